"""The parameters (firmware/src/params.h) through the firmware, on every board (the host build,
ASan/UBSan, the AT90CAN128 ELF in the emulator): MAVLink's parameter protocol, the ranges, the
EEPROM block (its CRC, the defaults), and that the live values drive the firmware."""
import math
import os

import pytest

from hexsil.protocol import params as P
from hexsil.protocol.mav import mavlink
from tests.support.fw_harness import Firmware, Harness, in_flight

REAL32 = mavlink.MAV_PARAM_TYPE_REAL32


def values(h: Harness, since_us: int = 0) -> dict[str, float]:
    return {m.param_id: m.param_value for m in h.messages("PARAM_VALUE", since_us)}


def texts(h: Harness, since_us: int = 0) -> list[str]:
    return [m.text for m in h.messages("STATUSTEXT", since_us)]


def param_set(h: Harness, name: str, value: float) -> None:
    h.send(mavlink.MAVLink_param_set_message(1, 1, name.encode(), value, REAL32))


def test_the_list_gives_every_parameter_with_its_default(harness):
    h = harness
    h.idle(0.5)
    h.send(mavlink.MAVLink_param_request_list_message(1, 1))
    h.idle(1.0)
    got = h.messages("PARAM_VALUE")
    assert [m.param_index for m in got] == list(range(len(P.PARAMS)))
    assert {m.param_count for m in got} == {len(P.PARAMS)} and {m.param_type for m in got} == {REAL32}
    assert values(h) == P.defaults()
    assert {k: P.defaults()[k] for k in ("FS_GCS_TIMEOUT", "RC_OVERRIDE_TIME", "ANGLE_MAX", "PILOT_Y_RATE",
                                         "SYSID_MYGCS", "FS_GCS_ENABLE", "PILOT_SPEED_UP", "PILOT_SPEED_DN",
                                         "LAND_SPEED", "LAND_SPEED_HIGH", "HX_OBS_BW")} == \
        {"FS_GCS_TIMEOUT": 5.0, "RC_OVERRIDE_TIME": 3.0, "ANGLE_MAX": 1000.0, "PILOT_Y_RATE": 30.0,
         "SYSID_MYGCS": 255.0, "FS_GCS_ENABLE": 1.0, "PILOT_SPEED_UP": 100.0, "PILOT_SPEED_DN": 100.0,
         "LAND_SPEED": 40.0, "LAND_SPEED_HIGH": 70.0, "HX_OBS_BW": 5.0}
    assert len(got) == len(P.PARAMS) == 34
    # one by name, one by index; a name it does not have: no answer (as ArduPilot)
    t0 = h.t_us
    h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"ANGLE_MAX", -1))
    h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"", 3))
    h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"NO_SUCH_PARAM", -1))
    h.send(mavlink.MAVLink_param_request_read_message(2, 1, b"ANGLE_MAX", -1))     # another craft's
    h.idle(1.0)
    assert [(m.param_id, m.param_index) for m in h.messages("PARAM_VALUE", t0)] == [("ANGLE_MAX", 2), ("PILOT_Y_RATE", 3)]


def test_a_set_in_range_is_taken_and_one_out_of_range_refused(harness):
    h = harness
    h.idle(0.5)
    t0 = h.t_us
    param_set(h, "FS_GCS_TIMEOUT", 2.5)
    h.idle(0.5)
    assert values(h, t0) == {"FS_GCS_TIMEOUT": 2.5}
    assert texts(h, t0) == []
    for name, bad in [("FS_GCS_TIMEOUT", 60.5), ("FS_GCS_TIMEOUT", 0.5), ("FS_GCS_TIMEOUT", math.nan),
                      ("ANGLE_MAX", 1234.5), ("ANGLE_MAX", 2600.0), ("PILOT_Y_RATE", -30.0)]:
        t1 = h.t_us
        param_set(h, name, bad)
        h.idle(0.6)
        unchanged = 2.5 if name == "FS_GCS_TIMEOUT" else P.defaults()[name]
        assert values(h, t1) == {name: unchanged}, (name, bad)          # the reply: the value it keeps
        assert texts(h, t1) == [f"Out of range: {name}"], (name, bad)
        with pytest.raises(ValueError):                                 # the Python twin refuses it too
            P.checked(name, bad)
    t2 = h.t_us
    param_set(h, "ANGLE_MAX", 2500)                                     # the bounds themselves are in range
    param_set(h, "RC_OVERRIDE_TIME", 0.2)
    h.idle(0.6)
    assert values(h, t2) == {"ANGLE_MAX": 2500.0, "RC_OVERRIDE_TIME": pytest.approx(0.2, rel=1e-7)}


def test_a_run_starts_from_the_block_it_is_given(fw_binary):
    """The HELLO's params= block (a SIL run's --params): written into the EEPROM before the start."""
    h = Harness(fw_binary, params=P.block({"FS_GCS_TIMEOUT": 3.0, "ANGLE_MAX": 500}))
    try:
        h.idle(0.3)
        h.send(mavlink.MAVLink_param_request_list_message(1, 1))
        h.idle(1.0)
        assert values(h) == {**P.defaults(), "FS_GCS_TIMEOUT": 3.0, "ANGLE_MAX": 500.0}
    finally:
        assert h.close() == 0


