"""A wheel that works: built from the checkout, installed into a clean venv outside it, and run
from somewhere else, it finds its data by package name and builds its firmware into the user's
cache, never into the checkout.

One module fixture builds the wheel (from a copy of the checkout, so that setuptools' build/
and egg-info land in tmp, not in the repository) and installs it with --no-deps into a new venv
whose dependencies come from the running venv through a .pth file holding a plain path line.
A plain path in a .pth is added to sys.path but not processed as a site dir, so the checkout's
editable finder (a .pth import line in that site-packages) stays off: the tests check it.
"""
from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import time
import tomllib
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
VERSION = PYPROJECT["project"]["version"]
SCENARIOS = {"failsafe_outage", "paper_5_1_takeoff", "paper_5_2_pitch", "paper_5_3_roll", "paper_5_4_yaw",
             "seat_balance", "gyro_hover", "gyro_keys", "gyro_landing", "gyro_failsafe", "motor_loss"}
TIMEOUT = 600


# ---------------------------------------------------------------------------------------------
# building and installing, once per module

def _build_offline() -> bool:
    """Can this interpreter build the wheel without build isolation (no download)?

    Every build-system requirement must be installed here, and setuptools must have bdist_wheel
    (built in from 70.1; before that it comes from the `wheel` package)."""
    from packaging.requirements import Requirement
    from packaging.version import Version
    for text in PYPROJECT["build-system"]["requires"]:
        req = Requirement(text)
        try:
            have = importlib.metadata.version(req.name)
        except importlib.metadata.PackageNotFoundError:
            return False
        if not req.specifier.contains(have, prereleases=True):
            return False
    return (Version(importlib.metadata.version("setuptools")) >= Version("70.1")
            or importlib.util.find_spec("wheel") is not None)


def _copy_checkout(dst: Path) -> Path:
    """The checkout's files without what is built or installed (.git, .venv, out, build dirs)."""
    top = {".git", ".venv", ".pytest_cache", "out", "build", "dist"}

    def ignore(folder: str, names: list[str]) -> set[str]:
        here = Path(folder).resolve()
        skip = {n for n in names if n == "__pycache__" or n.endswith((".pyc", ".egg-info"))}
        if here == ROOT:
            skip |= top & set(names)
        if here == ROOT / "firmware":
            skip |= {"build"} & set(names)
        return skip

    shutil.copytree(ROOT, dst, ignore=ignore, symlinks=True)
    return dst


# What a run may write in the checkout and still keep the claim: the running venv, whose packages
# the new venv imports (their byte-code caches are Python's, not the wheel's).
NOT_THE_CHECKOUTS = (".venv",)

# Each run sees the checkout through an overlay in a mount namespace of its own (`unshare`, as
# root): whatever it writes there lands in a scratch upper folder, so what that run wrote into the
# checkout is exactly that folder, whoever else (an editor, another test, another process writing
# into out/ or rebuilding firmware/build) writes into the real checkout meanwhile.
OVERLAY_FAILED = "hexsil test: the checkout's overlay could not be mounted"
_OVERLAY = r"""mount -t overlay overlay -o "lowerdir=$1,upperdir=$2,workdir=$3" "$1" || {
    echo "%s" >&2
    exit 125
}
shift 3
exec "$@"
""" % OVERLAY_FAILED


def _in_overlay(scratch: Path, argv: list[str]) -> tuple[list[str], Path]:
    """argv run with the checkout overlaid; the upper folder that gets what it writes there."""
    upper, work = scratch / "upper", scratch / "work"
    upper.mkdir(parents=True)
    work.mkdir()
    return ["unshare", "--mount", "--propagation", "private", "sh", "-c", _OVERLAY, "sh",
            str(ROOT), str(upper), str(work), *argv], upper


