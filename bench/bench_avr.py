"""The avr backend: the real AT90CAN128 ELF in the emulator (firmware/emulator), in the SIL.

Headless, link on at 57600, the same scripted flight as bench_sil.py (unlock, takeoff, a pitch
and a yaw key, in the ideal world: in the realistic one the craft tips within seconds, falls and
sits locked), medians of 3 runs of 20 simulated s:
  - the real-time factor against issue 13's goal (>= 20x), beside the host build's;
  - the budget per simulated second: emulation (the avr run minus the host-build run of the
    same flight: the board's run, its lockstep endpoint, the emulated peripherals) and the SIL
    side (the host-build run: the plant, the lockstep exchanges, the link model, the runner and
    the scripted ground station), and beside it the plant's kernel alone in the same
    world (one advance() call: the SIL's compiled loop drives it about as directly);
  - the board's own figures from its tick markers and paint (HEXSIL_AVR_STATS): the control
    step's mean and worst cycles against the goals (mean <= 8,000, worst <= 12,000), the CPU
    load (cycles not asleep), the peak stack and the RAM left;
  - the scheduler's figures (firmware/src/scheduler.h), against issue 28's goals: the fast loop's
    mean and worst (<= 8,000 / 12,000), the whole tick's worst (<= 24,000), each task's mean,
    worst and overruns (0 in the bench flight), the late ticks and the load, from the emulator's
    own markers and from the board's HEXSIL_PM (which must agree), the interrupts in a row of
    their own (--profile's __vector_* rows: inside the figures above, as the cycle counter sees
    them);
  - where the step's cycles go: the heaviest functions of --profile.
Wall-clock time is read here only, to time the runs.
"""
from __future__ import annotations

import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

from hexsil.sil.airframe import load_airframe
from hexsil.sil.backends import AvrOptions
from hexsil.sil.plant import Plant, PlantConfig
from hexsil.sil.runner import Sim, SimConfig

sys.path.insert(0, os.path.dirname(__file__))
from bench_sil import WORLD, script  # noqa: E402  (the same flight)

SIM_S = 20.0
F_CPU = 16_000_000
TICK = 40_000
RAM = 4096
GOAL_RTF, GOAL_MEAN, GOAL_WORST, GOAL_TICK = 20.0, 8_000, 12_000, 24_000
# `--board gyro` (issue 29): the ELF built for that board (make avr BOARD=gyro) against its
# emulated parts, once the SIL takes `board=`; its table puts the barometer first (tasks.c)
BOARD = sys.argv[sys.argv.index("--board") + 1] if "--board" in sys.argv else "paper"
TASKS = (("baro",) if BOARD == "gyro" else ()) + ("parser", "telemetry", "parameters", "statistics")   # tasks.c's table
BOARD_SETTING = {"board": BOARD, "mount": "free"}      # named: the default board is the gyro board


PMS: list = []


def run(backend: str, avr: AvrOptions = AvrOptions()) -> tuple[float, dict, int]:
    os.environ["HEXSIL_AVR_STATS"] = "1"
    g = script(BOARD)
    with Sim(SimConfig.of(backend=backend, avr=avr, world=WORLD, **BOARD_SETTING), g) as sim:
        t0 = time.perf_counter()
        sim.run(SIM_S)
        wall = time.perf_counter() - t0
        fw, exchanges = sim.fw, sim.exchanges
    stats = {}
    if backend == "avr":
        for what in ("stats", "parts"):
            m = re.search(rf"{what}: (.*)", fw.stderr_text)
            stats.update(dict(kv.split("=") for kv in m.group(1).split()))
        PMS[:] = [m for _, m in g.messages if m.get_type() == "HEXSIL_PM"]
    return wall, stats, exchanges


def plant_s() -> float:
    p = Plant(load_airframe(), PlantConfig(world=WORLD, board="paper", mount="free"))   # (the paper board's kernel,
                                                                                      # on either board: as measured)
    p.advance(0.01)                   # compiled (numba's cache)
    t0 = time.perf_counter()
    p.advance(SIM_S)
    return time.perf_counter() - t0


