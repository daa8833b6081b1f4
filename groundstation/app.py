"""The Textual ground station (the paper's MATLAB window, sec. 5 Fig. 20, in a terminal):
the 3D view, flight status and warnings, the six rotor speeds, the time plot, link and the
commands sent, the keys.

Updates are pushed, not polled: the radio link's thread posts `Telemetry` (coalesced: a newer
one replaces one still queued, and one is posted per snapshot the UI takes) when a message or a
truth sample arrives. The app's frame clock (FRAME_HZ) then draws a frame if one came, handing
the newest snapshot to each panel's reactive `snap`. A slow clock (AGE_HZ) redraws only while
nothing arrives, so stale values grey with their age."""
from __future__ import annotations

import time
from collections.abc import Callable

from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.message import Message
from textual.screen import ModalScreen
from textual.widgets import Static

from hexsil.protocol import keys as K
from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from hexsil.groundstation.state import PilotTelemetry, Snapshot, quat_from_euler
from hexsil.groundstation.widgets.panels import HelpPanel, KeysBar, LinkPanel, PlotPanel, RotorPanel, StatusPanel
from hexsil.groundstation.widgets.view3d import CraftView, Pose

FRAME_HZ = 32.0          # the frame clock: at most this many redraws a second (the goal is 30); a
                         # Textual interval keeps its grid, so a late frame does not delay the next
TEXT_HZ = 8.0            # the text panels: at most this often (no eye reads digits faster)
PLOT_HZ = 1.0            # the plot: at most this often (plotext builds it whole)
AGE_HZ = 4.0             # with nothing arriving, stale values are redrawn (greyer) this often

# digits always; familiar aliases beside them
KEY_ALIASES = {"1": 1, "2": 2, "3": 3, "4": 4, "5": 5, "6": 6, "7": 7, "8": 8, "9": 9,
               "a": 1, "d": 2, "left": 3, "right": 4, "up": 5, "down": 6, "w": 7, "s": 8}
# (no alias for 9: the lock is the one key that must be meant)


class Confirm(ModalScreen[bool]):
    """A y/n question before an action that cannot be taken back; a subclass is its text. Those
    asked twice (a plain try first, then the forced one) give a text for each: TEXT[force]."""
    BINDINGS = [Binding("y", "answer(True)", "yes"), Binding("n,escape", "answer(False)", "no")]
    TEXT: dict[bool, str] = {}

    def __init__(self, force: bool = False) -> None:
        super().__init__()
        self.force = force

    def compose(self) -> ComposeResult:
        with Vertical(id="confirm-box"):
            yield Static(self.TEXT[self.force] + "   [b]y[/b] / [b]n[/b]")

    def action_answer(self, yes: bool) -> None:
        self.dismiss(yes)


class ConfirmQuit(Confirm):
    TEXT = {False: "[b]The craft is UNLOCKED.[/b]\nQuit anyway? It keeps its last command\n"
                   "until its link-loss failsafe acts."}


class ConfirmLock(Confirm):
    """Lock in flight: asked once before a plain lock (which the craft refuses unless it has
    landed), and once more, differently, before the force code that stops the motors."""
    TEXT = {
        False: "[b]The craft is FLYING.[/b]\nSend lock? It is refused unless the craft has landed.",
        True: "[b]Lock REFUSED: the craft is flying.[/b]\nFORCE-STOP the motors? It will fall.",
    }


class ConfirmReset(Confirm):
    """r: the SIL's reset, asked first. Refused by the SIL while the craft is unlocked: asked
    once more, differently, before the forced one (as the lock in flight)."""
    TEXT = {
        False: "[b]Reset the SIL?[/b]\nThe craft back home, level, at rest; its firmware reboots.",
        True: "[b]Reset REFUSED: the craft is unlocked.[/b]\nFORCE it? The motors stop, it is put back home.",
    }


class ConfirmTcal(Confirm):
    """t: the gyro's temperature calibration (MAV_CMD_PREFLIGHT_CALIBRATION param1 3), asked first:
    the craft must stay locked and still for minutes."""
    TEXT = {False: "[b]Learn the gyro's temperature calibration?[/b]\nBest from a cold power-on. Leave the "
                   "craft locked and still\nwhile the board warms (~10 min); unlocks are refused meanwhile."}


