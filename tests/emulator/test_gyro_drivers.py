"""The gyro board's drivers on the real ELF against the emulated parts (the register models of
firmware/hal/sim/ on the emulated AT90CAN128's SPI). What they expect of the drivers
(firmware/src/mpu6000.h, ms5611.h, sensors.h):
  - the MPU-6000's WHO_AM_I accepted and its configuration read back: SYS_STATUS shows the gyro
    and accelerometer present and healthy, RAW_IMU carries its counts;
  - the MS5611's PROM passes its CRC-4, and the barometer reads the standard atmosphere's
    101325 Pa near 0 m (SCALED_PRESSURE, hPa);
  - the gyro ELF on the paper board (no parts: MISO reads 0xFF) reports the missing parts
    (STATUSTEXT) and refuses the unlock (COMMAND_ACK DENIED), SYS_STATUS shows them unhealthy;
  - the paper ELF on the gyro board (the strap reads 1) refuses the unlock, saying why.
"""
import pytest

from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

GYRO, ACCEL, BARO = 1, 2, 8            # MAV_SYS_STATUS_SENSOR_3D_GYRO, _3D_ACCEL, _ABSOLUTE_PRESSURE
UP_S = 1.0                             # the drivers' bring-up: ~0.43 s for the MPU-6000 (mpu6000.c), 20 ms the baro
UNLOCK_S = 1.5
SEEDS = (1, 2, 3)
# beside the parts' own faults: a late link, wind, a motor 5% weak and an accelerometer bias. No byte
# loss: the STATUSTEXTs and answers these tests read are sent once (as ArduPilot's), so a lost one
# would test the link, not the drivers (the link's own tests lose bytes)
FAULTS = dict(latency_ms=20.0,
              params=["SIM_WIND_SPD=4", "SIM_ENGINE_FAIL=1", "SIM_ENGINE_MUL=0.95", "SIM_ACC1_BIAS_X=0.3"])


def fly(board: str, firmware_board: str | None = None, seconds: float = 4.0, unlock: bool = False, seed: int = 1,
        params: tuple[str, ...] = (), fail_at_s: float | None = None) -> ScriptedGcs:
    g = ScriptedGcs()
    if unlock:
        g.unlock(UNLOCK_S)
    settings = dict(pacing=0.0, backend="avr", board=board, mount="free", world="realistic", seed=seed, **FAULTS)
    settings["params"] = [*FAULTS["params"], *params]
    if firmware_board is not None:  # the ELF built for another board than the one it sits on
        settings["firmware_board"] = firmware_board
    with Sim(SimConfig.of(**settings), g) as sim:
        sim.observers.append(lambda s: None)
        if fail_at_s is None:
            sim.run(seconds)
        else:                       # a part fails after the bring-up
            sim.run(fail_at_s)
            for p in params:
                name, value = p.split("=")
                sim.set_sim_param(name, float(value))
            sim.run(seconds - fail_at_s)
    return g


def last(g: ScriptedGcs, kind: str, after_s: float = 0.0):
    ms = [m for t, m in g.messages if m.get_type() == kind and t >= after_s * 1e9]
    assert ms, f"no {kind}"
    return ms[-1]


def texts(g: ScriptedGcs) -> list[str]:
    return [m.text for _, m in g.messages if m.get_type() == "STATUSTEXT"]


def unlock_acks(g: ScriptedGcs) -> list[int]:
    return [m.result for _, m in g.messages if m.get_type() == "COMMAND_ACK" and m.command == 400]


@pytest.fixture(scope="module", params=SEEDS)
def gyro(request):
    return fly("gyro", unlock=True, seed=request.param)


def test_whoami_accepted_and_the_imu_healthy(gyro):
    s = last(gyro, "SYS_STATUS", UP_S)
    assert s.onboard_control_sensors_present & (GYRO | ACCEL | BARO) == GYRO | ACCEL | BARO
    assert s.onboard_control_sensors_enabled & (GYRO | ACCEL | BARO) == GYRO | ACCEL | BARO
    assert s.onboard_control_sensors_health & (GYRO | ACCEL | BARO) == GYRO | ACCEL | BARO
    # while the MPU-6000 came up (its 100 ms waits): present, not yet in use, not a failure
    first = [m for _, m in gyro.messages if m.get_type() == "SYS_STATUS"][0]
    assert first.onboard_control_sensors_present & GYRO and not first.onboard_control_sensors_enabled & GYRO
    imu = last(gyro, "RAW_IMU", UP_S)
    # at rest on the ground: about 1 g on the sensor's z (4096 LSB/g at +-8 g), little rotation
    # its z points up (sil/airframe/boards/gyro.toml): +1 g at rest, as a real MPU-6000 on top reads
    assert 3500 < imu.zacc < 4700 and abs(imu.xacc) < 600 and abs(imu.yacc) < 600
    assert max(abs(imu.xgyro), abs(imu.ygyro), abs(imu.zgyro)) < 16.4 * 25  # the offsets' limit, +-20 deg/s
    assert imu.temperature != 0


