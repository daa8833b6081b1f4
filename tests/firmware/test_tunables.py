"""The tunables as parameters (issue 28): the balance law's gains, the observer, the climb and
landing rates and the failsafe's action, converted once when set (src/params.c params_derive).
The conversions give the generator's constants for the defaults (so the golden traces stand), the
same integers on the host and the AVR for any value, and a gain set over MAVLink changes the
flight alike on every board. Also the reset to defaults (MAV_CMD_PREFLIGHT_STORAGE), the one
CRC-16, and the metadata file that MAVProxy loads."""
import ctypes
import importlib.util
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hexsil.protocol import params as P
from hexsil.protocol.crc16 import crc16
from hexsil.protocol.mav import mavlink
from tests.firmware.test_params import eeprom_harness, param_set, texts, values
from tests.support.fw_harness import Firmware, Harness, in_flight

TOP = Path(__file__).resolve().parents[2]
FW = TOP / "firmware"
REAL32 = mavlink.MAV_PARAM_TYPE_REAL32
STORAGE = 245                                   # MAV_CMD_PREFLIGHT_STORAGE; param1 2: reset to defaults

# the gains attitude.c used before they were parameters: G(q8) = (q8 + 128) >> 8 of the generated
# Q8 constants (X roll, pitch, yaw; + roll, pitch, yaw: kp, kd) and their ki; the observer's
TODAY = {"FW_X_KP_ROLL": (982330 + 128) >> 8, "FW_X_KD_ROLL": (442048 + 128) >> 8, "FW_X_KI_ROLL": 61,
         "FW_X_KP_PITCH": (557600 + 128) >> 8, "FW_X_KD_PITCH": (250920 + 128) >> 8, "FW_X_KI_PITCH": 35,
         "FW_X_KD_YAW": (1280792 + 128) >> 8,
         "FW_PLUS_KP_ROLL": (567148 + 128) >> 8, "FW_PLUS_KD_ROLL": (255217 + 128) >> 8, "FW_PLUS_KI_ROLL": 35,
         "FW_PLUS_KP_PITCH": (643861 + 128) >> 8, "FW_PLUS_KD_PITCH": (289738 + 128) >> 8, "FW_PLUS_KI_PITCH": 40,
         "FW_PLUS_KD_YAW": (1280792 + 128) >> 8,
         "FW_OBS_L1_Q16": 2458, "FW_OBS_L2_Q16": 12288, "FW_OBS_L3_Q24": 13107, "FW_ACC_K_Q16": 82,
         "FW_VZ_PER_STICK_Q24": 16777, "FW_VERT_DESCENT_Q24": 11744051, "FW_VERT_LANDING_Q24": 6710886}


class AxisGains(ctypes.Structure):
    _fields_ = [("kp", ctypes.c_int16), ("kd", ctypes.c_int16), ("ki", ctypes.c_int16),
                ("delta_max", ctypes.c_int16), ("integ_max", ctypes.c_int16)]


class Tune(ctypes.Structure):
    """src/fc.h tune_t"""
    _fields_ = [("gains", AxisGains * 3), ("obs_l1_q16", ctypes.c_uint16), ("obs_l2_q16", ctypes.c_uint16),
                ("obs_l3_q24", ctypes.c_uint16), ("acc_k_q16", ctypes.c_uint16),
                ("vz_up_per_stick_q24", ctypes.c_uint16), ("vz_dn_per_stick_q24", ctypes.c_uint16),
                ("descent_q24", ctypes.c_int32), ("landing_q24", ctypes.c_int32), ("fs_action", ctypes.c_uint8)]


