"""Vertical figures (issue 15): the height the vertical law holds with no key pressed, and the
failsafe's touchdown speed from a height, through the firmware in the SIL. Simulated time only.

- Height hold: climb 6 s on 7 (to ~6.5 m), release; the truth's height error 60 s after the
  craft stopped: m per minute, median and worst over seeds 1-8. In the ideal world (free flight
  that lasts) and in the realistic world on the mast (the craft slides up and down a vertical
  rod and cannot tilt: the paper's board cannot hold free flight level there, docs/firmware.md).
- Touchdown: the failsafe from 10, 20, 50 and 100 m, seeds 1-4: the first touchdown's speed
  (median, worst), crashes, and whether it ended locked on the ground.

    .venv/bin/python bench/bench_vertical.py [--seeds N]
"""
from __future__ import annotations

import argparse
import statistics

from hexsil.sil.scenarios.vertical import climb_hold_descend, failsafe_from

WORLDS = (("ideal", {"world": "ideal"}), ("realistic, mast", {"world": "realistic", "mount": "mast"}))


def hold_drift(seeds: int) -> None:
    for name, sim in WORLDS:
        drift = []
        for seed in range(1, seeds + 1):
            f, tm = climb_hold_descend(seed, hold_s=64.0, descend_s=0.05, after_s=0.0, sim=sim)
            t0 = tm["release"] + 3.0
            drift.append(abs(f.alt[f.at(t0 + 60.0)] - f.alt[f.at(t0)]))
        print(f"height hold, {name}, {seeds} seeds: drift median {statistics.median(drift):.2f} m/min, "
              f"worst {max(drift):.2f} m/min")


def touchdowns(seeds: int) -> None:
    for name, sim in WORLDS:
        for height in (10.0, 20.0, 50.0, 100.0):
            speeds, crashed, locked = [], 0, 0
            for seed in range(1, seeds + 1):
                f, _ = failsafe_from(height, seed, sim=sim, margin_s=120.0)
                speeds.append(f.first_touchdown()[1])
                end = f.last()
                crashed += end["crashed"]
                locked += int(end["phase"] == 0 and end["on_ground"] == 1)
            print(f"failsafe from {height:g} m, {name}, {seeds} seeds: touchdown median {statistics.median(speeds):.2f} m/s, "
                  f"worst {max(speeds):.2f} m/s; {crashed} crashed; {locked} locked on the ground")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8)
    a = ap.parse_args()
    hold_drift(a.seeds)
    touchdowns(min(a.seeds, 4))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
