"""Named environment and fault parameters (ArduPilot's SIM_* names where they fit).

This table is the one place they are defined; docs/plant.md renders it. Set them from the
command line as NAME=VALUE (``hexsil fly --param SIM_WIND_SPD=3``) or in a scenario.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace


def _p(default: float, lo: float, hi: float, unit: str, doc: str, board: str = "") -> float:
    """board: the board whose part the parameter acts on ("": every board)."""
    return field(default=default, metadata={"range": (lo, hi), "unit": unit, "doc": doc, "board": board})


@dataclass(frozen=True)
class SimParams:
    SIM_ENGINE_FAIL: int = _p(0, 0, 63, "bitmask", "failed motors: bit 0 = m1 ... bit 5 = m6")
    SIM_ENGINE_MUL: float = _p(1.0, 0.0, 1.5, "factor",
                               "thrust and torque factor of the motors in SIM_ENGINE_FAIL (0 dead, above 1 strong)")
    SIM_WIND_SPD: float = _p(0.0, 0.0, 50.0, "m/s", "steady wind speed (needs drag: not in the ideal world)")
    SIM_WIND_DIR: float = _p(0.0, -360.0, 360.0, "deg", "direction the wind blows FROM, clockwise from north")
    SIM_WIND_TURB: float = _p(0.0, 0.0, 20.0, "m/s",
                              "turbulence rms per axis (first-order Gauss-Markov); > 0 replaces the world's own")
    SIM_WIND_TURB_TC: float = _p(2.0, 0.01, 100.0, "s", "its correlation time, with SIM_WIND_TURB > 0 (hexsil)")
    SIM_ACC1_RND: float = _p(0.0, 0.0, 50.0, "m/s^2", "extra accelerometer noise, rms per ADC reading")
    SIM_ACC1_BIAS_X: float = _p(0.0, -30.0, 30.0, "m/s^2", "accelerometer bias, x")
    SIM_ACC1_BIAS_Y: float = _p(0.0, -30.0, 30.0, "m/s^2", "accelerometer bias, y")
    SIM_ACC1_BIAS_Z: float = _p(0.0, -30.0, 30.0, "m/s^2", "accelerometer bias, z")
    SIM_ACC1_SCAL_X: float = _p(0.0, -0.5, 0.5, "fraction", "accelerometer scale error, x (reads 1+SCAL)")
    SIM_ACC1_SCAL_Y: float = _p(0.0, -0.5, 0.5, "fraction", "accelerometer scale error, y")
    SIM_ACC1_SCAL_Z: float = _p(0.0, -0.5, 0.5, "fraction", "accelerometer scale error, z")
    SIM_ACC1_STUCK: int = _p(0, 0, 7, "bitmask", "axes whose reading holds from when the bit is set: bit 0 = x")
    SIM_GYR_FAIL_MSK: int = _p(0, 0, 1, "bitmask",
                               "failed gyros: bit 0 = the MPU-6000 (gyro board), which stops answering on the bus",
                               board="gyro")
    SIM_BARO_DISABLE: int = _p(0, 0, 1, "0/1", "1: the MS5611 (gyro board) stops answering on the bus", board="gyro")
    SIM_BARO_FREEZE: int = _p(0, 0, 1, "0/1", "1: the MS5611 (gyro board) freezes: it answers, with the same D1 and D2 "
                              "conversion after conversion", board="gyro")
    SIM_GPS_DISABLE: int = _p(0, 0, 1, "0/1", "1: the GPS (gyro board) falls silent: no byte on its UART", board="gyro")
    SIM_GPS_GLITCH_X: float = _p(0.0, -1.0, 1.0, "deg", "an offset added to the GPS's latitude (ArduPilot's: degrees)",
                                 board="gyro")
    SIM_GPS_GLITCH_Y: float = _p(0.0, -1.0, 1.0, "deg", "an offset added to the GPS's longitude", board="gyro")
    SIM_GPS_GLITCH_Z: float = _p(0.0, -1000.0, 1000.0, "m", "an offset added to the GPS's altitude", board="gyro")
    SIM_GPS_NUMSATS: int = _p(10, 0, 24, "satellites", "the satellites the GPS uses; under 4 it has no fix",
                              board="gyro")

    @classmethod
    def names(cls) -> list[str]:
        return [f.name for f in fields(cls)]

    def with_pairs(self, pairs: list[str]) -> "SimParams":
        """Apply NAME=VALUE strings; a bad name or value raises ValueError naming it."""
        known = {f.name: f for f in fields(self)}
        changes: dict[str, float] = {}
        for pair in pairs:
            name, sep, text = pair.partition("=")
            name = name.strip().upper()
            if not sep or name not in known:
                raise ValueError(f"unknown parameter {pair!r}; known: {', '.join(known)}")
            f = known[name]
            lo, hi = f.metadata["range"]
            try:
                value = float(text)
            except ValueError:
                raise ValueError(f"parameter {name}: {text!r} is not a number") from None
            if not math.isfinite(value) or not lo <= value <= hi:
                raise ValueError(f"parameter {name} = {text} is out of range [{lo:g}, {hi:g}] {f.metadata['unit']}")
            if f.type in (int, "int"):
                if value != int(value):
                    raise ValueError(f"parameter {name} must be an integer, got {text}")
                value = int(value)
            changes[name] = value
        return replace(self, **changes)

    def thrust_multipliers(self) -> list[float]:
        return [self.SIM_ENGINE_MUL if (self.SIM_ENGINE_FAIL >> i) & 1 else 1.0 for i in range(6)]

    def wind_ned(self) -> tuple[float, float, float]:
        d = math.radians(self.SIM_WIND_DIR)
        return (-self.SIM_WIND_SPD * math.cos(d), -self.SIM_WIND_SPD * math.sin(d), 0.0)


def markdown_table() -> str:
    rows = ["| parameter | default | range | unit | meaning |", "|---|---|---|---|---|"]
    for f in fields(SimParams):
        lo, hi = f.metadata["range"]
        rows.append(f"| {f.name} | {f.default:g} | {lo:g} .. {hi:g} | {f.metadata['unit']} | {f.metadata['doc']} |")
    return "\n".join(rows)