class AskMotor(ModalScreen[int | None]):
    """f: which motor the SIL fails (a test of the craft's motor-loss handling: firmware/src/motor_loss.h),
    or 0 to give them all back."""
    BINDINGS = [Binding("escape,n", "pick(None)", "cancel")] + [Binding(str(k), f"pick({k})", f"m{k}") for k in range(7)]

    def compose(self) -> ComposeResult:
        with Vertical(id="confirm-box"):
            yield Static("[b]Fail a motor in the SIL?[/b]\n[b]1[/b]-[b]6[/b] the motor (its thrust to nothing), "
                         "[b]0[/b] all back, [b]n[/b] cancel")

    def action_pick(self, motor: int | None) -> None:
        self.dismiss(motor)


class SilFailed(ModalScreen[None]):
    """The SIL under `hexsil run` stopped: its exit status and the last lines of its log."""
    BINDINGS = [Binding("q,escape,enter", "dismiss_it", "close")]

    def __init__(self, status: int, tail: str) -> None:
        super().__init__()
        self.status, self.tail = status, tail

    def compose(self) -> ComposeResult:
        with Vertical(id="sil-failed-box"):
            yield Static(f"[b white on red] THE SIL STOPPED: exit status {self.status} [/]")
            yield Static(self.tail, id="sil-failed-text", markup=False)
            yield Static("[b]q[/b] quits: hexsil run exits with this status")

    def action_dismiss_it(self) -> None:
        self.app.exit(return_code=self.app.sil_exit_code)


class Telemetry(Message):
    """Something arrived on the link (posted from its thread); a newer one replaces a queued one."""

    def can_replace(self, message: Message) -> bool:
        return isinstance(message, Telemetry)


class PilotLink(RadioLink):
    """RadioLink, and what the pilot's screen adds: every message and truth sample also goes to
    a PilotTelemetry (when it was heard, HEXSIL_STATE's vertical fields and keys, the command log)
    and wakes the UI. `on_change` is called on the link's thread."""

    def __init__(self, cfg: GsConfig) -> None:
        super().__init__(cfg)
        self.pilot = PilotTelemetry(sysid=cfg.sysid)
        self.on_change: Callable[[], None] | None = None
        self._told = False           # the UI was woken and has not taken a snapshot since

    def _changed(self) -> None:
        """Wake the UI once per snapshot it takes: the messages and truth samples that arrive
        (~450 a second) before it takes the next one do not each wake its event loop."""
        if self.on_change is not None and not self._told:
            self._told = True
            self.on_change()

    def _on_message(self, m) -> None:
        super()._on_message(m)
        self.pilot.feed(m, time.monotonic())
        self._changed()

    def _read_truth(self) -> None:
        super()._read_truth()
        self._changed()

    def press(self, code: int) -> None:
        super().press(code)
        k = K.KEYS[code]
        if k.wire != "arm_toggle":
            self.pilot.sent(time.monotonic(), f"{code} {k.name}", key=code, hold_s=self.cfg.key_hold_s)

    def arm(self, unlock: bool, force: bool = False) -> None:
        super().arm(unlock, force)
        self.pilot.sent(time.monotonic(), "9 " + ("unlock" if unlock else "FORCED lock" if force else "lock"))

    def sim_fail_motor(self, motor: int) -> bool:
        sent = super().sim_fail_motor(motor)
        self.pilot.sent(time.monotonic(), (f"f motor m{motor} failed (SIL)" if motor else "f motors back (SIL)") if sent
                        else "f: no control channel (--control-port 0)")
        return sent

    def gyro_tcal(self) -> None:
        super().gyro_tcal()
        self.pilot.sent(time.monotonic(), "t gyro temperature calibration")

    def sim_reset(self, force: bool = False) -> bool:
        sent = super().sim_reset(force)
        self.pilot.sent(time.monotonic(), ("r FORCED reset (SIL)" if force else "r reset (SIL)") if sent
                        else "r: no control channel (--control-port 0)")
        return sent

    def snapshot(self) -> Snapshot:
        self._told = False           # (before the snapshot: what arrives during it wakes the UI again)
        s = super().snapshot()
        now = time.monotonic()
        self.pilot.truth_seen(s.truth, now)
        s = self.pilot.fill(s, now)
        s.ground_keys = frozenset(self.active_keys())
        return s


