"""`hexsil gs`: the ground station on a MAVLink port: a serial port (a real XBee dongle or the
SIL's pty) or any pymavlink connection string (udpin:, udpout:, tcp:)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hexsil import defaults
from hexsil.protocol.frame_mode import SHORT_NAMES
from hexsil.ranges import DURATION, SYSID, UDP_PORT, baud_arg

from .common import add_instance_option

NAME = "gs"
HELP = "the Textual ground station on a serial port (XBee dongle, the SIL's pty) or udpin:/udpout:/tcp:"


def add_gs_only_options(p: argparse.ArgumentParser) -> None:
    """What the ground station takes beyond the port (shared with `hexsil run`)."""
    from hexsil.groundstation.config import GsConfig
    p.add_argument("--tlog", type=Path, help="telemetry log (default out/gs/<time>.tlog)")
    p.add_argument("--sysid", type=SYSID.arg, default=None, metavar="N",
                   help=f"the MAVLink system id the station sends as (default: {GsConfig.sysid}); the craft obeys "
                        f"only its parameter SYSID_MYGCS (default 255): set that first, from the station it obeys "
                        f"(param set SYSID_MYGCS N) or with the SIL's --params FILE")


def add_options(p: argparse.ArgumentParser) -> None:
    from hexsil.groundstation.config import GsConfig
    p.add_argument("--port", default=None,
                   help=f"serial port (/dev/ttyUSB0, the SIL's pty; default {defaults.PTY_PATH}, xbeeN for "
                        f"--instance N) or a pymavlink connection: udpin:0.0.0.0:14550 (the SIL's UDP endpoint), "
                        f"udpout:HOST:PORT, tcp:HOST:PORT")
    p.add_argument("--baud", type=baud_arg, default=None,
                   help=f"the dongle's UART rate (XBee BD; default: {GsConfig.baud})")
    p.add_argument("--truth-port", type=UDP_PORT.arg, default=None,
                   help=f"the SIL's truth channel (default: {GsConfig.truth_port}, +10 N for --instance N; 0: none)")
    p.add_argument("--control-port", type=UDP_PORT.arg, default=None,
                   help=f"the SIL's control channel, where r asks for a reset (default: {GsConfig.control_port}, "
                        f"+10 N for --instance N; 0: none); used only while the SIL's truth channel is heard")
    add_instance_option(p)
    p.add_argument("--api-mode", type=int, choices=[0, 1, 2], default=None,
                   help=f"the dongle's XBee API mode (a serial port only; default: {GsConfig.api_mode})")
    p.add_argument("--duration", type=DURATION.arg, default=0.0,
                   help="headless: stop after this many seconds (default: 0, until Ctrl-C)")
    p.add_argument("--airframe", default=None, help=f"the airframe the 3D view draws (default: {GsConfig.airframe})")
    p.add_argument("--frame", choices=SHORT_NAMES, help="its frame mode (default: the airframe's)")
    add_gs_only_options(p)


def gs_config(args: argparse.Namespace):
    """The station's configuration: the options given, GsConfig's own defaults for the rest
    (the port and the truth port: the instance's)."""
    from hexsil.groundstation.config import GsConfig
    from hexsil.groundstation.link import is_serial
    port = args.port or defaults.pty_path(args.instance)
    truth = defaults.truth_port(args.instance) if args.truth_port is None else args.truth_port
    control = defaults.control_port(args.instance, args.truth_port) if args.control_port is None else args.control_port
    if args.api_mode and not is_serial(port):
        raise ValueError(f"--api-mode {args.api_mode}: XBee API frames are a serial dongle's; {port} is not one")
    given = {"baud": args.baud, "api_mode": args.api_mode, "airframe": args.airframe, "frame": args.frame,
             "sysid": args.sysid}
    return GsConfig(port=port, truth_port=truth or None, control_port=control or None, tlog=checked_tlog(args.tlog),
                    **{k: v for k, v in given.items() if v is not None})


def checked_tlog(path: Path | None) -> Path | None:
    """--tlog, if a log can be written there (a folder, a read-only place: ValueError now, one
    line, before the station starts)."""
    if path is None:
        return None
    if path.is_dir():
        raise ValueError(f"--tlog {path}: is a folder; give a file, e.g. {path / 'flight.tlog'}")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "ab"):
            pass
    except OSError as exc:
        raise ValueError(f"--tlog {path}: cannot write it: {exc.strerror}") from None
    return path


def run(args: argparse.Namespace) -> int:
    cfg = gs_config(args)
    if not sys.stdout.isatty() or not sys.stdin.isatty():
        from hexsil.groundstation.headless import run_headless
        return run_headless(cfg, args.duration)
    from hexsil.groundstation.app import GroundStation
    GroundStation(cfg).run()
    return 0
