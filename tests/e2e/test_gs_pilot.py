"""What the pilot sees (issue 17): the layout at 80x24 and 200x50 against a real SIL, a 3D view
that keeps the craft in frame after a 200 m drift, values that grey with their age when the pty
vanishes, the lock state from HEXSIL_STATE's phase, the rolling command log, the warnings."""
import math
import re
import time

import pytest
from textual import events

from hexsil.groundstation.app import GroundStation, PilotLink
from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.state import PilotTelemetry, Snapshot, descent_warning, quat_from_euler, tilt_warning
from hexsil.groundstation.widgets.panels import KeysBar, LinkPanel, PlotPanel, RotorPanel, StatusPanel
from hexsil.groundstation.widgets.view3d import PALETTE, CraftView, Pose, scene
from hexsil.protocol.generated import hexsil_mavlink as mavlink
from tests.e2e.test_groundstation import FIRST_CONTACT_S, wait_for
from tests.support.sil_process import PAPER_FREE, SilProcess

SIZES = [(80, 24), (200, 50)]
PANELS = ("#view3d", "#status", "#rotors", "#plot", "#link", "#keys")


def key(app, k: str) -> None:
    """A key as the terminal sends it (Pilot.press waits for an idle app, which a busy one is not)."""
    app.post_message(events.Key(k, k))


def shown(app, sel) -> str:
    return str(app.query_one(sel).render())


def state_msg(phase=0, held=1, landed=1, keys=0, climb_cms=0, height_dm=0, time_ms=0, failsafe=0, crash=0):
    return mavlink.MAVLink_hexsil_state_message(
        time_ms, 0, 0, 0, 0, 0, keys, 0, 0, 0, 0, 0, landed, 0, phase, failsafe, 0, 16_000_000, 1, held, 0,
        1, climb_cms, height_dm, 1, 0, crash=crash, crash_count=0)


def offline_gs(tmp_path) -> GroundStation:
    return GroundStation(GsConfig(port=str(tmp_path / "none"), truth_port=None, tlog=tmp_path / "t.tlog"))


@pytest.fixture
def sil(tmp_path):
    s = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=2.0, listen_truth=False)
    yield s
    s.stop()


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
async def test_every_panel_fits_and_shows_its_values(sil, tmp_path, size):
    """At 80x24 and 200x50: every panel on the screen, none overlapping, all six rotors, all nine
    keys, the plot with its axes and units; climb rate and the true attitude beside the estimate."""
    app = GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, tlog=tmp_path / "r.tlog"))
    w, h = size
    async with app.run_test(size=size) as pilot:
        assert await wait_for(pilot, lambda: "connected" in shown(app, LinkPanel), timeout=FIRST_CONTACT_S)
        key(app, "9")
        assert await wait_for(pilot, lambda: "STANDBY" in shown(app, StatusPanel))
        end = time.monotonic() + 60                    # hold 7 (a loaded machine: the SIL lags its pacing)
        while (app.link.snapshot().altitude or 0) <= 1.5 and time.monotonic() < end:
            key(app, "7")
            await pilot.pause(0.1)
        assert (app.link.snapshot().altitude or 0) > 1.5
        await wait_for(pilot, lambda: len(app.link.snapshot().history) > 20)
        await pilot.pause(0.5)                     # the plot redraws at PLOT_HZ
        regions = {sel: app.query_one(sel).region for sel in PANELS}
        for sel, r in regions.items():
            assert r.width >= 20 and r.height >= 1 and r.right <= w and r.bottom <= h, (sel, r)
        for a in PANELS:
            for b in PANELS:
                if a < b:
                    assert not regions[a].overlaps(regions[b]), (a, b)
        assert regions["#plot"].height >= 8 and regions["#view3d"].height >= 12
        rotors = shown(app, RotorPanel).splitlines()
        assert [r[:2] for r in rotors[:6]] == [f"m{i}" for i in range(1, 7)]
        assert all(len(r) <= app.query_one(RotorPanel).size.width for r in rotors)     # nothing wraps
        keys = shown(app, KeysBar)
        assert all(f"{k}" in keys for k in range(1, 10)) and len(keys) <= w and "? help" in keys
        status = shown(app, StatusPanel)
        assert re.search(r"climb +[+-]\d+\.\d\d +[+-]\d+\.\d\d m/s", status), status   # est and true
        assert re.search(r"roll +[+-]\d+\.\d +[+-]\d+\.\d deg", status), status
        assert "UNLOCKED" in status
        svg = app.save_screenshot(filename="s.svg", path=str(tmp_path))
        text = open(svg).read().replace("&#160;", " ")
        for needle in ("time s", "deg", "roll/pitch deg", "m6", "9lock", "Commands sent", "truth channel"):
            assert needle in text, needle
        plot = app.query_one(PlotPanel)
        assert plot.size.width >= 20 and plot.size.height >= 6


