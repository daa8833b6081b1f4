"""The `hexsil` command."""
from __future__ import annotations

import argparse
import os
import signal
import sys
from dataclasses import replace
from pathlib import Path

from .airframe import DEFAULT_AIRFRAME, AirframeError, list_airframes, load_airframe
from .plant import MOUNTS, PlantConfig
from .schedule import BUILTIN, ScheduleError, load_schedule
from .simparams import SimParams
from .lockstep import FirmwareError
from .options import DT, SEED


def _add_plant_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--airframe", default=DEFAULT_AIRFRAME,
                   help=f"bundled name ({', '.join(list_airframes())}) or a .toml path")
    p.add_argument("--frame", choices=["x", "plus"], help="quasi-* (x) or * (plus); default: the airframe's")
    p.add_argument("--mount", choices=list(MOUNTS), default="free")
    p.add_argument("--seed", type=SEED.arg, default=0, help="seed of every random stream (same seed, same flight)")
    p.add_argument("--dt", type=DT.arg, default=0.001, help="physics step, s (default 0.001 = 1 kHz)")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help=f"environment/fault parameter, e.g. SIM_WIND_SPD=3 ({len(SimParams.names())} known)")


def _plant_setup(args: argparse.Namespace):
    af = load_airframe(args.airframe)
    if args.frame:
        af = af.with_geometry("hexa_x" if args.frame == "x" else "hexa_plus")
    cfg = PlantConfig(dt=args.dt, mount=args.mount, seed=args.seed, params=SimParams().with_pairs(args.param))
    return af, cfg


def cmd_fly(args: argparse.Namespace) -> int:
    from .fly import PAPER_COMPAT_MASS_KG, fly_schedule, plot, summary

    af, cfg = _plant_setup(args)
    sched = load_schedule(args.schedule)
    out = Path(args.out)
    runs = [(af, cfg, f"{af.name} m={af.body.mass_kg:g} kg", out / "trajectory.csv")]
    if not args.no_paper_compat:
        # the paper's model: its implied mass and rotor speeds that jump to the command
        runs.append((af.with_mass(PAPER_COMPAT_MASS_KG), replace(cfg, ideal_motors=True),
                     f"paper-compatible m={PAPER_COMPAT_MASS_KG:g} kg", out / "trajectory_paper_compat.csv"))
    results = [fly_schedule(a, c, sched, csv_path=path, label=label) for a, c, label, path in runs]
    print(summary(results, sched))
    for *_, path in runs:
        print(f"wrote {path}")
    if args.plot:
        png = out / "fly.png"
        plot(results, png, f"hexsil fly: {sched.name} on {af.name} ({af.frame.geometry}, mount {cfg.mount})")
        print(f"wrote {png}")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="hexsil", description="hexsil: six-rotor UAV software-in-the-loop")
    sub = ap.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("fly", help="headless open-loop flight of the plant from a schedule")
    _add_plant_options(f)
    f.add_argument("--schedule", default="paper-5.1", help=f"built-in ({', '.join(BUILTIN)}) or a .toml file")
    f.add_argument("--out", default="out/fly", help="output folder for CSV and PNG")
    f.add_argument("--plot", action="store_true", help="also write fly.png")
    f.add_argument("--no-paper-compat", action="store_true", help="skip the 12.25 kg paper-compatible replay")
    f.set_defaults(func=cmd_fly)
    from .sim_cli import add_sim_options, cmd_sim
    sm = sub.add_parser("sim", help="plant + firmware + virtual XBee link; a pty for a ground station")
    _add_plant_options(sm)
    add_sim_options(sm)
    sm.set_defaults(func=lambda a: cmd_sim(a, _plant_setup))
    from groundstation.cli import add_gs_options, cmd_gs
    g = sub.add_parser("gs", help="the Textual ground station on a serial port (XBee dongle or the SIL's pty)")
    add_gs_options(g)
    g.set_defaults(func=cmd_gs)
    from .run_cli import add_run_options, cmd_run
    r = sub.add_parser("run", help="the main job: SIL and ground station together (headless without a terminal)")
    add_run_options(r)
    r.set_defaults(func=cmd_run)
    args = ap.parse_args(argv)
    try:
        return args.func(args)
    except BrokenPipeError:
        # the reader went away (`| head`): say nothing more, as cat and grep do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except FirmwareError as exc:
        print(f"hexsil: firmware failed: {exc}", file=sys.stderr)
        return 3
    except (AirframeError, ScheduleError, ValueError) as exc:
        print(f"hexsil {args.cmd}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