def main() -> int:
    host_runs = [run("process") for _ in range(3)]
    host = statistics.median(w for w, _, _ in host_runs)
    runs = [run("avr") for _ in range(3)]
    wall = statistics.median(w for w, _, _ in runs)
    s, exchanges = runs[0][1], runs[0][2]
    plant = statistics.median(plant_s() for _ in range(3))
    cycles, sleep = int(s["cycles"]), int(s["sleep_cycles"])
    busy_s = (cycles - sleep) / F_CPU
    rtf = SIM_S / wall
    per = lambda seconds: seconds / SIM_S * 1e3   # noqa: E731  ms per simulated s
    print(f"avr backend: real-time factor {rtf:5.1f}x (goal >= {GOAL_RTF:g}x; host build {SIM_S / host:5.0f}x), "
          f"median of 3 x {SIM_S:g} s, link on")
    print(f"  emulated: {cycles / wall / 1e6:5.0f} simulated MHz overall; the CPU is busy {100 - float(s['sleep_pct']):4.1f}% "
          f"of its cycles ({busy_s:.1f} s of {SIM_S:g} s)")
    print(f"  budget per simulated s: {per(wall):.1f} ms = emulation {per(wall - host):.1f} + the SIL side {per(host):.1f} "
          f"(the plant, {exchanges / SIM_S:.0f} lockstep exchanges, the link model, the runner and the ground script; "
          f"the plant's kernel alone: {per(plant):.1f})")
    mean, worst = float(s["tick_mean_cycles"]), int(s["tick_max_cycles"])
    print(f"  the tick (marker to marker): mean {mean:,.0f} cycles ({100 * mean / TICK:.0f}% of the 40,000-cycle tick), "
          f"worst {worst:,} ({100 * worst / TICK:.0f}%; goal <= {GOAL_TICK:,}), over {int(s['ticks']):,} ticks")
    pms = PMS[2:]
    fast_max, tick_max = int(float(s["fast_max_cycles"])), int(s["tick_max_cycles"])
    print(f"  scheduler (issue 28), the emulator's markers | the board's HEXSIL_PM over {len(pms)} windows:")
    print(f"    fast loop   mean {float(s['fast_mean_cycles']):8,.0f} (goal <= {GOAL_MEAN:,}) | "
          f"{sum(m.fast_mean for m in pms) / len(pms):8,.0f};  worst {fast_max:,} (goal <= {GOAL_WORST:,}) | "
          f"{max(m.fast_max for m in pms):,}")
    print(f"    whole tick  mean {mean:8,.0f}                 | {sum(m.tick_mean for m in pms) / len(pms):8,.0f};  "
          f"worst {tick_max:,} (goal <= {GOAL_TICK:,}) | {max(m.tick_max for m in pms):,}")
    print(f"    bookkeeping mean {float(s['sched_mean_cycles']):8,.0f}, worst {int(float(s['sched_max_cycles'])):,} "
          f"(between the tasks; in the board's task figures)")
    for i, name in enumerate(TASKS):
        print(f"    task {i} {name:<11} mean {float(s[f'task{i}_mean_cycles']):6,.0f} | "
              f"{sum(m.task_mean[i] for m in pms) / len(pms):6,.0f}, worst {int(float(s[f'task{i}_max_cycles'])):6,} | "
              f"{max(m.task_max[i] for m in pms):6,}, overruns {pms[-1].task_overruns[i]} (goal 0), "
              f"{pms[-1].task_runs[i]} runs a second")
    print(f"    late ticks {pms[-1].late_ticks} (the emulator: {s['tick_late_over_100us']}); latest start "
          f"{int(s['tick_late_max_cycles']) / 16:.1f} us after its tick; load {sum(m.load for m in pms) / len(pms) / 10:.1f}% "
          f"(SYS_STATUS.load)")
    print(f"  stack: peak {s['stack_peak']} B; static RAM {s['static_ram']} B; left {RAM - int(s['static_ram']) - int(s['stack_peak'])} B of {RAM}")
    with tempfile.TemporaryDirectory() as d:
        prof = Path(d) / "step.txt"
        run("avr", AvrOptions(profile=prof))
        lines = prof.read_text().splitlines()
    print("  where the step's cycles go (--profile, per step; inclusive, self):")
    rows = [line.split() for line in lines[3:]]
    for name, calls, incl, self_, pct in rows[:10]:
        print(f"    {name:<34} {float(incl):8,.0f} {float(self_):8,.0f}  ({calls} calls)")
    isr = [r for r in rows if r[0].startswith("__vector_")]
    print(f"    interrupts (inside the figures above): {sum(float(r[3]) for r in isr):,.0f} cycles a tick: "
          + ", ".join(f"{r[0]} {float(r[3]):,.0f}" for r in isr))
    return 0


if __name__ == "__main__":
    sys.exit(main())
