"""The board and its parts on the ground station's status panel, against a real SIL of the gyro
board (HEXSIL_STATE.board, SYS_STATUS's sensor bits, SCALED_PRESSURE, RAW_IMU)."""
import re
import shutil
import subprocess
from contextlib import asynccontextmanager

import pytest

from hexsil.groundstation.state import Snapshot
from hexsil.groundstation.widgets.panels import LinkPanel, StatusPanel
from tests.e2e.test_groundstation import FIRST_CONTACT_S, PACING, gs_for, text, wait_for
from tests.support.sil_process import SilProcess

BARO = re.compile(r"baro (\d+\.\d) hPa (-?\d+\.\d) degC")
GYRO = re.compile(r"gyro +([+-]\d+\.\d) ([+-]\d+\.\d) ([+-]\d+\.\d) deg/s")


@asynccontextmanager
async def _gyro_station(tmp_path, *args):
    """A SIL of the gyro board (ideal world, these options) and the station on it, once connected."""
    sil = SilProcess(tmp_path, "--backend", "process", "--world", "ideal", "--board", "gyro", *args,
                     pacing=PACING, listen_truth=False)
    try:
        app = gs_for(sil, tmp_path)
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel), timeout=FIRST_CONTACT_S)
            yield app, pilot
    finally:
        sil.stop()


def _png(svg_path) -> None:
    """The screenshot as PNG beside the SVG, where a converter is installed (to look at it)."""
    try:
        import cairosvg
        cairosvg.svg2png(url=str(svg_path), write_to=str(svg_path.with_suffix(".png")))
    except ImportError:
        if shutil.which("rsvg-convert"):
            subprocess.run(["rsvg-convert", "-o", str(svg_path.with_suffix(".png")), str(svg_path)], check=True)


async def test_the_gyro_board_shows_its_imu_ok_and_the_pressure_at_sea_level(tmp_path):
    async with _gyro_station(tmp_path) as (app, pilot):
        # IMU ok at the first SYS_STATUS (1 Hz) after the MPU-6000's bring-up (four 100 ms waits)
        assert await wait_for(pilot, lambda: "board gyro  IMU ok  baro " in text(app, StatusPanel)
                              and GYRO.search(text(app, StatusPanel)), timeout=30), text(app, StatusPanel)
        shown = text(app, StatusPanel)
        press, temp = (float(v) for v in BARO.search(shown).groups())
        assert 1005 <= press <= 1020                 # ISA's 1013.25 hPa at home (0 m), the part's error
        assert 15 <= temp <= 35                      # ambient 20 degC plus the board's self-heating
        # at rest in the ideal world (no offsets): noise alone, ~0.05 deg/s RMS
        assert all(abs(float(v)) <= 0.5 for v in GYRO.search(shown).groups())
        path = app.save_screenshot(filename="gs_gyro.svg", path=str(tmp_path))
    svg = open(path).read()
    assert "IMU&#160;ok" in svg or "IMU ok" in svg
    _png(tmp_path / "gs_gyro.svg")


GPS = re.compile(r"GPS +3D fix (\d+) sats hdop (\d+\.\d) \+-(\d+\.\d) m\n +(-?\d+\.\d{7}) (-?\d+\.\d{7}) (-?\d+\.\d) m")


async def test_the_gyro_board_shows_its_gps_fix_at_home(tmp_path):
    """The u-blox (ideal world: a hot start, no error) brought up by the driver and heard: the 3D
    fix with ten satellites at home, the default's latitude and longitude (ArduPilot's CMAC), at
    sea level; "no fix" (the receiver heard, no solution yet) before it."""
    async with _gyro_station(tmp_path) as (app, pilot):
        assert await wait_for(pilot, lambda: GPS.search(text(app, StatusPanel)), timeout=30), text(app, StatusPanel)
        sats, hdop, acc, lat, lon, alt = GPS.search(text(app, StatusPanel)).groups()
        assert (int(sats), float(hdop)) == (10, 1.2)
        assert abs(float(lat) + 35.363261) < 2e-7 and abs(float(lon) - 149.165230) < 2e-7 and float(alt) == 0.0
        assert float(acc) == 0.0                     # the ideal world's receiver: no error, none estimated
        app.save_screenshot(filename="gs_gps.svg", path=str(tmp_path))
    _png(tmp_path / "gs_gps.svg")


