"""Free-flight figures (issue 30's goals): the gyro board in the realistic world, turbulence
1.5 m/s, one motor 5% weak (the seed's: each in turn), the parts' offsets drawn from the seed,
through the firmware in the SIL. Simulated time only. Each goal's figure over seeds 1-8, its
median and its worst, and how many flights met it (sil/scenarios/free_flight.py; the tests are
tests/sil/test_free_flight.py). inf: nothing to measure (no height held, never level, the craft
down during the tilt key's window; -inf the tilt toward the key, likewise):

- hands off 120 s after a climb to 5 m: the true tilt's peak, the true height's peak error from
  the height held, from 10 s after the release (and the heading's drift: the gyro's bias left);
- a tilt key (3, 4, 5, 6) held 2 s, released: the time to level (under 1 deg), the overshoot;
- the failsafe from 10, 50 and 100 m: the first touchdown's speed, the contacts, the motors
  stopping in the air;
- a 10-minute hover: the true height's peak error;
- 8 held from 5 m: the first touchdown's speed;
- the gyro's temperature calibration learnt on the ground (the goals' board has it, once per
  seed: free_flight.calibrated): the slopes' error against the part's, the time it took; and the
  hands-off flight again on the uncalibrated board, for comparison.

    .venv/bin/python bench/bench_free_flight.py [--seeds N] [--board B --world W --mount M] [--uncalibrated]
"""
from __future__ import annotations

import argparse
import statistics

from hexsil.sil.scenarios.free_flight import (FAILSAFE_HEIGHTS_M, TILT_KEYS, Hover, calibrated, conditions, failsafe,
                                              hands_off, landing, learnt_calibration, tilt_step)


def summarize(title: str, records) -> None:
    """records: flown one at a time, each kept only for its figures (a flight's samples are large)."""
    goals, figures, met, crashed, also = (), [], [], 0, {}
    for r in records:
        goals = r.GOALS
        figures.append([getattr(r, g.figure) for g in goals])
        met.append([g.met(r) for g in goals])
        crashed += r.flight.last()["crashed"]
        for what, name, unit in getattr(r, "ALSO", ()):
            also.setdefault((what, unit), []).append(abs(getattr(r, name)))
    print(f"{title}, {len(figures)} flights, {crashed} crashed:")
    for i, g in enumerate(goals):
        values = [f[i] for f in figures]
        unit = f" {g.unit}" if g.unit else ""
        print(f"  {g.what}: median {statistics.median(values):.2f}{unit}, worst {g.worst(values):.2f}{unit} "
              f"(goal {'>=' if g.above else '<='} {g.limit:g}); {sum(m[i] for m in met)} of {len(met)} met")
    for (what, unit), values in also.items():   # figures beside the goals (their magnitudes)
        print(f"  {what}: median {statistics.median(values):.2f} {unit}, worst {max(values):.2f} {unit}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--board", default="gyro")
    ap.add_argument("--world", default="realistic", help="ideal: no turbulence (no drag to carry it)")
    ap.add_argument("--mount", default="free")
    ap.add_argument("--uncalibrated", action="store_true", help="the goals without the gyro's temperature calibration")
    a = ap.parse_args()
    seeds = range(1, a.seeds + 1)
    tcal = a.board == "gyro" and a.world == "realistic" and not a.uncalibrated

    def uncalibrated(seed: int) -> dict:
        return conditions(seed, board=a.board, world=a.world, mount=a.mount,
                          **({"turbulence_mps": 0.0} if a.world == "ideal" else {}))

    def sim(seed: int) -> dict:
        return calibrated(seed, uncalibrated(seed)) if tcal else uncalibrated(seed)

    where = f"{a.board} board, {a.world} world" + ("" if a.mount == "free" else f", {a.mount}")
    if tcal:
        summarize("gyro temperature calibration, on the ground", (learnt_calibration(s) for s in seeds))
        summarize(f"hands off 120 s, {where}, uncalibrated", (hands_off(s, sim=uncalibrated(s)) for s in seeds))
        where += ", temperature-calibrated"
    summarize(f"hands off 120 s, {where}", (hands_off(s, sim=sim(s)) for s in seeds))
    summarize(f"tilt keys 3-6, {where}", (tilt_step(k, s, sim=sim(s)) for s in seeds for k in TILT_KEYS))
    for h in FAILSAFE_HEIGHTS_M:
        summarize(f"failsafe from {h:g} m, {where}", (failsafe(h, s, sim=sim(s)) for s in seeds))
    summarize(f"hover 10 min, {where}", (hands_off(s, Hover, sim=sim(s)) for s in seeds))
    summarize(f"landing on 8 from 5 m, {where}", (landing(s, sim=sim(s)) for s in seeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
