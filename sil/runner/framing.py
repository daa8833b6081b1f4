"""What the plant hands the firmware at an exchange and takes back, in the lockstep frame's
blocks (protocol/lockstep.toml): the request's sense block (the ADC counts the AT90CAN128 reads,
the SPI parts' words) from the plant's state, and the reply's out block (the six pulses, the
parts' configuration) into the plant's inputs. Compiled, and used by both of the SIL's loops
(sim.py's Python path and fastloop.py), so each thing is done once and both fly alike."""
from __future__ import annotations

import numpy as np

from hexsil.protocol.generated.lockstep_layout import (OUT_BYTES, OUT_OFFSET, PART_CFG_BYTES, PWM_CHANNELS,
                                                       SENSE_BYTES, SENSE_OFFSET)
from hexsil.sil.plant import gps, kernel as K, parts
from hexsil.sil.plant.jit import kernel_jit

SENSE_ADC, SENSE_IMU, SENSE_BARO, SENSE_PARTS = (SENSE_OFFSET[k] for k in ("adc", "imu", "baro", "parts"))
SENSE_GPS_POS, SENSE_GPS_VEL, SENSE_GPS_EPOCH, SENSE_GPS_ACC, SENSE_GPS_FIX = (
    SENSE_OFFSET[k] for k in ("gps_pos", "gps_vel", "gps_epoch_ms", "gps_acc", "gps_fix"))
OUT_PULSE, OUT_PART_CFG = OUT_OFFSET["pulse"], OUT_OFFSET["part_cfg"]


def buffers() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(sense, out, pwm): a sense block and an out block as byte arrays, and the pulses (u16[6])."""
    return (np.zeros(SENSE_BYTES, dtype=np.uint8), np.zeros(OUT_BYTES, dtype=np.uint8),
            np.zeros(PWM_CHANNELS, dtype=np.uint16))


@kernel_jit
def _put16(buf, at, v):
    buf[at] = v & 0xFF
    buf[at + 1] = (v >> 8) & 0xFF


@kernel_jit
def _put32(buf, at, v):
    _put16(buf, at, v & 0xFFFF)
    _put16(buf, at + 2, (v >> 16) & 0xFFFF)


@kernel_jit
def fill_sense(S, sense):
    """The sense block from the plant S (a KernelState) now: the ADXL335's counts on ADC0-2
    (the other channels 0); on a board with SPI parts, their words and which of them answer
    (sil/plant/parts.py), with a GPS its solution (gps.py; on the paper's board these bytes stay 0)."""
    AUX, P = S.AUX, S.P
    for a in range(3):
        _put16(sense, SENSE_ADC + 2 * a, np.uint16(AUX[K.A_COUNTS + a]))
    if P[K.P_PARTS] != 0.0:
        imu, baro = np.empty(7, np.int64), np.empty(2, np.int64)
        alive = parts.sense(AUX, P, imu, baro)
        for i in range(7):
            _put16(sense, SENSE_IMU + 2 * i, imu[i])
        for i in range(2):
            _put16(sense, SENSE_BARO + 4 * i, baro[i] & 0xFFFF)
            _put16(sense, SENSE_BARO + 4 * i + 2, (baro[i] >> 16) & 0xFFFF)
        _put16(sense, SENSE_PARTS, alive)
        if int(P[K.P_PARTS]) & parts.GPS:
            g = np.empty(13, np.int64)
            gps.sense(AUX, P, g)
            for i in range(3):
                _put32(sense, SENSE_GPS_POS + 4 * i, g[i] & 0xFFFFFFFF)
                _put32(sense, SENSE_GPS_VEL + 4 * i, g[3 + i] & 0xFFFFFFFF)
                _put16(sense, SENSE_GPS_ACC + 2 * i, g[7 + i])
            _put32(sense, SENSE_GPS_EPOCH, g[6])
            for i in range(3):
                sense[SENSE_GPS_FIX + i] = g[10 + i]


@kernel_jit
def take_pulses(out, pwm):
    """The out block's pulses into pwm (0.5 us steps), for the reply's checks."""
    for i in range(PWM_CHANNELS):
        pwm[i] = np.uint16(out[OUT_PULSE + 2 * i]) | (np.uint16(out[OUT_PULSE + 2 * i + 1]) << np.uint16(8))


@kernel_jit
def apply_out(out, pwm, S):
    """A checked reply into the plant S: the pulses to its ESC inputs (us), the parts'
    configuration to their models (from their next sample)."""
    for i in range(PWM_CHANNELS):
        S.inputs[i] = pwm[i] * 0.5
    if S.P[K.P_PARTS] != 0.0:
        parts.configure(S.P, out[OUT_PART_CFG:OUT_PART_CFG + PART_CFG_BYTES], False)


assert PART_CFG_BYTES == OUT_BYTES - OUT_PART_CFG