async def test_a_failed_mpu6000_is_shown_failed(tmp_path):
    """SIM_GYR_FAIL_MSK=1 from power-on: WHO_AM_I reads 0xFF, the firmware says so and reports the
    IMU present but unhealthy; the barometer keeps working beside it."""
    async with _gyro_station(tmp_path, "--param", "SIM_GYR_FAIL_MSK=1") as (app, pilot):
        # past the bring-up: the driver has said why (STATUSTEXT) and the baro reads
        assert await wait_for(pilot, lambda: "craft: MPU6000: " in text(app, LinkPanel)
                              and BARO.search(text(app, StatusPanel)), timeout=30), text(app, LinkPanel)
        # the next SYS_STATUS (1 Hz) after the failure: in use, unhealthy (before it: starting)
        assert await wait_for(pilot, lambda: "board gyro  [b red]IMU FAILED[/]" in app.query_one(StatusPanel)._shown,
                              timeout=30), app.query_one(StatusPanel)._shown
        assert not GYRO.search(text(app, StatusPanel))        # no rates from a failed part
        app.save_screenshot(filename="gs_gyro_failed.svg", path=str(tmp_path))
    _png(tmp_path / "gs_gyro_failed.svg")


def test_the_paper_board_says_only_its_name_and_an_old_firmware_unknown():
    shown = []
    panel = StatusPanel()
    panel.update = shown.append
    panel.show(Snapshot(connected=True, board=0, ages={"HEXSIL_STATE": 0.1, "SYS_STATUS": 0.1},
                        sensors_present=2, sensors_health=2, press_hpa=1013.0, baro_temp_c=20.0))
    panel.show(Snapshot(connected=True, board=None, ages={"HEXSIL_STATE": 0.1}))
    assert shown[0].endswith("\nboard paper")
    assert shown[1].endswith("\nboard unknown")


def test_stale_and_absent_parts():
    """A late SCALED_PRESSURE greyed with the others; a part the firmware does not find in bold red."""
    from hexsil.groundstation.widgets.panels import board_lines
    ages = {"HEXSIL_STATE": 0.1, "SYS_STATUS": 0.2, "SCALED_PRESSURE": 4.0}
    s = Snapshot(connected=True, board=1, ages=ages, sensors_present=11, sensors_enabled=11, sensors_health=11,
                 press_hpa=1013.2, baro_temp_c=24.3)
    assert board_lines(s) == ["board gyro  IMU ok  [grey50]baro 1013.2 hPa 24.3 degC[/]"]
    s.sensors_enabled, s.sensors_health = 8, 8                  # the MPU-6000 still coming up: not a failure
    assert board_lines(s)[0].startswith("board gyro  [yellow]IMU starting[/]")
    s.sensors_enabled = 11                                      # in use, unhealthy: failed
    assert board_lines(s)[0].startswith("board gyro  [b red]IMU FAILED[/]")
    s.sensors_present = s.sensors_enabled = s.sensors_health = 8
    assert board_lines(s)[0].startswith("board gyro  [b red]IMU ABSENT[/]  [grey50]baro 1013.2")


def test_the_gps_lines_give_the_fix_and_the_way_home():
    """GPS_RAW_INT's fix and where it is; with HOME_POSITION and GLOBAL_POSITION_INT, the distance
    and bearing home and the height over it (11.09 m north and 9.08 m east at CMAC: 14.3 m at 039 deg)."""
    from hexsil.groundstation.state import gps_lines
    from hexsil.protocol.mav import mavlink
    raw = mavlink.MAVLink_gps_raw_int_message(0, 3, -353631610, 1491653300, 12000, 120, 65535, 30, 4000, 10,
                                              12000, 2121, 3000, 165, 0, 0)
    home = mavlink.MAVLink_home_position_message(-353632610, 1491652300, 0, 0, 0, 0, [1, 0, 0, 0], 0, 0, 0, 0)
    pos = mavlink.MAVLink_global_position_int_message(0, -353631610, 1491653300, 12000, 11500, 0, 0, 0, 65535)
    s = Snapshot(connected=True, board=1, gps=raw)
    assert gps_lines(s) == ["GPS    3D fix 10 sats hdop 1.2 +-2.1 m", "       -35.3631610 149.1653300 12.0 m"]
    s.home, s.position = home, pos
    assert gps_lines(s)[2] == "home   14.3 m at 039\N{DEGREE SIGN}, +11.5 m"
    raw.fix_type = 1
    assert gps_lines(s) == ["GPS    no fix"]
    assert gps_lines(Snapshot(connected=True, board=1)) == []