def _generator():
    spec = importlib.util.spec_from_file_location("hexsil_generate", TOP / "tools" / "generate.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _constants() -> dict[str, int]:
    text = (FW / "common" / "generated" / "fw_config.h").read_text()
    return {k: int(v) for k, v in re.findall(r"#define (FW_\w+) (-?\d+)\s*$", text, re.M)}


@pytest.fixture(scope="module")
def derive():
    """params_derive of the host build (the in-process library), on float32 values by name."""
    subprocess.run(["make", "-s", "-C", str(FW), "inproc"], check=True)
    lib = ctypes.CDLL(str(FW / "build" / "lib" / "libhexsil_fw.so"))
    lib.params_derive.argtypes = [ctypes.POINTER(ctypes.c_float), ctypes.c_uint8, ctypes.POINTER(Tune)]

    def run(frame_mode: int, **changed) -> Tune:
        v = {**P.defaults(), **changed}
        arr = (ctypes.c_float * len(P.PARAMS))(*(v[p.name] for p in P.PARAMS))
        t = Tune()
        lib.params_derive(arr, frame_mode, ctypes.byref(t))
        return t
    return run


def _flat(t: Tune) -> dict[str, int]:
    out = {f"{k}_{ax}": getattr(t.gains[i], k) for i, ax in enumerate(("ROLL", "PITCH", "YAW"))
           for k in ("kp", "kd", "ki")}
    out.update({k: getattr(t, k) for k, _ in Tune._fields_[1:]})
    return out


def test_the_default_conversions_are_the_generated_constants_and_todays(derive):
    c = _constants()
    for mode, tag in ((0, "X"), (1, "PLUS")):
        t = derive(mode)
        for i, ax in enumerate(("ROLL", "PITCH", "YAW")):
            g = t.gains[i]
            assert (g.kp, g.kd) == (c[f"FW_{tag}_KP_{ax}"], c[f"FW_{tag}_KD_{ax}"]), (tag, ax)
            assert g.ki == (c[f"FW_{tag}_KI_{ax}"] if ax != "YAW" else 0), (tag, ax)
            assert (g.delta_max, g.integ_max) == (c[f"FW_DELTA_MAX_{ax}"], c.get(f"FW_INTEGRAL_MAX_{ax}", 0))
        assert (t.obs_l1_q16, t.obs_l2_q16, t.obs_l3_q24, t.acc_k_q16) == \
            (c["FW_OBS_L1_Q16"], c["FW_OBS_L2_Q16"], c["FW_OBS_L3_Q24"], c["FW_ACC_K_Q16"])
        assert (t.vz_up_per_stick_q24, t.vz_dn_per_stick_q24, t.descent_q24, t.landing_q24) == \
            (c["FW_VZ_PER_STICK_Q24"], c["FW_VZ_DN_PER_STICK_Q24"], c["FW_VERT_DESCENT_Q24"], c["FW_VERT_LANDING_Q24"])
        assert t.fs_action == 1
    # and the constants are the ones the law had before it took parameters (the golden traces)
    assert {k: c[k] for k in TODAY} == TODAY


@pytest.mark.parametrize("changed", [
    {"ATC_ANG_RLL_P": 4.5, "HX_RAT_RLL_BW": 12.3, "HX_ANG_RLL_I": 0.0},
    {"ATC_ANG_PIT_P": 0.5, "HX_RAT_PIT_BW": 20.0, "HX_ANG_PIT_I": 3.0, "HX_RAT_YAW_BW": 1.0},
    {"HX_OBS_BW": 8.0, "AHRS_RP_P": 5.0, "PILOT_SPEED_UP": 300, "PILOT_SPEED_DN": 10, "LAND_SPEED": 100,
     "LAND_SPEED_HIGH": 20, "FS_GCS_ENABLE": 0},
    {"HX_OBS_BW": 1.0, "AHRS_RP_P": 0.05, "PILOT_SPEED_UP": 37, "LAND_SPEED": 23, "LAND_SPEED_HIGH": 299},
])
def test_a_changed_value_converts_as_the_generator_computes(derive, changed):
    """The generator's float32 emulation (tools/generate.py) is what the host build computes; the
    AVR build flies the same (test_a_gain_set_over_mavlink_changes_the_flight_alike_on_every_board)."""
    gen = _generator()
    prm = gen._params(__import__("tomllib").loads((FW / "config.toml").read_text()), FW / "config.toml")
    c = {k: v for k, v in re.findall(r"#define (FW_\w+) ([-\d.e]+)f\s*$",
                                     (FW / "common" / "generated" / "fw_config.h").read_text(), re.M)}
    vals = {k: P.checked(k, v) for k, v in changed.items()}
    obs = {k: float(c[k]) for k in ("FW_OBS_L1_PER_BW", "FW_OBS_L2_PER_BW2", "FW_OBS_L3_PER_BW3", "FW_ACC_K_PER_P")}
    for mode, tag in ((0, "X"), (1, "PLUS")):
        got = _flat(derive(mode, **vals))
        for i, (axis, ax) in enumerate((("roll", "ROLL"), ("pitch", "PITCH"), ("yaw", "YAW"))):
            kp, kd, ki = gen._attitude_gains(prm, axis, float(c[f"FW_{tag}_RPM_PER_ACC_{ax}"]), 0.0025, None, vals)
            assert (got[f"kp_{ax}"], got[f"kd_{ax}"], got[f"ki_{ax}"]) == (kp, kd, ki), (tag, ax)
        v = {**P.defaults(), **vals}
        assert (got["obs_l1_q16"], got["obs_l2_q16"], got["obs_l3_q24"], got["acc_k_q16"]) == \
            gen._observer_gains(v["HX_OBS_BW"], v["AHRS_RP_P"], obs)
        # the rates, exact: round(cm 2^24 / 10^5) per unit of stick, round(cm 2^24 / 100)
        assert got["vz_up_per_stick_q24"] == round(v["PILOT_SPEED_UP"] * 2**24 / 1e5)
        assert got["vz_dn_per_stick_q24"] == round(v["PILOT_SPEED_DN"] * 2**24 / 1e5)
        assert got["descent_q24"] == round(v["LAND_SPEED_HIGH"] * 2**24 / 100)
        assert got["landing_q24"] == round(v["LAND_SPEED"] * 2**24 / 100)
        assert got["fs_action"] == (v["FS_GCS_ENABLE"] != 0)
    # the gains follow their meaning: kd = BW x rpm per rad/s^2, kp = P kd, ki = I kp dt 8
    if "HX_RAT_RLL_BW" in changed:
        per = float(c["FW_X_RPM_PER_ACC_ROLL"])
        g = _flat(derive(0, **vals))
        assert g["kd_ROLL"] == pytest.approx(changed["HX_RAT_RLL_BW"] * per, abs=0.5)
        assert g["kp_ROLL"] == pytest.approx(changed["HX_RAT_RLL_BW"] * per * changed["ATC_ANG_RLL_P"], abs=0.5)


def test_the_generator_refuses_a_range_past_the_fixed_point(tmp_path):
    gen = _generator()
    base = (FW / "config.toml").read_text()
    for name, key, value, words in [("HX_RAT_RLL_BW", "max", "200.0", "16-bit factors"),
                                    ("HX_OBS_BW", "max", "12.0", "pass 16 bits"),
                                    ("PILOT_SPEED_UP", "max", "400", "16-bit factor"),
                                    ("FS_GCS_ENABLE", "max", "16", "values")]:
        head = base.index(f"[params.{name}]")
        at = base.index(f"\n{key} = ", head) + 1
        end = base.index("\n", at)
        cfg = tmp_path / "config.toml"
        cfg.write_text(base[:at] + f"{key} = {value}" + base[end:])
        with pytest.raises(ValueError, match=words):
            gen.gen_fw_config(tmp_path / "out", cfg)


def test_the_one_crc16_is_crc16_ccitt_false_for_every_byte(tmp_path):
    """firmware/common/crc16_ccitt.h's byte-at-once update against protocol/crc16.py's bit loop, for every
    CRC state and byte; hal/ (board_config.h) and src/ (params.c) both use it."""
    src = tmp_path / "crc.c"
    src.write_text('#include <stdio.h>\n#include "common/crc16_ccitt.h"\n'
                   "int main(int argc, char **argv) { (void)argv; if (argc > 1) {"
                   ' printf("%u\\n", crc16((const uint8_t *)"123456789", 9)); return 0; }'
                   " static uint16_t out[256]; for (unsigned c = 0; c < 65536; c++) {"
                   " for (unsigned b = 0; b < 256; b++) out[b] = crc16_update((uint16_t)c, (uint8_t)b);"
                   " fwrite(out, 2, 256, stdout); } return 0; }\n")
    exe = tmp_path / "crc"
    subprocess.run(["cc", "-O2", "-Wall", "-Werror", f"-I{FW}", "-o", str(exe), str(src)], check=True)
    got = np.frombuffer(subprocess.run([str(exe)], check=True, capture_output=True).stdout, dtype="<u2")

    def slow(c: int, b: int) -> int:
        c ^= b << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) & 0xFFFF if c & 0x8000 else (c << 1) & 0xFFFF
        return c
    # the bit loop is linear: slow(c, b) = (c << 8) ^ slow(0, (c >> 8) ^ b), from its 256-entry table
    table = np.array([slow(0, b) for b in range(256)], dtype=np.uint32)
    c = np.arange(65536, dtype=np.uint32)[:, None]
    b = np.arange(256, dtype=np.uint32)[None, :]
    want = (((c << 8) & 0xFFFF) ^ table[(c >> 8) ^ b]).ravel()
    rng = np.random.default_rng(3)
    for k in rng.integers(0, 65536 * 256, 2000):
        assert slow(int(k) >> 8, int(k) & 255) == int(want[k])
    assert np.array_equal(got, want)
    check = subprocess.run([str(exe), "check"], check=True, capture_output=True, text=True).stdout
    assert int(check) == crc16(b"123456789") == 0x29B1                      # CRC-16/CCITT-FALSE's check value
    # nothing else computes it: one definition in the firmware
    hits = [p for p in FW.rglob("*.[ch]") if "0x1021" in p.read_text() and "build" not in p.parts]
    assert hits == [FW / "common" / "crc16_ccitt.h"], hits


