"""A lost motor (issue 31's goals): the gyro board in the realistic world, turbulence 1.5 m/s,
a hover at ~20 m, then one motor loses all its thrust or half of it (each of the six, seeds 1-4),
through the firmware in the SIL (sil/scenarios/motor_loss.py; the tests are
tests/sil/test_motor_loss.py). Simulated time only. Each figure's median and worst over the 24
flights of a case: how soon the ground station hears the motor named, and the time the firmware
says it took (HEXSIL_STATE.motor_loss_ms: from the first sign), the tilt's and the yaw rate's peaks
in the air after the loss, the touchdown's speed; and how many landed upright. The third case
holds (HX_ML_ACTION 1) until the pilot holds 8 20 s after the loss: the height's range meanwhile.

    .venv/bin/python bench/bench_motor_loss.py [--seeds N]
"""
from __future__ import annotations

import argparse
import statistics

from hexsil.sil.scenarios.motor_loss import lost_motor

FIGURES = (("named after", "named_after_s", "s", 1.0), ("the firmware's count", "fw_named_s", "s", 1.0),
           ("tilt peak", "tilt_peak_deg", "deg", 30.0), ("yaw rate peak", "yaw_rate_peak_dps", "deg/s", 60.0),
           ("touchdown", "touchdown_mps", "m/s", 2.0))
HELD = ("height's range while it holds", "held_span_m", "m", 1.0)
CASES = ((0.0, False, "a motor lost"), (0.5, False, "a motor at half its thrust"),
         (0.0, True, "a motor lost, HX_ML_ACTION 1: it holds, then 8"))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4)
    a = ap.parse_args()
    for mul, hold, what in CASES:
        rs = [lost_motor(m, mul, s, hold=hold) for m in range(1, 7) for s in range(1, a.seeds + 1)]
        right = sum(r.named == (r.motor,) and r.fw_motor == r.motor for r in rs)
        upright = sum(r.contacts == 1 and not r.crashed and r.tilt_end_deg < 5.0 for r in rs)
        print(f"{what}, {len(rs)} flights: the right motor named in {right}, landed upright in {upright}")
        for name, field, unit, goal in FIGURES + ((HELD,) if hold else ()):
            v = [getattr(r, field) for r in rs]
            print(f"  {name}: median {statistics.median(v):.2f} {unit}, worst {max(v):.2f} {unit} (goal <= {goal:g})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
