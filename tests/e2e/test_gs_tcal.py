"""The gyro's temperature calibration from the ground station (firmware/src/gyro_tcal.h), against
the default SIL as a process (the gyro board): t asks first, then sends
MAV_CMD_PREFLIGHT_CALIBRATION param1 3; the craft accepts, says it is learning, and refuses the
unlock meanwhile with ArduPilot's words; the help lists the key. The learning itself (minutes of
a warming board) is the SIL's test: tests/sil/test_gyro_tcal.py."""
from hexsil.groundstation.app import ConfirmTcal
from hexsil.groundstation.widgets.panels import HelpPanel, LinkPanel, StatusPanel
from tests.e2e.test_groundstation import FIRST_CONTACT_S, gs_for, text, wait_for
from tests.support.sil_process import SilProcess


def log_lines(app) -> list[str]:
    return [e[3] for e in app.link.snapshot().log]


async def test_t_starts_the_temperature_calibration_and_the_unlock_waits_for_it(tmp_path):
    sil = SilProcess(tmp_path, "--backend", "process", pacing=3.0, listen_truth=False)
    try:
        app = gs_for(sil, tmp_path)
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel) and "LOCKED" in text(app, StatusPanel)
                                  and "board gyro" in text(app, StatusPanel), timeout=FIRST_CONTACT_S)
            await pilot.press("question_mark")
            assert "t learn the gyro's temperature calibration" in str(app.query_one(HelpPanel).render())
            await pilot.press("question_mark")
            # asked first: n sends nothing
            await pilot.press("t")
            assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmTcal))
            await pilot.press("n")
            assert await wait_for(pilot, lambda: not isinstance(app.screen, ConfirmTcal))
            assert not any(line.startswith("t gyro temperature calibration") for line in log_lines(app))
            # y: sent, accepted, learning
            await pilot.press("t")
            assert await wait_for(pilot, lambda: isinstance(app.screen, ConfirmTcal))
            await pilot.press("y")
            assert await wait_for(pilot, lambda: "craft: TCAL: learning, keep still as it warms" in log_lines(app),
                                  timeout=20), log_lines(app)
            assert any(line.startswith("ACK 241: ACCEPTED") for line in log_lines(app)), log_lines(app)
            # 9 meanwhile: refused, with the reason; still locked
            await pilot.press("9")
            assert await wait_for(pilot, lambda: "craft: PreArm: temperature cal running" in log_lines(app),
                                  timeout=20), log_lines(app)
            assert "t gyro temperature calibration" in log_lines(app), log_lines(app)   # what was sent
            assert "LOCKED" in text(app, StatusPanel)
    finally:
        code, out = sil.stop()
    assert code == 0, out
