"""The `hexsil` command. One module per sub-command, each with `add_options(parser)` and
`run(args) -> int`; they turn options into configuration and call plain functions of the
layers below, never `main()` or an argv again.

Exit status: 0 done, 1 a scenario's check failed or a failure at run time (one line: a port or
file the system refused), 2 bad input (one line naming the option or field, its value and what
is allowed; conflicting options are refused, never resolved in silence), 3 the firmware failed,
141 the reader went away.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys

from hexsil import __version__

from . import fly, gs, run, sim

COMMANDS = (fly, sim, gs, run)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="hexsil", description="hexsil: six-rotor UAV software-in-the-loop")
    ap.add_argument("--version", action="version", version=f"hexsil {__version__}")
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="{fly,sim,gs,run}")
    for mod in COMMANDS:
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_options(p)
        p.set_defaults(func=mod.run)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from hexsil.sil.airframe import AirframeError
    from hexsil.sil.backends.errors import FirmwareError
    from hexsil.sil.openloop import ScheduleError
    try:
        return args.func(args)
    except BrokenPipeError:
        # the reader went away (`| head`): say nothing more, as cat and grep do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except FirmwareError as exc:
        print(f"hexsil {args.cmd}: firmware failed: {exc}", file=sys.stderr)
        return 3
    except (AirframeError, ScheduleError, ValueError) as exc:
        print(f"hexsil {args.cmd}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:             # at run time: a port that vanished, a disk that filled
        print(f"hexsil {args.cmd}: failed: {exc}", file=sys.stderr)
        return 1
