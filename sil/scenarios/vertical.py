"""The vertical studies the tests and the benchmark share (tests/sil/test_vertical.py,
bench/bench_vertical.py): a climb, a hold and a descent on the keys, and the failsafe's descent
from a height, flown through the firmware in the SIL, in free flight on the paper's board unless
`sim` says otherwise (BOARD: the board their figures were measured on, not the default gyro
board). Each returns the truth sampled every SAMPLE_S, and the firmware's own view
(HEXSIL_STATE) beside it."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hexsil.protocol.params import BY_NAME
from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.run import run_scenario
from hexsil.sil.scenarios.scenario import Event, Scenario

UNLOCK_S = 0.5
TAKEOFF_S = 2.5            # the ascend key: after the ESC start and its level calibration
SAMPLE_S = 0.05
BOARD = {"board": "paper", "mount": "free"}     # the studies' board, in free flight (not its home, the seat)
TAKEOFF_CLIMB_M = 0.5      # what the takeoff pulse's coast adds to a climb at 1 m/s (measured)
LINK_TIMEOUT_S = BY_NAME["FS_GCS_TIMEOUT"].default   # the firmware parameter's default (firmware/config.toml [params])


@dataclass(frozen=True)
class Flight:
    t: np.ndarray
    alt: np.ndarray        # truth, m up
    climb: np.ndarray      # truth, m/s up
    samples: list
    texts: tuple[str, ...] = ()    # the STATUSTEXTs the ground station got (a refused unlock says why)

    @classmethod
    def of(cls, samples: list, texts: tuple[str, ...] = ()) -> "Flight":
        return cls(np.array([s["t"] for s in samples]), np.array([s["alt"] for s in samples]),
                   -np.array([s["vz"] for s in samples]), samples, texts)

    @property
    def tilt_deg(self) -> np.ndarray:
        return tilt_deg(self.samples)

    def at(self, t_s: float) -> int:
        return int(np.searchsorted(self.t, t_s - 1e-9))

    def between(self, t0: float, t1: float) -> np.ndarray:
        """The indices of the samples in [t0, t1] (empty: the flight ended before t0)."""
        return np.nonzero((self.t >= t0 - 1e-9) & (self.t <= t1 + 1e-9))[0]

    def mean_climb(self, t0: float, t1: float) -> float:
        return float(self.climb[(self.t >= t0) & (self.t <= t1)].mean())

    def first_touchdown(self) -> tuple[float, float]:
        """(time, speed) of the first touchdown after takeoff; (inf, nan) if none. The speed is
        the plant's, at the contact itself (Truth.first_touchdown_speed); the time, the first
        sample that counts it."""
        for s in self.samples:
            if s["touchdowns"] >= 1:
                return float(s["t"]), float(s["first_touchdown_speed"])
        return math.inf, math.nan

    def last(self) -> dict:
        return self.samples[-1]


def tilt_deg(samples: list) -> np.ndarray:
    """The truth's tilt from level (the angle between body z and the vertical), per sample."""
    roll = np.radians([s["roll_deg"] for s in samples])
    pitch = np.radians([s["pitch_deg"] for s in samples])
    return np.degrees(np.arccos(np.clip(np.cos(roll) * np.cos(pitch), -1.0, 1.0)))


def statustexts(gcs) -> tuple[str, ...]:
    return tuple(m.text for _, m in gcs.messages if m.get_type() == "STATUSTEXT")


def fly(name: str, duration_s: float, events: list[Event], sim: dict, backend: str = "inproc") -> Flight:
    sc = Scenario(name, duration_s, tuple(events), (), {"backend": backend, **BOARD, **sim})
    r = run_scenario(sc, SimConfig(pacing=0.0), sample_dt=SAMPLE_S)
    return Flight.of(r.samples, statustexts(r.gcs))


def fly_live(name: str, duration_s: float, sim: dict, pilot, backend: str = "inproc") -> Flight:
    """As fly, with a pilot who watches the craft instead of a script: pilot(t, now, gcs) after
    each sample (now: the sample; the first at t = 0) schedules keys, unlocks or silences on the
    ground station gcs from t on; returning False ends the flight there."""
    from hexsil.sil.runner import Sim
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    from hexsil.sil.scenarios.run import names, scenario_config
    cfg = scenario_config(Scenario(name, duration_s, (), (), {"backend": backend, **BOARD, **sim}), SimConfig(pacing=0.0))
    gcs = ScriptedGcs(api_mode=cfg.link.ground_api)
    samples = []
    with Sim(cfg, gcs) as s:
        t = 0.0
        while True:
            now = names(s, gcs)
            samples.append(now)
            if pilot(t, now, gcs) is False or t >= duration_s - 1e-9:
                break
            s.run(SAMPLE_S)
            t = round(t + SAMPLE_S, 9)
    return Flight.of(samples, statustexts(gcs))