def _flight(fw: Firmware, changed: dict) -> list:
    """Free flight (the model's estimate): take off, hold key 4 (tilt right) 1 s, release 1 s."""
    h = Harness(fw, adc=in_flight)
    try:
        h.idle(0.3)
        for name, v in changed.items():
            param_set(h, name, v)
        h.idle(0.3)
        assert values(h) == {k: P.checked(k, v) for k, v in changed.items()}
        h.fly()
        t0 = h.t_us
        h.hold({4}, 1.0)
        h.idle(1.0)
        return [p for t, p in h.pulses if t >= t0]
    finally:
        assert h.close() == 0


@pytest.fixture(scope="module")
def boards():
    from hexsil.sil.backends.build import build_avr, build_host
    board, elf = build_avr()
    return {"host": Firmware(build_host(asan=False)), "avr": Firmware(board, (str(elf),))}


def test_a_gain_set_over_mavlink_changes_the_flight_alike_on_every_board(boards):
    """PARAM_SET of the roll gains: from the next tick the law is another, and the host build and
    the AT90CAN128 ELF write the same six pulses at every tick, for the defaults and for the change."""
    change = {"ATC_ANG_RLL_P": 4.0, "HX_RAT_RLL_BW": 12.0}
    flights = {(name, bool(c)): _flight(fw, c) for name, fw in boards.items() for c in ({}, change)}
    assert flights[("host", False)] == flights[("avr", False)]
    assert flights[("host", True)] == flights[("avr", True)]
    assert flights[("host", True)] != flights[("host", False)]
    # the roll differential (m5 against m2: left minus right) reacts harder with the stiffer gains
    def peak(f):
        return max(abs(int(p[4]) - int(p[1])) for p in f)
    assert peak(flights[("host", True)]) > peak(flights[("host", False)])


