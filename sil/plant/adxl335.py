"""The ADXL335, its constants and axis errors (Python, for the plant's set-up) and its model
(compiled, a sub-step of sil/plant/kernel.py run_with): the true specific force in body axes,
through the mounting (which way up the part sits), the misalignment and scale errors, bias and
white noise, clipped at full scale, the RC filter; then the output stage and the AVR's ADC
(adc_counts): 0 g at Vs/2, 0.1 Vs per g, ADC = floor(V 2^bits / Vref), with the faults that act
on the reading (SIM_ACC1_RND, SIM_ACC1_STUCK) in `output`, so the counts the kernel leaves in
AUX[A_COUNTS] are what every loop hands the firmware."""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.airframe import Adxl335
from hexsil.sil.plant.ground import impact, in_stroke
from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_COUNTS, MOUNT_MAST, P_MOUNT, A_SENS, A_SF, A_STUCK, P_ADC_FULL, P_G, P_G0, P_MASS,
                                     P_READ_SIGMA, P_SENS_ALPHA, P_SENS_BIAS, P_SENS_FS, P_SENS_SIGMA,
                                     P_STUCK_MASK, P_VREF, P_VS, RNG_READ, RNG_SENSOR, X_QUAT)
from hexsil.sil.plant.rigid_body import body_force, rotation
from hexsil.sil.plant.rng import gauss

STANDARD_G = 9.80665  # the sensor's "g"


def misalignment_matrix(cfg: Adxl335, scale_error: tuple[float, float, float],
                        extra_scale: tuple[float, float, float]) -> np.ndarray:
    """Sensor axes = diag(scale) @ Rot(misalignment)^T @ mounting, applied to body-axis specific
    force. scale = (the airframe's scale + scale_error, the world's draw) * (1 + extra_scale, the
    SIM_ACC1_SCAL_* faults); mounting = diag(cfg.axis_signs) (which way up the part sits)."""
    r, p, y = (math.radians(a) for a in cfg.misalignment_deg)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rot = np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])
    scale = (np.array(cfg.scale) + np.array(scale_error)) * (1.0 + np.array(extra_scale))
    return (np.diag(scale) @ rot.T) * np.array(cfg.axis_signs)     # column b times body axis b's sign


@kernel_jit(inline="always")     # into run_with: no call per step
def measure(X, AUX, RNG, P, POS, MIS, wind, R, F, constrained):
    """One step of the sensor: the specific force (acceleration minus gravity) in body axes into
    AUX[A_SF], the filtered output (g) into AUX[A_SENS], its ADC counts into AUX[A_COUNTS].
    The force is rigid_body.body_force, the one the translation integrates (POS: the rotor
    positions its rotor drag needs). constrained: the body is held (a = 0, but for a touchdown's
    pulse, ground.impact: upward, on top of gravity; felt on through a hop, ground.in_stroke).
    R and F are scratch."""
    rotation(X[X_QUAT:X_QUAT + 4], R)
    held = constrained
    if not constrained:
        body_force(X, P, POS, wind, R, F)         # the rigid body's own force, rotor drag's rotation share too
        held = in_stroke(AUX, P, R, F)            # a hop off the ground within a touchdown's stroke
    if held:
        up = P[P_G] + impact(AUX, P)              # a touchdown's stop, felt over the gear's stroke
        for a in range(3):
            AUX[A_SF + a] = -R[2, a] * up         # a = 0 (or the stop's, upward), so f = R^T (0, 0, -(g + a))
    elif int(P[P_MOUNT]) == MOUNT_MAST:
        # the mast takes the horizontal force (a contact force: felt): only world z's is left
        fz = R[2, 0] * F[0] + R[2, 1] * F[1] + R[2, 2] * F[2]
        for a in range(3):
            AUX[A_SF + a] = R[2, a] * fz / P[P_MASS]
    else:
        for a in range(3):
            AUX[A_SF + a] = F[a] / P[P_MASS]
    g0 = P[P_G0]
    alpha = P[P_SENS_ALPHA]
    for a in range(3):
        m = P[P_SENS_BIAS + a]
        for b in range(3):
            m += MIS[a, b] * AUX[A_SF + b] / g0
        m += P[P_SENS_SIGMA + a] * gauss(RNG, RNG_SENSOR)
        fs = P[P_SENS_FS]
        m = min(max(m, -fs), fs)
        AUX[A_SENS + a] = alpha * AUX[A_SENS + a] + (1.0 - alpha) * m
    output(AUX, RNG, P)


@kernel_jit
def output(AUX, RNG, P):
    """The ADC counts of the filtered output into AUX[A_COUNTS]: with SIM_ACC1_RND's white noise
    on each reading (its own stream, RNG_READ; the firmware samples one step's counts per read,
    so the rms per read holds) and SIM_ACC1_STUCK's held axes: an axis whose bit is set holds
    the first reading after the bit was set (AUX[A_STUCK]), until the bit is cleared."""
    mask = int(P[P_STUCK_MASK])
    for a in range(3):
        g = AUX[A_SENS + a]
        if P[P_READ_SIGMA] > 0.0:
            g += P[P_READ_SIGMA] * gauss(RNG, RNG_READ)
        n = adc_counts(g, P)
        if (mask >> a) & 1:
            if AUX[A_STUCK + a] < 0.0:
                AUX[A_STUCK + a] = n
            n = AUX[A_STUCK + a]
        else:
            AUX[A_STUCK + a] = -1.0
        AUX[A_COUNTS + a] = n


@kernel_jit
def adc_counts(accel_g, P):
    """Ratiometric output V = Vs/2 + 0.1 Vs a; the AVR's ADC = floor(V 2^bits / Vref), clamped."""
    v = P[P_VS] * (0.5 + 0.1 * accel_g)
    n = math.floor(v * P[P_ADC_FULL] / P[P_VREF])
    return min(max(n, 0.0), P[P_ADC_FULL] - 1.0)
