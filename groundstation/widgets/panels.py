"""The text panels: flight status (warnings, climb, height, estimated and true attitude), rotors,
link (with the rolling log of commands sent), the keys bar, the time plot, help.

Each panel redraws from its `snap` reactive, which the app sets with the newest snapshot; a
panel whose text did not change does not repaint. A value from a message that is late, or while
the link is lost, is drawn grey, darker with its age, with the age beside it."""
from __future__ import annotations

import math
import time

from rich.text import Text
from textual.reactive import reactive
from textual.strip import Strip
from textual.widgets import Static
from textual_plotext import PlotextPlot

from hexsil.groundstation.state import (FAILSAFES, GYRO_BOARD, SENSOR_BARO, SENSOR_IMU, VERT_STATES, Snapshot,
                                        age_style, descent_warning, gps_lines, motor_lost_warning, stale_note,
                                        tilt_warning)
from hexsil.groundstation.widgets.rows import RowWidget, refresh_rows, text_segments

BAR = "█"


def bar(value: float, full: float, width: int) -> str:
    n = max(0, min(width, round(width * value / full))) if full else 0
    return BAR * n + "·" * (width - n)


def aged(s: Snapshot, kind: str, text: str) -> str:
    """text as it is while its message is current; grey with its age when it is not."""
    if not s.stale(kind):
        return text
    return f"[{age_style(s.age(kind))}]{text}[/]"


def signed(v: float | None, fmt: str) -> str:
    return "    --" if v is None else format(v, fmt)


class Panel(RowWidget):
    """Shows a snapshot: set `snap`, and `show` renders it as markup. A new text is made into
    strips, a line each (render_line hands them out), and only the lines that changed repaint:
    not the whole panel, nor the screen's layout (a Static's update would lay it out again)."""
    snap: reactive[Snapshot | None] = reactive(None, always_update=True, layout=False, repaint=False)

    def __init__(self, **kw) -> None:
        super().__init__(**kw)
        self._shown: str | None = None
        self._text = Text()
        self._lines_for = None             # (width, height, base style) of the rows
        self._made: dict = {}              # the strips made at this size: (text, spans) -> strip

    def watch_snap(self, s: Snapshot | None) -> None:
        if s is not None:
            self.show(s)

    def show(self, s: Snapshot) -> None:      # pragma: no cover - each panel has its own
        raise NotImplementedError

    def put(self, markup: str) -> None:
        if markup != self._shown:
            self._shown = markup
            self.update(markup)

    def update(self, markup: str) -> None:
        self._text = Text.from_markup(markup, overflow="ellipsis")
        self._text.no_wrap = True
        self._draw()

    def on_resize(self, event) -> None:
        self._draw()

    def _draw(self) -> None:
        w, h = self.size.width, self.size.height
        base = self.rich_style
        if (w, h, base) != self._lines_for or len(self._made) > 256:
            self._made = {}
        lines = []
        for line in self._text.split("\n", allow_blank=True)[:h]:
            key = (line.plain, tuple(line.spans))        # a line shown before: its strip again
            strip = self._made.get(key)
            if strip is None:
                line.truncate(w, overflow="ellipsis")
                strip = self._made[key] = Strip(text_segments(line, base, self.app.console),
                                                line.cell_len).extend_cell_length(w, base)
            lines.append(strip)
        blank = Strip.blank(w, base)
        lines += [blank] * (h - len(lines))
        old, self.rows = self.rows, lines
        if (w, h, base) != self._lines_for:
            self._lines_for = (w, h, base)
            self.refresh()
        else:
            refresh_rows(self, [y for y in range(h) if lines[y] != old[y]], w)

    def render(self) -> Text:
        """The text shown (what render_line draws, a line at a time)."""
        return self._text