def test_the_new_ranges_and_values_are_refused(harness):
    h = harness
    h.idle(0.5)
    for name, bad in [("FS_GCS_ENABLE", 3), ("FS_GCS_ENABLE", 6), ("FS_GCS_ENABLE", 0.5), ("PILOT_SPEED_UP", 301),
                      ("PILOT_SPEED_UP", 150.5), ("PILOT_SPEED_DN", 5), ("LAND_SPEED", 150), ("LAND_SPEED_HIGH", 10),
                      ("ATC_ANG_RLL_P", 6.5), ("ATC_ANG_PIT_P", 0.1), ("HX_RAT_RLL_BW", 25.0), ("HX_RAT_YAW_BW", 0.0),
                      ("HX_ANG_RLL_I", -0.1), ("HX_OBS_BW", 9.0), ("AHRS_RP_P", 0.0), ("HX_RAT_PIT_BW", math.nan)]:
        t1 = h.t_us
        param_set(h, name, bad)
        h.idle(0.4)
        assert values(h, t1) == {name: P.defaults()[name]}, (name, bad)
        assert texts(h, t1) == [f"Out of range: {name}"], (name, bad)
        with pytest.raises(ValueError):
            P.checked(name, bad)
    t2 = h.t_us
    for name, good in [("FS_GCS_ENABLE", 5), ("FS_GCS_ENABLE", 0), ("PILOT_SPEED_UP", 300), ("HX_ANG_PIT_I", 0.0)]:
        param_set(h, name, good)
    h.idle(0.6)
    assert values(h, t2) == {"FS_GCS_ENABLE": 0.0, "PILOT_SPEED_UP": 300.0, "HX_ANG_PIT_I": 0.0}
    assert texts(h, t2) == []