def _overlay_writes(upper: Path) -> list[str]:
    """Every path the run created, changed or deleted in the checkout (a deletion is a whiteout
    in the upper folder; a folder is listed only if empty: its files say the rest)."""
    out = []
    for p in upper.rglob("*"):
        rel = p.relative_to(upper)
        if rel.parts[0] in NOT_THE_CHECKOUTS or (p.is_dir() and not p.is_symlink() and any(p.iterdir())):
            continue
        out.append(str(rel))
    return sorted(out)


_overlay_ok: bool | None = None


def overlay_available(scratch: Path) -> bool:
    """Can this machine run a command with the checkout overlaid (root, and mount namespaces)?"""
    global _overlay_ok
    if _overlay_ok is None:
        _overlay_ok = False
        if shutil.which("unshare") and hasattr(os, "geteuid") and os.geteuid() == 0:
            argv, upper = _in_overlay(scratch / "probe", ["sh", "-c", f"test -f {ROOT}/pyproject.toml"])
            r = subprocess.run(argv, capture_output=True, timeout=60)
            _overlay_ok = r.returncode == 0 and not _overlay_writes(upper)
    return _overlay_ok


def _checkout_state() -> dict[str, tuple[int, int] | None]:
    """Without the overlay (not root): the checkout's own files (git's tracked files) and every
    file under the firmware's build folders (the checkout's build, firmware/build), each with its
    mtime and size. Only what the claim is about: out/, .venv, caches and other scratch are not
    looked at, so that what other processes write there cannot fail the test."""
    paths: set[Path] = set()
    r = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True, timeout=60)
    if r.returncode == 0:
        paths |= {ROOT / f for f in r.stdout.decode().split("\0") if f}
    else:                                      # (no git: a source tree) its files outside the scratch
        skip = {".git", ".venv", ".pytest_cache", "out", "build", "dist", "__pycache__"}
        paths |= {p for p in ROOT.rglob("*") if p.is_file() and not skip & set(p.relative_to(ROOT).parts)}
    for folder in (ROOT / "firmware").glob("build*"):
        paths |= {p for p in folder.rglob("*")} | {folder}
    state: dict[str, tuple[int, int] | None] = {}
    for p in paths:
        try:
            st = p.lstat()
            state[str(p.relative_to(ROOT))] = (st.st_mtime_ns, st.st_size)
        except FileNotFoundError:
            state[str(p.relative_to(ROOT))] = None
    return state


@dataclass
class Install:
    venv: Path
    site: Path          # the new venv's site-packages
    work: Path          # cwd of every run, outside the checkout
    home: Path
    cache: Path         # XDG_CACHE_HOME
    env: dict[str, str]
    runs: int = 0

    @property
    def python(self) -> Path:
        return self.venv / "bin" / "python"

    @property
    def hexsil(self) -> Path:
        return self.venv / "bin" / "hexsil"

    def run(self, *argv: str | Path) -> subprocess.CompletedProcess:
        """argv from the work folder; fails if it wrote anything into the checkout: through the
        overlay (root), anything at all but the running venv; else its own files and build."""
        cmd = [str(a) for a in argv]
        if overlay_available(self.home.parent):
            self.runs += 1
            cmd, upper = _in_overlay(self.home.parent / f"overlay-{self.runs}", cmd)
        else:
            before = _checkout_state()
        r = subprocess.run(cmd, cwd=self.work, env=self.env, capture_output=True, text=True, timeout=TIMEOUT,
                           stdin=subprocess.DEVNULL)
        if cmd[0] == "unshare":
            assert OVERLAY_FAILED not in r.stderr, r.stderr
            changed = _overlay_writes(upper)
        else:
            after = _checkout_state()
            changed = sorted(k for k in before.keys() | after.keys() if before.get(k, -1) != after.get(k, -1))
        assert not changed, f"{argv[1:]} wrote into the checkout: {changed}"
        return r


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("wheel")
    src = _copy_checkout(tmp / "src")
    dist = tmp / "dist"
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--disable-pip-version-check", "-q",
           "-w", str(dist), str(src)]
    if _build_offline():
        cmd.insert(4, "--no-build-isolation")
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT)
    assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stdout}{r.stderr}"
    wheels = sorted(dist.glob("hexsil-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> Install:
    tmp = tmp_path_factory.mktemp("install")
    assert ROOT not in tmp.resolve().parents
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=TIMEOUT)
    py = venv / "bin" / "python"
    r = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "--no-index",
                        "--disable-pip-version-check", "-q", str(wheel)],
                       capture_output=True, text=True, timeout=TIMEOUT)
    assert r.returncode == 0, r.stdout + r.stderr
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    deps = dict.fromkeys(sysconfig.get_paths()[k] for k in ("purelib", "platlib"))   # this venv's
    (site / "_hexsil_test_deps.pth").write_text("".join(f"{d}\n" for d in deps))
    work, home = tmp / "work", tmp / "home"
    work.mkdir()
    home.mkdir()
    env = {k: v for k, v in os.environ.items()
           if k not in {"PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP", "PYTHONUSERBASE", "VIRTUAL_ENV"}}
    env.update(HOME=str(home), XDG_CACHE_HOME=str(home / ".cache"), PYTHONNOUSERSITE="1",
               PATH=f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}")
    return Install(venv=venv, site=site, work=work, home=home, cache=home / ".cache", env=env)


