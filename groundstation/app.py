"""The Textual ground station (the paper's MATLAB window, sec. 5 Fig. 20, in a terminal):
the 3D view, the six rotor speeds, commands and connection, flight status and attitude."""
from __future__ import annotations

import math

from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.css.query import NoMatches
from textual.screen import ModalScreen
from textual.widgets import Footer, Static

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from hexsil.groundstation.widgets.panels import AttitudePanel, HelpPanel, LinkPanel, RotorPanel, StatusPanel
from hexsil.groundstation.widgets.view3d import CraftView, quat_from_euler

# digits always; familiar aliases beside them
KEY_ALIASES = {"1": 1, "2": 2, "3": 3, "4": 4, "5": 5, "6": 6, "7": 7, "8": 8, "9": 9,
               "a": 1, "d": 2, "left": 3, "right": 4, "up": 5, "down": 6, "w": 7, "s": 8}
# (no alias for 9: the lock is the one key that must be meant)


class ConfirmQuit(ModalScreen[bool]):
    BINDINGS = [Binding("y", "answer(True)", "yes"), Binding("n,escape", "answer(False)", "no")]

    def compose(self) -> ComposeResult:
        with Vertical(id="confirm-box"):
            yield Static("[b]The craft is UNLOCKED.[/b]\nQuit anyway? It keeps its last command\n"
                         "until its link-loss failsafe acts.   [b]y[/b] / [b]n[/b]")

    def action_answer(self, yes: bool) -> None:
        self.dismiss(yes)


class ConfirmLock(ModalScreen[bool]):
    """Lock in flight: asked once before a plain lock (which the craft refuses unless it has
    landed), and once more, differently, before the force code that stops the motors."""
    BINDINGS = [Binding("y", "answer(True)", "yes"), Binding("n,escape", "answer(False)", "no")]
    TEXT = {
        False: "[b]The craft is FLYING.[/b]\nSend lock? It is refused unless the craft has landed.   "
               "[b]y[/b] / [b]n[/b]",
        True: "[b]Lock REFUSED: the craft is flying.[/b]\nFORCE-STOP the motors? It will fall.   "
              "[b]y[/b] / [b]n[/b]",
    }

    def __init__(self, force: bool) -> None:
        super().__init__()
        self.force = force

    def compose(self) -> ComposeResult:
        with Vertical(id="confirm-box"):
            yield Static(self.TEXT[self.force])

    def action_answer(self, yes: bool) -> None:
        self.dismiss(yes)


class GroundStation(App):
    CSS_PATH = "gs.tcss"
    TITLE = "hexsil ground station"
    BINDINGS = [Binding("q", "quit_checked", "quit"), Binding("ctrl+c", "quit_checked", "quit", priority=True),
                Binding("question_mark", "toggle_help", "help")]

    def __init__(self, cfg: GsConfig, link: RadioLink | None = None) -> None:
        super().__init__()
        self.cfg = cfg
        self.link = link or RadioLink(cfg)
        self.frames = 0
        self._lock_ack_after: int | None = None     # a plain lock in flight sent: its ACK is awaited

    def compose(self) -> ComposeResult:
        yield CraftView(self.cfg.airframe, self.cfg.frame, id="view3d")
        yield StatusPanel(id="status")
        yield LinkPanel(self.cfg.port, self.cfg.baud, id="link")
        yield RotorPanel(id="rotors")
        yield AttitudePanel(id="attitude")
        yield HelpPanel(id="help")
        yield Footer()

    def on_mount(self) -> None:
        self.link.start()
        self.set_interval(1 / 25, self.refresh_panels)

    def on_unmount(self) -> None:
        self.link.stop()

    def refresh_panels(self) -> None:
        try:
            self._refresh_panels()
        except NoMatches:          # shutting down: the panels are already gone
            pass

    def _refresh_panels(self) -> None:
        s = self.link.snapshot()
        t = s.truth
        if t is not None and s.connected:
            q, pos, src = tuple(t.q), (t.x, t.y, t.z), "truth channel"
        else:
            q, pos, src = quat_from_euler(s.roll, s.pitch, s.yaw), None, "telemetry attitude only"
        self.query_one(CraftView).draw(q, pos, s.trail, src)
        self.query_one(RotorPanel).show(s)
        self.query_one(LinkPanel).show(s)
        self.query_one(StatusPanel).show(s)
        self.query_one(AttitudePanel).show(s)
        self.frames += 1
        if self._lock_ack_after is not None and s.ack_seq > self._lock_ack_after and s.ack_command == 400:
            self._lock_ack_after = None
            if s.ack_result == 2 and s.in_flight:              # DENIED: only now offer the force code
                self.push_screen(ConfirmLock(force=True), lambda yes: self.link.arm(False, force=True) if yes else None)

    def on_key(self, event) -> None:
        code = KEY_ALIASES.get(event.key)
        if code is None or isinstance(self.screen, (ConfirmQuit, ConfirmLock)):
            return
        event.stop()
        s = self.link.snapshot()
        if code == 9 and s.in_flight:
            self.push_screen(ConfirmLock(force=False), self._lock_confirmed)
            return
        self.link.press(code)

    def _lock_confirmed(self, yes: bool) -> None:
        if yes:
            self._lock_ack_after = self.link.snapshot().ack_seq
            self.link.arm(False)

    def action_toggle_help(self) -> None:
        helpw = self.query_one(HelpPanel)
        helpw.display = not helpw.display

    def action_quit_checked(self) -> None:
        if isinstance(self.screen, ConfirmQuit):
            return
        if self.link.snapshot().armed:
            self.push_screen(ConfirmQuit(), lambda yes: self.exit() if yes else None)
        else:
            self.exit()