def test_prom_crc_good_and_the_pressure_at_sea_level(gyro):
    assert not any(t.startswith(("MS5611", "MPU6000")) for t in texts(gyro)), texts(gyro)
    p = last(gyro, "SCALED_PRESSURE", UP_S)
    # Pa: 101325 at 0 m, the part's drawn error (+-1.5 mbar) and its noise
    assert abs(p.press_abs * 100.0 - 101325.0) < 300.0
    assert 1500 < p.temperature < 4500       # cdegC: ambient 20 degC and the board's self-heating


def test_the_unlock_goes_through_on_its_own_board(gyro):
    acks = unlock_acks(gyro)
    assert acks and acks[-1] == 0  # MAV_RESULT_ACCEPTED after the level calibration
    assert last(gyro, "HEXSIL_STATE").phase == 2          # and standby reached


def test_state_and_version_name_the_board(gyro):
    assert last(gyro, "HEXSIL_STATE").board == 1
    v = [m for _, m in gyro.messages if m.get_type() == "AUTOPILOT_VERSION"]
    assert not v or bytes(v[-1].os_custom_version).rstrip(b"\0") == b"gyro"


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_a_missing_part_is_reported_and_unlock_refused(seed):
    """The gyro ELF on the paper board: no MPU-6000, no MS5611 (MISO reads 0xFF), and the strap
    says paper: each said in a STATUSTEXT, the unlock refused."""
    g = fly("paper", firmware_board="gyro", unlock=True, seed=seed)
    said = texts(g)
    assert "MPU6000: not found" in said and "MS5611: not found" in said, said
    assert "Board mismatch: built for gyro" in said, said
    acks = unlock_acks(g)
    assert acks and all(a == 2 for a in acks)  # MAV_RESULT_DENIED
    s = last(g, "SYS_STATUS", UP_S)
    assert s.onboard_control_sensors_health & (GYRO | ACCEL | BARO) == 0
    assert last(g, "HEARTBEAT").base_mode & 128 == 0  # never armed


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_the_paper_elf_on_the_gyro_board_refuses_the_unlock(seed):
    g = fly("gyro", firmware_board="paper", unlock=True, seed=seed)
    assert "Board mismatch: built for paper" in texts(g), texts(g)
    acks = unlock_acks(g)
    assert acks and all(a == 2 for a in acks)


@pytest.mark.parametrize("fault, sensor, said", [("SIM_GYR_FAIL_MSK=1", GYRO | ACCEL, "MPU6000: "),
                                                 ("SIM_BARO_DISABLE=1", BARO, "MS5611: "),
                                                 ("SIM_BARO_FREEZE=1", BARO, "MS5611: frozen")])
@pytest.mark.parametrize("seed", SEEDS[:2])
def test_a_part_that_fails_after_its_bring_up_is_reported_and_not_flown(fault, sensor, said, seed):
    """A part that stops answering (the plant's fault) once the drivers had it: the firmware says
    so, shows it unhealthy and refuses the unlock that follows."""
    g = fly("gyro", unlock=True, seed=seed, params=(fault,), fail_at_s=1.0)
    assert any(t.startswith(said) for t in texts(g)), texts(g)
    s = last(g, "SYS_STATUS", UNLOCK_S)
    assert s.onboard_control_sensors_present & sensor == sensor
    assert s.onboard_control_sensors_enabled & sensor == sensor       # in use, and failed
    assert s.onboard_control_sensors_health & sensor == 0
    acks = unlock_acks(g)
    assert acks and all(a == 2 for a in acks)
    assert last(g, "HEARTBEAT").base_mode & 128 == 0


STANDBY_US = 1144


@pytest.mark.parametrize("fault, said", [("SIM_GYR_FAIL_MSK", "MPU6000: no data"), ("SIM_BARO_DISABLE", "MS5611: no data"),
                                         ("SIM_BARO_FREEZE", "MS5611: frozen")])
