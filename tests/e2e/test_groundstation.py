"""The Textual ground station against a real SIL over the pty (pytest-asyncio, run_test, Pilot)."""
import math
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from hexsil.groundstation.app import ConfirmLock, ConfirmQuit, GroundStation
from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from hexsil.groundstation.widgets.panels import LinkPanel, RotorPanel, StatusPanel
from hexsil.groundstation.widgets.view3d import CraftView
from tests.support.sil_process import PAPER_FREE, SilProcess

PACING = 2.0


def text(app, widget_type) -> str:
    return str(app.query_one(widget_type).render())


# The first telemetry waits for the SIL's compiled loop: on a fresh machine numba compiles it
# (its cache is empty), which takes tens of seconds on a loaded 2-core box.
FIRST_CONTACT_S = 90.0


async def wait_for(pilot, cond, timeout: float = 10.0, step: float = 0.1):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        await pilot.pause(step)
    return cond()


@pytest.fixture
def sil(tmp_path):
    # free flight with the paper's keys on its board: the ideal world (the realistic one tips the
    # paper's accelerometer-only board within a second of takeoff, docs/firmware.md)
    s = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=PACING, listen_truth=False)
    yield s
    s.stop()


def gs_for(sil, tmp_path, **cfg) -> GroundStation:
    return GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, tlog=tmp_path / "run.tlog", **cfg))


# Key 7 held for this long of the SIL's simulated time (as the station's truth channel shows it),
# whatever the SIL's real pace. In vert_mode rate (the default) 7 asks for a climb of
# climb_rate_mps = 1 m/s (firmware/config.toml); the takeoff pulse (1608 us for 100 ms,
# docs/firmware.md) throws the craft ~1.3 m up within the hold's first second. Measured (ideal
# world, pacing 2): 1.28 m at 1.0 s, 2.40 m at 2.0 s (1.11 m/s in between); released, the craft
# keeps the key 300 ms more (hold_timeout_ms), brakes and holds 3.4 m (climbing < 0.05 m/s).
HOLD_SIM_S = 2.0
KEYS_HELD_S = 60.0      # a press holds this long of wall time: the test releases its keys itself
HOLD_WALL_S = 120.0     # no simulated time for this long: the SIL stalled (a failure, not a wait)


def sim_now(app) -> float:
    return app.link.snapshot().truth.time_usec / 1e6


class SimHold:
    """Hold a key for a span of the SIL's simulated time: from its press (the UI's path: on_key,
    link.press) until the station's truth channel shows sim_s more, then link.release. A thread
    of its own watches, since the UI's event loop may be busy (under load a press alone can take
    a second of wall time: Textual waits for the app to go idle), and records (sim time, height,
    climb rate up) from the truth every 5 ms of wall time. `until` (a condition on the link's
    snapshot) releases it sooner: 8 held until the craft has landed."""

    def __init__(self, link, code: int, sim_s: float, until=None) -> None:
        self.link, self.code, self.sim_s, self.until = link, code, sim_s, until
        self.samples: list = []
        self.start: float | None = None         # the SIL's time (the station's view) at the press
        self.released: float | None = None      # ...and at the release
        self.done = threading.Event()
        press = link.press

        def noting_press(c: int) -> None:
            press(c)
            if c == code and self.start is None:
                self.start = self._sample()[0]
                threading.Thread(target=self._watch, daemon=True).start()
        link.press = noting_press

    def _sample(self) -> tuple:
        truth = RadioLink.snapshot(self.link).truth   # (RadioLink's: PilotLink's belongs to the UI thread)
        return truth.time_usec / 1e6, -truth.z, -truth.vz

    def _watch(self) -> None:
        deadline = time.monotonic() + HOLD_WALL_S
        try:
            while time.monotonic() < deadline:
                self.samples.append(self._sample())
                if self.samples[-1][0] >= self.start + self.sim_s or \
                        self.until is not None and self.until(RadioLink.snapshot(self.link)):
                    self.released = self.samples[-1][0]
                    break
                time.sleep(0.005)
        finally:
            self.link.release(self.code)
            self.done.set()

    async def wait(self, pilot) -> None:
        assert await wait_for(pilot, self.done.is_set, timeout=HOLD_WALL_S, step=0.02), "the press never came"
        assert self.released is not None, f"the SIL's time stalled at {self.samples[-1][0]:.2f} s"


