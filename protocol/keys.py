"""The nine commands as data (protocol/keys.toml), and their wire form for a ground station."""
from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from hexsil.protocol.mav import FC_COMPID, FC_SYSID, mavlink

_DATA = tomllib.loads((Path(__file__).parent / "keys.toml").read_text())
HOLD_TIMEOUT_MS: int = _DATA["hold_timeout_ms"]
RAW: dict[str, int] = dict(_DATA["raw"])      # the keypad runs' wire format (firmware/src/input.h)
FULL_SCALE: int = _DATA["axis_full_scale"]


@dataclass(frozen=True)
class Key:
    code: int        # 1..9, the paper's keypad
    name: str
    wire: str        # "manual_control" or "arm_toggle"
    axis: str = ""   # x, y, z or r
    sign: int = 0

    @property
    def raw_byte(self) -> bytes:
        """What the paper's keypad remote sends: the ASCII digit."""
        return bytes([ord("0") + self.code])


KEYS: dict[int, Key] = {k["code"]: Key(k["code"], k["name"], k["wire"], k.get("axis", ""), k.get("sign", 0))
                        for k in _DATA["key"]}
BY_NAME: dict[str, Key] = {k.name: k for k in KEYS.values()}
UNLOCK_LOCK = BY_NAME["unlock_lock"]


def manual_control(active: set[int], target: int = FC_SYSID):
    """MANUAL_CONTROL for the motion keys held now; opposite keys cancel."""
    axes = {"x": 0, "y": 0, "z": 0, "r": 0}
    buttons = 0
    for code in active:
        k = KEYS[code]
        if k.wire == "manual_control":
            axes[k.axis] += k.sign * FULL_SCALE
            buttons |= 1 << (code - 1)
    axes = {a: max(-FULL_SCALE, min(FULL_SCALE, v)) for a, v in axes.items()}
    return mavlink.MAVLink_manual_control_message(target, axes["x"], axes["y"], axes["z"], axes["r"], buttons)


def raw_run(key: int, duration_s: float, gap_s: float = 0.05) -> list[tuple[float, bytes]]:
    """A held keypad key as the remote sends it: (time offset, byte) every `gap_s` for `duration_s`."""
    n = max(1, int(round(duration_s / gap_s)) + 1)
    return [(i * gap_s, str(key).encode()) for i in range(n)]


FORCE_CODE = 21196     # MAV_CMD_COMPONENT_ARM_DISARM param2: disarm even in flight (ArduPilot's)


def gyro_tcal_command(target: int = FC_SYSID):
    """MAV_CMD_PREFLIGHT_CALIBRATION param1 3: learn the gyro's temperature calibration
    (INS_TCAL1_GYR1_*) as the cold board warms, locked and still (firmware/src/gyro_tcal.h)."""
    return mavlink.MAVLink_command_long_message(target, FC_COMPID, mavlink.MAV_CMD_PREFLIGHT_CALIBRATION, 0,
                                               3.0, 0, 0, 0, 0, 0, 0)


def arm_command(unlock: bool, target: int = FC_SYSID, force: bool = False):
    """Unlock (param1 1) or lock (0); a lock in flight is refused unless `force`d."""
    return mavlink.MAVLink_command_long_message(target, FC_COMPID, mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0,
                                               1.0 if unlock else 0.0, float(FORCE_CODE) if force else 0.0,
                                               0, 0, 0, 0, 0)
