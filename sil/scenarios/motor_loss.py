"""A motor lost in a hover (issue 31), flown through the firmware in the SIL on the gyro board in
the realistic world, turbulence 1.5 m/s: 7 held to ~20 m, then one motor gives all its thrust up,
or part of it (the plant's SIM_ENGINE_FAIL and SIM_ENGINE_MUL: a fault the firmware cannot read).
The firmware names the motor (firmware/src/motor_loss.h), stops it and its opposite, flies on the
other four with yaw given up, and lands (mixer.h). The record: when and which motor it named, the
tilt's and the yaw rate's peaks in the air after the loss, the touchdown. Shared by
tests/sil/test_motor_loss.py and bench/bench_motor_loss.py.

    .venv/bin/python -m hexsil.sil.scenarios.motor_loss --motor 3 --mul 0 --seed 2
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


@dataclass(frozen=True)
class MotorLoss:
    motor: int
    mul: float
    seed: int
    alt_at_loss_m: float
    named: tuple            # the motors the firmware named (STATUSTEXT), in order
    named_after_s: float    # the first naming's arrival at the ground station after the loss (inf: none)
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
               down_s: float = DOWN_S, sim: dict | None = None, climb_s: float = CLIMB_S) -> MotorLoss:
    events = (Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=climb_s),
              Event(fail_s, "param", params=(f"SIM_ENGINE_FAIL={1 << (motor - 1)}", f"SIM_ENGINE_MUL={mul}")))
    sim = {"backend": backend, "seed": seed, "board": "gyro", "world": "realistic", "mount": "free",
           "params": [f"SIM_WIND_TURB={TURBULENCE_MPS}"], **(sim or {})}
    r = run_scenario(Scenario("motor-loss", fail_s + down_s, events, (), sim), SimConfig(pacing=0.0),
                     sample_dt=SAMPLE_S)
    after = [x for x in r.samples if x["t"] >= fail_s]
    air = [x for x in after if not x["on_ground"]]
    names = [(t / 1e9, m.text) for t, m in r.gcs.messages if m.get_type() == "STATUSTEXT" and "Thrust Loss" in m.text]
    down = next((x for x in after if x["touchdowns"] > after[0]["touchdowns"]), None)
    last = r.samples[-1]
    then = next((x for x in after if names and x["t"] >= names[0][0] + 1.0), None)
    stopped = tuple(i for i in range(1, 7) if then is not None and then[f"rpm{i}"] < 300.0)
    return MotorLoss(motor, mul, seed, after[0]["alt"], tuple(int(t.rsplit("(", 1)[1].rstrip(")")) for _, t in names),
                     names[0][0] - fail_s if names else math.inf, max(map(tilt_deg, air)),
                     max(abs(x["r"]) for x in air) * 180.0 / math.pi,
                     down["first_touchdown_speed"] if down and after[0]["touchdowns"] == 0 else math.inf,
                     last["touchdowns"], last["crashed"], tilt_deg(last), stopped)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="A motor lost in a hover at ~20 m: what the firmware does (issue 31).")
    ap.add_argument("--motor", type=int, choices=range(1, 7), default=1)
    ap.add_argument("--mul", type=float, default=0.0, help="what thrust it keeps: 0 lost, 0.5 half")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--backend", default="inproc")
    a = ap.parse_args(argv)
    r = lost_motor(a.motor, a.mul, a.seed, backend=a.backend)
    print(f"motor {a.motor} at {a.mul:g} of its thrust, seed {a.seed}:\n{r.report()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