# ---------------------------------------------------------------------------------------------
# the wheel

def test_the_wheel_is_named_for_the_version(wheel):
    assert wheel.name == f"hexsil-{VERSION}-py3-none-any.whl"


def test_the_wheel_holds_the_package_data(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())

    def under(prefix: str, suffix: str = "") -> set[str]:
        return {n for n in names if n.startswith(prefix) and n.endswith(suffix)}

    assert under("hexsil/sil/airframe/airframes/", ".toml") >= {"hexsil/sil/airframe/airframes/paper_table1.toml"}
    assert under("hexsil/sil/airframe/frames/", ".toml") == {"hexsil/sil/airframe/frames/hexa_x.toml",
                                                             "hexsil/sil/airframe/frames/hexa_plus.toml"}
    bundled = {Path(n).stem for n in under("hexsil/sil/scenarios/bundled/", ".toml")}
    assert bundled == SCENARIOS
    assert bundled == {p.stem for p in (ROOT / "sil/scenarios/bundled").glob("*.toml")}
    for f in ("keys.toml", "hexsil.xml", "lockstep.h", "generated/GENERATOR", "generated/c/protocol.h",
              "generated/c/hexsil_keys.h", "generated/c/mavlink_types.h", "generated/c/hexsil/mavlink.h",
              "generated/c/hexsil/mavlink_msg_hexsil_truth.h"):
        assert f"hexsil/protocol/{f}" in names, f
    # every generated C header of the checkout, none left behind
    want = {f"hexsil/protocol/{p.relative_to(ROOT / 'protocol')}" for p in (ROOT / "protocol/generated/c").rglob("*.h")}
    assert len(want) >= 20 and want <= names, sorted(want - names)
    assert "hexsil/groundstation/gs.tcss" in names
    # the firmware: its Makefile and every source it compiles, the generated config header too
    assert {"hexsil/firmware/Makefile", "hexsil/firmware/src/main.c", "hexsil/firmware/common/generated/fw_config.h",
            "hexsil/firmware/hal/hal.h", "hexsil/firmware/hal/host/hal_host.c",
            "hexsil/firmware/hal/sim/shm_plant.c", "hexsil/firmware/hal/lib/hal_lib.c",
            "hexsil/firmware/hal/avr/board_avr.c"} <= names
    sources = {f"hexsil/firmware/{p.relative_to(ROOT / 'firmware')}"
               for pat in ("src/*.[ch]", "common/*.h", "common/generated/*.h", "hal/*.h", "hal/*/*.[ch]")
               for p in (ROOT / "firmware").glob(pat)}
    assert len(sources) >= 30 and sources <= names, sorted(sources - names)
    assert not under("hexsil/firmware/build/"), "a build of the checkout went into the wheel"
    assert not under("", ".pyc")