def failsafe_after(h: Harness) -> float:
    """Fly, stop talking, and the seconds from the last frame until HEXSIL_STATE says DESCENDING."""
    h.fly()
    h.idle(1.0)
    last = h.last_send_us
    while h.t_us - last < 70e6:
        h.run(0.05)
        st = h.last("HEXSIL_STATE")
        if st.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING:
            return (h.t_us - last) / 1e6
    raise AssertionError("no failsafe")


@pytest.mark.parametrize("timeout_s", [2.0, 9.0])
def test_fs_gcs_timeout_sets_when_the_failsafe_comes(fw_binary, timeout_s):
    h = Harness(fw_binary, adc=in_flight)
    try:
        h.idle(0.3)
        param_set(h, "FS_GCS_TIMEOUT", timeout_s)
        h.idle(0.5)
        assert values(h) == {"FS_GCS_TIMEOUT": timeout_s}
        t = failsafe_after(h)
        # the frame reaches the firmware a tick or two after it is handed over; HEXSIL_STATE comes at 5 Hz
        assert timeout_s < t <= timeout_s + 0.25, t
        h.run(1.1)                                                      # the next heartbeat (1 Hz)
        assert "Failsafe: landing" in texts(h)
        assert h.last("HEARTBEAT").custom_mode == mavlink.HEXSIL_MODE_LAND
    finally:
        assert h.close() == 0


def eeprom_harness(fw: Firmware, image) -> Harness:
    """The board with an EEPROM image file: the emulator's --eeprom, the host process's HEXSIL_EEPROM."""
    if fw.args:                                                        # the avr board: --eeprom FILE ELF
        return Harness(Firmware(fw.binary, ("--eeprom", str(image), *fw.args), fw.timeout_s))
    return Harness(fw, env={**os.environ, "HEXSIL_EEPROM": str(image)})


def test_a_set_survives_a_reset_in_the_eeprom_image(fw_binary, tmp_path):
    image = tmp_path / "eeprom.bin"
    h = eeprom_harness(fw_binary, image)
    try:
        h.idle(0.3)
        param_set(h, "FS_GCS_TIMEOUT", 7.5)
        param_set(h, "PILOT_Y_RATE", 45.0)
        param_set(h, "ANGLE_MAX", 9999)                                 # refused: not written
        h.idle(P.BLOCK_BYTES * P.WRITE_S_PER_BYTE + 0.2)                  # the whole write-back
    finally:
        assert h.close() == 0
    data = image.read_bytes()
    assert len(data) == 4096
    assert P.unpack_block(data[P.ADDR:]) == {**P.defaults(), "FS_GCS_TIMEOUT": 7.5, "PILOT_Y_RATE": 45.0}
    h = eeprom_harness(fw_binary, image)                               # a reset: the same part, its EEPROM kept
    try:
        h.idle(0.3)
        h.send(mavlink.MAVLink_param_request_list_message(1, 1))
        h.idle(1.0)
        assert values(h) == {**P.defaults(), "FS_GCS_TIMEOUT": 7.5, "PILOT_Y_RATE": 45.0}
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("damage", ["crc", "table", "blank", "range"])
def test_a_bad_block_gives_the_defaults(fw_binary, tmp_path, damage):
    block = bytearray(P.block({"FS_GCS_TIMEOUT": 7.5, "ANGLE_MAX": 2000}))
    if damage == "crc":
        block[5] ^= 0x01                                               # one bit of a value: the CRC fails
    elif damage == "table":                                            # another table's block, its CRC good
        block[2] ^= 0xFF
        block[-2:] = P.crc16(bytes(block[:-2])).to_bytes(2, "little")
    elif damage == "blank":
        block = bytearray(b"\xff" * len(block))
    else:                                                              # a good CRC over a value out of range
        block[4:8] = bytes.fromhex("0000c842")                          # FS_GCS_TIMEOUT = 100.0
        block[-2:] = P.crc16(bytes(block[:-2])).to_bytes(2, "little")
    image = tmp_path / "eeprom.bin"
    image.write_bytes(b"\xff" * P.ADDR + bytes(block) + b"\xff" * (4096 - P.ADDR - len(block)))
    h = eeprom_harness(fw_binary, image)
    try:
        h.idle(0.3)
        h.send(mavlink.MAVLink_param_request_list_message(1, 1))
        h.idle(1.0)
        # the range case keeps the block's good values and takes the default for the bad one only
        want = {**P.defaults(), "ANGLE_MAX": 2000.0} if damage == "range" else P.defaults()
        assert values(h) == want
    finally:
        assert h.close() == 0