def _inside(sc, w, h, styles) -> bool:
    pts = [(x, y) for st in styles for seg in sc.segments.get(st, ()) for x, y in (seg[:2], seg[2:])]
    return bool(pts) and all(0 <= x < w and 0 <= y < h for x, y in pts)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
async def test_the_craft_stays_in_frame_after_a_200_m_drift(tmp_path, size):
    """Driven with truth positions: a climb to 30 m and a 200 m drift north-east, then up to
    124 m. The craft (its arms and rotors) and the foot of its pole stay on the canvas at every
    sample; home goes off screen and a ground line points back to it; the trail is in world
    coordinates (it ends at the craft's foot). The rendered canvas has the craft's colours at
    the hub."""
    app = offline_gs(tmp_path)
    async with app.run_test(size=size) as pilot:
        view = app.query_one(CraftView)
        app.frame = lambda: None          # no link data: the test drives the view alone
        await pilot.pause(0.2)
        w, h = view.size.width, view.size.height
        q = quat_from_euler(0.05, -0.1, 0.3)
        trail = []
        path = [(0.0, 0.0, 0.5 * k) for k in range(61)]                                   # climb to 30 m
        path += [(k * 2.01 / math.sqrt(2), k * 2.01 / math.sqrt(2), 30.0) for k in range(1, 101)]
        path += [(path[-1][0], path[-1][1], 30.0 + k) for k in range(1, 95)]              # up to 124 m
        hubs = set()
        for n, e, alt in path:
            trail.append((n, e, alt))
            view.pose = Pose(q, (n, e, -alt), tuple(trail[-300:]), "truth channel")
            sc = view.last_scene
            hubs.add(sc.hub)
            assert _inside(sc, w, h, ("red", "green", "blue", "white")), (n, e, alt)     # the craft
            foot = sc.segments["yellow"][0][:2]                                          # the pole's foot
            assert 0 <= foot[0] < w and 0 <= foot[1] < h, (n, e, alt, foot)
            if len(trail) > 1:                                                           # world coordinates:
                assert math.dist(sc.segments["dark_cyan"][-1][2:], sc.hub) < 1e-6        # it ends at the craft
        assert len(hubs) == 1                         # the camera is on the craft
        assert math.hypot(n, e) >= 200 and not sc.home_on_screen and sc.segments["magenta"]
        assert "home   201 m 225" in sc.header and "alt 124.0 m" in sc.header
        await pilot.pause(0.1)
        hx, hy = map(int, sc.hub)
        styles = {str(seg.style) for dy in (-1, 0, 1) for seg in view.render_line(hy + dy)._segments}
        assert any(PALETTE["red"] in st for st in styles) and any(PALETTE["green"] in st for st in styles), styles


def test_the_scene_draws_the_craft_at_its_position_not_the_origin():
    """The bug of issue 17: the craft was drawn at the world origin while the view was centred
    on the craft. The trail's last point (the craft's own position) is at the hub."""
    arms = [(0.27 * math.cos(a), 0.27 * math.sin(a), 0.0) for a in (math.pi / 3 * k for k in range(6))]
    trail = ((150.0, -80.0, 12.0),)
    sc = scene(arms, [1, -1] * 3, Pose((1, 0, 0, 0), (150.0, -80.0, -12.0), trail * 2, "truth"), 60, 20)
    end = sc.segments["dark_cyan"][-1][2:]
    assert math.dist(end, sc.hub) < 1e-6
    assert sc.segments["yellow"][0][2:] == sc.hub