def test_the_wheel_installs_only_hexsil(wheel):
    z = zipfile.ZipFile(wheel)
    tops = {n.split("/", 1)[0] for n in z.namelist()}
    assert tops == {"hexsil", f"hexsil-{VERSION}.dist-info"}, tops
    assert z.read(f"hexsil-{VERSION}.dist-info/top_level.txt").decode().split() == ["hexsil"]
    entry = z.read(f"hexsil-{VERSION}.dist-info/entry_points.txt").decode()
    assert re.search(r"^hexsil = hexsil\.cli:main$", entry, re.M), entry


# ---------------------------------------------------------------------------------------------
# the install

PROBE = r"""
import importlib.util, sys
from pathlib import Path
import hexsil, hexsil.sil, hexsil.protocol, hexsil.groundstation, hexsil.groundstation.app as app
from hexsil.sil.backends import build
from hexsil.sil.scenarios.scenario import SCENARIO_DIR
from hexsil.sil.airframe import list_airframes
from hexsil.protocol import keys
print("file", hexsil.__file__)
for m in (hexsil.sil, hexsil.protocol, hexsil.groundstation):
    print("file", m.__file__)
print("version", hexsil.__version__)
for top in ("sil", "protocol", "groundstation", "firmware"):
    print("top", top, importlib.util.find_spec(top) is not None)
print("finders", [type(f).__name__ for f in sys.meta_path if "editable" in repr(f).lower()])
print("firmware", build.FIRMWARE_DIR)
print("build", build.BUILD_DIR)
print("scenarios", SCENARIO_DIR, len(list(SCENARIO_DIR.glob("*.toml"))))
print("airframes", ",".join(list_airframes()))
print("keys", len(keys.KEYS))
print("css", (Path(app.__file__).parent / app.GroundStation.CSS_PATH).is_file())
"""


def _probe(installed: Install) -> dict[str, list[str]]:
    r = installed.run(installed.python, "-c", PROBE)
    assert r.returncode == 0, r.stderr
    out: dict[str, list[str]] = {}
    for line in r.stdout.splitlines():
        k, _, v = line.partition(" ")
        out.setdefault(k, []).append(v)
    return out


def test_the_installed_package_is_the_wheel_not_the_checkout(installed):
    site = installed.site.resolve()
    p = _probe(installed)
    files = [Path(f).resolve() for f in p["file"]]
    assert len(files) == 4
    for f in files:
        assert site in f.parents, f"{f} is not in the new venv's {site}"
        assert ROOT not in f.parents, f
    assert files[0] == site / "hexsil" / "__init__.py"
    assert files[1] == site / "hexsil" / "sil" / "__init__.py"
    assert p["version"] == [VERSION]
    # nothing importable as a top-level sil, protocol, groundstation or firmware
    assert p["top"] == [f"{t} False" for t in ("sil", "protocol", "groundstation", "firmware")]
    assert p["finders"] == ["[]"], "the checkout's editable finder is active in the new venv"
    # the firmware's sources are the installed ones; it builds into the user cache
    assert Path(p["firmware"][0]) == site / "hexsil" / "firmware"
    assert Path(p["build"][0]) == installed.cache / "hexsil" / f"firmware-{VERSION}"
    scen_dir, n = p["scenarios"][0].rsplit(" ", 1)
    assert Path(scen_dir) == site / "hexsil" / "sil" / "scenarios" / "bundled" and int(n) == len(SCENARIOS)
    assert "paper_table1" in p["airframes"][0].split(",")
    assert p["keys"] == ["9"]                       # keys.toml, the nine commands
    assert p["css"] == ["True"]
    assert not list(installed.site.glob("*.egg-link"))
    assert sorted(x.name for x in installed.site.iterdir() if not x.name.startswith("_")) == \
        ["hexsil", f"hexsil-{VERSION}.dist-info"]


