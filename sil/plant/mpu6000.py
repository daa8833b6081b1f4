"""The MPU-6000 (gyro and accelerometer), from InvenSense's PS-MPU-6000A-00 rev. 3.4 (product
specification) and RM-MPU-6000A-00 rev. 4.2 (register map); figures in sil/airframe/board_parts.toml.

What the model does, at the plant's 2 kHz steps (parts.step calls `sample` after the ADXL335's
sub-step has left the specific force in AUX[A_SF]):
- Input: body rates X[X_RATE] and specific force AUX[A_SF], through `axis_matrix` (the board's
  mounting, axis_signs; the sensitivity error, PS sec. 6.1/6.2 "sensitivity scale factor tolerance";
  cross-axis sensitivity), plus the zero-rate / zero-g offset and its linear drift with the board
  temperature from 25 degC, plus white noise of the datasheet's density.
- The internal clocks (RM sec. 4.2, register 25): the gyro's output rate is 1 kHz with the DLPF on
  (DLPF_CFG 1-6) and 8 kHz with it off (0, 7); the accelerometer's is always 1 kHz. An internal
  sample falls at every whole period of the board's time; the plant's step (0.5 ms) holds its
  input, so in 8 kHz mode the four internal samples of a step see the same input and the filter's
  four updates are one of alpha^4 (exact for a first-order section with a held input), its noise
  drawn once at the step's rate (its density kept up to the step's Nyquist, 1 kHz).
- The DLPF (RM sec. 4.3, register 26, CONFIG): the table gives a -3 dB bandwidth and a delay per
  setting, not a structure. Modelled as a first-order low-pass at the table's bandwidth followed
  by a pure delay of whole internal samples (`dlpf_delay_samples`: what the first-order section's
  own group delay, 1 / (2 pi f), leaves short of the table's, rounded: 0 or 1 sample). Why: it
  meets the bandwidth exactly and the delay within half a sample for DLPF_CFG 0-4 (the settings
  a flight controller uses: ArduPilot's APM 2.x drivers chose 20-42 Hz); at 10 and 5 Hz a
  first-order section's own delay (15.9, 31.8 ms) exceeds the table's (13.4, 18.6 ms), which no
  well-damped low-order filter at those bandwidths can meet; there the model is slower than the part.
- The sample rate (register 25): the data registers take a new sample every 1 + SMPLRT_DIV gyro
  output periods; the value latched is the filter's at the plant step in which that period fell
  (up to one step, 0.5 ms, early in 8 kHz mode), accelerometer values repeating in 8 kHz mode as
  the register map says. PWR_MGMT_1's SLEEP (bit 6, set at power-on) holds the registers.
- Output: two's complement counts, round(value * LSB), saturating at the int16 range (the full
  scale: +-250 deg/s is 32,750 LSB); TEMP_OUT = round((T - 36.53) * 340) (RM sec. 4.18).
"""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_BOARD_T, A_MPU_A, A_MPU_APREV, A_MPU_G, A_MPU_GPREV, A_MPU_REG, A_SF,
                                     P_DT_NS, P_G0, P_MPU_ABW, P_MPU_ADLY, P_MPU_ALSB, P_MPU_AM, P_MPU_AND,
                                     P_MPU_AOFF, P_MPU_ATC, P_MPU_GBW, P_MPU_GDLY, P_MPU_GLSB, P_MPU_GM,
                                     P_MPU_GND, P_MPU_GOFF, P_MPU_GTC, P_MPU_SEL, P_MPU_TLSB, P_MPU_TZERO,
                                     P_PART_CFG, RNG_ACCEL, RNG_GYRO, X_RATE)
from hexsil.sil.plant.rng import gauss

RAD_TO_DEG = 180.0 / math.pi
SLOW_NS = 1_000_000       # 1 kHz: the accelerometer, and the gyro with the DLPF on
FAST_NS = 125_000         # 8 kHz: the gyro with the DLPF off (DLPF_CFG 0 or 7)
SLEEP = 0x40              # PWR_MGMT_1 bit 6
# P_MPU_SEL: what configure() derives from the part's registers (PART_CFG)
SEL_GLSB, SEL_ALSB, SEL_GALPHA, SEL_AALPHA, SEL_GDLY, SEL_ADLY, SEL_DIV, SEL_DLPF = range(8)


def axis_matrix(axis_signs, sensitivity_error=(0.0, 0.0, 0.0), cross_axis=(0.0,) * 6) -> np.ndarray:
    """Body axes -> the part's: diag(1 + sensitivity error) (I + C) diag(axis_signs), C the
    cross-axis couplings off the diagonal, in the order xy, xz, yx, yz, zx, zy."""
    c = np.eye(3)
    for (a, b), v in zip(((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)), cross_axis):
        c[a, b] = v
    return np.diag(1.0 + np.asarray(sensitivity_error)) @ c @ np.diag(np.asarray(axis_signs, dtype=float))