async def test_stale_values_go_grey_with_their_age_when_the_pty_vanishes(tmp_path):
    """The SIL stops (its pty vanishes): the link says so, the attitude, rotors and state turn
    grey with their age shown, darker as it grows, and the quality is marked as when last heard."""
    first = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=1.0,
                       listen_truth=False)
    app = GroundStation(GsConfig(port=str(first.pty), truth_port=first.truth_port, tlog=tmp_path / "r.tlog"))
    try:
        async with app.run_test(size=(80, 24)) as pilot:
            status, rotors = app.query_one(StatusPanel), app.query_one(RotorPanel)
            assert await wait_for(pilot, lambda: "connected" in shown(app, LinkPanel)
                                  and "ATTITUDE" in app.link.snapshot().ages, timeout=FIRST_CONTACT_S)
            assert await wait_for(pilot, lambda: "grey" not in status._shown and "grey7" not in rotors._shown)
            first.stop()
            assert await wait_for(pilot, lambda: "LINK LOST" in shown(app, LinkPanel), timeout=8)
            assert await wait_for(pilot, lambda: "grey70]" in status._shown and "s old" in status._shown)
            assert rotors._shown.startswith("[grey")
            assert "(when last heard)" in app.query_one(LinkPanel)._shown
            m = re.search(r"\(([\d.]+) s old\)", status._shown)
            age0 = float(m.group(1))
            assert await wait_for(pilot, lambda: float(re.search(r"\(([\d.]+) s old\)", status._shown).group(1))
                                  >= age0 + 1.0, timeout=5)             # the age keeps counting, unfed
            assert await wait_for(pilot, lambda: "grey50]" in status._shown, timeout=10)   # and darkens
    finally:
        first.stop()


def test_the_lock_state_comes_from_the_phase_not_the_heartbeat():
    """HEXSIL_STATE (5 Hz) says ESC START: unlocked, though the last heartbeat (1 Hz) said locked;
    and back: a later heartbeat wins over an older phase."""
    pt = PilotTelemetry()
    hb = mavlink.MAVLink_heartbeat_message(2, 0, 0, 0, 3, 3)
    pt.feed(hb, 10.0)
    pt.feed(state_msg(phase=1), 10.2)
    s = pt.fill(Snapshot(connected=True, armed=False, phase=1), 10.3)
    assert s.armed is True and s.hb_armed is False
    pt.feed(hb, 10.4)                                    # a heartbeat newer than the phase
    s = pt.fill(Snapshot(connected=True, armed=False, phase=1), 10.5)
    assert s.armed is False


def test_an_unlocks_outcome_replaces_its_in_progress_line_and_the_craft_speaks_in_the_log():
    """The unlock's IN PROGRESS, then its outcome in the same line with the time it took; an
    answer to another station marked so; the craft's STATUSTEXT lines between."""
    pt = PilotTelemetry()

    def ack(result, to=255):
        return mavlink.MAVLink_command_ack_message(400, result, 0, 0, to, 190)
    pt.feed(ack(5), 10.0)
    pt.feed(mavlink.MAVLink_statustext_message(5, b"Unlocked: calibrating", 0, 0), 10.01)
    assert [e[3] for e in pt.log] == ["ACK 400: IN PROGRESS", "craft: Unlocked: calibrating"]
    pt.feed(ack(0), 11.3)
    pt.feed(mavlink.MAVLink_statustext_message(6, b"Calibrated: standby", 0, 0), 11.31)
    assert [e[3] for e in pt.log] == ["ACK 400: ACCEPTED (1.3 s)", "craft: Unlocked: calibrating",
                                      "craft: Calibrated: standby"]
    assert pt.log[0][0] == 10.0 and pt.log[0][1] == 11.3
    pt.feed(ack(2, to=66), 12.0)                                   # another station's unlock, refused
    pt.feed(ack(5), 13.0)
    pt.feed(ack(2), 14.3)                                          # this one's, refused: not level
    assert [e[3] for e in pt.log][-2:] == ["ACK 400: DENIED (to station 66)", "ACK 400: DENIED (1.3 s)"]


async def test_commands_sent_is_a_rolling_log_with_times(tmp_path):
    """Every press is logged with its time; a key held (repeated within its hold time) is one
    line with its count and duration; a new press after the hold is a new line; the log rolls."""
    app = offline_gs(tmp_path)
    async with app.run_test(size=(80, 24)) as pilot:
        link = app.link
        assert isinstance(link, PilotLink)
        for _ in range(3):
            key(app, "5")
            await pilot.pause(0.05)
        await pilot.pause(app.cfg.key_hold_s + 0.2)
        key(app, "5")
        key(app, "up")                                    # the alias, held on: the same line
        key(app, "7")
        key(app, "9")                                     # on the ground: unlock at once
        assert await wait_for(pilot, lambda: len(link.snapshot().log) == 4)
        log = link.snapshot().log
        assert [(e[3], e[4]) for e in log] == [("5 forward", 3), ("5 forward", 2), ("7 ascend", 1), ("9 unlock", 1)]
        assert all(b[0] >= a[0] for a, b in zip(log, log[1:]))
        assert await wait_for(pilot, lambda: "9 unlock" in shown(app, LinkPanel))
        lines = shown(app, LinkPanel).splitlines()
        assert re.fullmatch(r"\d\d:\d\d:\d\d(\.\d)? 9 unlock", lines[-1]), lines      # (tenths where they fit)
        assert re.fullmatch(r"\d\d:\d\d:\d\d(\.\d)? 5 forward x3 \d\.\d s", lines[-4]), lines
        for k in range(100):                              # rolls: the newest 64 kept
            link.pilot.sent(1e6 + k, f"note {k}")
        log = link.snapshot().log
        assert len(log) == 64 and log[-1][3] == "note 99" and log[0][3] == "note 36"


