"""The vertical law (firmware/src/vertical.h), flown through the firmware in the SIL: the climb
rate the keys ask for, the height held once they are released, the descent, and the failsafe's
landing from 10 m and 50 m. The paper's ideal world where free flight lasts; the default,
realistic world for as long as the paper's board holds level (docs/firmware.md, the limits)."""
from __future__ import annotations

import numpy as np
import pytest

from hexsil.sil.scenarios.vertical import climb_hold_descend, failsafe_from

IDEAL = {"world": "ideal"}
SEEDS = (1, 2, 3)


@pytest.mark.parametrize("seed", SEEDS)
def test_the_keys_climb_hold_and_descend_at_the_rate_asked(seed):
    f, tm = climb_hold_descend(seed, sim=IDEAL)
    r, d, e = tm["release"], tm["descend"], tm["descend_end"]
    # 7 held: +1 m/s (the estimate's; the ideal world's sensor has no scale error)
    assert 0.9 < f.mean_climb(r - 3.0, r) < 1.1
    # released: braked within 2.5 s, then the height where it stopped is held within the
    # estimate's drift (the ADC's quantization: bench/bench_vertical.py, README)
    settled = f.t[(f.t > r) & (np.abs(f.climb) > 0.1)]
    assert settled.max() - r < 2.5, f"still moving {settled.max() - r:.2f} s after the release"
    stop = f.alt[f.at(r + 3.0)]
    held = f.alt[(f.t >= r + 3.0) & (f.t <= d)]
    assert np.abs(held - stop).max() < 2.5, f"height error {np.abs(held - stop).max():.2f} m"
    # 8 held: -1 m/s, above the landing height
    assert -1.2 < f.mean_climb(d + 1.5, e) < -0.8
    # released again: holds
    assert np.abs(f.climb[f.t > e + 3.0]).max() < 0.25


@pytest.mark.parametrize("seed", SEEDS)
def test_the_failsafe_lands_softly_from_10_m(seed):
    f, began = failsafe_from(10.0, seed, sim=IDEAL)
    assert 9.0 < f.alt[f.at(began)] < 12.0
    t_td, speed = f.first_touchdown()
    assert t_td > began
    assert speed <= 1.5, f"touchdown at {speed:.2f} m/s"
    end = f.last()
    assert end["phase"] == 0 and end["failsafe"] == 2, "locked by the failsafe on the ground"
    assert max(end[f"rpm{i}"] for i in range(1, 7)) < 100 and end["on_ground"] == 1 and end["crashed"] == 0
    # the motors stopped only on the ground: no drop
    stopped = [s["t"] for s in f.samples if s["t"] > began and s["phase"] == 0]
    assert stopped and stopped[0] >= t_td


@pytest.mark.parametrize("seed", (1, 2))
def test_the_failsafe_from_50_m_ends_on_the_ground(seed):
    f, began = failsafe_from(50.0, seed, sim=IDEAL)
    assert f.alt[f.at(began)] > 45.0
    end = f.last()
    assert end["on_ground"] == 1 and end["phase"] == 0
    assert max(end[f"rpm{i}"] for i in range(1, 7)) < 100
