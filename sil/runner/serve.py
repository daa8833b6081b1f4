"""Serving the SIL to a ground station: `serve` runs one Sim in real time (or as paced) until
Ctrl-C, SIGTERM or a simulated duration; `SilChild` runs `serve` in a child process for
`hexsil run`, so the ground station's UI and the SIL never share an interpreter."""
from __future__ import annotations

import multiprocessing
import signal
import sys
from dataclasses import replace
from pathlib import Path

from hexsil import defaults

from .control import run_log_path
from .sim import Sim, SimConfig

READY = "ground-side XBee port: "


class SilStartError(RuntimeError):
    """The SIL's child process did not come up; the message carries its log's tail."""


def _say(*text) -> None:
    """A line out at once: a reader on a pipe (a test, `| tee`, hexsil run's log) waits for the
    banner, and a pipe is block-buffered unless the environment says otherwise (PYTHONUNBUFFERED:
    set on the developers' machines, not on a new one)."""
    print(*text, flush=True)


def serve(cfg: SimConfig, duration_s: float = 0.0, say=_say) -> None:
    """Run the SIL, printing where to connect, until stopped; the pty and its lock go with it."""
    stop = {"now": False}

    def on_signal(signum, frame):
        stop["now"] = True

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    if cfg.control_port and not cfg.control_log:          # every run records itself (out/runs/)
        cfg = replace(cfg, control_log=str(run_log_path(instance_port=cfg.control_port)))
    try:
        with Sim(cfg) as sim:
            where = sim.pty.path if sim.pty else "(no pty)"
            say(f"hexsil sim: {sim.airframe.name} ({sim.airframe.frame.geometry}, vert {cfg.vert_mode.short}), "
                f"board {cfg.plant.board}, mount {cfg.plant.effective_mount}, backend {cfg.backend}, "
                f"{cfg.link.baud} baud, pacing {cfg.pacing:g}")
            for line in sim.plant.world_draw.summary().splitlines():
                say(line)
            if sim.link.rate_warning:
                say("warning: " + sim.link.rate_warning)
            mavproxy = defaults.venv_tool("mavproxy.py")
            for host, port in cfg.udp_out:                # before READY: its line ends the banner
                say(f"MAVLink on UDP: to {host}:{port} and back (QGroundControl; or MAVProxy: " +
                    (f"{mavproxy} --master=udpin:0.0.0.0:{port})" if mavproxy else
                     f"pip install MAVProxy, then mavproxy.py --master=udpin:0.0.0.0:{port})"))
            say(READY + where)
            if cfg.truth_port:
                say(f"truth channel: udp 127.0.0.1:{cfg.truth_port} (HEXSIL_TRUTH)")
            if cfg.control_port:
                say(f"control channel: udp 127.0.0.1:{cfg.control_port} (HEXSIL_SIM_COMMAND: reset, SIM_* parameters); "
                    f"its log: {cfg.control_log}")
            gs = (f"{where} --baud {cfg.link.baud}" if sim.pty else
                  f"udpin:0.0.0.0:{cfg.udp_out[0][1]}" if cfg.udp_out else None)
            say(f"fly it with: {defaults.hexsil_command()} gs --port {gs}   (Ctrl-C stops)" if gs else "no pty, no UDP: nothing to fly it "
                "with (Ctrl-C stops)")
            told = 0
            while not stop["now"]:
                if duration_s and sim.t_ns >= duration_s * 1e9:
                    break
                sim.run(0.05)
                if sim.ground is not None:
                    for note in sim.ground.take_notes():
                        say(note)
                while told < len(sim.control_results):          # the control channel's requests, as they act
                    r = sim.control_results[told]
                    told += 1
                    say(f"t={r.t_ns / 1e9:.3f} s: control {r.request.describe()} from {r.request.source}: "
                        f"{'ok' if r.ok else 'refused'}: {r.text}")
            tr = sim.truth_state()
            say(f"stopped at t={tr.t:.2f} s: altitude {tr.altitude:.2f} m, {sim.exchanges} firmware exchanges")
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def _child(cfg: SimConfig, log: str, conn) -> None:
    with open(log, "w", buffering=1) as fh:
        sys.stdout = sys.stderr = fh

        def say(line: str) -> None:
            print(line, flush=True)
            if line.startswith(READY):
                conn.send(line[len(READY):])
        try:
            serve(cfg, say=say)
        except Exception as exc:                      # reported in the log and to the parent
            print(f"hexsil sim: {exc}", flush=True)
            try:
                conn.send(None)                       # a start that failed: the parent waits on it
            except OSError:                           # after the start the parent has closed its end
                pass
            raise SystemExit(2 if isinstance(exc, ValueError) else 3)


class SilChild:
    """The SIL in a child process (a plain function, spawned: no argv re-entry)."""

    def __init__(self, cfg: SimConfig, log: Path, start_timeout_s: float = 120.0) -> None:
        log.parent.mkdir(parents=True, exist_ok=True)
        self.log = log
        ctx = multiprocessing.get_context("spawn")
        parent, child = ctx.Pipe(duplex=False)
        self.proc = ctx.Process(target=_child, args=(cfg, str(log), child), name="hexsil-sim", daemon=True)
        self.proc.start()
        child.close()
        port = parent.recv() if parent.poll(start_timeout_s) else None
        if port is None:
            self.close()
            raise SilStartError(f"the SIL did not start; its log {log}:\n" + log.read_text()[-2000:])
        self.port = port

    def close(self) -> int | None:
        if self.proc.is_alive():
            self.proc.terminate()                     # SIGTERM: serve() stops and cleans up
            self.proc.join(10)
            if self.proc.is_alive():
                self.proc.kill()
                self.proc.join()
        return self.proc.exitcode

    def __enter__(self) -> "SilChild":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
