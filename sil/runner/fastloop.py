"""The SIL's inner loop compiled: physics steps and firmware exchanges with no Python between
them, up to the next event that needs Python (the scripted ground station, a truth sample,
the pty, the end). It does exactly what `Sim.run`'s loop does, in the same order, so a flight
is bit-identical with or without it (tests/sil/test_sil_determinism.py).

The firmware is called through a C function pointer with the lockstep step's signature,
declared once in hexsil.sil.backends.bindings (STEP_ARGTYPES): a backend's `c_step`, the
in-process library's `fw_step` or the plant-side library's `shm_step`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from hexsil.sil.plant import kernel as K
from hexsil.sil.backends.reply_check import reply_fault
from hexsil.sil.runner.framing import apply_out, fill_sense, take_pulses

# what the loop returns
STOPPED_AT_BOUNDARY, DOWNLINK_FULL, FIRMWARE_FAILED, FIRMWARE_BROKE_PROTOCOL = 0, 1, 2, 3
STEP_FAILED = np.uint64(0xFFFFFFFFFFFFFFFF)      # what a step function returns when the firmware failed

# the buffers it works in (sil/runner/sim.py _FastBuffers allocates them with these sizes)
RX_MAX = 1024            # uplink bytes handed to the firmware at one exchange
TX_MAX = 1024            # bytes the firmware may send at one exchange (the step's tx_max)
DOWNLINK_CAP = 65536     # downlink bytes (and their times) kept until Python takes them
DOWNLINK_MARGIN = 1100   # room left below which the loop returns DOWNLINK_FULL: one more exchange fits
assert DOWNLINK_MARGIN >= TX_MAX and DOWNLINK_CAP > DOWNLINK_MARGIN


def make_fast_loop(step_fn):
    """Compile a loop around one C step function (a ctypes function with argtypes set).
    It takes the plant as one handle, `Plant.kernel_state` (sil/plant/kernel.py KernelState)."""

    @njit(cache=False)
    def fast_loop(stop_ns, dt_ns, S, wake_ns, up_t, up_b, up_pos, sense, rx, out, pwm, tx, ntx, down_t, down_b,
                  down_n, exchanges, fault):
        W = K.workspace()
        STEP, AUX, MODE, inputs = S.STEP, S.AUX, S.MODE, S.inputs
        while True:
            t = STEP[0] * dt_ns
            nxt = min(wake_ns[0], stop_ns)
            steps = max(1, -(-(nxt - t) // dt_ns))
            K.run_with(steps, S, W)
            t = STEP[0] * dt_ns
            if t >= stop_ns:
                return STOPPED_AT_BOUNDARY            # Python handles this iteration
            if t >= wake_ns[0]:
                n = 0
                while up_pos[0] < up_t.shape[0] and up_t[up_pos[0]] <= t and n < RX_MAX:
                    rx[n] = up_b[up_pos[0]]
                    n += 1
                    up_pos[0] += 1
                fill_sense(S, sense)
                w = step_fn(np.uint64(t // 1000), sense.ctypes.data, rx.ctypes.data, np.uint16(n),
                            out.ctypes.data, tx.ctypes.data, np.uint16(TX_MAX), ntx.ctypes.data)
                if w == STEP_FAILED:
                    return FIRMWARE_FAILED             # died, hung or broke protocol: Python reports it
                take_pulses(out, pwm)
                f = reply_fault(np.uint64(t // 1000), w, pwm, ntx[0], np.uint16(TX_MAX))
                if f != 0:                             # never trust it: Python names the field
                    fault[0], fault[1], fault[2] = f, np.uint64(t // 1000), w
                    return FIRMWARE_BROKE_PROTOCOL
                apply_out(out, pwm, S)
                MODE[0] = K.INPUT_PULSES
                m = int(ntx[0])
                for j in range(m):
                    down_t[down_n[0] + j] = t
                    down_b[down_n[0] + j] = tx[j]
                down_n[0] += m
                wake_ns[0] = np.int64(w) * 1000
                exchanges[0] += 1
                if down_n[0] > down_t.shape[0] - DOWNLINK_MARGIN:
                    return DOWNLINK_FULL

    return fast_loop
