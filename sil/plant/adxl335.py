"""The ADXL335, its constants and axis errors (Python, for the plant's set-up) and its model
(compiled, a sub-step of sil/plant/kernel.py run_with): the true specific force in body axes,
through the misalignment and scale errors, bias and white noise, clipped at full scale, the
RC filter; then the output stage and the AVR's ADC (adc_counts): 0 g at Vs/2, 0.1 Vs per g,
ADC = floor(V 2^bits / Vref)."""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.airframe import Adxl335
from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_COUNTS, A_SENS, A_SF, P_ADC_FULL, P_G, P_G0, P_MASS, P_SENS_ALPHA,
                                     P_SENS_BIAS, P_SENS_FS, P_SENS_SIGMA, P_VREF, P_VS, X_QUAT)
from hexsil.sil.plant.rigid_body import body_force, rotation
from hexsil.sil.plant.rng import gauss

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


@kernel_jit(inline="always")     # into run_with: no call per step
def measure(X, AUX, RNG, P, MIS, wind, R, F, constrained):
    """One step of the sensor: the specific force (acceleration minus gravity) in body axes into
    AUX[A_SF], the filtered output (g) into AUX[A_SENS], its ADC counts into AUX[A_COUNTS].
    constrained: the body is held (a = 0). R and F are scratch."""
    rotation(X[X_QUAT:X_QUAT + 4], R)
    if constrained:
        for a in range(3):
            AUX[A_SF + a] = -R[2, a] * P[P_G]     # a = 0, so f = R^T (0, 0, -g)
    else:
        body_force(X, P, wind, R, F)
        for a in range(3):
            AUX[A_SF + a] = F[a] / P[P_MASS]
    g0 = P[P_G0]
    alpha = P[P_SENS_ALPHA]
    for a in range(3):
        m = P[P_SENS_BIAS + a]
        for b in range(3):
            m += MIS[a, b] * AUX[A_SF + b] / g0
        m += P[P_SENS_SIGMA + a] * gauss(RNG)
        fs = P[P_SENS_FS]
        m = min(max(m, -fs), fs)
        AUX[A_SENS + a] = alpha * AUX[A_SENS + a] + (1.0 - alpha) * m
        AUX[A_COUNTS + a] = adc_counts(AUX[A_SENS + a], P)


@kernel_jit
def adc_counts(accel_g, P):
    """Ratiometric output V = Vs/2 + 0.1 Vs a; the AVR's ADC = floor(V 2^bits / Vref), clamped."""
    v = P[P_VS] * (0.5 + 0.1 * accel_g)
    n = math.floor(v * P[P_ADC_FULL] / P[P_VREF])
    return min(max(n, 0.0), P[P_ADC_FULL] - 1.0)