def dlpf_delay_samples(bandwidth_hz: float, delay_s: float, period_s: float) -> int:
    """The pure delay, in whole samples of period_s, that a first-order section at bandwidth_hz
    lacks of the table's delay (0 where its own is already as long or longer)."""
    n = round((delay_s - 1.0 / (2.0 * math.pi * bandwidth_hz)) / period_s)
    return max(int(n), 0)


def gyro_period_ns(dlpf: int) -> int:
    return FAST_NS if dlpf in (0, 7) else SLOW_NS


@kernel_jit
def configure(P):
    """P_MPU_SEL from the registers in P_PART_CFG (SMPLRT_DIV, CONFIG, GYRO_CONFIG, ACCEL_CONFIG):
    the LSB sizes, the DLPF's poles and delays, the sample-rate divider."""
    dlpf = int(P[P_PART_CFG + 1]) & 7
    P[P_MPU_SEL + SEL_GLSB] = P[P_MPU_GLSB + ((int(P[P_PART_CFG + 2]) >> 3) & 3)]
    P[P_MPU_SEL + SEL_ALSB] = P[P_MPU_ALSB + ((int(P[P_PART_CFG + 3]) >> 3) & 3)]
    gp = (FAST_NS if dlpf == 0 or dlpf == 7 else SLOW_NS) * 1e-9
    P[P_MPU_SEL + SEL_GALPHA] = math.exp(-2.0 * math.pi * P[P_MPU_GBW + dlpf] * gp)
    P[P_MPU_SEL + SEL_AALPHA] = math.exp(-2.0 * math.pi * P[P_MPU_ABW + dlpf] * SLOW_NS * 1e-9)
    P[P_MPU_SEL + SEL_GDLY] = P[P_MPU_GDLY + dlpf]
    P[P_MPU_SEL + SEL_ADLY] = P[P_MPU_ADLY + dlpf]
    P[P_MPU_SEL + SEL_DIV] = 1.0 + P[P_PART_CFG + 0]
    P[P_MPU_SEL + SEL_DLPF] = dlpf


@kernel_jit
def _count(v, lsb):
    return min(max(round(v * lsb), -32768.0), 32767.0)


@kernel_jit(inline="always")
def sample(k, X, AUX, RNG, P):
    """The part at the end of step k (board time k dt): its filters' internal samples in that
    step, and the data registers latched if a sample-rate period fell in it (and it is awake)."""
    dt_ns = int(P[P_DT_NS])
    t, t0 = k * dt_ns, (k - 1) * dt_ns
    dlpf = int(P[P_MPU_SEL + SEL_DLPF])
    gp = FAST_NS if dlpf == 0 or dlpf == 7 else SLOW_NS
    tb = AUX[A_BOARD_T] - 25.0
    n = t // gp - t0 // gp                                      # gyro internal samples in this step
    if n > 0:
        alpha = P[P_MPU_SEL + SEL_GALPHA] ** n
        sigma = P[P_MPU_GND] * math.sqrt(0.5e9 / (n * gp))     # white, of the density, at the update rate
        for a in range(3):
            x = P[P_MPU_GOFF + a] + P[P_MPU_GTC + a] * tb + sigma * gauss(RNG, RNG_GYRO)
            for b in range(3):
                x += P[P_MPU_GM + 3 * a + b] * X[X_RATE + b] * RAD_TO_DEG
            AUX[A_MPU_GPREV + a] = AUX[A_MPU_G + a]
            AUX[A_MPU_G + a] = alpha * AUX[A_MPU_G + a] + (1.0 - alpha) * x
    if t // SLOW_NS != t0 // SLOW_NS:                           # the accelerometer's 1 kHz sample
        alpha = P[P_MPU_SEL + SEL_AALPHA]
        sigma = P[P_MPU_AND] * math.sqrt(0.5e9 / SLOW_NS)
        g0 = P[P_G0]
        for a in range(3):
            x = P[P_MPU_AOFF + a] + P[P_MPU_ATC + a] * tb + sigma * gauss(RNG, RNG_ACCEL)
            for b in range(3):
                x += P[P_MPU_AM + 3 * a + b] * AUX[A_SF + b] / g0
            AUX[A_MPU_APREV + a] = AUX[A_MPU_A + a]
            AUX[A_MPU_A + a] = alpha * AUX[A_MPU_A + a] + (1.0 - alpha) * x
    div = int(P[P_MPU_SEL + SEL_DIV])
    if (t // gp) // div != (t0 // gp) // div and not (int(P[P_PART_CFG + 4]) & SLEEP):
        glsb, alsb = P[P_MPU_SEL + SEL_GLSB], P[P_MPU_SEL + SEL_ALSB]
        g = A_MPU_GPREV if P[P_MPU_SEL + SEL_GDLY] > 0.0 else A_MPU_G
        acc = A_MPU_APREV if P[P_MPU_SEL + SEL_ADLY] > 0.0 else A_MPU_A
        for a in range(3):
            AUX[A_MPU_REG + a] = _count(AUX[acc + a], alsb)
            AUX[A_MPU_REG + 4 + a] = _count(AUX[g + a], glsb)
        AUX[A_MPU_REG + 3] = _count(AUX[A_BOARD_T] - P[P_MPU_TZERO], P[P_MPU_TLSB])