async def until_sim(pilot, app, t_end: float, samples: list | None = None) -> None:
    """Wait until the station's truth channel shows simulated time t_end, recording (sim time,
    height, climb rate up) of every snapshot meanwhile."""
    def reached() -> bool:
        s = app.link.snapshot()
        if samples is not None:
            samples.append((s.truth.time_usec / 1e6, s.altitude, -s.truth.vz))
        return s.truth.time_usec / 1e6 >= t_end
    assert await wait_for(pilot, reached, timeout=HOLD_WALL_S, step=0.02), \
        f"the SIL's time never reached {t_end:.2f} s (at {sim_now(app):.2f} s)"


def near(samples: list, t: float) -> tuple:
    return min(samples, key=lambda x: abs(x[0] - t))


async def test_9_then_7_unlocks_and_climbs_and_5_pitches_forward(sil, tmp_path):
    app = gs_for(sil, tmp_path, key_hold_s=KEYS_HELD_S)
    hold = SimHold(app.link, 7, HOLD_SIM_S)
    async with app.run_test(size=(150, 45)) as pilot:
        assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel) and "LOCKED" in text(app, StatusPanel),
                              timeout=FIRST_CONTACT_S)
        assert "UNLOCKED" not in text(app, StatusPanel)
        await pilot.press("9")
        assert await wait_for(pilot, lambda: "UNLOCKED" in text(app, StatusPanel))
        assert await wait_for(pilot, lambda: "ACK 400: ACCEPTED" in text(app, LinkPanel))   # the log
        assert await wait_for(pilot, lambda: "STANDBY" in text(app, StatusPanel))
        assert "16.0 MHz" in text(app, StatusPanel)                # HEXSIL_STATE.clock_hz, the check passed
        assert re.search(r"load \d+\.\d%", text(app, StatusPanel))   # SYS_STATUS.load, the board's scheduler
        s0 = app.link.snapshot()
        assert s0.altitude is not None and s0.altitude < 0.01 and max(s0.rpm) <= 1500
        await pilot.press("7")
        await hold.wait(pilot)                                           # held for HOLD_SIM_S of sim time
        s1 = app.link.snapshot()
        assert min(s1.rpm) > 4000 and min(s1.truth.rpm) > 4000           # rotor speeds up
        # the hold's second second: the climb rate the law asks, 1 m/s (measured 1.11)
        (ta, ha, _), (tb, hb, _) = near(hold.samples, hold.start + 1.0), hold.samples[-1]
        assert tb - ta >= 0.5 * (HOLD_SIM_S - 1.0), hold.samples
        assert 0.8 <= (hb - ha) / (tb - ta) <= 1.4, (ta, ha, tb, hb)
        assert 1.8 <= hb <= 3.0, hold.samples[-5:]                        # (measured 2.40 at 2.0 s)
        after: list = []
        await until_sim(pilot, app, hold.released + 3.0, after)          # released: it stops, and holds
        _, h_end, climb_end = after[-1]
        assert abs(climb_end) < 0.15 and 0.2 <= h_end - hb <= 1.5, (hb, after[-1])   # (measured +1.0)
        assert 2.6 <= h_end <= 4.2, after[-1]                             # (measured 3.4)
        # the panel shows what the link knows (give it a frame to catch up with the newest value)
        assert await wait_for(pilot, lambda: "m1 " in text(app, RotorPanel)
                              and str(app.link.snapshot().rpm[0]) in text(app, RotorPanel))
        shown = [int(v) for v in re.findall(r"m\d \S+\s+(\d+)", text(app, RotorPanel))]
        assert len(shown) == 6 and min(shown) > 4000
        assert await wait_for(pilot, lambda: "FLYING" in text(app, StatusPanel))
        alt_text = text(app, StatusPanel)
        assert re.search(r"height +-?\d+\.\d +-?\d+\.\d m", alt_text), alt_text   # estimated, true
        t_key = app.link.snapshot().history[-1][0]                       # firmware time, s
        await pilot.press("5")
        await pilot.press("5")
        # nose down while the key holds (until released, below): look at what the telemetry
        # recorded after the press, not at the attitude of the moment the wait happens to start
        assert await wait_for(pilot, lambda: any(t > t_key and pitch < -math.degrees(0.05)
                                                 for t, _, pitch, _ in app.link.snapshot().history))
        app.link.release(5)
        frames = app.query_one(CraftView).frames
        await pilot.pause(1.0)
        assert app.query_one(CraftView).frames > frames                   # the view keeps drawing
        s = app.link.snapshot()                                           # (the rate is a benchmark:
        trail = s.trail                                                   #  bench/bench_gs.py)
        assert len(trail) > 10 and max(p[2] for p in trail) > 1.0          # the trail: world coordinates
        assert math.dist(trail[-1], (s.truth.x, s.truth.y, -s.truth.z)) < 0.5
        await pilot.press("9")                                            # lock in flight: asked first
        assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmLock) and not app.screen.force)
        await pilot.press("y")                                            # sent, and refused by the craft
        assert await wait_for(pilot, lambda: "ACK 400: DENIED" in text(app, LinkPanel)
                              or isinstance(app.screen, ConfirmLock))
        assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmLock) and app.screen.force)
        assert app.link.snapshot().armed                                  # nothing stopped yet
        await pilot.press("y")                                            # the second, explicit yes
        assert await wait_for(pilot, lambda: not app.link.snapshot().armed)
        assert any("FORCED lock" in c for c in app.link.snapshot().commands)
        assert any("9 FORCED lock" == e[3] for e in app.link.snapshot().log)          # the rolling log


