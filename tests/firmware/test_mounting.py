"""Both ADXL335 mountings (sil/airframe: adxl335.mounting), through the firmware.

The firmware is built for an airframe, mounting included (tools/generate.py, FW_ACC_SIGN_*).
The default is the paper's, "bottom" (under the microcontroller, sec. 6: -1 g on z at rest).
Here a variant is built for "top" (+1 g at rest, y and z flipped) with the generator's
--fw-config, from a copy of the tree, and:
- the top build on a top-mounted part, on the lab seat in the realistic world, holds the seat
  level with a weak motor and tilts to the paper's ~10 degrees with its key, as the default
  build does on the default part (tests/sil/test_balance.py);
- a build for one mounting on a part mounted the other way reads ~2 g of z offset at unlock and
  refuses it: a wrong build never spins a motor. Always, not only for these seeds: the z limit
  (0.88 g) lies below 2 g less the worst legal part's offset and sensitivity error (1.1 g);
  tests/firmware/test_level_and_held.py refuses that worst part.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import hexsil.sil.backends as backends
from hexsil.sil.airframe import AIRFRAME_DIR
from hexsil.sil.scenarios.balance import SETTLED_AFTER_S, TAKEOFF_S, seat_flight
from hexsil.sil.scenarios.scenario import Event

TOP = Path(__file__).resolve().parents[2]


def _variant_airframe(tmp: Path) -> Path:
    text = (AIRFRAME_DIR / "paper_table1.toml").read_text()
    assert 'mounting = "bottom"' in text
    path = tmp / "paper_table1_top.toml"
    path.write_text(text.replace('mounting = "bottom"', 'mounting = "top"', 1).replace(
        'name = "paper_table1"', 'name = "paper_table1_top"', 1))
    return path


@pytest.fixture(scope="module")
def top(tmp_path_factory):
    """(the top-mounted airframe, the host firmware built for it)."""
    tmp = tmp_path_factory.mktemp("top_mount")
    airframe = _variant_airframe(tmp)
    tree = tmp / "tree"
    shutil.copytree(TOP / "firmware", tree / "firmware", ignore=shutil.ignore_patterns("build", "build-*"))
    shutil.copytree(TOP / "protocol", tree / "protocol", ignore=shutil.ignore_patterns("__pycache__"))
    config = tree / "firmware" / "config.toml"
    text = config.read_text()
    assert 'airframe = "paper_table1"' in text
    config.write_text(text.replace('airframe = "paper_table1"', f'airframe = "{airframe}"', 1))
    subprocess.run([sys.executable, str(TOP / "tools" / "generate.py"), "--fw-config", str(config), "--out", str(tree)],
                   check=True, capture_output=True, text=True)
    header = (tree / "firmware" / "common" / "generated" / "fw_config.h").read_text()
    assert "#define FW_ACC_SIGN_Y -1" in header and "#define FW_ACC_SIGN_Z -1" in header
    build = tmp / "build"
    r = subprocess.run(["make", "-s", "-C", str(tree / "firmware"), f"B={build}", "host"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return airframe, build / "host" / "hexsil-fw"


def _with_binary(monkeypatch, binary: Path | None) -> None:
    if binary is not None:
        monkeypatch.setattr(backends, "build_host", lambda asan=False, board="paper": binary)   # a paper build


def test_the_top_build_balances_a_top_mounted_part_on_the_seat(top, monkeypatch):
    airframe, binary = top
    _with_binary(monkeypatch, binary)
    hold = 20.0
    f = seat_flight(1, 0.95, 1, duration_s=hold + 3.0, backend="process", sim={"airframe": str(airframe)},
                    keys=(Event(hold, "hold", keys=(6,), for_s=3.0),))
    settled = f.tilt_deg[(f.t >= TAKEOFF_S + SETTLED_AFTER_S) & (f.t < hold)]
    assert len(settled) > 100 and settled.mean() <= 1.0 and settled.max() <= 2.0, (settled.mean(), settled.max())
    pitch = [s["pitch_deg"] for s in f.samples if hold + 2.0 < s["t"] <= hold + 3.0]
    assert 8.0 < min(pitch) and max(pitch) < 12.0, (min(pitch), max(pitch))


@pytest.mark.parametrize("build, part", [("top", "bottom"), ("bottom", "top")])
def test_a_build_for_the_other_mounting_refuses_the_unlock(top, monkeypatch, build, part):
    airframe, binary = top
    _with_binary(monkeypatch, binary if build == "top" else None)
    sim = {"airframe": str(airframe)} if part == "top" else {}
    f = seat_flight(1, 1.0, 1, duration_s=6.0, backend="process", sim=sim)
    # no motor ever spun: the level calibration found 2 g on z and refused, each unlock
    assert all(s["rpm1"] < 1.0 and s["phase"] in (0, 1, -1) for s in f.samples)
    assert f.samples[-1]["phase"] == 0