def part_state(s: Snapshot, name: str, bits: int) -> str | None:
    """A part as SYS_STATUS gives it: None while healthy, else why (absent, in bold red: the firmware
    does not find it; starting: present, not yet in use; failed, in bold red: in use but unhealthy);
    '--' before the first SYS_STATUS."""
    if s.age("SYS_STATUS") is None:
        return f"{name} --"
    if s.sensors_present & bits != bits:
        return aged(s, "SYS_STATUS", f"[b red]{name} ABSENT[/]")
    if s.sensors_enabled & bits != bits:
        return aged(s, "SYS_STATUS", f"[yellow]{name} starting[/]")
    if s.sensors_health & bits != bits:
        return aged(s, "SYS_STATUS", f"[b red]{name} FAILED[/]")
    return None


def board_lines(s: Snapshot) -> list[str]:
    """The board the firmware was built for and, on the gyro board, its parts: the IMU's health and
    the barometer's pressure and temperature (SCALED_PRESSURE); a line more with the gyro's rates
    (RAW_IMU, sensor axes) while the IMU is healthy."""
    head = aged(s, "HEXSIL_STATE", f"board {s.board_name}")
    if s.board != GYRO_BOARD:
        return [head]
    imu_bad = part_state(s, "IMU", SENSOR_IMU)
    baro = part_state(s, "baro", SENSOR_BARO)
    if baro is None:
        baro = ("baro --" if s.press_hpa is None else
                aged(s, "SCALED_PRESSURE", f"baro {s.press_hpa:.1f} hPa {s.baro_temp_c:.1f} degC"))
    lines = [f"{head}  {imu_bad or aged(s, 'SYS_STATUS', 'IMU ok')}  {baro}"]
    if s.gyro_dps is not None and imu_bad is None:
        lines.append(aged(s, "RAW_IMU", "gyro   " + " ".join(f"{v:+.1f}" for v in s.gyro_dps) + " deg/s"))
    lines += [aged(s, "GPS_RAW_INT", line) for line in gps_lines(s)]
    return lines


