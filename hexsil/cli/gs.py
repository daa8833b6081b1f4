"""`hexsil gs`: the ground station on a serial port (a real XBee dongle or the SIL's pty)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hexsil import defaults
from hexsil.protocol.frame_mode import SHORT_NAMES
from hexsil.ranges import DURATION, UDP_PORT, baud_arg

NAME = "gs"
HELP = "the Textual ground station on a serial port (XBee dongle or the SIL's pty)"


def add_gs_only_options(p: argparse.ArgumentParser) -> None:
    """What the ground station takes beyond the port (shared with `hexsil run`)."""
    p.add_argument("--tlog", type=Path, help="telemetry log (default out/gs/<time>.tlog)")


def add_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--port", default=defaults.PTY_PATH, help="serial port: /dev/ttyUSB0 or the SIL's pty")
    p.add_argument("--baud", type=baud_arg, default=defaults.BAUD, help="the dongle's UART rate (XBee BD)")
    p.add_argument("--truth-port", type=UDP_PORT.arg, default=defaults.TRUTH_PORT,
                   help="the SIL's truth channel (0: none)")
    p.add_argument("--api-mode", type=int, choices=[0, 1, 2], default=0, help="the dongle's XBee API mode")
    p.add_argument("--duration", type=DURATION.arg, default=0.0, help="headless: stop after this many seconds")
    p.add_argument("--airframe", default=None, help="the airframe the 3D view draws (default: the paper's)")
    p.add_argument("--frame", choices=SHORT_NAMES, help="its frame mode (default: the airframe's)")
    add_gs_only_options(p)


def run(args: argparse.Namespace) -> int:
    from hexsil.groundstation.config import GsConfig
    cfg = GsConfig(port=args.port, baud=args.baud, truth_port=args.truth_port or None, tlog=args.tlog,
                   api_mode=args.api_mode, frame=args.frame, **({"airframe": args.airframe} if args.airframe else {}))
    if not sys.stdout.isatty() or not sys.stdin.isatty():
        from hexsil.groundstation.headless import run_headless
        return run_headless(cfg, args.duration)
    from hexsil.groundstation.app import GroundStation
    GroundStation(cfg).run()
    return 0
