"""A motor lost in a hover (issue 31), flown through the firmware in the SIL on the gyro board in
the realistic world, turbulence 1.5 m/s: 7 held to ~20 m, then one motor gives all its thrust up,
or part of it (the plant's SIM_ENGINE_FAIL and SIM_ENGINE_MUL: a fault the firmware cannot read).
The firmware names the motor (firmware/src/motor_loss.h), stops it and its opposite, flies on the
other four with yaw given up, and lands (mixer.h); or, with HX_ML_ACTION 1 (hold=True), holds its
height until the pilot holds 8 HOLD_S after the loss. The record: when and which motor it named
(the ground station's clock, and the firmware's own count in HEXSIL_STATE), the tilt's and the yaw
rate's peaks in the air after the loss, the height kept while it holds, the touchdown. Shared by
tests/sil/test_motor_loss.py and bench/bench_motor_loss.py.

    .venv/bin/python -m hexsil.sil.scenarios.motor_loss --motor 3 --mul 0 --seed 2 [--hold]
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.run import run_scenario
from hexsil.sil.scenarios.scenario import Event, Scenario

UNLOCK_S, TAKEOFF_S = 1.5, 3.5
CLIMB_S = 21.0             # 7 held: ~20 m
FAIL_S = 37.0              # the loss, ~12 s into the hover
DOWN_S = 50.0              # from 20 m at the descent's 1 m/s (0.4 under 3 m), and time to spare
SAMPLE_S = 0.05
TURBULENCE_MPS = 1.5
NAMED = "Potential Thrust Loss ({})"
HOLD_S = 20.0              # hold=True: the pilot holds 8 this long after the loss
SETTLE_S = 3.0             # ...the height judged from this long after the loss until then


@dataclass(frozen=True)
class MotorLoss:
    motor: int
    mul: float
    seed: int
    alt_at_loss_m: float
    named: tuple            # the motors the firmware named (STATUSTEXT), in order
    named_after_s: float    # the first naming's arrival at the ground station after the loss (inf: none)
    fw_motor: int           # HEXSIL_STATE.motor_lost: the motor the firmware says it found (0: none)
    fw_named_s: float       # HEXSIL_STATE.motor_loss_ms: the time it says it took, from the first sign
    held_span_m: float      # hold=True: the height's range from SETTLE_S after the loss until 8 (0 otherwise)
    tilt_peak_deg: float    # in the air, from the loss
    yaw_rate_peak_dps: float
    touchdown_mps: float    # the first touchdown since the loss (inf: none)
    contacts: int           # touchdowns since the takeoff
    crashed: int
    tilt_end_deg: float     # at the end, on the ground: upright
    stopped: tuple          # the motors under 300 rpm 1 s after the naming (the lost one and its opposite)

    def report(self) -> str:
        return "\n".join(f"  {k:18s} {v}" for k, v in vars(self).items())


def tilt_deg(x: dict) -> float:
    c = math.cos(math.radians(x["roll_deg"])) * math.cos(math.radians(x["pitch_deg"]))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def lost_motor(motor: int, mul: float, seed: int, *, backend: str = "inproc", fail_s: float = FAIL_S,
               down_s: float = DOWN_S, sim: dict | None = None, climb_s: float = CLIMB_S,
               hold: bool = False) -> MotorLoss:
    events = (Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=climb_s),
              Event(fail_s, "param", params=(f"SIM_ENGINE_FAIL={1 << (motor - 1)}", f"SIM_ENGINE_MUL={mul}")))
    sim = {"backend": backend, "seed": seed, "board": "gyro", "world": "realistic", "mount": "free",
           "params": [f"SIM_WIND_TURB={TURBULENCE_MPS}"], **(sim or {})}
    land_s = fail_s + (HOLD_S if hold else 0.0)
    if hold:
        events += (Event(land_s, "hold", keys=(8,), for_s=down_s),)
        sim["fw_params"] = (*sim.get("fw_params", ()), ("HX_ML_ACTION", 1.0))
    r = run_scenario(Scenario("motor-loss", land_s + down_s, events, (), sim), SimConfig(pacing=0.0),
                     sample_dt=SAMPLE_S)
    after = [x for x in r.samples if x["t"] >= fail_s]
    kept = [x["alt"] for x in after if fail_s + SETTLE_S <= x["t"] < land_s]
    state = next((m for _, m in r.gcs.messages if m.get_type() == "HEXSIL_STATE" and m.motor_lost), None)
    air = [x for x in after if not x["on_ground"]]
    names = [(t / 1e9, m.text) for t, m in r.gcs.messages if m.get_type() == "STATUSTEXT" and "Thrust Loss" in m.text]
    down = next((x for x in after if x["touchdowns"] > after[0]["touchdowns"]), None)
    last = r.samples[-1]
    then = next((x for x in after if names and x["t"] >= names[0][0] + 1.0), None)
    stopped = tuple(i for i in range(1, 7) if then is not None and then[f"rpm{i}"] < 300.0)
    return MotorLoss(motor, mul, seed, after[0]["alt"], tuple(int(t.rsplit("(", 1)[1].rstrip(")")) for _, t in names),
                     names[0][0] - fail_s if names else math.inf, state.motor_lost if state else 0,
                     state.motor_loss_ms / 1000 if state else math.inf, max(kept) - min(kept) if kept else 0.0,
                     max(map(tilt_deg, air)),
                     max(abs(x["r"]) for x in air) * 180.0 / math.pi,
                     down["first_touchdown_speed"] if down and after[0]["touchdowns"] == 0 else math.inf,
                     last["touchdowns"], last["crashed"], tilt_deg(last), stopped)


@dataclass(frozen=True)
class PaperBoardLoss:
    """The paper's board (no gyro; free flight in the ideal world, ~3 m: it cannot fly free in the
    realistic one, docs/firmware.md, the limits) losing motor 1: what it cannot see, and its crash
    check."""
    tilt_90_after_s: float      # the true tilt past 90 deg, after the loss
    est_tilt_peak_deg: float    # the firmware's estimate meanwhile, until the ground
    ground_after_s: float
    stopped_after_s: float      # every motor under 300 rpm
    crashed: int
    named: int                  # STATUSTEXTs naming a motor (none: it has no detection)


def paper_board(seed: int, fail_s: float = 6.0) -> PaperBoardLoss:
    events = (Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=4.0),
              Event(fail_s, "param", params=("SIM_ENGINE_FAIL=1", "SIM_ENGINE_MUL=0")))
    sim = {"backend": "inproc", "seed": seed, "board": "paper", "world": "ideal", "mount": "free"}
    r = run_scenario(Scenario("motor-loss-paper", fail_s + 6.0, events, (), sim), SimConfig(pacing=0.0),
                     sample_dt=SAMPLE_S)
    after = [x for x in r.samples if x["t"] >= fail_s]
    ground = next(x["t"] for x in after if x["on_ground"])
    first = lambda ok: next((x["t"] - fail_s for x in after if ok(x)), math.inf)  # noqa: E731
    est = [math.hypot(x["roll_est_deg"], x["pitch_est_deg"]) for x in after if x["t"] < ground]
    return PaperBoardLoss(first(lambda x: tilt_deg(x) > 90.0), max(est), ground - fail_s,
                          first(lambda x: max(x[f"rpm{i}"] for i in range(1, 7)) < 300.0), r.samples[-1]["crashed"],
                          sum(m.get_type() == "STATUSTEXT" and "Thrust Loss" in m.text for _, m in r.gcs.messages))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="A motor lost in a hover at ~20 m: what the firmware does (issue 31).")
    ap.add_argument("--motor", type=int, choices=range(1, 7), default=1)
    ap.add_argument("--mul", type=float, default=0.0, help="what thrust it keeps: 0 lost, 0.5 half")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--backend", default="inproc")
    ap.add_argument("--hold", action="store_true", help=f"HX_ML_ACTION 1: hold, then 8 held {HOLD_S:g} s after the loss")
    a = ap.parse_args(argv)
    r = lost_motor(a.motor, a.mul, a.seed, backend=a.backend, hold=a.hold)
    print(f"motor {a.motor} at {a.mul:g} of its thrust, seed {a.seed}:\n{r.report()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