def climb_hold_descend(seed: int, *, climb_s: float = 6.0, hold_s: float = 20.0, descend_s: float = 5.0,
                       after_s: float = 5.0, sim: dict | None = None, backend: str = "inproc") -> tuple[Flight, dict]:
    """7 held climb_s from takeoff, nothing for hold_s, 8 held descend_s, nothing for after_s.
    Returns the flight and its key times."""
    release = TAKEOFF_S + climb_s
    descend = release + hold_s
    end = descend + descend_s + after_s
    events = [Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=climb_s),
              Event(descend, "hold", keys=(8,), for_s=descend_s)]
    times = dict(release=release, descend=descend, descend_end=descend + descend_s, end=end)
    return fly("climb-hold-descend", end, events, {"seed": seed, **(sim or {})}, backend), times


@dataclass(frozen=True)
class FailsafePlan:
    """A failsafe study's times, from the takeoff: 7 held climb_s, the ground station silent
    from silent_s for good, the failsafe from began_s (the link timeout later), the flight's end."""
    climb_s: float
    silent_s: float
    began_s: float
    end_s: float

    @classmethod
    def of(cls, height_m: float, margin_s: float) -> "FailsafePlan":
        climb_s = max(0.05, height_m - TAKEOFF_CLIMB_M)
        silent = climb_s + 3.0
        began = silent + LINK_TIMEOUT_S
        return cls(climb_s, silent, began, began + height_m / 0.4 + margin_s)  # slower than the slowest descent (0.4 m/s)


def failsafe_from(height_m: float, seed: int, *, sim: dict | None = None, backend: str = "inproc",
                  margin_s: float = 60.0, faults: tuple[str, ...] = ()) -> tuple[Flight, float]:
    """Climb to about height_m on the 7 key, hold 3 s, then the ground station falls silent for
    good: the firmware's failsafe descends, lands and locks. `faults` (SIM_* pairs) act from the
    takeoff, after the level calibration. Returns the flight and the time the failsafe began (the
    link timeout after the silence)."""
    plan = FailsafePlan.of(height_m, margin_s)
    duration = TAKEOFF_S + plan.end_s
    events = [Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=plan.climb_s),
              Event(TAKEOFF_S + plan.silent_s, "silence", for_s=duration)]
    if faults:
        events.append(Event(TAKEOFF_S, "param", params=tuple(faults)))
    return (fly(f"failsafe-from-{height_m:g}m", duration, events, {"seed": seed, **(sim or {})}, backend),
            TAKEOFF_S + plan.began_s)


def piloted(seed: int, *, fly_s: float, maneuvers: list[tuple[tuple[int, ...], float, float]] = (),
            band_m: tuple[float, float] = (4.0, 12.0), land_within_s: float = 120.0, sim: dict | None = None,
            backend: str = "inproc") -> tuple[Flight, float]:
    """A person at the keys: take off on 7 to the band, then for fly_s keep the craft in band_m
    (7 or 8 for a second when the truth leaves it: what a pilot watching it does) while the
    scripted maneuvers ((keys,), t, for_s) are flown; then 8 held until it is on the ground, and
    5 s more. Returns the flight and the time the landing began."""
    land_at = TAKEOFF_S + band_m[0] + 1.0 + fly_s
    busy = [(t, t + d) for _, t, d in maneuvers]
    down_at = None

    def pilot(t: float, now: dict, gcs) -> bool:
        nonlocal down_at
        if t == 0.0:
            gcs.unlock(UNLOCK_S)
            gcs.hold({7}, TAKEOFF_S, band_m[0] + 1.0)
            for keys, at, d in maneuvers:
                gcs.hold(set(keys), at, d)
            gcs.hold({8}, land_at, land_within_s)         # held down, as a person lands
        second = abs(t - round(t)) < 1e-9
        if second and TAKEOFF_S + band_m[0] + 1.0 < t < land_at and not any(a <= t < b for a, b in busy):
            if now["alt"] < band_m[0]:
                gcs.hold({7}, t, 1.0)
            elif now["alt"] > band_m[1]:
                gcs.hold({8}, t, 1.0)
        if t >= land_at and down_at is None and now["on_ground"]:
            down_at = t
        return down_at is None or t <= down_at + 5.0

    return fly_live("piloted", land_at + land_within_s, {"seed": seed, **(sim or {})}, pilot, backend), land_at