async def test_quitting_while_unlocked_asks_first(sil, tmp_path):
    app = gs_for(sil, tmp_path)
    async with app.run_test(size=(150, 45)) as pilot:
        assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel), timeout=FIRST_CONTACT_S)
        await pilot.press("9")
        assert await wait_for(pilot, lambda: app.link.snapshot().armed)
        await pilot.press("q")
        await pilot.pause(0.2)
        assert isinstance(app.screen, ConfirmQuit)
        await pilot.press("n")
        await pilot.pause(0.2)
        assert not isinstance(app.screen, ConfirmQuit) and app.is_running
        await pilot.press("q")
        await pilot.pause(0.2)
        await pilot.press("y")
        await pilot.pause(0.2)
        assert app._exit, "y quits"
    assert app.return_code == 0


async def test_link_lost_when_the_pty_closes_and_back_when_it_returns(tmp_path):
    first = SilProcess(tmp_path, "--backend", "process", pacing=1.0, listen_truth=False)
    app = GroundStation(GsConfig(port=str(first.pty), truth_port=first.truth_port, tlog=tmp_path / "run.tlog"))
    second = None
    try:
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel), timeout=FIRST_CONTACT_S)
            first.stop()                                                  # the port vanishes
            assert await wait_for(pilot, lambda: "LINK LOST" in text(app, LinkPanel), timeout=8)
            assert app.is_running                                         # and the UI keeps going
            second = SilProcess(tmp_path, "--backend", "process", pacing=1.0, listen_truth=False)
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel)
                                  and app.link.snapshot().heartbeat_age < 2.0, timeout=15)
    finally:
        first.stop()
        if second is not None:
            second.stop()


async def test_tlog_holds_the_whole_run(sil, tmp_path):
    app = gs_for(sil, tmp_path)
    async with app.run_test(size=(150, 45)) as pilot:
        assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel), timeout=FIRST_CONTACT_S)
        await pilot.press("9")
        assert await wait_for(pilot, lambda: app.link.snapshot().armed)
        await pilot.press("9")
        assert await wait_for(pilot, lambda: not app.link.snapshot().armed)
        # 3 s more of the SIL's time: a heartbeat a second each way, whatever the speed of the above
        t_end = app.link.snapshot().truth.time_usec + 3_000_000
        assert await wait_for(pilot, lambda: app.link.snapshot().truth.time_usec >= t_end)
    records = app.link.tlog.records          # the app has stopped its link: the log is closed
    from hexsil.protocol.mav import install_dialect
    install_dialect()
    from pymavlink import mavutil
    log = mavutil.mavlink_connection(str(tmp_path / "run.tlog"), dialect="hexsil")
    kinds, stamps = {}, []
    while (m := log.recv_match()) is not None:
        kinds.setdefault(m.get_type(), 0)
        kinds[m.get_type()] += 1
        stamps.append(m._timestamp)
    assert sum(kinds.values()) == records                                # every record reads back
    # what we sent, what came back: the unlock's IN_PROGRESS, the lock's answer, and the unlock's
    # outcome (FAILED if the lock came before its level calibration ended, else ACCEPTED first)
    assert kinds["COMMAND_LONG"] == 2 and kinds["COMMAND_ACK"] == 3
    assert kinds["HEARTBEAT"] > 4 and kinds["ATTITUDE"] > 10 and kinds["HEXSIL_ROTORS"] > 10
    assert stamps == sorted(stamps)
    dump = subprocess.run([sys.executable, str(Path(sys.executable).parent / "mavlogdump.py"), "--types",
                           "HEARTBEAT,COMMAND_LONG", str(tmp_path / "run.tlog")], capture_output=True, text=True)
    assert dump.returncode == 0 and dump.stdout.count("COMMAND_LONG") == 2