def _command(h: Harness, command: int, p1: float, sysid: int | None = None) -> int:
    t = h.t_us
    msg = mavlink.MAVLink_command_long_message(1, 1, command, 0, p1, 0, 0, 0, 0, 0, 0)
    if sysid is None:
        h.send(msg)
    else:
        from hexsil.protocol.mav import Encoder
        h.send(Encoder(sysid).pack(msg))
    h.idle(0.4)
    acks = [m.result for m in h.messages("COMMAND_ACK", t) if m.command == command]
    assert len(acks) == 1, acks
    return acks[0]


def test_preflight_storage_resets_every_parameter_to_its_default_on_the_ground_only(fw_binary, tmp_path):
    image = tmp_path / "eeprom.bin"
    h = eeprom_harness(fw_binary, image)
    try:
        h.idle(0.3)
        changed = {"FS_GCS_TIMEOUT": 9.0, "HX_RAT_RLL_BW": 10.0, "PILOT_SPEED_UP": 50, "FS_GCS_ENABLE": 0}
        for name, v in changed.items():
            param_set(h, name, v)
        h.idle(1.5)                                                     # written back
        assert _command(h, STORAGE, 1.0) == mavlink.MAV_RESULT_UNSUPPORTED       # only 2: reset
        assert _command(h, STORAGE, 2.0, sysid=66) == mavlink.MAV_RESULT_DENIED  # not the bound station
        t0 = h.t_us
        assert _command(h, STORAGE, 2.0) == mavlink.MAV_RESULT_ACCEPTED
        h.idle(1.5)
        sent = values(h, t0)
        assert sent == P.defaults()                                     # every value sent again, the defaults
    finally:
        assert h.close() == 0
    assert P.unpack_block(image.read_bytes()[P.ADDR:]) == P.defaults()  # and written back
    h = Harness(fw_binary, adc=in_flight)
    try:
        h.idle(0.3)
        param_set(h, "HX_RAT_RLL_BW", 10.0)
        h.fly()
        t1 = h.t_us
        assert _command(h, STORAGE, 2.0) == mavlink.MAV_RESULT_DENIED   # flying: the gains stay under the pilot
        h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"HX_RAT_RLL_BW", -1))
        h.idle(0.4)
        assert values(h, t1) == {"HX_RAT_RLL_BW": 10.0}
    finally:
        assert h.close() == 0


def test_the_old_tables_block_reads_as_the_defaults(fw_binary, tmp_path):
    """A block the five-parameter firmware wrote (table id 0x33DE, 26 bytes, its CRC good): another
    table's, so every parameter starts from its default (and nothing is written until a set)."""
    import struct
    head = b"HP" + struct.pack("<H", 0x33DE) + struct.pack("<5f", 7.5, 3.0, 2000.0, 30.0, 255.0)
    old = head + struct.pack("<H", crc16(head))
    image = tmp_path / "eeprom.bin"
    image.write_bytes(b"\xff" * P.ADDR + old + b"\xff" * (4096 - P.ADDR - len(old)))
    h = eeprom_harness(fw_binary, image)
    try:
        h.idle(0.3)
        h.send(mavlink.MAVLink_param_request_list_message(1, 1))
        h.idle(1.5)
        got = h.messages("PARAM_VALUE")
        assert values(h) == P.defaults()
        assert [m.param_index for m in got] == list(range(len(P.PARAMS))) and len(P.PARAMS) > 16
    finally:
        assert h.close() == 0
    assert image.read_bytes()[P.ADDR:P.ADDR + len(old)] == old


def test_fs_gcs_enable_0_does_nothing_in_flight_and_still_locks_on_the_ground(fw_binary):
    from tests.firmware.test_params import failsafe_after  # noqa: F401  (the pattern: fly, fall silent)
    h = Harness(fw_binary, adc=in_flight)
    try:
        h.idle(0.3)
        param_set(h, "FS_GCS_ENABLE", 0)
        h.idle(0.4)
        assert values(h) == {"FS_GCS_ENABLE": 0.0}
        h.fly()
        h.idle(1.0)
        last = h.last_send_us
        h.run(8.0)                                                      # 5 s FS_GCS_TIMEOUT, and 3 more
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_NONE and h.t_us - last > 7.5e6
        assert not any(t.startswith("Failsafe") for t in texts(h))
        assert h.last("HEARTBEAT").base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED   # still flying
        assert min(h.pulse_us()) > 1144.0                              # the motors still turn
    finally:
        assert h.close() == 0
    h = Harness(fw_binary)                                              # standing in standby: locked all the same
    try:
        h.idle(0.3)
        param_set(h, "FS_GCS_ENABLE", 0)
        h.unlock()
        h.idle(2.5)                                                     # the ESC start, then standby
        h.run(6.0)
        assert "Failsafe: locked" in texts(h)
        assert not h.last("HEARTBEAT").base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED
    finally:
        assert h.close() == 0


