"""A motor lost in flight, seen from the ground station (issue 31), against the default SIL as a
process (the gyro board, free, the realistic world): 9 unlocks, 7 held climbs, then f asks which
motor and 3 fails it (the SIL's control channel: SIM_ENGINE_FAIL bit 2, SIM_ENGINE_MUL 0). The craft
names it, the station's status shows which motor and what the craft does about it, and the craft
lands on the other four, upright; f 0 gives the motors back, 9 locks it and the warning goes. The goals over seeds are the SIL's
(tests/sil/test_motor_loss.py)."""
import re

from hexsil.groundstation.app import AskMotor, GroundStation
from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.widgets.panels import HelpPanel, LinkPanel, StatusPanel
from tests.e2e.test_gs_free_flight import CLIMB_S, LAND_MAX_S, Recorder, unlock
from tests.e2e.test_groundstation import FIRST_CONTACT_S, KEYS_HELD_S, PACING, SimHold, text, wait_for
from tests.support.sil_process import SilProcess, free_udp_port

NAMED = re.compile(r"MOTOR m3 LOST \(named in (\d\.\d\d) s\): landing on the other four")


async def test_a_lost_motor_is_shown_and_the_craft_lands_on_four(tmp_path):
    control = free_udp_port()
    sil = SilProcess(tmp_path, "--backend", "process", "--control-port", str(control), pacing=PACING,
                     listen_truth=False)
    rec = None
    try:
        app = GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, control_port=control,
                                     tlog=tmp_path / "run.tlog", key_hold_s=KEYS_HELD_S))
        climb = SimHold(app.link, 7, CLIMB_S)
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel) and "board gyro" in text(app, StatusPanel),
                                  timeout=FIRST_CONTACT_S)
            rec = Recorder(app.link)
            await unlock(pilot, app)
            await pilot.press("7")
            await climb.wait(pilot)
            await rec.until(pilot, climb.released + 3.0)
            assert rec.samples[-1]["alt"] > 3.0, rec.samples[-1]
            await pilot.press("question_mark")
            assert "f fail a motor in the SIL" in str(app.query_one(HelpPanel).render())
            await pilot.press("question_mark")
            await pilot.press("f")
            assert await wait_for(pilot, lambda: isinstance(app.screen, AskMotor))
            await pilot.press("3")
            assert await wait_for(pilot, lambda: not isinstance(app.screen, AskMotor))
            t_fail = rec.now()
            assert await wait_for(pilot, lambda: NAMED.search(text(app, StatusPanel)), timeout=30), \
                (text(app, StatusPanel), [e[3] for e in app.link.snapshot().log])
            named_s = float(NAMED.search(text(app, StatusPanel))[1])
            assert 0.2 <= named_s <= 0.5, text(app, StatusPanel)        # the firmware's own count (HEXSIL_STATE)
            assert await wait_for(pilot, lambda: app.link.snapshot().landed and app.link.snapshot().truth.on_ground,
                                  timeout=LAND_MAX_S * 3), text(app, StatusPanel)
            await pilot.press("f")
            assert await wait_for(pilot, lambda: isinstance(app.screen, AskMotor))
            await pilot.press("0")
            assert await wait_for(pilot, lambda: sum(e[3].startswith("SIL param: ok") for e in app.link.snapshot().log) >= 4,
                                  timeout=15), [e[3] for e in app.link.snapshot().log]
            down = [x for x in rec.window(t_fail, rec.now()) if not x["on_ground"]]
            assert max(x["tilt"] for x in down) < 30.0, max(down, key=lambda x: x["tilt"])
            assert rec.samples[-1]["tilt"] < 5.0 and not rec.samples[-1]["crash"], rec.samples[-1]
            assert any(e[3] == "craft: Potential Thrust Loss (3)" for e in app.link.snapshot().log)
            await pilot.press("9")
            assert await wait_for(pilot, lambda: "LOCKED" in text(app, StatusPanel) and "LOST" not in text(app, StatusPanel),
                                  timeout=20), text(app, StatusPanel)
    finally:
        if rec is not None:
            rec.stop()
        code, out = sil.stop()
    assert code == 0, out
