"""SIL figures: real-time factor with the link on, and keypress-to-PWM latency in simulated time.

Headless: 1 kHz RK4 physics, the firmware's 400 Hz control, the XBee link model at 57600 with
a scripted ground station (heartbeats, a takeoff, a held key), no pty, no truth channel.
Wall-clock time is read here only, to time the runs. Medians of 5 runs of 20 simulated s.
"""
from __future__ import annotations

import statistics
import sys
import time

from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.link.xbee import LinkConfig

SIM_S = 20.0


# the ideal world: in the realistic one the paper's board tips within seconds (docs/firmware.md),
# the crash check locks it, and the rest of the run would time a craft lying on the ground
WORLD = "ideal"
BOARD = {"board": "paper", "mount": "free"}     # the board its figures were measured on (not the default gyro board)


# the gyro board refuses an unlock until its gyro is calibrated and its estimate settled (~1 s after
# boot, firmware/src/ahrs.h): its flight starts this much later
PREARM_S = {"gyro": 1.5}


def script(board: str = "paper") -> ScriptedGcs:
    g, d = ScriptedGcs(), PREARM_S.get(board, 0.0)
    g.unlock(0.5 + d)
    g.hold({7}, 2.5 + d, 0.05)
    g.hold({5}, 6.0 + d, 2.0)
    g.hold({2}, 12.0 + d, 2.0)
    return g


def rtf(backend: str, runs: int = 5) -> float:
    walls = []
    for _ in range(runs):
        with Sim(SimConfig.of(backend=backend, world=WORLD, **BOARD), script()) as sim:
            t0 = time.perf_counter()
            sim.run(SIM_S)
            walls.append(time.perf_counter() - t0)
    return SIM_S / statistics.median(walls)


def latency_ms(baud: int, trials: int = 20) -> tuple[float, float, float]:
    """From the ground station sending a forward key to the firmware's pulses changing."""
    lat = []
    for k in range(trials):
        g = ScriptedGcs()
        g.unlock(0.5)
        g.hold({7}, 2.5, 0.05)
        t_key = 5.0 + k * 0.0137            # spread the key over the 2.5 ms control period
        g.hold({5}, t_key, 0.5)
        seen = {}

        def watch(sim, seen=seen, t_key=t_key):
            p = sim.last_reply.pulse_halfus
            if "t" not in seen and sim.t_ns >= t_key * 1e9 and p[2] > p[0]:
                seen["t"] = sim.t_ns / 1e9
        with Sim(SimConfig.of(backend="inproc", link=LinkConfig(baud=baud), **BOARD), g) as sim:
            sim.observers.append(watch)
            sim.run(t_key + 0.5)
        lat.append((seen["t"] - t_key) * 1e3)
    return min(lat), statistics.median(lat), max(lat)


def main() -> int:
    for backend in ("process", "inproc"):
        print(f"SIL {backend:7s}: real-time factor {rtf(backend):6.0f}x  (median of 5 x {SIM_S:g} s, link on)")
    for baud in (9600, 57600):
        lo, med, hi = latency_ms(baud)
        print(f"keypress-to-PWM at {baud:5d} baud: median {med:5.1f} ms (min {lo:.1f}, max {hi:.1f}) simulated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
