"""`hexsil sim`: plant, firmware and the virtual XBee link, with a pty for a ground station."""
from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

from .backends import BACKENDS
from .runner import Sim, SimConfig
from .scenario import ScenarioError, load_scenario
from .scenario_run import run_scenario
from .simparams import SimParams
from .truth import DEFAULT_PORT
from .options import DURATION, LATENCY_MS, PACING, PROBABILITY, UDP_PORT, baud_arg
from .xbee import OUTAGE_DURATION, OUTAGE_START, LinkConfig

DEFAULT_PTY = "/tmp/hexsil/xbee0"


def _outage(text: str) -> tuple[float, float]:
    try:
        start, dur = (float(v) for v in text.split(":"))
        return OUTAGE_START.check("start", start), OUTAGE_DURATION.check("duration", dur)
    except ValueError as exc:
        why = f" ({exc})" if "want" in str(exc) else ""
        raise argparse.ArgumentTypeError(f"{text!r}: want START:DURATION in seconds, e.g. 10:3{why}") from None


def add_sim_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=BACKENDS, default="process",
                   help="process: the host build over pipes; inproc: the same code as a library (fast)")
    p.add_argument("--asan", action="store_true", help="run the AddressSanitizer/UBSan firmware build")
    p.add_argument("--pacing", type=PACING.arg, default=1.0, help="1.0 real time (default), 0 as fast as possible")
    p.add_argument("--baud", type=baud_arg, default=57600, help="XBee UART rate (9600 is the module's default)")
    p.add_argument("--link-latency-ms", type=LATENCY_MS.arg, default=8.0, help="radio latency per packet, each way")
    p.add_argument("--link-loss", type=PROBABILITY.arg, default=0.0, help="per-byte loss probability")
    p.add_argument("--link-corrupt", type=PROBABILITY.arg, default=0.0, help="per-byte bit-flip probability")
    p.add_argument("--link-outage", type=_outage, action="append", default=[], metavar="START:DURATION")
    p.add_argument("--ground-api", type=int, choices=[0, 1, 2], default=0,
                   help="XBee API mode on the ground station's side (0 transparent)")
    p.add_argument("--pty", default=DEFAULT_PTY, help=f"symlink for the ground-side serial port ({DEFAULT_PTY})")
    p.add_argument("--no-pty", action="store_true", help="headless: no serial port for a ground station")
    p.add_argument("--truth-port", type=UDP_PORT.arg, default=DEFAULT_PORT,
                   help="UDP port on 127.0.0.1 for HEXSIL_TRUTH (0: off)")
    p.add_argument("--duration", type=DURATION.arg, default=0.0,
                   help="stop after this much simulated time (0: run until Ctrl-C)")
    p.add_argument("--scenario", help="run a scenario file (or a bundled name) headless and report its checks")


def sim_config(args: argparse.Namespace, plant_setup) -> SimConfig:
    af, pcfg = plant_setup(args)
    link = LinkConfig(baud=args.baud, latency_ms=args.link_latency_ms, loss=args.link_loss,
                      corrupt=args.link_corrupt, outages=tuple(args.link_outage), ground_api=args.ground_api,
                      seed=args.seed)
    frame = None if not args.frame else args.frame
    return SimConfig(airframe=args.airframe, frame=frame, mount=args.mount, seed=args.seed, dt=args.dt,
                     params=pcfg.params, link=link, backend=args.backend, asan=args.asan, pacing=args.pacing,
                     truth_port=args.truth_port or None, pty_link=None if args.no_pty else args.pty)


def cmd_sim(args: argparse.Namespace, plant_setup) -> int:
    cfg = sim_config(args, plant_setup)
    if args.scenario:
        sc = load_scenario(args.scenario)
        result = run_scenario(sc, base=cfg)
        print(result.report())
        return 0 if result.passed else 1
    stop = {"now": False}

    def on_signal(signum, frame):
        stop["now"] = True

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        with Sim(cfg) as sim:
            where = sim.pty.path if sim.pty else "(no pty)"
            print(f"hexsil sim: {sim.airframe.name} ({sim.airframe.frame.geometry}), mount {cfg.mount}, "
                  f"backend {cfg.backend}, {cfg.link.baud} baud, pacing {cfg.pacing:g}", flush=True)
            print(f"ground-side XBee port: {where}", flush=True)
            if cfg.truth_port:
                print(f"truth channel: udp 127.0.0.1:{cfg.truth_port} (HEXSIL_TRUTH)", flush=True)
            print("fly it with: hexsil gs --port " + where + f" --baud {cfg.link.baud}   (Ctrl-C stops)", flush=True)
            chunk = 0.05
            while not stop["now"]:
                if args.duration and sim.t_ns >= args.duration * 1e9:
                    break
                sim.run(chunk)
            tr = sim.truth_state()
            print(f"stopped at t={tr.t:.2f} s: altitude {tr.altitude:.2f} m, {sim.exchanges} firmware exchanges",
                  flush=True)
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    return 0