class StatusPanel(Panel):
    """Warnings first (crash, a lost motor, descent, failsafe, free-flight tilt), then lock and phase, the
    estimated and true values side by side, failsafe and clock, where the tilt comes from, the
    board and its parts."""

    def show(self, s: Snapshot) -> None:
        st = "HEXSIL_STATE"
        warn = []
        # the crash check stopped the motors (firmware/src/crash.h): shown until an unlock goes through
        if s.crash_name:
            hint = "  r: reset the SIL" if s.flies_sil else ""
            warn.append(f"[b white on red] CRASHED: {s.crash_name}{hint} [/]")
        if (lost := motor_lost_warning(s)) is not None:
            warn.append(f"[b white on red] {lost} [/]")
        if (d := descent_warning(s)) is not None:
            warn.append(f"[b white on red] {d} [/]")
        if s.failsafe:
            warn.append(aged(s, st, f"[b black on dark_orange] FAILSAFE: {FAILSAFES.get(s.failsafe, s.failsafe)} [/]"))
        if (tw := tilt_warning(s)) is not None:
            text, past = tw
            warn.append(f"[b white on red] {text} [/]" if past else f"[b black on yellow] {text} [/]")
        lock = "[b green]UNLOCKED[/]" if s.armed else "[b]LOCKED[/]"
        phase = f"  {s.phase_name}" if s.phase not in (0, None) else ""
        vert = f"  vert {VERT_STATES.get(s.vert_state, s.vert_state)}" if s.vert_state is not None else ""
        head = aged(s, st, f"{lock}{phase}{vert}" if s.phase is not None or s.hb_armed is not None else "no data")
        if s.stale(st):
            head += f" [grey50]({stale_note(s, st)})[/]"
        t = s.truth is not None
        tr_old = "HEXSIL_TRUTH"
        e = s.true_euler

        def row(name, est, kind, true, fmt, unit):
            est_s = aged(s, kind, f"{signed(est, fmt):>7}")
            true_s = aged(s, tr_old, f"{signed(true, fmt):>7}") if t else "      -"
            return f"{name:<6}{est_s}  {true_s} {unit}"

        deg = math.degrees
        table = [f"{'':<6}{'est':>7}  {'true' if t else 'no truth':>7}",
                 row("climb", s.climb_est, st, s.true_climb, "+.2f", "m/s"),
                 row("height", s.height_est, st, s.altitude, ".1f", "m"),
                 row("roll", deg(s.roll), "ATTITUDE", e and deg(e[0]), "+.1f", "deg"),
                 row("pitch", deg(s.pitch), "ATTITUDE", e and deg(e[1]), "+.1f", "deg"),
                 row("yaw", deg(s.yaw), "ATTITUDE", e and deg(e[2]), "+.1f", "deg")]
        fs = FAILSAFES.get(s.failsafe, str(s.failsafe))
        if s.clock_hz is None:
            clock = "clock not reported"
        elif s.clock_ok:
            clock = f"{s.clock_hz / 1e6:.1f} MHz"
        else:   # the board's clock check failed (docs/bring-up.md): it refuses to unlock
            clock = f"[b red]{s.clock_hz / 1e6:.1f} MHz: WRONG CLOCK (fuses?), unlock refused[/]"
        trim = f"  trim {s.trim_rpm:+d}" if s.trim_rpm is not None else ""
        # the board's main-loop load (SYS_STATUS.load, its scheduler's measure: docs/firmware.md);
        # past 80% a tick's slack for an overrun or the interrupts is nearly gone
        if s.load_pct is None:
            load = ""
        else:
            load = aged(s, "SYS_STATUS", f"load {s.load_pct:.1f}%" if s.load_pct < 80 else f"[b red]load {s.load_pct:.1f}%[/]")
        if s.level_refused and s.phase_name == "LOCKED":    # the level calibration refused it
            tilt = "[b red]unlock refused: tilted, or the sensor past its limits[/]"
        elif s.held or s.phase_name != "FLYING":
            tilt = "measured (sees gravity)"
        elif s.board == GYRO_BOARD:   # the gyro's, its bias pulled by the accelerometer (docs/firmware.md)
            tilt = "gyro (free flight)"
        else:   # free flight on the paper's board: the tilt is the model's (docs/firmware.md)
            tilt = "[b yellow]model only (free flight)[/]"
        self.put("\n".join([*warn, head, *table, aged(s, st, f"failsafe {fs}  {clock}{trim}"),
                            f"tilt   {tilt}" + (f"  {load}" if load else ""), *board_lines(s)]))


class RotorPanel(Panel):
    """m1..m6: a bar and the commanded rpm; the pulse width and the true rpm where they fit."""

    def show(self, s: Snapshot) -> None:
        true_rpm = s.truth.rpm if s.truth is not None else None
        width = self.size.width or 40
        cols = 9 + (6 if true_rpm is not None else 0)          # "m1 " + bar + " 12345" (+ " 12345")
        pulse = width - cols >= 13                               # room for " 1234" and a bar of 8
        bar_w = max(3, width - cols - (5 if pulse else 0))
        rows = []
        for i in range(6):
            p = f" {s.pulse_us[i]:4d}" if pulse else ""
            t = f" {true_rpm[i]:5d}" if true_rpm is not None else ""
            rows.append(f"m{i + 1} {bar(s.rpm[i], 12500, bar_w)} {s.rpm[i]:5d}{p}{t}")
        note = "rpm cmd" + (", pulse us" if pulse else "") + (", true" if true_rpm is not None else "")
        self.put(aged(s, "HEXSIL_ROTORS", "\n".join(rows)) + f"\n[grey50]{note}[/]")


def clock_text(t_wall: float) -> str:
    """A monotonic time as the wall clock's time of day, to the tenth of a second."""
    wall = time.time() - (time.monotonic() - t_wall)
    return time.strftime("%H:%M:%S", time.localtime(wall)) + f".{int(wall * 10) % 10}"


def log_line(entry, tenths: bool = True) -> str:
    t0, t1, key, text, n = entry
    more = f" x{n} {t1 - t0:.1f} s" if n > 1 else ""
    stamp = clock_text(t0) if tenths else clock_text(t0)[:8]
    return f"{stamp} {text}{more}"


