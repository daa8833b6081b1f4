"""`hexsil gs`: the ground station on a serial port (a real XBee dongle or the SIL's pty)."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from sil.options import DURATION, UDP_PORT, baud_arg

from .config import GsConfig


def add_gs_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--port", default="/tmp/hexsil/xbee0", help="serial port: /dev/ttyUSB0 or the SIL's pty")
    p.add_argument("--baud", type=baud_arg, default=57600, help="the dongle's UART rate (XBee BD)")
    p.add_argument("--truth-port", type=UDP_PORT.arg, default=14660, help="the SIL's truth channel (0: none)")
    p.add_argument("--tlog", type=Path, help="telemetry log (default out/gs/<time>.tlog)")
    p.add_argument("--api-mode", type=int, choices=[0, 1, 2], default=0, help="the dongle's XBee API mode")
    p.add_argument("--duration", type=DURATION.arg, default=0.0, help="headless: stop after this many seconds")


def gs_config(args: argparse.Namespace) -> GsConfig:
    return GsConfig(port=args.port, baud=args.baud, truth_port=args.truth_port or None, tlog=args.tlog,
                    api_mode=args.api_mode)


def run_headless(cfg: GsConfig, duration: float) -> int:
    """No terminal: the same link, printing the status once a second."""
    from .link import RadioLink
    link = RadioLink(cfg)
    link.start()
    print(f"hexsil gs: no terminal, so no user interface; logging {cfg.port} to {link.tlog.path}", flush=True)
    t0 = time.monotonic()
    try:
        while not duration or time.monotonic() - t0 < duration:
            time.sleep(1.0)
            s = link.snapshot()
            alt = "" if s.altitude is None else f" alt {s.altitude:.2f} m"
            state = "link lost" if s.link_lost else "connected"
            print(f"  {state}: {'UNLOCKED' if s.armed else 'LOCKED'} {s.phase_name}{alt}, "
                  f"{s.packets_per_s:.0f} pkt/s", flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        link.stop()
    return 0


def cmd_gs(args: argparse.Namespace) -> int:
    cfg = gs_config(args)
    if not sys.stdout.isatty() or not sys.stdin.isatty():
        return run_headless(cfg, args.duration)
    from .app import GroundStation
    GroundStation(cfg).run()
    return 0
