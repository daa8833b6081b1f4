"""AFTER THE MERGE (issue 29): the gyro board's drivers on the real ELF against the emulated parts.

Needs the pieces built in parallel: the parts' register models (spi_parts.h in firmware/hal/sim/),
the emulator's SPI slaves, the lockstep frame v2 and `board=` in SimConfig. Until all are on the
branch these tests skip; the lead runs them after the merge. What they expect of the drivers
(firmware/src/mpu6000.h, ms5611.h, sensors.h):
  - the MPU-6000's WHO_AM_I accepted and its configuration read back: SYS_STATUS shows the gyro
    and accelerometer present and healthy, RAW_IMU carries its counts;
  - the MS5611's PROM passes its CRC-4, and the barometer reads the standard atmosphere's
    101325 Pa near 0 m (SCALED_PRESSURE, hPa);
  - the gyro ELF on the paper board (no parts: MISO reads 0xFF) reports the missing parts
    (STATUSTEXT) and refuses the unlock (COMMAND_ACK DENIED), SYS_STATUS shows them unhealthy;
  - the paper ELF on the gyro board (the strap reads 1) refuses the unlock, saying why.
"""
import dataclasses
from pathlib import Path

import pytest

from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

FW = Path(__file__).resolve().parents[2] / "firmware"
MERGED = (FW / "hal" / "sim" / "spi_parts.h").exists() and "board" in {f.name for f in dataclasses.fields(SimConfig)}
pytestmark = pytest.mark.skipif(not MERGED, reason="after the merge: the emulated parts, lockstep v2 and SimConfig.board")

GYRO, ACCEL, BARO = 1, 2, 8            # MAV_SYS_STATUS_SENSOR_3D_GYRO, _3D_ACCEL, _ABSOLUTE_PRESSURE
UP_S = 1.0                             # the drivers' bring-up: ~0.43 s for the MPU-6000 (mpu6000.c), 20 ms the baro
UNLOCK_S = 1.5


def fly(board: str, firmware_board: str | None = None, seconds: float = 2.5, unlock: bool = False) -> ScriptedGcs:
    g = ScriptedGcs()
    if unlock:
        g.unlock(UNLOCK_S)
    settings = dict(pacing=0.0, backend="avr", board=board, mount="free", world="ideal")
    if firmware_board is not None:  # the ELF built for another board than the one it sits on
        settings["firmware_board"] = firmware_board
    with Sim(SimConfig.of(**settings), g) as sim:
        sim.observers.append(lambda s: None)
        sim.run(seconds)
    return g


def last(g: ScriptedGcs, kind: str, after_s: float = 0.0):
    ms = [m for t, m in g.messages if m.get_type() == kind and t >= after_s * 1e9]
    assert ms, f"no {kind}"
    return ms[-1]


@pytest.fixture(scope="module")
def gyro():
    return fly("gyro", unlock=True)


def test_whoami_accepted_and_the_imu_healthy(gyro):
    s = last(gyro, "SYS_STATUS", UP_S)
    assert s.onboard_control_sensors_present & (GYRO | ACCEL | BARO) == GYRO | ACCEL | BARO
    assert s.onboard_control_sensors_health & (GYRO | ACCEL | BARO) == GYRO | ACCEL | BARO
    imu = last(gyro, "RAW_IMU", UP_S)
    # at rest on the ground: about 1 g on the sensor's z (4096 LSB/g at +-8 g), little rotation
    assert 3500 < abs(imu.zacc) < 4700 and abs(imu.xacc) < 600 and abs(imu.yacc) < 600
    assert max(abs(imu.xgyro), abs(imu.ygyro), abs(imu.zgyro)) < 16.4 * 25  # the offsets' limit, +-20 deg/s
    assert imu.temperature != 0


def test_prom_crc_good_and_the_pressure_at_sea_level(gyro):
    texts = [m.text for _, m in gyro.messages if m.get_type() == "STATUSTEXT"]
    assert not any(t.startswith(("MS5611", "MPU6000")) for t in texts), texts
    p = last(gyro, "SCALED_PRESSURE", UP_S)
    assert abs(p.press_abs * 100.0 - 101325.0) < 150.0   # Pa: within about 12 m of 0 m
    assert 0 < p.temperature < 6000


def test_the_unlock_goes_through_on_its_own_board(gyro):
    acks = [m for _, m in gyro.messages if m.get_type() == "COMMAND_ACK" and m.command == 400]
    assert acks and acks[-1].result == 0  # MAV_RESULT_ACCEPTED after the level calibration


def test_state_and_version_name_the_board(gyro):
    assert last(gyro, "HEXSIL_STATE").board == 1


def test_a_missing_part_is_reported_and_unlock_refused():
    """The gyro ELF on the paper board: no MPU-6000, no MS5611 (MISO reads 0xFF), and the strap
    says paper: each said in a STATUSTEXT, the unlock refused."""
    g = fly("paper", firmware_board="gyro", unlock=True)
    texts = [m.text for _, m in g.messages if m.get_type() == "STATUSTEXT"]
    assert "MPU6000: not found" in texts and "MS5611: not found" in texts, texts
    assert "Board mismatch: built for gyro" in texts, texts
    acks = [m for _, m in g.messages if m.get_type() == "COMMAND_ACK" and m.command == 400]
    assert acks and all(a.result == 2 for a in acks)  # MAV_RESULT_DENIED
    s = last(g, "SYS_STATUS", UP_S)
    assert s.onboard_control_sensors_health & (GYRO | ACCEL | BARO) == 0
    assert last(g, "HEARTBEAT").base_mode & 128 == 0  # never armed


def test_the_paper_elf_on_the_gyro_board_refuses_the_unlock():
    g = fly("gyro", firmware_board="paper", unlock=True)
    texts = [m.text for _, m in g.messages if m.get_type() == "STATUSTEXT"]
    assert "Board mismatch: built for paper" in texts, texts
    acks = [m for _, m in g.messages if m.get_type() == "COMMAND_ACK" and m.command == 400]
    assert acks and all(a.result == 2 for a in acks)
