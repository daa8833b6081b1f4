"""The install is complete (issue 26): every file the builds and tests take from Debian comes
from a package that tools/bootstrap installs, with its dependencies alone. bootstrap installs
tools/apt-packages.txt with --no-install-recommends, so a file that comes only with a
recommended package (clang's libFuzzer runtime, libclang-rt-*-dev, before issue 26) is there on
a machine where someone once installed it by hand, and missing on a new one. `./dev fresh` is the
rehearsal on a machine that never saw the project; this is the check that runs in CI."""
from __future__ import annotations

import shutil
import subprocess
from functools import lru_cache
from pathlib import Path

import pytest

TOP = Path(__file__).resolve().parents[2]
LISTED = [line.split()[0] for line in (TOP / "tools" / "apt-packages.txt").read_text().splitlines()
          if line.split() and not line.lstrip().startswith("#")]


def _clang_file(name: str) -> str:
    return subprocess.run(["clang", f"-print-file-name={name}"], capture_output=True, text=True,
                          check=True).stdout.strip()


# what the builds and tests use from Debian: (what, how to find the file)
USED = {
    "avr-gcc": lambda: shutil.which("avr-gcc"),
    "avr-libc's io.h": lambda: "/usr/lib/avr/include/avr/io.h",
    "avr-objcopy": lambda: shutil.which("avr-objcopy"),
    "simavr's headers": lambda: "/usr/include/simavr/sim_avr.h",
    "libelf's header": lambda: "/usr/include/libelf.h",
    "clang": lambda: shutil.which("clang"),
    "libFuzzer's runtime": lambda: _clang_file("libclang_rt.fuzzer-x86_64.a"),
    "ASan's runtime": lambda: _clang_file("libclang_rt.asan_static-x86_64.a"),
    "gcc": lambda: shutil.which("gcc"),
    "make": lambda: shutil.which("make"),
    "avrdude": lambda: shutil.which("avrdude"),
    "avr-gdb": lambda: shutil.which("avr-gdb"),
    "pgrep": lambda: shutil.which("pgrep"),          # procps: not in a minimal Debian (./dev fresh found it)
}


@lru_cache(maxsize=1)
def _closure() -> frozenset[str]:
    """The listed packages and everything they depend on (pre-depends too), never what they
    only recommend or suggest: what bootstrap's apt-get brings to a new machine."""
    r = subprocess.run(["apt-cache", "depends", "--recurse", "--installed", "--no-recommends", "--no-suggests",
                        "--no-conflicts", "--no-breaks", "--no-replaces", "--no-enhances", *LISTED],
                       capture_output=True, text=True, check=True)
    return frozenset(line.strip().split(":")[0] for line in r.stdout.splitlines() if not line.startswith(" "))


@pytest.mark.parametrize("what", sorted(USED))
def test_what_the_builds_use_comes_with_the_listed_packages(what):
    assert shutil.which("dpkg") and shutil.which("apt-cache"), "a Debian machine: dpkg and apt-cache"
    path = USED[what]()
    assert path and Path(path).exists(), f"{what}: not on this machine ({path}); tools/bootstrap installs it"
    owner = subprocess.run(["dpkg", "-S", str(Path(path).resolve())], capture_output=True, text=True)
    assert owner.returncode == 0, f"{what}: {path} belongs to no Debian package: {owner.stderr.strip()}"
    packages = {p.strip().split(":")[0] for p in owner.stdout.split(":", 1)[0].split(",")}
    assert packages & _closure(), (f"{what} ({path}) comes from {sorted(packages)}, which no package in "
                                   f"tools/apt-packages.txt depends on: list it there")


def test_bootstrap_installs_exactly_the_list_without_recommends():
    text = (TOP / "tools" / "bootstrap").read_text()
    assert "tools/apt-packages.txt" in text and "--no-install-recommends" in text
    assert "libclang-rt-dev" in LISTED and len(LISTED) == len(set(LISTED))
