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
    still = f.t[(f.t > r) & (f.t < d) & (np.abs(f.climb) < 0.1)]
    assert still[0] - r < 2.5, f"still moving {still[0] - r:.2f} s after the release"
    stop = f.alt[f.at(r + 3.0)]
    held = f.alt[(f.t >= r + 3.0) & (f.t <= d)]
    assert np.abs(held - stop).max() < 2.5, f"height error {np.abs(held - stop).max():.2f} m"
    # 8 held: -1 m/s, above the landing height
    assert -1.2 < f.mean_climb(d + 1.5, e) < -0.8
    # released again: holds
    assert np.abs(f.climb[f.t > e + 3.0]).max() < 0.25


# the realistic world's free flight tips within seconds (the paper's board cannot see the tilt):
# its law is flown on the mast, where the craft cannot tilt (sil/plant)
WORLDS = [("ideal", {"world": "ideal"}), ("realistic-mast", {"world": "realistic", "mount": "mast"})]
TEN_M = [(w, sim, seed) for w, sim in WORLDS for seed in SEEDS]


@pytest.mark.parametrize("world, sim, seed", TEN_M, ids=[f"{w}-{s}" for w, _, s in TEN_M])
def test_the_failsafe_lands_softly_from_10_m(world, sim, seed):
    f, began = failsafe_from(10.0, seed, sim=sim)
    assert 9.0 < f.alt[f.at(began)] < 12.5
    t_td, speed = f.first_touchdown()
    assert t_td > began
    assert speed <= 1.5, f"touchdown at {speed:.2f} m/s"
    end = f.last()
    assert end["phase"] == 0 and end["failsafe"] == 2, "locked by the failsafe on the ground"
    assert max(end[f"rpm{i}"] for i in range(1, 7)) < 100 and end["on_ground"] == 1 and end["crashed"] == 0
    # the motors stopped only on the ground: no drop
    stopped = [s["t"] for s in f.samples if s["t"] > began and s["phase"] == 0]
    assert stopped and stopped[0] >= t_td


FIFTY_M = [("ideal", IDEAL, 1), ("ideal", IDEAL, 2), ("realistic-mast", WORLDS[1][1], 1),
           ("realistic-free", {"world": "realistic"}, 1)]


@pytest.mark.parametrize("world, sim, seed", FIFTY_M, ids=[f"{w}-{s}" for w, _, s in FIFTY_M])
def test_the_failsafe_from_50_m_ends_on_the_ground(world, sim, seed):
    """Above 10 m the estimate drifts: the touchdown's speed is measured (README), not bounded
    here; every descent ends on the ground, locked. In the realistic world's free flight the craft
    tips and falls long before (the crash check locks it)."""
    f, began = failsafe_from(50.0, seed, sim=sim)
    if world != "realistic-free":
        assert f.alt[f.at(began)] > 25.0     # "50 m" by the estimate: a long climb drifts (tilt, README)
    end = f.last()
    assert end["on_ground"] == 1 and end["phase"] == 0
    assert max(end[f"rpm{i}"] for i in range(1, 7)) < 100
    t_td, _ = f.first_touchdown()                        # the motors stopped only on the ground
    stopped = [s["t"] for s in f.samples if s["t"] > 3.0 and s["phase"] == 0]
    assert stopped and stopped[0] >= t_td
    if end["crashed"]:
        assert end["crash"] in (1, 2)                    # the crash check's lock, impact or tipped


# The accelerometer's bias drifting after the level calibration (temperature: the ADXL335's z
# offset moves ~1 mg per degree), on the mast, with a weak motor besides. Within the fallback's
# envelope (fallback_bias_mps2 = 0.012 in firmware/config.toml) the descent stays soft; past it
# the bound breaks and only the escalation under the ground brings the craft down (README).
WEAK = ("SIM_ENGINE_FAIL=4", "SIM_ENGINE_MUL=0.9")
MAST = {"world": "realistic", "mount": "mast"}
WITHIN = [(b, seed) for b in (0.01, -0.01) for seed in SEEDS]


