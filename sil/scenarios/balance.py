"""The balance studies the tests and the benchmark share (tests/sil/test_balance.py,
bench/bench_balance.py): the paper's lab seat (Fig. 16) with one motor weak or strong and the
accelerometer's bias drifting after the level calibration, and free flight, hands off, until
the craft tips past 5 degrees. Both fly the firmware in the SIL on the paper's board (its
accelerometer-only balance is what they study; `sim` may say another), in the default world
unless told otherwise, and measure the truth's tilt (the angle between body z and the vertical)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.run import run_scenario
from hexsil.sil.scenarios.scenario import Event, Scenario
from hexsil.sil.scenarios.vertical import tilt_deg

UNLOCK_S = 0.5
TAKEOFF_S = 2.5            # the ascend key: after the ESC start and its level calibration
SETTLED_AFTER_S = 10.0     # the seat's figures count from this long after takeoff
SAMPLE_S = 0.05
BOARD = {"board": "paper"}  # the studies' board, named: not the default (the gyro board)


@dataclass(frozen=True)
class Flight:
    t: np.ndarray          # s
    tilt_deg: np.ndarray   # the truth's tilt from level
    samples: list

    def window(self, start_s: float) -> np.ndarray:
        return self.tilt_deg[self.t >= start_s]


def _fly(name: str, duration_s: float, events: list[Event], sim: dict, backend: str) -> Flight:
    sc = Scenario(name, duration_s, tuple(events), (), {"backend": backend, **BOARD, **sim})
    r = run_scenario(sc, SimConfig(pacing=0.0), sample_dt=SAMPLE_S)
    return Flight(np.array([s["t"] for s in r.samples]), tilt_deg(r.samples), r.samples)


def bias_drift(magnitude_mps2: float, heading_deg: float) -> tuple[str, ...]:
    """SIM_ACC1_BIAS_X/Y of a drift of this size in this direction (body x toward y)."""
    a = math.radians(heading_deg)
    return (f"SIM_ACC1_BIAS_X={magnitude_mps2 * math.cos(a):.6f}", f"SIM_ACC1_BIAS_Y={magnitude_mps2 * math.sin(a):.6f}")


def seat_flight(motor: int, factor: float, seed: int, *, duration_s: float = 25.0, drift_mps2: float = 0.1,
                drift_heading_deg: float = 45.0, keys: tuple[Event, ...] = (), sim: dict | None = None,
                backend: str = "inproc") -> Flight:
    """On the seat: motor `motor` (1..6) at `factor` of its thrust and torque from takeoff, and
    the accelerometer's bias drifting by drift_mps2 after the calibration (which ends before
    takeoff), with the world's own noise and offsets."""
    fault = (f"SIM_ENGINE_FAIL={1 << (motor - 1)}", f"SIM_ENGINE_MUL={factor}",
             *bias_drift(drift_mps2, drift_heading_deg))
    events = [Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=0.05),
              Event(TAKEOFF_S, "param", params=fault), *keys]
    return _fly("seat-balance-study", duration_s, events, {"mount": "seat", "seed": seed, **(sim or {})}, backend)


def free_flight(seed: int, *, duration_s: float = 60.0, sim: dict | None = None, backend: str = "inproc") -> Flight:
    """Take off and let go: no key after the ascend."""
    events = [Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=0.05)]
    return _fly("free-flight-study", duration_s, events, {"mount": "free", "seed": seed, **(sim or {})}, backend)


def time_to_tilt(f: Flight, limit_deg: float = 5.0) -> float:
    """Seconds from takeoff until the tilt first exceeds limit_deg; inf if it never does."""
    over = np.nonzero((f.t > TAKEOFF_S) & (f.tilt_deg > limit_deg))[0]
    return float(f.t[over[0]] - TAKEOFF_S) if len(over) else math.inf


def settling_time(f: Flight, band_deg: float = 1.0) -> float:
    """Seconds from takeoff until the tilt enters band_deg for good."""
    out = np.nonzero((f.t > TAKEOFF_S) & (f.tilt_deg > band_deg))[0]
    return float(f.t[out[-1]] + SAMPLE_S - TAKEOFF_S) if len(out) else 0.0