class GroundStation(App):
    CSS_PATH = "gs.tcss"
    TITLE = "hexsil ground station"
    BINDINGS = [Binding("q", "quit_checked", "quit"), Binding("ctrl+c", "quit_checked", "quit", priority=True),
                Binding("question_mark", "toggle_help", "help"), Binding("r", "sim_reset", "reset the SIL"),
                Binding("t", "gyro_tcal", "gyro temperature calibration"),
                Binding("f", "sim_fail_motor", "fail a motor (SIL)")]
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (120, "-wide")]
    VERTICAL_BREAKPOINTS = [(0, "-short"), (34, "-tall")]

    def __init__(self, cfg: GsConfig, link: RadioLink | None = None,
                 sil_watch: Callable[[], tuple[int, str] | None] | None = None) -> None:
        """sil_watch (hexsil run): None while the SIL runs, else (its exit status, its log's tail)."""
        super().__init__()
        self.cfg = cfg
        self.link = link or PilotLink(cfg)
        self.sil_watch = sil_watch
        self.sil_exit_code: int | None = None
        self.frames = 0
        self._lock_ack_after: int | None = None     # a plain lock in flight sent: its ACK is awaited
        self._reset_ack_after: int | None = None    # a plain reset sent: the SIL's answer is awaited
        self._last_frame = self._last_plot = self._last_text = 0.0
        self._news = False               # something arrived since the last frame
        self._view: CraftView | None = None      # set on mount, with the panels a frame feeds
        self._keys_now = False           # a key: the keys bar and the log show it in this frame

    def compose(self) -> ComposeResult:
        yield CraftView(self.cfg.airframe, self.cfg.frame, id="view3d")
        yield StatusPanel(id="status")
        yield RotorPanel(id="rotors")
        yield PlotPanel(id="plot")
        yield LinkPanel(self.cfg.port, self.cfg.baud, id="link")
        yield HelpPanel(id="help")
        yield KeysBar(id="keys")

    def on_mount(self) -> None:
        titles = {"#view3d": "3D view", "#status": "Flight status", "#rotors": "Rotors",
                  "#plot": "roll/pitch deg, height m", "#link": "Link", "#help": "Keys"}
        for sel, title in titles.items():
            self.query_one(sel).border_title = title
        if isinstance(self.link, PilotLink):
            self.link.on_change = lambda: self.post_message(Telemetry())
        self.link.start()
        self.set_interval(1 / AGE_HZ, self._age_tick)
        self.set_interval(1 / FRAME_HZ, self._frame_tick)     # (Textual's interval keeps its grid)
        # the widgets a frame feeds, found once (not a DOM query for each, 32 times a second)
        self._view, self._plot = self.query_one(CraftView), self.query_one(PlotPanel)
        self._key_panels = (self.query_one(LinkPanel), self.query_one(KeysBar))
        self._text_panels = (self.query_one(StatusPanel), self.query_one(RotorPanel), *self._key_panels)
        self.frame()

    def on_unmount(self) -> None:
        self.link.stop()

    def on_telemetry(self, _: Telemetry) -> None:
        self._news = True

    def _frame_tick(self) -> None:
        """The frame clock: a frame if something arrived (or a key was pressed) since the last."""
        if self._news:
            self._news = False
            self.frame()

    def _age_tick(self) -> None:
        if self.sil_watch is not None and self.sil_exit_code is None:
            failed = self.sil_watch()
            if failed is not None:
                self.sil_exit_code = failed[0] or 1          # (a SIL that stopped by itself is a failure too)
                self.push_screen(SilFailed(*failed))
        if time.monotonic() - self._last_frame > 1 / AGE_HZ:
            self.frame()

    def frame(self) -> None:
        """One redraw: the newest snapshot to every panel's reactive."""
        if self._view is not None and self._view.is_attached:     # (not before mounting, nor after)
            self._frame()

    def _frame(self) -> None:
        now = time.monotonic()
        self._last_frame = now
        s = self.link.snapshot()
        t = s.truth
        if t is not None:
            stale = "" if not s.stale_truth else f"(truth {s.age('HEXSIL_TRUTH'):.1f} s old)"
            pose = Pose(tuple(t.q), (t.x, t.y, t.z), tuple(s.trail[-300:]), "truth channel", stale)
        else:
            att_old = s.stale("ATTITUDE")
            pose = Pose(quat_from_euler(s.roll, s.pitch, s.yaw), None, (), "telemetry attitude only",
                        "(stale)" if att_old else "")
        self._view.pose = pose
        if now - self._last_text >= 1 / TEXT_HZ:
            self._last_text, self._keys_now = now, False
            for w in self._text_panels:
                w.snap = s
        elif self._keys_now:              # (a held key repeats ~30 times a second: not the whole text)
            self._keys_now = False
            for w in self._key_panels:
                w.snap = s
        if now - self._last_plot >= 1 / PLOT_HZ:
            self._last_plot = now
            self._plot.snap = s
        self.frames += 1
        if self._lock_ack_after is not None and s.ack_seq > self._lock_ack_after and s.ack_command == 400:
            self._lock_ack_after = None
            if s.ack_result == 2 and s.in_flight:              # DENIED: only now offer the force code
                self.push_screen(ConfirmLock(force=True), self._force_lock_confirmed)
        if self._reset_ack_after is not None and s.sim_ack_seq > self._reset_ack_after and s.sim_ack_command == 1:
            self._reset_ack_after = None
            if s.sim_ack_result == 2 and not isinstance(self.screen, ModalScreen):   # refused: unlocked
                self.push_screen(ConfirmReset(force=True), self._force_reset_confirmed)

    def on_key(self, event) -> None:
        code = KEY_ALIASES.get(event.key)
        if code is None or isinstance(self.screen, (ConfirmQuit, ConfirmLock, ConfirmReset, ConfirmTcal, AskMotor, SilFailed)):
            return
        event.stop()
        s = self.link.snapshot()
        if code == 9 and s.in_flight:
            self.push_screen(ConfirmLock(force=False), self._lock_confirmed)
            return
        self.link.press(code)
        self._command_sent()

    def _command_sent(self) -> None:
        """The next frame shows it in the keys bar and the log."""
        self._keys_now = self._news = True

    def _lock_confirmed(self, yes: bool) -> None:
        if yes:
            self._lock_ack_after = self.link.snapshot().ack_seq
            self.link.arm(False)
            self._command_sent()

    def _force_lock_confirmed(self, yes: bool) -> None:
        if yes:
            self.link.arm(False, force=True)
            self._command_sent()

    def _ask_sil(self, screen: ModalScreen, answered, refusal: str) -> None:
        """A SIL-only key (its control channel): its question, or, flying no SIL (no truth channel
        heard), nothing sent and why in the command log."""
        if isinstance(self.screen, ModalScreen):
            return
        if self.link.snapshot().flies_sil:
            self.push_screen(screen, answered)
            return
        pilot = getattr(self.link, "pilot", None)
        if pilot is not None:
            pilot.sent(time.monotonic(), refusal)
        self._command_sent()

    def action_sim_reset(self) -> None:
        """r: the SIL's reset (its control channel), asked first; only when flying a SIL."""
        self._ask_sil(ConfirmReset(force=False), self._reset_confirmed,
                      "r: no SIL heard (no truth channel): a real craft has no reset")

    def _reset_confirmed(self, yes: bool) -> None:
        if yes:
            self._reset_ack_after = self.link.snapshot().sim_ack_seq
            self.link.sim_reset(force=False)
            self._command_sent()

    def _force_reset_confirmed(self, yes: bool) -> None:
        if yes:
            self.link.sim_reset(force=True)
            self._command_sent()

    def action_sim_fail_motor(self) -> None:
        """f: fail a motor in the SIL (its control channel), asked which first; only flying a SIL."""
        self._ask_sil(AskMotor(), self._motor_picked, "f: no SIL heard (no truth channel): a real craft's motors are its own")

    def _motor_picked(self, motor: int | None) -> None:
        if motor is not None:
            self.link.sim_fail_motor(motor)
            self._command_sent()

    def action_gyro_tcal(self) -> None:
        """t: the gyro's temperature calibration, asked first; the craft answers (COMMAND_ACK, the
        log) and says how it went (STATUSTEXT "TCAL: ...")."""
        if not isinstance(self.screen, ModalScreen):
            self.push_screen(ConfirmTcal(), self._tcal_confirmed)

    def _tcal_confirmed(self, yes: bool) -> None:
        if yes:
            self.link.gyro_tcal()
            self._command_sent()

    def action_toggle_help(self) -> None:
        helpw = self.query_one(HelpPanel)
        helpw.display = not helpw.display

    def action_quit_checked(self) -> None:
        if isinstance(self.screen, ConfirmQuit):
            return
        if self.sil_exit_code is not None:            # nothing left to fly
            self.exit(return_code=self.sil_exit_code)
        elif self.link.snapshot().armed:
            self.push_screen(ConfirmQuit(), lambda yes: self.exit() if yes else None)
        else:
            self.exit()