def test_the_metadata_loads_with_mavproxys_own_parser(capsys):
    """protocol/generated/hexsil.pdef.xml (ArduPilot's apm.pdef.xml layout) through MAVProxy's
    param_help (what `param help`, `param check` and `param set_xml_filepath` use)."""
    pytest.importorskip("MAVProxy")
    from MAVProxy.modules.lib.param_help import ParamHelp
    ph = ParamHelp()
    ph.param_use_xml_filepath(str(TOP / "protocol" / "generated" / "hexsil.pdef.xml"))
    tree = ph.param_help_tree()
    assert set(tree) == {p.name for p in P.PARAMS}
    for p in P.PARAMS:
        e = tree[p.name]
        fields = {f.get("name"): str(f) for f in e.field}
        assert fields["Range"] == f"{p.min:g} {p.max:g}" and fields.get("Units", "") == p.units, p.name
        assert e.get("documentation") == p.doc and e.get("humanName") == (p.title or p.name)
        assert float(fields["Default"]) == pytest.approx(p.default, rel=1e-6)
    assert [(int(v.get("code")), str(v)) for v in ph.get_Values_from_help(tree["FS_GCS_ENABLE"])] == \
        [(code, meaning) for code, meaning in BY("FS_GCS_ENABLE").values]
    capsys.readouterr()
    ph.param_help(["ATC_ANG_RLL_P", "FS_GCS_ENABLE"])
    out = capsys.readouterr().out
    assert "ATC_ANG_RLL_P: Roll axis angle controller P gain" in out and "Range : 0.5 6" in out
    assert "5 : Enabled: always land" in out
    ph.param_check(P.defaults(), [])
    out = capsys.readouterr().out
    assert "not found" not in out and "not in Values" not in out


def BY(name: str):
    return P.BY_NAME[name]


def test_the_gyro_board_section_gives_the_registers_the_commands_and_the_baro_period(tmp_path):
    """[gyro_board]: the datasheets' choices only; the register bytes, LSB sizes, the MS5611's commands and
    its period (the conversion or the reset's 2.8 ms, + 0.9 ms, in 2.5 ms ticks) follow from it."""
    gen = _generator()
    base = (FW / "config.toml").read_text()

    def derived(**changes):
        text = base
        for key, value in changes.items():
            at = text.index(f"\n{key} = ", text.index("[gyro_board]")) + 1
            text = text[:at] + f"{key} = {value}" + text[text.index("\n", at):]
        cfg = tmp_path / "config.toml"
        cfg.write_text(text)
        return gen._gyro_board(__import__("tomllib").loads(text), cfg)

    g = derived()        # the drivers' choice: as the hand-written values were
    assert (g["smplrt_div"], g["config"], g["gyro_config"], g["accel_config"], g["pwr_mgmt_1"]) == (0, 3, 0x18, 0x10, 3)
    assert (g["cmd_d1"], g["cmd_d2"], g["baro_every_ticks"], g["gyro_lsb_per_dps"], g["accel_lsb_per_g"]) == \
        (0x48, 0x58, 4, 16.4, 4096.0)
    # OSR 2048: 4.54 + 0.9 ms -> 3 ticks; OSR 256: the reset's 2.8 + 0.9 ms (over 0.60 + 0.9) -> 2
    assert [(derived(baro_osr=o)["cmd_d1"], derived(baro_osr=o)["baro_every_ticks"]) for o in (2048, 256)] == \
        [(0x46, 3), (0x40, 2)]
    g = derived(gyro_full_scale_dps=250, accel_full_scale_g=16, dlpf_cfg=6)
    assert (g["gyro_config"], g["accel_config"], g["config"], g["gyro_lsb_per_dps"], g["accel_lsb_per_g"]) == \
        (0, 0x18, 6, 131.0, 2048.0)
    for key, value in [("gyro_full_scale_dps", 300), ("accel_full_scale_g", 6), ("dlpf_cfg", 7), ("baro_osr", 8192),
                       ("sample_rate_div", 256), ("dlpf_cfg", "true")]:
        with pytest.raises(ValueError, match=rf"\[gyro_board\] {key} = "):
            derived(**{key: value})
