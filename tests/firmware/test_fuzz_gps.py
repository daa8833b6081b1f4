"""The GPS's input path under libFuzzer (firmware/fuzz/fuzz_gps.c, the gyro board's driver with
ASan and UBSan, its invariants G1-G5): seeds made here from the UBX spec (hexsil.protocol.ubx) run
clean and reach the NAV decoding; 20 s of fuzzing from them finds nothing."""
from __future__ import annotations

import re
import shutil
import struct
import subprocess
from pathlib import Path

import pytest

from hexsil.protocol.ubx import frame

FW = Path(__file__).resolve().parents[2] / "firmware"
BIN = FW / "build" / "fuzz" / "fuzz_gps"
SECONDS = 20
MIN_EXECS = 2000           # a busy 2-core machine runs ~18,000/s idle: a floor far under it


def epoch(itow: int, fix: int = 3, flags: int = 0x0D) -> bytes:
    pos = frame(1, 0x02, struct.pack("<IiiiiII", itow, 1491652300, -353632610, 5000, 5000, 2121, 3000))
    sol = bytearray(52)
    struct.pack_into("<I", sol, 0, itow)
    sol[10], sol[11], sol[47] = fix, flags, 10
    struct.pack_into("<H", sol, 44, 120)
    vel = frame(1, 0x12, struct.pack("<IiiiIIiII", itow, 123, -45, 6, 131, 131, 34000000, 17, 800000))
    return pos + frame(1, 0x06, bytes(sol)) + vel


SEEDS = {
    "factory_gga": b"\x10" + b"$GPGGA,000001.00,3521.79566,S,14909.91380,E,1,10,1.20,0.0,M,0.0,M,,*7A\r\n" * 3,
    "ack_then_epochs": b"\x28" + frame(5, 1, b"\x06\x00") + epoch(200) + epoch(400) + epoch(600, fix=0, flags=0),
    "epochs_1_byte_a_call": b"\x00" + epoch(1000) + epoch(1200),
    "cut_and_bad": b"\x3f" + epoch(200)[:50] + bytes((0xB5, 0x62, 1, 2, 0xFF, 0xFF)) + epoch(400)[:-1] + b"\x00",
}


@pytest.fixture(scope="module")
def seeds(tmp_path_factory) -> Path:
    if shutil.which("clang") is None:
        pytest.fail("clang is missing: tools/bootstrap installs it (tools/apt-packages.txt)")
    r = subprocess.run(["make", "-C", str(FW / "fuzz"), "gps"], capture_output=True, text=True)
    assert r.returncode == 0 and "warning" not in (r.stdout + r.stderr).lower(), r.stdout + r.stderr
    d = tmp_path_factory.mktemp("gps_seeds")
    for name, data in SEEDS.items():
        (d / name).write_bytes(data)
    return d


def run(tmp: Path, seeds: Path, *args: str) -> str:
    work = tmp / "work"
    work.mkdir(exist_ok=True)
    r = subprocess.run([str(BIN), f"-artifact_prefix={tmp}/", "-timeout=10", *args, str(work), str(seeds)],
                       capture_output=True, text=True, timeout=SECONDS * 4 + 60, cwd=tmp)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log[-3000:]
    return log


def test_the_seeds_run_clean_and_reach_the_nav_decoding(seeds, tmp_path):
    log = run(tmp_path, seeds, "-runs=0")
    cov = int(re.findall(r"\bcov: (\d+)", log)[-1])
    assert cov >= 120, log[-2000:]    # 129 with clang 14; a byte alone reaches 29: the decode, the bring-up


def test_twenty_seconds_of_fuzzing_finds_nothing(seeds, tmp_path):
    log = run(tmp_path, seeds, f"-max_total_time={SECONDS}", "-print_final_stats=1")
    execs = int(re.search(r"stat::number_of_executed_units:\s*(\d+)", log).group(1))
    assert execs >= MIN_EXECS and "invariant" not in log, log[-2000:]
