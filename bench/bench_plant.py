"""Plant real-time factor at the default 2 kHz physics (RK4, ESCs, ADXL335 noise, turbulence on).

Three ways of calling it:
  - batch:      advance(10 s) in one call (the kernel alone);
  - per-tick:   400 calls per simulated second, 5 steps each (2.5 ms), with adc_counts()
                every call: how a firmware backend drives it;
  - per-step:   2,000 calls per simulated second, one step each, with adc_counts().
Prints medians of 7 runs. Wall-clock time is read here only, never in the SIL.
`--board gyro` adds the gyro board's parts (MPU-6000 awake at 1 kHz, MS5611: sil/plant/parts.py).
"""
from __future__ import annotations

import json
import statistics
import sys
import time

from hexsil.sil.airframe import load_airframe
from hexsil.sil.plant import Plant, PlantConfig
from hexsil.sil.plant.simparams import SimParams

SIM_SECONDS = 10.0


BOARD = sys.argv[sys.argv.index("--board") + 1] if "--board" in sys.argv else "paper"


def make() -> Plant:
    p = Plant(load_airframe(), PlantConfig(seed=1, board=BOARD, mount="free",
                                           params=SimParams(SIM_WIND_SPD=3.0, SIM_WIND_TURB=1.0)))
    if BOARD != "paper":
        p.set_part_config(bytes((0, 3, 0x18, 0x10, 0x00, 4, 4, 0)))   # as a driver leaves it: awake, 42 Hz
    p.set_pulses([940] * 6)
    p.advance(1.2)
    p.set_pulses([1330] * 6)
    return p


def run_batch(p: Plant) -> None:
    p.advance(SIM_SECONDS)


def run_per_tick(p: Plant) -> None:
    steps = p.steps_for(SIM_SECONDS)
    n = p.steps_for(0.0025)                 # the 2.5 ms control period
    done = 0
    while done < steps:
        p.advance_steps(n)
        p.adc_counts()
        done += n


def run_per_step(p: Plant) -> None:
    for _ in range(p.steps_for(SIM_SECONDS)):
        p.advance_steps(1)
        p.adc_counts()


def figures(wall_s: float, steps: int) -> dict:
    """A run's wall time as a cost per physics step (the plant's own steps: 2,000 a simulated
    second at the default 0.5 ms, not 1,000) and a real-time factor."""
    return {"median_s": wall_s, "steps": steps, "us_per_step": wall_s / steps * 1e6, "rtf": SIM_SECONDS / wall_s}


def measure(fn, repeats: int = 7) -> dict:
    make().advance(0.01)   # compile / load the numba cache
    times = []
    for _ in range(repeats):
        p = make()
        t0 = time.perf_counter()
        fn(p)
        times.append(time.perf_counter() - t0)
    return figures(statistics.median(times), make().steps_for(SIM_SECONDS))


def main() -> int:
    results = {name: measure(fn) for name, fn in
               (("batch", run_batch), ("per-tick", run_per_tick), ("per-step", run_per_step))}
    for name, r in results.items():
        print(f"plant {BOARD} {name:9s}: {r['us_per_step']:6.2f} us/step  real-time factor {r['rtf']:7.0f}x  "
              f"(median of 7, {SIM_SECONDS:g} s simulated, {r['steps']} steps)")
    if "--json" in sys.argv:
        print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
