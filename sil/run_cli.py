"""`hexsil run`: the main job. The SIL and the ground station together, on the default airframe.
With no terminal it says so and runs headless: the paper's sec. 5.1 takeoff through the real
firmware and the link, then the plant's sec. 5.1 replay with its plot."""
from __future__ import annotations

import argparse
import signal
import subprocess
import sys
import time
from pathlib import Path

from .options import UDP_PORT, baud_arg


def add_run_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--pty", default="/tmp/hexsil/xbee0", help="symlink for the ground-side serial port")
    p.add_argument("--baud", type=baud_arg, default=57600, help="XBee UART rate")
    p.add_argument("--truth-port", type=UDP_PORT.arg, default=14660, help="UDP port for HEXSIL_TRUTH (0: off)")
    p.add_argument("--headless", action="store_true", help="run headless even with a terminal")


def _headless(args: argparse.Namespace) -> int:
    from .cli import main as hexsil
    print("hexsil run: no terminal here (CI or a pipe), so no ground station window: running headless.",
          flush=True)
    print("  1) the paper's sec. 5.1 takeoff, flown by the real firmware over the XBee link model:", flush=True)
    rc = hexsil(["sim", "--scenario", "paper_5_1_takeoff", "--pacing", "0", "--no-pty", "--truth-port", "0"])
    print("  2) the plant alone, the paper's sec. 5.1 schedule (Table 1 mass and the paper's 12.25 kg):",
          flush=True)
    rc2 = hexsil(["fly", "--plot"])
    return rc or rc2


def cmd_run(args: argparse.Namespace) -> int:
    if args.headless or not sys.stdout.isatty() or not sys.stdin.isatty():
        return _headless(args)
    sim = subprocess.Popen([sys.executable, "-m", "sil.cli", "sim", "--pty", args.pty, "--baud", str(args.baud),
                            "--truth-port", str(args.truth_port)], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    log = Path("out/run/sim.log")
    log.parent.mkdir(parents=True, exist_ok=True)
    banner = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = sim.stdout.readline()
            if not line:
                print("hexsil run: the SIL did not start:\n" + "".join(banner), file=sys.stderr)
                return 3
            banner.append(line)
            if line.startswith("ground-side XBee port:"):
                break
        log.write_text("".join(banner))
        from groundstation.app import GroundStation
        from groundstation.config import GsConfig
        GroundStation(GsConfig(port=args.pty, baud=args.baud, truth_port=args.truth_port)).run()
    finally:
        if sim.poll() is None:
            sim.send_signal(signal.SIGINT)
            try:
                out, _ = sim.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                sim.kill()
                out, _ = sim.communicate()
            with open(log, "a") as fh:
                fh.write(out or "")
    return 0
