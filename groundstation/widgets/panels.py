"""The text panels: rotors, link, status, attitude (with short time plots), keys."""
from __future__ import annotations

import math

from textual.app import ComposeResult
from textual.containers import Vertical
from textual.widgets import Sparkline, Static

from hexsil.groundstation.state import FAILSAFES, Snapshot

BAR = "█"


def bar(value: float, full: float, width: int) -> str:
    n = max(0, min(width, round(width * value / full))) if full else 0
    return BAR * n + "·" * (width - n)


class RotorPanel(Static):
    def show(self, s: Snapshot) -> None:
        rows = ["[b]Rotors [/b]     rpm (cmd)   pulse", ""]
        true_rpm = s.truth.rpm if s.truth is not None else None
        for i in range(6):
            rpm, us = s.rpm[i], s.pulse_us[i]
            t = f" true {true_rpm[i]:5d}" if true_rpm is not None else ""
            rows.append(f"m{i + 1} {bar(rpm, 12500, 14)} {rpm:5d}  {us:4d} us{t}")
        self.update("\n".join(rows))


class LinkPanel(Static):
    def __init__(self, port: str, baud: int, **kw) -> None:
        super().__init__(**kw)
        self.port, self.baud = port, baud

    def show(self, s: Snapshot) -> None:
        if not s.connected:
            state = f"[b red]link lost[/]: {s.port_error or 'port not open'} (retrying)"
        elif s.link_lost:
            state = "[b red]link lost[/]: no heartbeat"
        else:
            state = "[b green]connected[/]"
        age = "never" if s.heartbeat_age is None else f"{s.heartbeat_age:4.1f} s"
        rows = ["[b]Link [/b]", state, f"port {self.port} @ {self.baud}",
                f"quality {s.quality:5.1f} %   {s.packets_per_s:4.0f} pkt/s",
                f"errors: here {s.rx_errors}, craft {s.fc_parse_errors}", f"last heartbeat {age}", "",
                "[b]Commands sent [/b]"] + [f"  {c}" for c in list(s.commands)[-5:]]
        self.update("\n".join(rows))


class StatusPanel(Static):
    def show(self, s: Snapshot) -> None:
        lock = "[b green]UNLOCKED[/]" if s.armed else "[b]LOCKED[/]"
        fs = FAILSAFES.get(s.failsafe, str(s.failsafe))
        fs_text = f"[b red]{fs}[/]" if s.failsafe else fs
        if s.clock_hz is None:
            clock = "not reported"
        elif s.clock_ok:
            clock = f"{s.clock_hz / 1e6:.1f} MHz"
        else:   # the board's clock check failed (docs/bring-up.md): it refuses to unlock
            clock = f"[b red]{s.clock_hz / 1e6:.1f} MHz: WRONG CLOCK (fuses?), unlock refused[/]"
        if s.level_refused and s.phase_name == "LOCKED":    # the level calibration refused it
            tilt = "[b red]unlock refused: tilted, or the sensor past its limits[/]"
        elif s.held or s.phase_name != "FLYING":
            tilt = "measured (sees gravity)"
        else:   # free flight on the paper's board: the tilt is the model's (docs/firmware.md)
            tilt = "[b yellow]model only: free flight drifts[/]"
        # the crash check stopped the motors (firmware/src/crash.h): shown until an unlock goes through
        crash = [f"[b white on red] CRASHED: {s.crash_name} [/]"] if s.crash_name else []
        self.update("\n".join(["[b]Flight status [/b]", *crash, f"lock   {lock}", f"phase  {s.phase_name}",
                               f"failsafe {fs_text}", f"clock  {clock}", f"tilt   {tilt}",
                               s.last_ack or "no command acknowledged yet"]))


class AttitudePanel(Vertical):
    def compose(self) -> ComposeResult:
        yield Static(id="att-text")
        yield Static("roll", classes="plot-label")
        yield Sparkline([0.0], id="plot-roll")
        yield Static("pitch", classes="plot-label")
        yield Sparkline([0.0], id="plot-pitch")
        yield Static("altitude", classes="plot-label")
        yield Sparkline([0.0], id="plot-alt")

    def show(self, s: Snapshot) -> None:
        alt = "n/a (no truth channel)" if s.altitude is None else f"{s.altitude:6.2f} m"
        self.query_one("#att-text", Static).update("\n".join([
            "[b]Attitude [/b](telemetry)",
            f"roll  {math.degrees(s.roll):+7.2f} deg", f"pitch {math.degrees(s.pitch):+7.2f} deg",
            f"yaw   {math.degrees(s.yaw):+7.2f} deg", f"altitude {alt}"]))
        hist = list(s.history)[-120:] or [(0, 0.0, 0.0, 0.0)]
        self.query_one("#plot-roll", Sparkline).data = [h[1] for h in hist]
        self.query_one("#plot-pitch", Sparkline).data = [h[2] for h in hist]
        self.query_one("#plot-alt", Sparkline).data = [h[3] for h in hist]


HELP = """[b]Keys [/b](the paper's keypad; aliases)
1 rotate left (a)     2 rotate right (d)
3 tilt left (left)    4 tilt right (right)
5 forward (up)        6 backward (down)
7 ascend (w)          8 descend (s)
9 unlock / lock (asks in flight)
q or ctrl+c quit      ? this help
A motion key stays active 0.6 s after a press;
hold it (key repeat) to keep it active."""


class HelpPanel(Static):
    def on_mount(self) -> None:
        self.update(HELP)
