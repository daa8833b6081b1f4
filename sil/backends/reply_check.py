"""What a firmware reply may say, checked on every exchange by every backend and by the
compiled loop (one jitted function serves both), so a firmware that breaks the lockstep
contract is stopped and named, never trusted: a wake time of 2^50 would freeze the run.

A reply is valid when
  - its wake time is after the request's time and at most MAX_WAKE_AHEAD_US later (the
    firmware's control tick is 2.5 ms; a second is far beyond any honest wait);
  - every pulse is at most one 400 Hz frame (2,500 us = 5,000 half-us; 0 = no pulse);
  - it sent no more bytes than the plant offered room for.
The transports check the framing (magic, version, type, sequence, time echo) themselves.
"""
from __future__ import annotations

import numpy as np
from numba import njit

MAX_WAKE_AHEAD_US = 1_000_000
MAX_PULSE_HALFUS = 5000
OK, BAD_WAKE, BAD_PULSE, BAD_SIZE = 0, 1, 2, 3


@njit(cache=True)
def reply_fault(time_us, wake_us, pwm, n_tx, tx_max):
    """0 if the reply is valid, else the code of the first field that is not (uint64 times)."""
    if wake_us <= time_us or wake_us - time_us > MAX_WAKE_AHEAD_US:
        return BAD_WAKE
    for i in range(6):
        if pwm[i] > MAX_PULSE_HALFUS:
            return BAD_PULSE
    if n_tx > tx_max:
        return BAD_SIZE
    return OK


def check_reply(time_us: int, wake_us: int, pwm, n_tx: int, tx_max: int) -> str | None:
    """None if valid, else what is wrong, naming the field, its value and the allowed range."""
    pwm = np.asarray(pwm, dtype=np.uint16) if not isinstance(pwm, np.ndarray) else pwm
    code = reply_fault(np.uint64(time_us), np.uint64(wake_us), pwm, np.uint16(n_tx), np.uint16(tx_max))
    return describe(code, time_us, wake_us, pwm, n_tx, tx_max)


def describe(code: int, time_us: int, wake_us: int, pwm, n_tx: int, tx_max: int) -> str | None:
    if code == OK:
        return None
    if code == BAD_WAKE:
        return (f"firmware broke protocol: wake_us = {wake_us} at time_us = {time_us}; "
                f"want ({time_us}, {time_us + MAX_WAKE_AHEAD_US}]")
    if code == BAD_PULSE:
        bad = next(i for i in range(6) if pwm[i] > MAX_PULSE_HALFUS)
        return (f"firmware broke protocol: pulse_halfus[{bad}] = {int(pwm[bad])}; "
                f"want 0..{MAX_PULSE_HALFUS} (one 400 Hz frame)")
    return f"firmware broke protocol: n_tx = {n_tx}; want 0..{tx_max}"