# ---------------------------------------------------------------------------------------------
# the command, from a folder outside the checkout

def test_version(installed):
    r = installed.run(installed.hexsil, "--version")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == f"hexsil {VERSION}"


def test_a_write_into_the_checkout_is_caught(installed):
    """The check itself: a run that writes into the checkout's firmware build (and, through the
    overlay, touches a tracked file) fails as one that wrote into the checkout; through the
    overlay the real checkout never sees the write."""
    overlay = overlay_available(installed.home.parent)
    probe = ROOT / "firmware" / "build" / f".hexsil-wheel-test-{os.getpid()}"
    made_dir = not probe.parent.exists()
    code = f"import os; os.makedirs({str(probe.parent)!r}, exist_ok=True); open({str(probe)!r}, 'w').write('x')"
    if overlay:
        code += f"; os.utime({str(ROOT / 'pyproject.toml')!r})"
    try:
        with pytest.raises(AssertionError, match="wrote into the checkout") as caught:
            installed.run(installed.python, "-c", code)
        assert f"firmware/build/{probe.name}" in str(caught.value), caught.value
        if overlay:
            assert "pyproject.toml" in str(caught.value), caught.value
            assert not probe.exists(), "the overlay let the write through to the checkout"
    finally:
        if not overlay:                       # (then the write was real: take it back)
            probe.unlink(missing_ok=True)
            if made_dir:
                shutil.rmtree(probe.parent, ignore_errors=True)


def test_fly_plots_into_the_out_folder(installed):
    r = installed.run(installed.hexsil, "fly", "--plot", "--out", "OUT")
    assert r.returncode == 0, r.stderr
    png = installed.work / "OUT" / "fly.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert (installed.work / "OUT" / "trajectory.csv").stat().st_size > 1000
    assert "wrote OUT/fly.png" in r.stdout.splitlines()
    # the paper-compatible replay hovers near the paper's 46.26 m (sec. 5.1)
    row = next(line for line in r.stdout.splitlines() if line.startswith("paper-compatible"))
    max_alt = float(re.findall(r"([-\d.]+)m\b", row)[3])
    assert max_alt == pytest.approx(46.26, abs=0.5), row


def test_sim_scenario_builds_the_firmware_into_the_user_cache(installed):
    fw_dir = installed.cache / "hexsil" / f"firmware-{VERSION}"
    binary = fw_dir / "host" / "hexsil-fw"
    assert not binary.exists(), "the cache should start empty"
    start = time.time()
    r = installed.run(installed.hexsil, "sim", "--scenario", "paper_5_1_takeoff", "--pacing", "0",
                      "--no-pty", "--truth-port", "0")
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.strip().splitlines()
    assert lines[0] == "scenario paper-5.1-takeoff: PASS (backend process)", r.stdout
    checks = [line for line in lines[1:] if line.lstrip().startswith("t=")]
    assert len(checks) == 3 and all(" ok " in c and "FAIL" not in c for c in checks), r.stdout
    # built fresh, by make, into $XDG_CACHE_HOME/hexsil/firmware-<version>
    assert binary.is_file() and os.access(binary, os.X_OK)
    assert binary.stat().st_mtime >= start - 1
    assert (fw_dir / "lib" / "libhexsil_plantside.so").is_file()
    assert not list(installed.site.joinpath("hexsil", "firmware").glob("build*"))


def test_gs_help(installed):
    r = installed.run(installed.hexsil, "gs", "--help")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("usage: hexsil gs")
    for opt in ("--port", "--baud", "--truth-port", "--duration", "--tlog"):
        assert opt in r.stdout
