"""The mount and the ground, compiled (a sub-step of sil/plant/kernel.py run_with), after each
RK4 step: a mounted body (seat, rigs) does not translate; a free one (or one on the mast, which
slides up and down only) that reaches the ground
(z >= 0, NED) stops there, inelastic, and counts the touchdown and its speed. A gentle one
(slower than the airframe's [landing] crash speed, less tilted than its tip angle) stands on
its skids, which hold it level; any other is a crash: the craft lies where and as it fell,
still, for the rest of the run, whatever its motors do.

The stop is felt, not flown: the motion still stops in that one step, but the landing gear's
stroke s (the airframe's [landing] gear_stroke_m: the legs flex, the ground gives) sets what
the ADXL335 feels: at a touchdown at v (down) a constant upward deceleration a = v^2 / (2 s)
for t = 2 s / v, on top of gravity, along world up (`impact`, which adxl335.measure takes each
held step). A gentle touchdown and a crash alike, each touchdown its own pulse. Stopped in one
step at thrust ~ weight, the craft can hop off the ground within the stroke's time: the gear
would still be pushing, so the pulse is felt on (`in_stroke`) until thrust alone lifts more
than g + a (a real lift-off: the gear lets go), and a touchdown within a stronger pulse is part
of it."""
from __future__ import annotations

import math

from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (HOP_M, A_AIR_TOP, A_CRASH_POSE, A_CRASHED, A_IMPACT_ACC, A_IMPACT_LEFT,
                                     A_ON_GROUND, A_TOUCH_COUNT, A_TOUCH_FIRST, A_TOUCH_SPEED, A_TOUCH_WORST,
                                     MOUNT_FREE, MOUNT_MAST, P_CRASH_SPEED, P_DT, P_G, P_GEAR_STROKE, P_MASS, P_MOUNT,
                                     P_TIP_COS, X_POS, X_QUAT, X_RATE, X_VEL)


@kernel_jit
def _level_keep_yaw(q):
    yaw = math.atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]))
    q[0] = math.cos(0.5 * yaw); q[1] = 0.0; q[2] = 0.0; q[3] = math.sin(0.5 * yaw)


@kernel_jit(inline="always")     # into run_with: no call per step
def constrain(X, AUX, P):
    """Apply the mount or the ground to X; True when the body is held (mounted or resting),
    so its acceleration is zero."""
    mount = int(P[P_MOUNT])
    constrained = mount != MOUNT_FREE and mount != MOUNT_MAST
    if constrained:
        for a in range(3):
            X[X_VEL + a] = 0.0
    elif AUX[A_CRASHED] != 0.0 or (X[X_POS + 2] >= 0.0 and (X[X_VEL + 2] >= 0.0 or AUX[A_ON_GROUND] != 0.0)):
        # ground contact: inelastic, with friction
        if AUX[A_ON_GROUND] == 0.0:
            v = X[X_VEL + 2]
            AUX[A_TOUCH_SPEED] = v
            AUX[A_TOUCH_WORST] = max(AUX[A_TOUCH_WORST], v)
            if AUX[A_TOUCH_COUNT] == 0.0:
                AUX[A_TOUCH_FIRST] = v
                AUX[A_TOUCH_COUNT] = 1.0
            elif AUX[A_AIR_TOP] >= HOP_M:        # a new contact: it had really lifted off
                AUX[A_TOUCH_COUNT] += 1.0
            AUX[A_AIR_TOP] = 0.0
            s = P[P_GEAR_STROKE]        # the stop, felt over the stroke: v^2 / (2 s) for 2 s / v
            decel = v * v / (2.0 * s) if v > 0.0 else 0.0
            if AUX[A_IMPACT_LEFT] <= 0.0 or decel > AUX[A_IMPACT_ACC]:
                AUX[A_IMPACT_ACC] = decel
                AUX[A_IMPACT_LEFT] = 2.0 * s / v if v > 0.0 else 0.0
            q = X[X_QUAT:X_QUAT + 4]
            up = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2])      # cos(tilt): body z against the vertical
            if X[X_VEL + 2] > P[P_CRASH_SPEED] or up < P[P_TIP_COS]:
                AUX[A_CRASHED] = 1.0
                X[X_POS + 2] = 0.0
                for j in range(3):
                    AUX[A_CRASH_POSE + j] = X[X_POS + j]
                for j in range(4):
                    AUX[A_CRASH_POSE + 3 + j] = X[X_QUAT + j]
        AUX[A_ON_GROUND] = 1.0
        X[X_POS + 2] = 0.0
        if AUX[A_CRASHED] != 0.0:        # lying there: what the step moved, put back
            for j in range(3):
                X[X_POS + j] = AUX[A_CRASH_POSE + j]
            for j in range(4):
                X[X_QUAT + j] = AUX[A_CRASH_POSE + 3 + j]
        for a in range(3):
            X[X_VEL + a] = 0.0
            X[X_RATE + a] = 0.0
        if AUX[A_CRASHED] == 0.0:
            _level_keep_yaw(X[X_QUAT:X_QUAT + 4])   # on its skids
        constrained = True
    else:
        AUX[A_ON_GROUND] = 0.0
        AUX[A_AIR_TOP] = max(AUX[A_AIR_TOP], -X[X_POS + 2])
    return constrained


@kernel_jit(inline="always")     # into adxl335.measure
def in_stroke(AUX, P, R, F):
    """Off the ground: is a touchdown's pulse still felt? True while one lasts and the body's
    own force (F, body axes; R its rotation) lifts it less than g + a along world up, so the gear
    is still pushing; else False, and a pulse still running ends (the gear lets go)."""
    if AUX[A_IMPACT_LEFT] <= 0.0:
        return False
    lift = -(R[2, 0] * F[0] + R[2, 1] * F[1] + R[2, 2] * F[2]) / P[P_MASS]
    if lift < P[P_G] + AUX[A_IMPACT_ACC]:
        return True
    AUX[A_IMPACT_LEFT] = 0.0
    return False


@kernel_jit(inline="always")     # into adxl335.measure
def impact(AUX, P):
    """This step's share of the touchdown's upward deceleration, m/s^2, counted off the pulse
    constrain started; 0.0 once it is over (and always on a mount). The last step takes its
    fraction, so the pulse integrates to the touchdown speed whatever dt."""
    left = AUX[A_IMPACT_LEFT]
    if left <= 0.0:
        return 0.0
    dt = P[P_DT]
    AUX[A_IMPACT_LEFT] = max(left - dt, 0.0)
    return AUX[A_IMPACT_ACC] * (min(left, dt) / dt)