def test_angle_max_sets_the_tilt_a_key_asks_for(fw_binary):
    """Key 4 (tilt right) held in free flight (the attitude is the model's, which follows its
    reference): the roll goes to ANGLE_MAX, and PILOT_Y_RATE is the yaw rate key 2 asks for."""
    for angle, yaw_rate in ((1000, 30.0), (2000, 60.0)):
        h = Harness(fw_binary, adc=in_flight)
        try:
            h.idle(0.3)
            param_set(h, "ANGLE_MAX", angle)
            param_set(h, "PILOT_Y_RATE", yaw_rate)
            h.fly()
            t0 = h.t_us
            h.hold({4}, 2.0)
            roll = max(m.roll for m in h.messages("ATTITUDE", t0))
            assert math.degrees(roll) == pytest.approx(angle / 100, rel=0.1), (angle, math.degrees(roll))
            h.idle(2.0)
            t1 = h.t_us
            h.hold({2}, 2.0)
            rate = max(m.yawspeed for m in h.messages("ATTITUDE", t1))
            assert math.degrees(rate) == pytest.approx(yaw_rate, rel=0.1), (yaw_rate, math.degrees(rate))
        finally:
            assert h.close() == 0


def test_the_parameter_file_and_its_errors(tmp_path):
    f = tmp_path / "p.parm"
    f.write_text("# MAVProxy param save\nFS_GCS_TIMEOUT 2.5\nANGLE_MAX,1500\n\nPILOT_Y_RATE\t40  # deg/s\n")
    assert P.load_file(f) == {"FS_GCS_TIMEOUT": 2.5, "ANGLE_MAX": 1500.0, "PILOT_Y_RATE": 40.0}
    for text, why in [("NOPE 1\n", "no such parameter"), ("FS_GCS_TIMEOUT 99\n", "out of its range"),
                      ("ANGLE_MAX 1000.5\n", "whole number"), ("FS_GCS_TIMEOUT\n", "want NAME VALUE"),
                      ("FS_GCS_TIMEOUT five\n", "not a number")]:
        f.write_text(text)
        with pytest.raises(ValueError, match=why):
            P.load_file(f)
    with pytest.raises(ValueError, match="parameter file"):
        P.load_file(tmp_path / "missing.parm")


@pytest.mark.parametrize("backend", ["process", "inproc", "avr"])
def test_a_sil_run_takes_its_parameters_from_a_file_and_starts_from_the_defaults_without(backend, tmp_path):
    """`hexsil sim --params FILE` (SimConfig.fw_params) through the runner, on each backend:
    the firmware answers with the file's values; without one, with its defaults (a clean EEPROM)."""
    from hexsil.protocol.mav import Decoder, Encoder
    from hexsil.sil.runner import Sim, SimConfig
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    f = tmp_path / "my.parm"
    f.write_text("FS_GCS_TIMEOUT 2.5\nPILOT_Y_RATE 45\n")
    for given, want in ((P.load_file(f), {**P.defaults(), "FS_GCS_TIMEOUT": 2.5, "PILOT_Y_RATE": 45.0}),
                        ((), P.defaults())):
        g = ScriptedGcs()
        g.raw(0.5, Encoder().pack(mavlink.MAVLink_param_request_list_message(1, 1)))
        tx = []
        with Sim(SimConfig.of(board="paper", mount="free",
                              pacing=0.0, backend=backend, fw_params=tuple(dict(given).items())), g) as sim:
            sim.observers.append(lambda s: tx.append(s.last_reply.tx))
            sim.run(1.5)
        got = {m.param_id: m.param_value for m in Decoder().feed(b"".join(tx)) if m.get_type() == "PARAM_VALUE"}
        assert got == want, (backend, given)


def test_the_command_line_refuses_a_bad_parameter_file(tmp_path):
    import subprocess
    import sys
    f = tmp_path / "bad.parm"
    f.write_text("FS_GCS_TIMEOUT 0.1\n")
    r = subprocess.run([sys.executable, "-m", "hexsil", "run", "--params", str(f), "--duration", "1"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "bad.parm:1: FS_GCS_TIMEOUT = 0.1: out of its range 1..60 s" in r.stderr, r.stderr


def test_a_boards_own_defaults_are_in_its_block():
    """board_defaults (firmware/config.toml): the gyro board's angle loop defaults to ArduPilot's 4.5,
    the paper's law keeps its 2.22; the block a run writes (a --fw-param) keeps each board's own."""
    assert P.defaults("gyro")["ATC_ANG_RLL_P"] == 4.5 and P.defaults("gyro")["ATC_ANG_PIT_P"] == 4.5
    assert abs(P.defaults("paper")["ATC_ANG_RLL_P"] - 2.2222222) < 1e-6
    assert P.unpack_block(P.block({"FS_GCS_TIMEOUT": 3.0}, "gyro"), "gyro")["ATC_ANG_RLL_P"] == 4.5
    assert abs(P.unpack_block(P.block({"FS_GCS_TIMEOUT": 3.0}))["ATC_ANG_RLL_P"] - 2.2222222) < 1e-6