@pytest.mark.parametrize("seed", SEEDS[:2])
def test_a_part_that_fails_in_flight_is_reported_and_the_motors_keep_running(fault, said, seed):
    """DESIGN.md's safety rule: nothing but the pilot's lock, a touchdown or a crash stops the
    motors in flight. A part that dies while the craft flies (on the lab seat, the balance law
    running) is reported and shown unhealthy; the craft flies on."""
    g = ScriptedGcs()
    g.unlock(UNLOCK_S)
    g.hold({7}, 3.5, 0.05)                  # the takeoff: flying on the seat from here
    settings = dict(pacing=0.0, backend="avr", board="gyro", mount="seat", world="realistic", seed=seed, **FAULTS)
    settings["params"] = list(FAULTS["params"])
    with Sim(SimConfig.of(**settings), g) as sim:
        sim.observers.append(lambda s: None)
        sim.run(4.5)
        assert last(g, "HEXSIL_STATE").phase == 4          # FLYING before the fault
        sim.set_sim_param(fault, 1.0)
        sim.run(2.5)
    t_fail = 4.5e9
    assert said in [m.text for t, m in g.messages if m.get_type() == "STATUSTEXT" and t > t_fail], texts(g)
    after = [m for t, m in g.messages if m.get_type() == "HEXSIL_STATE" and t > t_fail]
    assert len(after) > 8 and all(m.phase == 4 for m in after)          # still flying, to the end
    rotors = [m for t, m in g.messages if m.get_type() == "HEXSIL_ROTORS" and t > t_fail + 0.5e9]
    assert rotors and all(min(m.pulse_us) > STANDBY_US for m in rotors)  # every motor over standby
    assert all(m.base_mode & 128 for t, m in g.messages if m.get_type() == "HEARTBEAT" and t > t_fail)
    s = last(g, "SYS_STATUS", 5.5)
    bit = GYRO if fault == "SIM_GYR_FAIL_MSK" else BARO
    assert s.onboard_control_sensors_health & bit == 0


@pytest.mark.parametrize("seed", SEEDS[:2])
def test_a_part_that_fails_during_the_level_calibration_denies_the_unlock(seed):
    """The unlock was taken (IN_PROGRESS), then the MPU-6000 dies before the level is found:
    the final answer is DENIED and the motors never reach standby."""
    g = ScriptedGcs()
    g.unlock(UNLOCK_S)
    settings = dict(pacing=0.0, backend="avr", board="gyro", mount="free", world="realistic", seed=seed, **FAULTS)
    settings["params"] = list(FAULTS["params"])
    with Sim(SimConfig.of(**settings), g) as sim:
        sim.observers.append(lambda s: None)
        sim.run(UNLOCK_S + 0.3)
        sim.set_sim_param("SIM_GYR_FAIL_MSK", 1.0)
        sim.run(2.2)
    acks = unlock_acks(g)
    assert acks[0] == 5 and acks[-1] == 2              # IN_PROGRESS, then DENIED
    assert all(m.phase <= 1 for _, m in g.messages if m.get_type() == "HEXSIL_STATE")   # never standby
    assert last(g, "HEXSIL_STATE").phase == 0          # locked again


@pytest.mark.parametrize("backend", ["process", "avr"])
def test_a_prom_with_a_bad_crc_is_reported_and_unlock_refused(backend):
    """The MS5611's PROM as the part holds it, one bit of C3 flipped after its CRC-4 was made: the
    driver resets the part and reads it again, then says so and refuses the unlock, on the host
    build and on the real ELF alike."""
    from hexsil.protocol.frame_mode import FrameMode
    from hexsil.sil.backends import open_backend
    from hexsil.sil.backends.lockstep import sense_block
    from hexsil.sil.plant.ms5611 import prom_words

    prom = list(prom_words([40127, 36924, 23317, 23282, 33464, 28312], serial=0x0D))
    prom[3] ^= 0x0040                                   # the CRC no longer fits
    fw = open_backend(backend, baud=57600, frame=FrameMode.X, firmware_board="gyro", board_id=1, prom=prom)
    g = ScriptedGcs()
    g.unlock(2.0)
    try:
        while fw.wake_us < 3_000_000:       # the SIL's own stepping, without a plant: every wake-up
            t = fw.wake_us
            noise = (t // 2500) % 5                     # at rest, z up; a live part's samples differ
            sense = sense_block(adc=[512, 512, 410], imu=[noise, -noise, 4096 + noise, 0, noise, 0, -noise],
                                baro=[9085466, 8569150], parts=3)
            g.feed(fw.step(t, sense, g.poll(t * 1000)).tx, t * 1000)
    finally:
        fw.close()
    msgs = [m for _, m in g.messages]
    said = [m.text for m in msgs if m.get_type() == "STATUSTEXT"]
    assert "MS5611: PROM CRC bad" in said, said
    assert not any(t.startswith("MPU6000") for t in said), said
    acks = [m.result for m in msgs if m.get_type() == "COMMAND_ACK" and m.command == 400]
    assert acks == [2]                                   # DENIED
    status = [m for m in msgs if m.get_type() == "SYS_STATUS"][-1]
    assert status.onboard_control_sensors_health & BARO == 0
    assert status.onboard_control_sensors_health & (GYRO | ACCEL) == GYRO | ACCEL