async def test_screenshot_shows_every_panel(sil, tmp_path):
    app = gs_for(sil, tmp_path, key_hold_s=KEYS_HELD_S)
    async with app.run_test(size=(150, 45)) as pilot:
        assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel), timeout=FIRST_CONTACT_S)
        await pilot.press("9")
        assert await wait_for(pilot, lambda: "STANDBY" in text(app, StatusPanel))
        hold = SimHold(app.link, 7, HOLD_SIM_S)
        await pilot.press("7")
        await hold.wait(pilot)                                            # held for HOLD_SIM_S of sim time
        assert await wait_for(pilot, lambda: app.link.snapshot().altitude > 2.0)   # it stops at ~3.4 m
        path = app.save_screenshot(filename="gs.svg", path=str(tmp_path))
    svg = Path(path).read_text()
    for needle in ("3D view", "truth channel", "Flight status", "UNLOCKED", "FLYING", "Link", "connected",
                   "Commands sent", "Rotors", "m6", "height", "roll", "keys", "9lock", "time s"):
        assert needle.replace(" ", "&#160;") in svg or needle in svg, needle
    assert svg.count("⠀") + sum(svg.count(chr(c)) for c in range(0x2801, 0x2900)) > 50   # braille drawing


async def test_a_port_that_does_not_exist_is_shown_not_fatal(tmp_path):
    app = GroundStation(GsConfig(port=str(tmp_path / "nothing"), truth_port=None, tlog=tmp_path / "x.tlog"))
    async with app.run_test(size=(150, 45)) as pilot:
        assert await wait_for(pilot, lambda: "LINK LOST" in text(app, LinkPanel) and "retrying" in text(app, LinkPanel))
        assert await wait_for(pilot, lambda: "telemetry attitude only" in str(app.query_one(CraftView).render_line(0)))


def test_no_terminal_runs_headless_and_says_so(tmp_path):
    r = subprocess.run([sys.executable, "-m", "hexsil", "gs", "--port", str(tmp_path / "none"), "--truth-port", "0",
                        "--duration", "1.5", "--tlog", str(tmp_path / "h.tlog")], capture_output=True, text=True,
                       timeout=30)
    assert r.returncode == 0
    assert "no terminal, so no user interface" in r.stdout
    assert "link lost" in r.stdout


def test_the_status_panel_shows_a_failed_clock_check():
    """HEXSIL_STATE.clock_ok 0 (a board whose fuses were never set, docs/bring-up.md): in red,
    with the measured clock and what it means; 0 Hz (a firmware without the check): not reported."""
    from hexsil.groundstation.state import Snapshot
    shown = []
    panel = StatusPanel()
    panel.update = shown.append
    panel.show(Snapshot(clock_hz=8_000_000, clock_ok=False))
    panel.show(Snapshot(clock_hz=16_000_000, clock_ok=True))
    panel.show(Snapshot())
    assert "[b red]8.0 MHz: WRONG CLOCK (fuses?), unlock refused[/]" in shown[0]
    assert "16.0 MHz" in shown[1] and "WRONG" not in shown[1]
    assert "clock not reported" in shown[2]


def test_the_status_panel_says_whether_the_tilt_is_measured():
    """HEXSIL_STATE.held 0 in flight (free flight on the accelerometer-only board: the tilt is
    the model's, docs/firmware.md) in yellow; held or on the ground: measured; locked after a
    refused unlock (level_refusals grew since the last unlock that went through) in red."""
    from hexsil.groundstation.state import Snapshot
    shown = []
    panel = StatusPanel()
    panel.update = shown.append
    panel.show(Snapshot(phase=4, held=False))
    panel.show(Snapshot(phase=4, held=True))
    panel.show(Snapshot(phase=2, held=False))
    panel.show(Snapshot(phase=0, level_refused=True))
    panel.show(Snapshot(phase=4, held=True, level_refused=True))
    assert "tilt   [b yellow]model only (free flight)[/]" in shown[0]
    assert "tilt   measured (sees gravity)" in shown[1] and "tilt   measured (sees gravity)" in shown[2]
    assert "tilt   [b red]unlock refused: tilted, or the sensor past its limits[/]" in shown[3]
    assert "tilt   measured (sees gravity)" in shown[4]


