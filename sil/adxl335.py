"""ADXL335 output stage and the AT90CAN128 ADC: datasheet arithmetic, shared by plant and tests.

The part is ratiometric: 0 g sits at Vs/2 and the sensitivity is 0.1 Vs per g (300 mV/g at 3 V).
The AVR's 10-bit ADC gives ADC = floor(Vin * 1024 / Vref), clamped to 0..1023.
"""
from __future__ import annotations

import math

import numpy as np

from .airframe import Adxl335

STANDARD_G = 9.80665  # the sensor's "g"


def volts(cfg: Adxl335, accel_g: float) -> float:
    """Output voltage for an acceleration in g (no saturation: see the plant for that)."""
    return cfg.supply_v / 2.0 + 0.1 * cfg.supply_v * accel_g


def counts_from_volts(cfg: Adxl335, v: float) -> int:
    full = 1 << cfg.adc_bits
    return int(min(max(math.floor(v * full / cfg.adc_vref_v), 0), full - 1))


def counts(cfg: Adxl335, accel_g: float) -> int:
    return counts_from_volts(cfg, volts(cfg, accel_g))


def g_from_counts(cfg: Adxl335, n: float) -> float:
    """Inverse for analysis (mid-step of the count): what the firmware estimates."""
    v = (n + 0.5) * cfg.adc_vref_v / (1 << cfg.adc_bits)
    return (v - cfg.supply_v / 2.0) / (0.1 * cfg.supply_v)


def misalignment_matrix(cfg: Adxl335, extra_scale: tuple[float, float, float]) -> np.ndarray:
    """Sensor axes = diag(scale) @ Rot(misalignment)^T applied to body-axis specific force."""
    r, p, y = (math.radians(a) for a in cfg.misalignment_deg)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rot = np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])
    scale = np.array(cfg.scale) * (1.0 + np.array(extra_scale))
    return np.diag(scale) @ rot.T