def test_fast_descent_near_the_ground_is_warned_from_the_truth_or_the_estimate():
    truth = mavlink.MAVLink_hexsil_truth_message(0, [1, 0, 0, 0], 0, 0, -6.0, 0, 0, 2.5, 0, 0, 0, [0] * 6, 0)
    flying = dict(connected=True, phase=4, landed=False)
    s = Snapshot(truth=truth, ages={"HEXSIL_TRUTH": 0.1}, **flying)
    assert descent_warning(s) == "SINKING 2.5 m/s at 6.0 m: ground in 2.4 s"
    truth.vz = 3.5
    assert descent_warning(s).startswith("SINKING HARD 3.5 m/s")
    truth.z = -60.0                                       # high up: 17 s to the ground
    assert descent_warning(s) is None
    s = Snapshot(climb_est=-1.5, height_est=3.0, ages={"HEXSIL_STATE": 0.1}, **flying)   # a real dongle
    assert descent_warning(s) == "SINKING 1.5 m/s at 3.0 m: ground in 2.0 s (estimated)"
    assert descent_warning(Snapshot(climb_est=-0.5, height_est=1.0, **flying)) is None    # slow
    assert descent_warning(Snapshot(climb_est=-1.5, height_est=1.0, connected=True, phase=4, landed=True)) is None


def test_free_flight_warns_as_it_nears_and_passes_the_measured_time_to_5_degrees():
    """Free flight (HEXSIL_STATE.held 0, flying) on the paper's board: the measured time-to-5 deg
    (docs/firmware.md: realistic median 1.0 s, earliest 0.6 s; ideal first 14.3 s)."""
    pt = PilotTelemetry()
    seen = []
    for ms in (1000, 1200, 1480, 1700, 2100, 16000):
        pt.feed(state_msg(phase=4, held=0, landed=0, time_ms=ms), ms / 1000)
        seen.append(tilt_warning(pt.fill(Snapshot(connected=True), ms / 1000)))
    assert seen[0] is None and seen[1] is None                                 # 0 and 0.2 s
    assert seen[2] == ("free flight 0.5 s: nearing 0.6 s to 5° (realistic, earliest)", False)
    assert seen[3] == ("free flight 0.7 s > 0.6 s to 5° (realistic, earliest)", True)
    assert seen[4] == ("free flight 1.1 s > 1 s to 5° (realistic, median)", True)
    assert seen[5] == ("free flight 15.0 s > 14.3 s to 5° (ideal, first)", True)
    assert tilt_warning(pt.fill(Snapshot(connected=True, board=0), 16.0)) == seen[5]   # said to be the paper's
    assert tilt_warning(pt.fill(Snapshot(connected=True, board=1), 16.0)) is None      # the gyro board sees its tilt
    pt.feed(state_msg(phase=4, held=1, landed=0, time_ms=17000), 17.0)         # on the seat: measured
    assert tilt_warning(pt.fill(Snapshot(connected=True), 17.0)) is None


def test_the_status_panel_shows_the_warnings_first():
    panel = StatusPanel()
    out = []
    panel.update = out.append
    truth = mavlink.MAVLink_hexsil_truth_message(0, [1, 0, 0, 0], 0, 0, -2.0, 0, 0, 2.0, 0, 0, 0, [0] * 6, 0)
    panel.show(Snapshot(connected=True, phase=4, landed=False, failsafe=1, truth=truth, free_flight_s=2.0,
                        ages={"HEXSIL_TRUTH": 0.0, "HEXSIL_STATE": 0.1, "ATTITUDE": 0.1}))
    lines = out[0].splitlines()
    assert lines[0].startswith("[b white on red] SINKING 2.0 m/s at 2.0 m")
    assert lines[1] == "[b black on dark_orange] FAILSAFE: DESCENDING (link lost) [/]"
    assert lines[2].startswith("[b white on red] free flight 2.0 s > 1 s to 5°")
