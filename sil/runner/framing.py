"""What the plant hands the firmware at an exchange and takes back, in the lockstep frame's
blocks (protocol/lockstep.toml): the request's sense block (the ADC counts the AT90CAN128 reads,
the SPI parts' words) from the plant's state, and the reply's out block (the six pulses, the
parts' configuration) into the plant's inputs. Compiled, and used by both of the SIL's loops
(sim.py's Python path and fastloop.py), so each thing is done once and both fly alike."""
from __future__ import annotations

import numpy as np

from hexsil.protocol.generated.lockstep_layout import (OUT_BYTES, OUT_OFFSET, PART_CFG_BYTES, PWM_CHANNELS,
                                                       SENSE_BYTES, SENSE_OFFSET)
from hexsil.sil.plant import kernel as K
from hexsil.sil.plant.jit import kernel_jit

SENSE_ADC = SENSE_OFFSET["adc"]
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
def fill_sense(S, sense):
    """The sense block from the plant S (a KernelState) now: the ADXL335's counts on ADC0-2
    (the other channels 0)."""
    AUX = S.AUX
    for a in range(3):
        _put16(sense, SENSE_ADC + 2 * a, np.uint16(AUX[K.A_COUNTS + a]))


@kernel_jit
def take_pulses(out, pwm):
    """The out block's pulses into pwm (0.5 us steps), for the reply's checks."""
    for i in range(PWM_CHANNELS):
        pwm[i] = np.uint16(out[OUT_PULSE + 2 * i]) | (np.uint16(out[OUT_PULSE + 2 * i + 1]) << np.uint16(8))


@kernel_jit
def apply_out(out, pwm, inputs):
    """A checked reply into the plant: the pulses to its ESC inputs (us)."""
    for i in range(PWM_CHANNELS):
        inputs[i] = pwm[i] * 0.5


assert PART_CFG_BYTES == OUT_BYTES - OUT_PART_CFG
