"""The SIL's inner loop compiled: physics steps and firmware exchanges with no Python between
them, up to the next event that needs Python (the scripted ground station, a truth sample,
the pty, the end). It does exactly what `Sim.run`'s loop does, in the same order, so a flight
is bit-identical with or without it (tests/test_sil_determinism.py).

The firmware is called through a C function pointer with the lockstep step's signature:
    uint64 step(uint64 t_us, const uint16 adc[8], const uint8 *rx, uint16 n_rx,
                uint16 pwm[6], uint8 *tx, uint16 tx_max, uint16 *n_tx)   -> wake_us
`fw_step` of the in-process library is one.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from hexsil.sil.plant import kernel as K
from hexsil.sil.backends.reply_check import reply_fault

STOPPED_AT_BOUNDARY, DOWNLINK_FULL, FIRMWARE_FAILED, FIRMWARE_BROKE_PROTOCOL = 0, 1, 2, 3
STEP_FAILED = np.uint64(0xFFFFFFFFFFFFFFFF)


def make_fast_loop(step_fn):
    """Compile a loop around one C step function (a ctypes function with argtypes set)."""

    @njit(cache=False)
    def fast_loop(stop_ns, dt_ns, X, ESC, AUX, STEP, RNG, P, POS, SPIN, CU, CR, MIS, inputs,
                  wake_ns, up_t, up_b, up_pos, adc, rx, pwm, tx, ntx, down_t, down_b, down_n, exchanges, fault):
        K4, R, V = K.workspace()
        while True:
            t = STEP[0] * dt_ns
            nxt = min(wake_ns[0], stop_ns)
            steps = max(1, -(-(nxt - t) // dt_ns))
            K.run_with(steps, X, ESC, AUX, STEP, RNG, P, POS, SPIN, CU, CR, MIS, inputs, K4, R, V)
            t = STEP[0] * dt_ns
            if t >= stop_ns:
                return STOPPED_AT_BOUNDARY            # Python handles this iteration
            if t >= wake_ns[0]:
                n = 0
                while up_pos[0] < up_t.shape[0] and up_t[up_pos[0]] <= t and n < 1024:
                    rx[n] = up_b[up_pos[0]]
                    n += 1
                    up_pos[0] += 1
                for a in range(3):
                    adc[a] = np.uint16(AUX[K.A_COUNTS + a])
                w = step_fn(np.uint64(t // 1000), adc.ctypes.data, rx.ctypes.data, np.uint16(n),
                            pwm.ctypes.data, tx.ctypes.data, np.uint16(1024), ntx.ctypes.data)
                if w == STEP_FAILED:
                    return FIRMWARE_FAILED             # died, hung or broke protocol: Python reports it
                f = reply_fault(np.uint64(t // 1000), w, pwm, ntx[0], np.uint16(1024))
                if f != 0:                             # never trust it: Python names the field
                    fault[0], fault[1], fault[2] = f, np.uint64(t // 1000), w
                    return FIRMWARE_BROKE_PROTOCOL
                for i in range(6):
                    inputs[i] = pwm[i] * 0.5
                P[K.P_DIRECT_RPM] = 0.0
                m = int(ntx[0])
                for j in range(m):
                    down_t[down_n[0] + j] = t
                    down_b[down_n[0] + j] = tx[j]
                down_n[0] += m
                wake_ns[0] = np.int64(w) * 1000
                exchanges[0] += 1
                if down_n[0] > down_t.shape[0] - 1100:
                    return DOWNLINK_FULL

    return fast_loop
