"""The mount and the ground, compiled (a sub-step of sil/plant/kernel.py run_with), after each
RK4 step: a mounted body (seat, rigs) does not translate; a free one that reaches the ground
(z >= 0, NED) stops there, inelastic, with friction and skids that hold it level, and counts
the touchdown and its speed."""
from __future__ import annotations

import math

from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_ON_GROUND, A_TOUCH_COUNT, A_TOUCH_SPEED, MOUNT_FREE, P_MOUNT, X_POS,
                                     X_QUAT, X_RATE, X_VEL)


@kernel_jit
def _level_keep_yaw(q):
    yaw = math.atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]))
    q[0] = math.cos(0.5 * yaw); q[1] = 0.0; q[2] = 0.0; q[3] = math.sin(0.5 * yaw)


@kernel_jit(inline="always")     # into run_with: no call per step
def constrain(X, AUX, P):
    """Apply the mount or the ground to X; True when the body is held (mounted or resting),
    so its acceleration is zero."""
    mount = int(P[P_MOUNT])
    constrained = mount != MOUNT_FREE
    if mount != MOUNT_FREE:
        for a in range(3):
            X[X_VEL + a] = 0.0
    elif X[X_POS + 2] >= 0.0 and (X[X_VEL + 2] >= 0.0 or AUX[A_ON_GROUND] != 0.0):
        # ground contact: inelastic, with friction and skids that hold it level
        if AUX[A_ON_GROUND] == 0.0:
            AUX[A_TOUCH_SPEED] = X[X_VEL + 2]
            AUX[A_TOUCH_COUNT] += 1.0
        AUX[A_ON_GROUND] = 1.0
        X[X_POS + 2] = 0.0
        for a in range(3):
            X[X_VEL + a] = 0.0
            X[X_RATE + a] = 0.0
        _level_keep_yaw(X[X_QUAT:X_QUAT + 4])
        constrained = True
    else:
        AUX[A_ON_GROUND] = 0.0
    return constrained