class LinkPanel(Panel):
    def __init__(self, port: str, baud: int, **kw) -> None:
        super().__init__(**kw)
        self.border_subtitle = f"{port} @ {baud}"

    def show(self, s: Snapshot) -> None:
        hb = s.heartbeat_age
        if not s.connected:
            state = f"[b red]LINK LOST[/]: {s.port_error or 'port not open'} (retrying)"
        elif s.link_lost:
            state = "[b red]LINK LOST[/]: no heartbeat" + (f" for {hb:.1f} s" if hb is not None else "")
        else:
            state = "[b green]connected[/]"
        hb_s = "never" if hb is None else f"{hb:.1f} s"
        quality = f"{s.quality:3.0f}%  {s.packets_per_s:3.0f} msg/s"
        if s.link_lost:           # what it was, not what it is
            quality = f"[grey50]{quality} (when last heard)[/]"
        room = max(1, self.size.height - 4) if self.size.height else 5
        tenths = (self.size.width or 80) >= 40
        log = [log_line(e, tenths) for e in s.log[-room:]] or ["(none yet)"]
        rows = [state, quality, f"heartbeat {hb_s}  errors {s.rx_errors}/{s.fc_parse_errors}",
                "[b]Commands sent[/b]", *log]
        self.put("\n".join(rows))


KEY_GLYPHS = {1: "⟲", 2: "⟳", 3: "←", 4: "→", 5: "↑", 6: "↓", 7: "▲", 8: "▼", 9: "lock"}


class KeysBar(Panel):
    """The nine keys on one line: reversed while this ground station sends one, green while the
    craft reports it held (HEXSIL_STATE.keys)."""

    def show(self, s: Snapshot) -> None:
        craft_fresh = not s.stale("HEXSIL_STATE")
        parts = []
        for k in range(1, 10):
            style = []
            if k in s.ground_keys:
                style.append("reverse")
            if k in s.craft_keys and craft_fresh:
                style.append("b green")
            label = f"{k}{KEY_GLYPHS[k]}"
            parts.append(f"[{' '.join(style)}]{label}[/]" if style else label)
        self.put("keys " + " ".join(parts) + "  [grey50]sent: reverse, craft: green[/]  q quit ? help")


class PlotPanel(PlotextPlot):
    """Roll and pitch (deg, left axis) and the true height (m, right axis) against firmware time."""
    snap: reactive[Snapshot | None] = reactive(None, always_update=True, layout=False, repaint=False)
    SECONDS = 20.0

    def watch_snap(self, s: Snapshot | None) -> None:
        if s is None:
            return
        hist = s.history
        if hist:
            t_end = hist[-1][0]
            hist = [h for h in hist if h[0] >= t_end - self.SECONDS]
        p = self.plt
        p.clear_data()
        p.clear_figure()
        p.xlabel("time s")
        p.ylabel("deg")
        if len(hist) >= 2:
            t = [h[0] for h in hist]
            p.plot(t, [h[1] for h in hist], label="roll", color="cyan", marker="braille")
            p.plot(t, [h[2] for h in hist], label="pitch", color="magenta", marker="braille")
            if s.truth is not None:
                p.plot(t, [h[3] for h in hist], label="height m", color="yellow", marker="braille", yside="right")
                p.ylabel("m", yside="right")
        self.refresh()


HELP = """[b]Keys [/b](the paper's keypad; aliases)
1 rotate left (a)     2 rotate right (d)
3 tilt left (left)    4 tilt right (right)
5 forward (up)        6 backward (down)
7 ascend (w)          8 descend (s)
9 unlock / lock (asks in flight)
r reset the SIL: home, level, at rest, firmware
  rebooted (asks first; a SIL only)
t learn the gyro's temperature calibration
  (asks first; locked and still ~10 min)
f fail a motor in the SIL (asks which; 0 all back)
q or ctrl+c quit      ? this help
A motion key stays active 0.6 s after a press;
hold it (key repeat) to keep it active."""


class HelpPanel(Static):
    def on_mount(self) -> None:
        self.update(HELP)

