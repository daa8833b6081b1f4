"""Generated code matches its sources; the dialect's standard messages match MAVLink's."""
import filecmp
import importlib.util
import sys
import tempfile
from pathlib import Path

import pytest

TOP = Path(__file__).resolve().parents[1]


def _load_generator():
    spec = importlib.util.spec_from_file_location("hexsil_generate", TOP / "tools" / "generate.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _diff(a: Path, b: Path) -> list[str]:
    cmp = filecmp.dircmp(a, b)
    out = [f"only in repo: {x}" for x in cmp.left_only] + [f"only regenerated: {x}" for x in cmp.right_only]
    out += [f"differs: {x}" for x in cmp.diff_files]
    for sub in cmp.common_dirs:
        out += _diff(a / sub, b / sub)
    return out


def test_generated_code_has_not_drifted():
    gen = _load_generator()
    with tempfile.TemporaryDirectory() as tmp:
        gen.generate(Path(tmp))
        for rel in gen.GENERATED_DIRS:
            problems = [p for p in _diff(TOP / rel, Path(tmp) / rel) if "__pycache__" not in p]
            assert not problems, f"{rel} drifted from its sources; run ./dev generate: {problems}"


def test_standard_messages_match_mavlink_common():
    """Same CRC_EXTRA and fields as pymavlink's common dialect: any MAVLink tool decodes them."""
    from pymavlink.dialects.v20 import common
    from protocol.mav import mavlink as ours
    standard = ["HEARTBEAT", "SYS_STATUS", "RAW_IMU", "ATTITUDE", "SERVO_OUTPUT_RAW", "MANUAL_CONTROL",
                "COMMAND_LONG", "COMMAND_ACK", "RADIO_STATUS"]
    for name in standard:
        a = getattr(ours, f"MAVLink_{name.lower()}_message")
        b = getattr(common, f"MAVLink_{name.lower()}_message")
        assert a.id == b.id and a.crc_extra == b.crc_extra, name
        assert a.fieldnames == b.fieldnames, name
    assert ours.MAV_TYPE_HEXAROTOR == 13
    assert ours.MAV_CMD_COMPONENT_ARM_DISARM == 400


def test_own_messages_carry_rotors_and_state():
    from protocol.mav import mavlink as ours
    rot = ours.MAVLink_hexsil_rotors_message
    assert rot.fieldnames == ["time_boot_ms", "rpm_cmd", "pulse_us"]
    assert rot.array_lengths == [0, 6, 6]
    st = ours.MAVLink_hexsil_state_message
    assert {"phase", "failsafe", "parse_errors", "keys", "link_age_ms"} <= set(st.fieldnames)


def test_keys_are_defined_once_and_match_design():
    from protocol import keys as K
    names = [K.KEYS[i].name for i in range(1, 10)]
    assert names == ["rotate_left", "rotate_right", "tilt_left", "tilt_right", "forward", "backward",
                     "ascend", "descend", "unlock_lock"]
    header = (TOP / "protocol" / "generated" / "c" / "hexsil_keys.h").read_text()
    assert "#define KEY_AXIS_TABLE { KEY_AXIS_NONE, KEY_AXIS_R, KEY_AXIS_R, KEY_AXIS_Y, KEY_AXIS_Y, " \
           "KEY_AXIS_X, KEY_AXIS_X, KEY_AXIS_Z, KEY_AXIS_Z, KEY_AXIS_NONE }" in header
    assert "#define KEY_SIGN_TABLE { 0, -1, 1, -1, 1, 1, -1, 1, -1, 0 }" in header
    mc = K.manual_control({5, 7})
    assert (mc.x, mc.y, mc.z, mc.r, mc.buttons) == (1000, 0, 1000, 0, (1 << 4) | (1 << 6))
    assert K.manual_control({3, 4}).y == 0          # opposite keys cancel