def test_a_refused_unlock_is_shown_until_one_goes_through(tmp_path):
    """The link's bookkeeping of HEXSIL_STATE.level_refusals (a count that never falls): refused
    while it grew since the last unlock that reached standby."""
    from hexsil.groundstation.config import GsConfig
    from hexsil.groundstation.link import RadioLink
    from hexsil.protocol.generated import hexsil_mavlink as mavlink
    link = RadioLink(GsConfig(port=str(tmp_path / "none"), tlog=tmp_path / "t.tlog", truth_port=None))

    def state(phase, refusals):
        m = mavlink.MAVLink_hexsil_state_message(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, phase, 0, 0,
                                                 16_000_000, 1, 1, refusals)
        link._on_message(m)
        return link.snapshot().level_refused

    assert state(0, 0) is False
    assert state(0, 1) is True          # refused
    assert state(2, 1) is False         # the next unlock went through
    assert state(0, 1) is False         # locked again after a flight: no new refusal
    assert state(0, 2) is True


def test_the_status_panel_shows_a_crash_first_and_in_red():
    """HEXSIL_STATE.crash (firmware/src/crash.h: the crash check stopped the motors): its cause
    on a line of its own at the top, white on red, until it reads 0 again (an unlock went
    through); every line fits an 80-column terminal."""
    from rich.text import Text

    from hexsil.groundstation.state import Snapshot
    shown = []
    panel = StatusPanel()
    panel.update = shown.append
    panel.show(Snapshot(phase=0, crash=1, crash_count=1))
    panel.show(Snapshot(phase=0, crash=2, crash_count=2, level_refused=True))
    panel.show(Snapshot(phase=2, crash=0, crash_count=2))
    assert shown[0].splitlines()[0] == "[b white on red] CRASHED: impact [/]"
    assert shown[1].splitlines()[0] == "[b white on red] CRASHED: tipped over [/]"
    assert "CRASHED" not in shown[2]
    for s in shown:
        assert max(len(Text.from_markup(line).plain) for line in s.splitlines()) <= 80


def test_the_link_reads_the_crash_from_hexsil_state(tmp_path):
    from hexsil.groundstation.config import GsConfig
    from hexsil.groundstation.link import RadioLink
    from hexsil.protocol.generated import hexsil_mavlink as mavlink
    link = RadioLink(GsConfig(port=str(tmp_path / "none"), tlog=tmp_path / "t.tlog", truth_port=None))

    def state(crash, count):
        m = mavlink.MAVLink_hexsil_state_message(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,
                                                 16_000_000, 1, 1, 0, 0, 0, 0, 0, crash=crash, crash_count=count)
        link._on_message(m)
        s = link.snapshot()
        return s.crash_name, s.crash_count

    assert state(0, 0) == (None, 0)
    assert state(mavlink.HEXSIL_CRASH_IMPACT, 1) == ("impact", 1)
    assert state(mavlink.HEXSIL_CRASH_TIPPED, 2) == ("tipped over", 2)
    assert state(0, 2) == (None, 2)            # an unlock went through: the cause is cleared


def test_the_status_panel_shows_the_boards_load():
    """SYS_STATUS.load (permille of the firmware's main loop, its scheduler's measure:
    docs/firmware.md, Scheduler) through the station's telemetry into the status panel; past 80% in red."""
    from hexsil.groundstation.state import PilotTelemetry, Snapshot
    from hexsil.protocol.mav import mavlink
    tel = PilotTelemetry()
    tel.feed(mavlink.MAVLink_sys_status_message(1, 1, 1, 354, 65535, -1, -1, 0, 0, 0, 0, 0, 0), 10.0)
    s = tel.fill(Snapshot(), 10.2)
    assert s.load_pct == pytest.approx(35.4)
    shown = []
    panel = StatusPanel()
    panel.update = shown.append
    panel.show(s)
    panel.show(Snapshot(load_pct=85.0, ages={"SYS_STATUS": 0.1}))
    panel.show(Snapshot())
    assert "load 35.4%" in shown[0]
    assert "[b red]load 85.0%[/]" in shown[1]
    assert "load" not in shown[2]
