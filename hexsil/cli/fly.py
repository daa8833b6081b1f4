"""`hexsil fly`: the plant alone, open loop, from a pulse or rpm schedule (no firmware)."""
from __future__ import annotations

import argparse
from pathlib import Path

from .common import add_plant_options, plant_setup

NAME = "fly"
HELP = "headless open-loop flight of the plant from a schedule"


def add_options(p: argparse.ArgumentParser) -> None:
    from hexsil.sil.openloop import BUILTIN
    add_plant_options(p, open_loop=True)
    p.add_argument("--schedule", default="paper-5.1", help=f"built-in ({', '.join(BUILTIN)}) or a .toml file")
    p.add_argument("--out", default="out/fly", help="output folder for CSV and PNG")
    p.add_argument("--plot", action="store_true", help="also write fly.png")
    p.add_argument("--no-paper-compat", action="store_true", help="skip the 12.25 kg paper-compatible replay")


def run(args: argparse.Namespace) -> int:
    from hexsil.sil.openloop import fly_with_paper_compat, load_schedule
    af, cfg = plant_setup(args)
    print(fly_with_paper_compat(af, cfg, load_schedule(args.schedule), Path(args.out),
                                paper_compat=not args.no_paper_compat, plot_png=args.plot))
    return 0
