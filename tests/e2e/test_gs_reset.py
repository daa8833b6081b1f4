"""The way back after a crash, from the ground station (issue 27), against the real SIL as a
process: three motors fail in flight (a tool on the control channel), the craft rolls, falls and
lies where it fell, tilted; r asks first, then the SIL's control channel resets it:
home, level, at rest, the firmware rebooted (its time since boot from 0, locked), and the next
unlock and takeoff work. While it flies, the SIL refuses the reset and the station asks before it
forces one."""
import math
import time

from hexsil.groundstation.app import ConfirmReset, GroundStation
from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.widgets.panels import HelpPanel, LinkPanel, StatusPanel
from hexsil.protocol.sim_control import SimControlClient
from tests.e2e.test_groundstation import FIRST_CONTACT_S, text, wait_for
from tests.support.sil_process import PAPER_FREE, SilProcess, free_udp_port


def log_lines(app) -> list[str]:
    return [e[3] for e in app.link.snapshot().log]


def boot_ms(app):
    st = app.link.pilot.state
    return None if st is None else st.time_boot_ms


async def test_r_resets_a_crashed_craft_and_it_flies_again(tmp_path):
    control = free_udp_port()
    # the ideal world, as tests/e2e/test_groundstation.py flies the paper's keys (the realistic one tips
    # the paper's accelerometer-only board within a second of a takeoff, before it is a metre up)
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", "--control-port", str(control),
                     pacing=3.0, listen_truth=False)
    app = GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, control_port=control,
                                 tlog=tmp_path / "run.tlog"))
    try:
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel) and "LOCKED" in text(app, StatusPanel),
                                  timeout=FIRST_CONTACT_S)
            assert app.link.snapshot().flies_sil                          # it hears the truth channel
            await pilot.press("question_mark")
            assert "r reset the SIL" in str(app.query_one(HelpPanel).render())
            await pilot.press("question_mark")
            await pilot.press("9")
            assert await wait_for(pilot, lambda: "STANDBY" in text(app, StatusPanel), timeout=20)
            # unlocked (the motors idle): the SIL refuses the reset; the station then asks about forcing it: no
            await pilot.press("r")
            assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmReset) and not app.screen.force)
            await pilot.press("y")
            assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmReset) and app.screen.force, timeout=15), \
                (log_lines(app), list(app.link.snapshot().commands))
            assert any(line.startswith("SIL reset: REFUSED: refused: the craft is unlocked") for line in log_lines(app))
            await pilot.press("n")
            assert await wait_for(pilot, lambda: not isinstance(app.screen, ConfirmReset))
            assert app.link.snapshot().phase == 2                           # nothing happened
            for _ in range(12):                                             # up 1.5 m (1 m/s while 7 holds)
                await pilot.press("7")
                if await wait_for(pilot, lambda: app.link.snapshot().altitude > 1.5, timeout=1.0):
                    break
            assert app.link.snapshot().altitude > 1.5, (text(app, StatusPanel), log_lines(app))
            # the right-hand motors fail (a tool on the control channel): it rolls over and falls; the
            # crash check locks it
            with SimControlClient(control) as tool:
                assert tool.set_param("SIM_ENGINE_MUL", 0.0).result == 0
                assert tool.set_param("SIM_ENGINE_FAIL", 0b000111).result == 0
                assert await wait_for(pilot, lambda: "CRASHED" in text(app, StatusPanel), timeout=30)
                assert tool.set_param("SIM_ENGINE_FAIL", 0).result == 0       # (SIM_* outlive a reset)
            assert "r: reset the SIL" in text(app, StatusPanel)             # offered
            assert await wait_for(pilot, lambda: app.link.snapshot().truth.on_ground, timeout=20)
            e = app.link.snapshot().true_euler
            assert math.degrees(max(abs(e[0]), abs(e[1]))) > 5              # it lies where it fell, tilted
            old_boot = boot_ms(app)
            # the way back: r, asked first
            await pilot.press("r")
            assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmReset) and not app.screen.force)
            await pilot.press("y")
            assert await wait_for(pilot, lambda: any(
                line == "SIL reset: ok: home, level, at rest; firmware rebooted (process)" for line in log_lines(app)),
                timeout=15)
            assert not isinstance(app.screen, ConfirmReset)
            # home, level, at rest; the firmware rebooted: a fresh boot's clock (back from where it was:
            # the old one had run old_boot ms, and goes on), locked, no crash
            assert await wait_for(pilot, lambda: boot_ms(app) is not None and boot_ms(app) < old_boot, timeout=15)
            assert await wait_for(pilot, lambda: "CRASHED" not in text(app, StatusPanel), timeout=15)
            s = app.link.snapshot()
            t = s.truth
            assert abs(t.x) + abs(t.y) + abs(t.z) < 0.01 and abs(t.vx) + abs(t.vy) + abs(t.vz) < 0.01
            assert max(abs(a) for a in s.true_euler) < math.radians(0.5)
            assert s.phase == 0 and not s.armed
            # and it flies again: the level calibration passes now
            await pilot.press("9")
            assert await wait_for(pilot, lambda: "STANDBY" in text(app, StatusPanel), timeout=20)
            await pilot.press("7")
            assert await wait_for(pilot, lambda: app.link.snapshot().altitude > 0.3, timeout=20)
    finally:
        code, out = sil.stop()
    assert code == 0, out
    for said in ("control reset from udp 127.0.0.1:",
                 "refused: refused: the craft is unlocked", "control SIM_ENGINE_FAIL=7 from udp",
                 "ok: home, level, at rest"):
        assert said in out, said + " not in:\n" + out


async def test_r_is_not_offered_without_a_sil(tmp_path):
    """A real craft (no truth channel heard, not told by hexsil run): r asks nothing, sends nothing."""
    app = GroundStation(GsConfig(port=str(tmp_path / "nothing"), truth_port=None, control_port=free_udp_port(),
                                 tlog=tmp_path / "x.tlog"))
    async with app.run_test(size=(150, 45)) as pilot:
        await pilot.press("r")
        await pilot.pause(0.3)
        assert not isinstance(app.screen, ConfirmReset)
        assert any("no SIL heard" in line for line in log_lines(app))
        t0 = time.monotonic()
        assert await wait_for(pilot, lambda: "no SIL heard" in text(app, LinkPanel))
        assert time.monotonic() - t0 < 5


def test_the_station_knows_a_sil_by_its_truth_or_by_being_told():
    from hexsil.groundstation.state import Snapshot
    assert not Snapshot().flies_sil                                   # a real dongle: no truth heard
    assert Snapshot(sil_told=True).flies_sil                          # hexsil run says so
    assert Snapshot(ages={"HEXSIL_TRUTH": 0.2}).flies_sil             # the truth channel, fresh
    assert not Snapshot(ages={"HEXSIL_TRUTH": 5.0}).flies_sil         # ...and stale
