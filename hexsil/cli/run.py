"""`hexsil run`: the main job. The SIL and the ground station together; every option of
`hexsil sim` works here too. With no terminal it says so and runs headless: the paper's sec. 5.1
takeoff through the real firmware and the link, then the plant's sec. 5.1 replay with its plot."""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from hexsil import defaults

from .common import add_sim_options, explicit_settings, plant_setup, sim_config
from .gs import add_gs_only_options, checked_tlog

NAME = "run"
HELP = "the main job: SIL and ground station together (headless without a terminal)"
SIM_LOG = Path("out/run/sim.log")
HEADLESS = ("pacing", "truth_port", "control_port")   # what headless runs decide for themselves: as fast as
                                                     # possible, no truth, no control channel


def add_options(p: argparse.ArgumentParser) -> None:
    add_sim_options(p)
    add_gs_only_options(p)
    p.add_argument("--headless", action="store_true", help="run headless even with a terminal")


def _headless(args: argparse.Namespace) -> int:
    from hexsil.sil.openloop import fly_with_paper_compat, load_schedule
    from hexsil.sil.scenarios import load_scenario, run_scenario
    if args.tlog is not None:
        raise ValueError(f"--tlog {args.tlog}: a headless run has no ground station to log; run it in a terminal, "
                         f"or log the SIL's port with `{defaults.hexsil_command()} gs --tlog FILE`")
    if args.sysid is not None:
        raise ValueError(f"--sysid {args.sysid}: a headless run has no ground station (its scenario's scripted one "
                         f"sends as 255); run it in a terminal, or `{defaults.hexsil_command()} gs --sysid N`")
    print("hexsil run: no terminal here (CI or a pipe), so no ground station window: running headless.",
          flush=True)
    cfg = replace(sim_config(args), pacing=0.0, pty_link=None, udp_out=(), truth_port=None, control_port=None)
    told = {k: v for k, v in explicit_settings(args).items() if k not in HEADLESS}
    # the default board's hover in the realistic world's gusts, then the paper's sec. 5.1 on its board
    flights = ((args.scenario, "the scenario"),) if args.scenario else (
        ("gyro_hover", "the gyro board (the default) hovering hands off in the realistic world's gusts"),
        ("paper_5_1_takeoff", "the paper's sec. 5.1 takeoff on the paper's board"))
    if not args.scenario and "board" in told:     # --board: that board's flight alone
        flights = tuple(f for f in flights if load_scenario(f[0]).sim.get("board") == told["board"])
    passed = True
    for n, (name, what) in enumerate(flights, 1):
        print(f"  {n}) {what}, flown by the real firmware over the XBee link model:", flush=True)
        result = run_scenario(load_scenario(name), base=cfg, overrides=told)
        print(result.report(), flush=True)
        passed = passed and result.passed
    print(f"  {len(flights) + 1}) the plant alone, the paper's sec. 5.1 schedule (Table 1 mass and the paper's 12.25 kg):",
          flush=True)
    af, pcfg = plant_setup(args)
    print(fly_with_paper_compat(af, pcfg, load_schedule("paper-5.1"), Path("out/fly"), plot_png=True), flush=True)
    return 0 if passed else 1


def log_tail(path: Path, lines: int = 12) -> str:
    try:
        return "\n".join(path.read_text(errors="replace").splitlines()[-lines:])
    except OSError as exc:
        return f"({path}: {exc.strerror})"


def exit_status(code: int) -> int:
    """A child's exit code as a shell reports it: a signal N is 128 + N."""
    return code if code >= 0 else 128 - code


def run(args: argparse.Namespace) -> int:
    if args.headless or not sys.stdout.isatty() or not sys.stdin.isatty():
        return _headless(args)
    from hexsil.groundstation.app import GroundStation
    from hexsil.groundstation.config import GsConfig
    from hexsil.sil.runner import SilChild
    cfg = sim_config(args)
    if cfg.pty_link is None:
        raise ValueError(f"--no-pty: the ground station needs the pty; use `{defaults.hexsil_command()} sim --no-pty` "
                         f"for a headless SIL")
    if args.scenario:
        raise ValueError(f"--scenario {args.scenario}: a scenario flies its own scripted station, headless; "
                         f"add --headless, or use `{defaults.hexsil_command()} sim --scenario {args.scenario}`")
    tlog = checked_tlog(args.tlog)                       # before the SIL starts
    with SilChild(cfg, SIM_LOG) as child:                # the SIL in its own process, logging to SIM_LOG
        def sil_failed() -> tuple[int, str] | None:     # asked by the UI a few times a second
            code = child.proc.exitcode
            return None if code is None else (exit_status(code), log_tail(SIM_LOG))

        app = GroundStation(GsConfig(port=child.port, baud=cfg.link.baud, truth_port=cfg.truth_port, tlog=tlog,
                                     api_mode=cfg.link.ground_api, airframe=cfg.airframe, frame=cfg.frame,
                                     control_port=cfg.control_port, sil=True,
                                     **({} if args.sysid is None else {"sysid": args.sysid})),
                            sil_watch=sil_failed)
        app.run()
        failed = sil_failed()
    if failed is not None:                               # the SIL stopped under the UI: say so here too
        print(f"hexsil run: the SIL stopped (exit status {failed[0]}); the last lines of {SIM_LOG}:\n{failed[1]}",
              file=sys.stderr)
        return failed[0] or 1
    return 0
