"""`hexsil sim`: plant, firmware and the virtual XBee link, with a pty for a ground station;
or, with --scenario, one scenario headless with its checks."""
from __future__ import annotations

import argparse

from .common import add_duration_option, add_sim_options, explicit_settings, sim_config

NAME = "sim"
HELP = "plant + firmware + virtual XBee link; a pty for a ground station"


def add_options(p: argparse.ArgumentParser) -> None:
    add_sim_options(p)
    add_duration_option(p)


def run(args: argparse.Namespace) -> int:
    cfg = sim_config(args)
    if args.scenario:
        from dataclasses import replace
        from hexsil.sil.scenarios import load_scenario, run_scenario
        cfg = replace(cfg, udp_out=(), control_port=None)   # a scenario flies its scripted station alone
        told = explicit_settings(args)                      # (a control port given on purpose: open, and logged)
        if told.get("control_port"):
            from hexsil.sil.runner.control import run_log_path
            told["control_log"] = str(run_log_path(instance_port=told["control_port"]))
        result = run_scenario(load_scenario(args.scenario), base=cfg, overrides=told)
        print(result.report())
        return 0 if result.passed else 1
    from hexsil.sil.runner import serve
    serve(cfg, duration_s=args.duration)
    return 0
