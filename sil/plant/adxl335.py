"""ADXL335 constants and axis errors. The output stage and the ADC conversion are in the
kernel (sil/kernel.py adc_counts): 0 g at Vs/2, 0.1 Vs per g, ADC = floor(V 1024 / Vref)."""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.airframe import Adxl335

STANDARD_G = 9.80665  # the sensor's "g"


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