def _landed_and_locked(f, began):
    end = f.last()
    assert end["phase"] == 0 and end["failsafe"] == 2 and end["on_ground"] == 1, "locked by the failsafe on the ground"
    assert max(end[f"rpm{i}"] for i in range(1, 7)) < 100
    t_td, speed = f.first_touchdown()
    stopped = [s["t"] for s in f.samples if s["t"] > began and s["phase"] == 0]
    assert stopped and stopped[0] >= t_td, "the motors stopped only on the ground"
    return t_td, speed


@pytest.mark.parametrize("bias, seed", WITHIN, ids=[f"{b:+g}-{s}" for b, s in WITHIN])
def test_a_bias_drift_within_the_envelope_still_lands_softly(bias, seed):
    f, began = failsafe_from(10.0, seed, sim=MAST, margin_s=120.0, faults=WEAK + (f"SIM_ACC1_BIAS_Z={bias}",))
    t_td, speed = _landed_and_locked(f, began)
    assert speed <= 1.5, f"touchdown at {speed:.2f} m/s"
    assert f.alt.max() < 15.0, "it never climbed away"
    assert f.last()["crash"] == 0


BEYOND = [(b, seed) for b in (0.02, -0.02) for seed in SEEDS]


@pytest.mark.parametrize("bias, seed", BEYOND, ids=[f"{b:+g}-{s}" for b, s in BEYOND])
def test_a_bias_drift_beyond_the_envelope_still_ends_on_the_ground(bias, seed):
    """Twice the envelope: the bound breaks, and the fallback's escalation under the ground (by
    the model or by the estimate, which drifts down with a +z bias) brings the craft down: before
    it, a +0.02 m/s^2 drift climbed away to 135-186 m. Measured: up to 15 m, down at up to 1.73 m/s."""
    f, began = failsafe_from(10.0, seed, sim=MAST, margin_s=200.0, faults=(f"SIM_ACC1_BIAS_Z={bias}",))
    _, speed = _landed_and_locked(f, began)
    assert f.alt.max() < 20.0, "it never climbed away"
    assert speed < 2.5 and f.last()["crash"] == 0


# a rough flight: gusts, yaw both ways, climbs and short descents (on the mast: the attitude keys
# would tilt the firmware's model, which the rod does not let the craft follow)
MANEUVERS = [((1,), 15.0, 4.0), ((2,), 25.0, 4.0), ((8,), 35.0, 2.0), ((7,), 42.0, 3.0), ((1,), 50.0, 8.0),
             ((8,), 65.0, 1.5), ((2,), 75.0, 3.0), ((8,), 90.0, 2.0), ((7,), 100.0, 2.5), ((1,), 110.0, 2.0)]


@pytest.mark.parametrize("seed", (1, 2))
def test_no_false_touchdown_in_two_minutes_of_rough_flight(seed):
    """On the mast (a vertical test stand, sil/plant: the realistic world's paper board cannot hold
    free flight level for two minutes), in gusts (5 m/s wind, 1.5 m/s turbulence), with a pilot
    keeping it between 4 and 12 m: the thrust model against the accelerometer never takes the air
    for the ground, and nothing locks."""
    from hexsil.sil.scenarios.vertical import piloted
    sim = {"world": "realistic", "mount": "mast",
           "params": ["SIM_WIND_SPD=5", "SIM_WIND_DIR=45", "SIM_WIND_TURB=1.5", "SIM_WIND_TURB_TC=1.0"]}
    f, land_at = piloted(seed, fly_s=120.0, maneuvers=MANEUVERS, sim=sim, land_within_s=0.0)
    air = [s for s in f.samples if 4.0 <= s["t"] <= land_at]
    assert land_at - 4.0 >= 120.0 and min(s["alt"] for s in air if s["t"] > 8.0) > 2.0
    assert all(s["on_ground"] == 0 for s in air)
    assert all(s["landed"] == 0 and s["phase"] == 4 and s["crash"] == 0 for s in air), "a false touchdown"
