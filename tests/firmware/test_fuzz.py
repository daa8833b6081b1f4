"""The fuzzer (firmware/fuzz): it builds, every seed runs clean, a bounded fuzz of about a
minute finds nothing, the seeds are what make_corpus.py makes, and the harness does catch a
broken invariant. fuzz_input.c lists the invariants; ./dev fuzz runs the longer campaign."""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

FW = Path(__file__).resolve().parents[2] / "firmware"
FUZZ = FW / "fuzz"
BUILD = FW / "build" / "fuzz"
CORPUS = FUZZ / "corpus"

FUZZ_SECONDS = 60          # libFuzzer's -max_total_time: the fuzz is bounded by time, not by a count
# What a minute must reach on any machine, however loaded (a rate is a benchmark, not a test): a
# floor of executions, and the coverage the committed seeds reach by themselves. On the 2-core
# reference machine a minute runs 10,600-11,800 executions (177-194/s) when idle; a busy machine
# gets a fraction of that, so the floor is a few hundred.
MIN_EXECS = 500
# The committed seeds alone (-runs=0; test_every_seed_runs_clean prints it) reach cov: 910 (30
# seeds) and 914 (31, with the keypad-run seed), the same on each of 3 runs (clang/libFuzzer 14);
# a little below that, so a small firmware change does not trip it while a harness that no longer
# reaches the seeds' paths does.
MIN_COV = 890


def _fuzz(binary: Path, tmp: Path, *args: str, timeout: float) -> subprocess.CompletedProcess:
    """libFuzzer with a scratch corpus first (new units go there, never into the seeds)."""
    work = tmp / "work"
    work.mkdir(exist_ok=True)
    return subprocess.run([str(binary), f"-artifact_prefix={tmp}/", "-timeout=10", *args, str(work), str(CORPUS)],
                          capture_output=True, text=True, timeout=timeout, cwd=tmp)


def _cov(log: str) -> int:
    found = re.findall(r"\bcov: (\d+)", log)
    assert found, log[-2000:]
    return int(found[-1])


def _findings(tmp: Path, log: str) -> str:
    units = sorted(p.name for p in tmp.glob("*-*") if p.is_file())
    broken = [l for l in log.splitlines() if l.startswith("hexsil fuzz:") or "ERROR" in l or "SUMMARY" in l]
    return "findings: %s\n%s\n...\n%s" % (units, "\n".join(broken[:20]), log[-3000:])


@pytest.fixture(scope="module")
def harnesses() -> dict[str, Path]:
    if shutil.which("clang") is None:
        pytest.fail("clang is missing: tools/bootstrap installs it (tools/apt-packages.txt)")
    r = subprocess.run(["make", "-C", str(FUZZ), "all", "selftest"], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "warning" not in out.lower(), out
    return {"fuzz": BUILD / "fuzz_input", "selftest": BUILD / "fuzz_input_selftest"}


def test_the_corpus_is_what_make_corpus_makes(tmp_path):
    r = subprocess.run([sys.executable, str(FUZZ / "make_corpus.py"), "--out", str(tmp_path)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    made = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    committed = {p.name: p.read_bytes() for p in CORPUS.iterdir()}
    assert sorted(made) == sorted(committed), "run firmware/fuzz/make_corpus.py and commit firmware/fuzz/corpus"
    assert len(made) >= 15
    for name in made:
        assert made[name] == committed[name], f"{name} differs from make_corpus.py's: rerun it and commit"


def test_every_seed_runs_clean(harnesses, tmp_path, capsys):
    r = _fuzz(harnesses["fuzz"], tmp_path, "-runs=0", timeout=120)
    log = r.stdout + r.stderr
    assert r.returncode == 0, _findings(tmp_path, log)
    assert re.search(rf"seed corpus: files: {len(list(CORPUS.iterdir()))}\b", log), log[-2000:]
    with capsys.disabled():
        print(f"\nfuzz seeds: {len(list(CORPUS.iterdir()))} run clean, cov: {_cov(log)}")
    assert _cov(log) >= MIN_COV, f"the seeds reach cov {_cov(log)} (want >= {MIN_COV}): remeasure and set MIN_COV"


def test_a_minute_of_fuzzing_finds_nothing(harnesses, tmp_path, capsys, record_property):
    r = _fuzz(harnesses["fuzz"], tmp_path, f"-max_total_time={FUZZ_SECONDS}", "-print_final_stats=1",
              timeout=FUZZ_SECONDS * 4 + 60)
    log = r.stdout + r.stderr
    assert r.returncode == 0, _findings(tmp_path, log)
    execs = int(re.search(r"stat::number_of_executed_units:\s*(\d+)", log).group(1))
    rate = int(re.search(r"stat::average_exec_per_sec:\s*(\d+)", log).group(1))
    cov = _cov(log)
    record_property("fuzz_executions", execs)
    record_property("fuzz_cov", cov)
    with capsys.disabled():
        print(f"\nfuzz {FUZZ_SECONDS} s: {execs} executions ({rate}/s), cov: {cov}, "
              f"corpus {len(list((tmp_path / 'work').iterdir()))} new units, no findings")
    assert execs >= MIN_EXECS, f"{execs} executions in {FUZZ_SECONDS} s (want >= {MIN_EXECS})"
    assert cov >= MIN_COV, f"cov {cov} after {FUZZ_SECONDS} s (want >= {MIN_COV}, the seeds' cov less a margin)"


def test_the_harness_catches_a_broken_invariant(harnesses, tmp_path):
    """The selftest build treats a valid ARM frame as no unlock request: the unlock seeds
    break "no unlock without a request" at once, and libFuzzer reports the crash."""
    r = _fuzz(harnesses["selftest"], tmp_path, "-max_total_time=30", timeout=150)
    log = r.stdout + r.stderr
    assert r.returncode != 0, log[-2000:]
    assert "hexsil fuzz: invariant broken" in log and "unlocked without an unlock request" in log, log[-2000:]
    assert "deadly signal" in log
    assert list(tmp_path.glob("crash-*")), log[-2000:]
