"""The MS5611-01BA03 barometer, from MEAS's datasheet DA5611-01BA03_011 and application note AN520
(the PROM's CRC-4); figures in sil/airframe/board_parts.toml.

- `compensate(D1, D2, C)`: the datasheet's "Pressure and temperature calculation" flow chart and
  its "Second order temperature compensation" (below 20 degC, and again below -15 degC), in
  integers as the flow chart gives them (C's signed division, truncating toward zero; 64-bit
  products). The tests check it against the datasheet's worked example. Python only: the
  firmware's driver is the other user of these equations.
- `raw` (compiled): the D1, D2 a conversion would return for a true pressure and temperature:
  the flow chart inverted in floating point (the second order included: a quadratic in dT below
  20 degC), plus the OSR's RMS noise ("Technical data": resolution RMS, taken as white noise
  per conversion, turned into counts through the compensation's slopes), rounded and clipped to
  the 24-bit ADC. Its quantisation (a count is ~0.0002 mbar) is far below every OSR's noise.
- `prom_words(C, serial)` and `crc4` (AN520): the eight 16-bit PROM words: word 0 the factory's
  (0 here), words 1-6 C1..C6, word 7 a serial byte and the CRC-4 in its low nibble.
- The pressure: the standard atmosphere's troposphere (ICAO: T0 288.15 K, lapse 6.5 K/km, exponent
  g M / (R L) = 5.25588) at the craft's height above mean sea level (home altitude - z), from QNH.
"""
from __future__ import annotations

import math

from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_BARO_D, A_BOARD_T, P_MS_C, P_MS_POFF, P_MS_PSIG, P_MS_TOFF, P_MS_TSIG,
                                     P_HOME_ALT, P_PART_CFG, P_QNH, RNG_BARO, X_POS)
from hexsil.sil.plant.rng import gauss

OSRS = (256, 512, 1024, 2048, 4096)
NO_COMMAND = 0xFF          # part_cfg[5] / [6] before the first D1 / D2 command: the model uses OSR 4096
ADC_MAX = (1 << 24) - 1
ISA_LAPSE_PER_M = 0.0065 / 288.15
ISA_EXPONENT = 5.25588


def _div(a: int, b: int) -> int:
    """C's integer division: truncating toward zero."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b > 0) else -q


def compensate(d1: int, d2: int, c: tuple[int, ...]) -> tuple[int, int]:
    """(TEMP in 0.01 degC, P in 0.01 mbar) from the raw D1, D2 and C1..C6 (c[0] is C1), first and
    second order, as the datasheet's flow chart."""
    c1, c2, c3, c4, c5, c6 = c
    dt = d2 - c5 * 2 ** 8
    temp = 2000 + _div(dt * c6, 2 ** 23)
    off = c2 * 2 ** 16 + _div(c4 * dt, 2 ** 7)
    sens = c1 * 2 ** 15 + _div(c3 * dt, 2 ** 8)
    if temp < 2000:                                    # second order, below 20 degC
        t2 = _div(dt * dt, 2 ** 31)
        off2 = _div(5 * (temp - 2000) ** 2, 2)
        sens2 = _div(5 * (temp - 2000) ** 2, 4)
        if temp < -1500:                               # ...and below -15 degC
            off2 += 7 * (temp + 1500) ** 2
            sens2 += _div(11 * (temp + 1500) ** 2, 2)
        temp -= t2
        off -= off2
        sens -= sens2
    p = _div(_div(d1 * sens, 2 ** 21) - off, 2 ** 15)
    return temp, p


def crc4(words) -> int:
    """AN520's CRC-4 of the eight PROM words, the low byte of word 7 taken as 0 (it holds the CRC)."""
    w = [int(x) & 0xFFFF for x in words]
    w[7] &= 0xFF00
    rem = 0
    for cnt in range(16):
        rem ^= (w[cnt >> 1] & 0x00FF) if cnt % 2 else (w[cnt >> 1] >> 8)
        for _ in range(8):
            rem = ((rem << 1) ^ 0x3000) if rem & 0x8000 else (rem << 1)
            rem &= 0xFFFF
    return (rem >> 12) & 0xF


def prom_words(c, serial: int = 0) -> tuple[int, ...]:
    """The PROM as the part holds it: word 0 (factory: 0), C1..C6, word 7 = serial << 8 | CRC-4."""
    if not all(0 <= int(v) <= 0xFFFF for v in c) or len(c) != 6 or not 0 <= serial <= 0xFF:
        raise ValueError(f"PROM coefficients {tuple(c)} / serial {serial}: out of the 16-bit words")
    w = [0, *(int(v) for v in c), (serial & 0xFF) << 8]
    w[7] |= crc4(w)
    return tuple(w)


@kernel_jit
def pressure_pa(X, P):
    """The standard atmosphere's pressure at the craft's height above mean sea level."""
    h = P[P_HOME_ALT] - X[X_POS + 2]
    return P[P_QNH] * (1.0 - ISA_LAPSE_PER_M * h) ** ISA_EXPONENT


@kernel_jit
def _osr(code):
    c = int(code)
    return 4 if c > 4 else c


@kernel_jit(inline="always")
def raw(X, AUX, RNG, P):
    """AUX[A_BARO_D]: the D1, D2 a conversion begun now would return, at part_cfg's OSRs."""
    c1, c2, c3, c4, c5, c6 = (P[P_MS_C], P[P_MS_C + 1], P[P_MS_C + 2], P[P_MS_C + 3], P[P_MS_C + 4],
                              P[P_MS_C + 5])
    target_t = 100.0 * (AUX[A_BOARD_T] + P[P_MS_TOFF])           # 0.01 degC
    target_p = pressure_pa(X, P) + P[P_MS_POFF]                  # Pa = 0.01 mbar
    kt = c6 / 8388608.0                                          # TEMP per count of dT
    if target_t >= 2000.0:
        dt = (target_t - 2000.0) / kt
    else:                                                        # TEMP - dT^2 / 2^31 = target
        dt = (kt - math.sqrt(kt * kt - 4.0 * (target_t - 2000.0) / 2147483648.0)) * 1073741824.0
    temp = 2000.0 + dt * kt
    off = c2 * 65536.0 + c4 * dt / 128.0
    sens = c1 * 32768.0 + c3 * dt / 256.0
    if temp < 2000.0:
        off -= 2.5 * (temp - 2000.0) ** 2
        sens -= 1.25 * (temp - 2000.0) ** 2
        if temp < -1500.0:
            off -= 7.0 * (temp + 1500.0) ** 2
            sens -= 5.5 * (temp + 1500.0) ** 2
    d1 = (target_p * 32768.0 + off) * 2097152.0 / sens
    d1 += P[P_MS_PSIG + _osr(P[P_PART_CFG + 5])] * 68719476736.0 / sens * gauss(RNG, RNG_BARO)
    d2 = dt + c5 * 256.0 + P[P_MS_TSIG + _osr(P[P_PART_CFG + 6])] * 100.0 / kt * gauss(RNG, RNG_BARO)
    AUX[A_BARO_D] = min(max(round(d1), 0.0), ADC_MAX)
    AUX[A_BARO_D + 1] = min(max(round(d2), 0.0), ADC_MAX)
