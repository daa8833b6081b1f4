"""The motors and the 6-DOF rigid body, compiled (a sub-step of sil/plant/kernel.py run_with):
thrust (per-motor c_T), frame drag and rotor drag (with its yaw moment), first-order motor lag toward the ESCs' targets, rotor gyroscopic and spin-up
torques, Euler's equations, quaternion kinematics; one classic RK4 step, then the quaternion
renormalised. The mounts (seat, rigs) hold the body still or to one axis here."""
from __future__ import annotations

import math

from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (MOUNT_FREE, MOUNT_MAST, MOUNT_RIG_X, MOUNT_RIG_Y, MOUNT_RIG_Z, P_DRAG_LIN,
                                     P_DRAG_QUAD, P_G, P_IXX, P_IYY, P_IZZ, P_JR, P_KQ, P_KT, P_MASS,
                                     P_MOUNT, P_ROTOR_DRAG, P_TAU, P_THRUST_MUL, X_LEN, X_POS, X_QUAT,
                                     X_RATE, X_RPM, X_VEL)

RPM_TO_RADS = 2.0 * math.pi / 60.0


@kernel_jit
def rotation(q, R):
    """Body-to-world rotation matrix of unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    R[0, 0] = 1 - 2 * (y * y + z * z); R[0, 1] = 2 * (x * y - w * z); R[0, 2] = 2 * (x * z + w * y)
    R[1, 0] = 2 * (x * y + w * z); R[1, 1] = 1 - 2 * (x * x + z * z); R[1, 2] = 2 * (y * z - w * x)
    R[2, 0] = 2 * (x * z - w * y); R[2, 1] = 2 * (y * z + w * x); R[2, 2] = 1 - 2 * (x * x + y * y)


@kernel_jit
def body_force(x, P, POS, wind, R, F):
    """Thrust plus drag in body axes into F (N); returns the rotor drag's yaw moment (N m).
    R must already hold rotation(x quat). Frame drag acts on each body axis of the air-relative
    velocity at the centre of mass. Rotor drag (Martin & Salaun 2010) acts on the in-plane part
    of each hub's own air speed, v_hub,i = v_air + omega x r_i (r_i = POS[i], in the rotor plane
    through the centre of mass, so its in-plane part is v_air + r (-y_i, x_i)):
    F_i = -k_d |w_i| v_hub,i (body x, y). Summed: the force -k_d (sum |w_i|) v_air plus the
    rotation's share k_d r (sum |w_i| y_i, -sum |w_i| x_i) (zero for equal rotors), and the
    yaw moment sum(x_i F_y,i - y_i F_x,i) = -k_d [sum |w_i| (x_i v_y - y_i v_x)
    + r sum |w_i| (x_i^2 + y_i^2)]: the translation's share (zero for equal rotors) and the
    yaw damping. The forces lie in the plane of the centre of mass: no roll or pitch moment."""
    T = 0.0
    for i in range(6):
        w = x[X_RPM + i]
        T += P[P_KT + i] * P[P_THRUST_MUL + i] * w * w
    # air-relative velocity in body axes
    vx = 0.0; vy = 0.0
    for a in range(3):
        va = 0.0
        for b in range(3):
            va += R[b, a] * (x[X_VEL + b] - wind[b])
        F[a] = -P[P_DRAG_LIN + a] * va - P[P_DRAG_QUAD + a] * abs(va) * va
        if a == 0:
            vx = va
        elif a == 1:
            vy = va
    F[2] -= T
    kd = P[P_ROTOR_DRAG]
    if kd == 0.0:                        # (the ideal world's 0 leaves the sum's bits alone)
        return 0.0
    w_sum = 0.0; wx = 0.0; wy = 0.0; wl2 = 0.0
    for i in range(6):
        w = abs(x[X_RPM + i])
        w_sum += w
        wx += w * POS[i, 0]
        wy += w * POS[i, 1]
        wl2 += w * (POS[i, 0] * POS[i, 0] + POS[i, 1] * POS[i, 1])
    r = x[X_RATE + 2]
    F[0] -= kd * (w_sum * vx - r * wy)
    F[1] -= kd * (w_sum * vy + r * wx)
    return -kd * (wx * vy - wy * vx + r * wl2)


@kernel_jit
def deriv(x, target, P, POS, SPIN, wind, R, F, dx):
    q = x[X_QUAT:X_QUAT + 4]
    rotation(q, R)
    mount = int(P[P_MOUNT])
    mz_drag = body_force(x, P, POS, wind, R, F)
    # translation (world NED)
    for a in range(3):
        dx[X_POS + a] = x[X_VEL + a]
        if mount == MOUNT_FREE or (mount == MOUNT_MAST and a == 2):     # the mast: up and down only
            dx[X_VEL + a] = (R[a, 0] * F[0] + R[a, 1] * F[1] + R[a, 2] * F[2]) / P[P_MASS]
        else:
            dx[X_VEL + a] = 0.0
    if mount == MOUNT_FREE or mount == MOUNT_MAST:
        dx[X_VEL + 2] += P[P_G]
    # motors: first-order lag toward the ESC's target
    hz = 0.0      # rotor angular momentum along z_body
    hz_dot = 0.0
    for i in range(6):
        d = (target[i] - x[X_RPM + i]) / P[P_TAU]
        dx[X_RPM + i] = d
        hz += SPIN[i] * P[P_JR] * x[X_RPM + i] * RPM_TO_RADS
        hz_dot += SPIN[i] * P[P_JR] * d * RPM_TO_RADS
    # torques (body FRD): thrust moments, reaction torques, rotor gyroscopic and spin-up terms
    tx = 0.0; ty = 0.0; tz = mz_drag
    for i in range(6):
        w2 = x[X_RPM + i] * x[X_RPM + i]
        Ti = P[P_KT + i] * P[P_THRUST_MUL + i] * w2
        tx += -POS[i, 1] * Ti
        ty += POS[i, 0] * Ti
        tz += -SPIN[i] * P[P_KQ + i] * P[P_THRUST_MUL + i] * w2
    p, qr, r = x[X_RATE], x[X_RATE + 1], x[X_RATE + 2]
    # -omega x h with h = (0, 0, hz); -dh/dt acts on z
    tx += -qr * hz
    ty += p * hz
    tz += -hz_dot
    Ixx, Iyy, Izz = P[P_IXX], P[P_IYY], P[P_IZZ]
    # Euler's equations: I w' = tau - w x (I w)
    dp = (tx - (qr * Izz * r - r * Iyy * qr)) / Ixx
    dq = (ty - (r * Ixx * p - p * Izz * r)) / Iyy
    dr = (tz - (p * Iyy * qr - qr * Ixx * p)) / Izz
    if mount == MOUNT_RIG_X:
        dq = 0.0; dr = 0.0
    elif mount == MOUNT_RIG_Y:
        dp = 0.0; dr = 0.0
    elif mount == MOUNT_RIG_Z:
        dp = 0.0; dq = 0.0
    elif mount == MOUNT_MAST:        # it turns about the rod, nothing else
        dp = 0.0; dq = 0.0
    dx[X_RATE] = dp; dx[X_RATE + 1] = dq; dx[X_RATE + 2] = dr
    # quaternion kinematics: q' = 1/2 q (x) (0, w)
    qw, qx, qy, qz = q[0], q[1], q[2], q[3]
    dx[X_QUAT] = 0.5 * (-qx * p - qy * qr - qz * r)
    dx[X_QUAT + 1] = 0.5 * (qw * p + qy * r - qz * qr)
    dx[X_QUAT + 2] = 0.5 * (qw * qr - qx * r + qz * p)
    dx[X_QUAT + 3] = 0.5 * (qw * r + qx * qr - qy * p)


@kernel_jit(inline="always")     # into run_with: no call per step
def rk4_step(X, target, P, POS, SPIN, wind, R, F, k1, k2, k3, k4, xt, dt):
    """One classic RK4 step of X with the motors' targets and the wind held; k1..k4, xt (each
    float64[X_LEN]), R and F are scratch. Then the quaternion back to unit length."""
    deriv(X, target, P, POS, SPIN, wind, R, F, k1)
    for j in range(X_LEN):
        xt[j] = X[j] + 0.5 * dt * k1[j]
    deriv(xt, target, P, POS, SPIN, wind, R, F, k2)
    for j in range(X_LEN):
        xt[j] = X[j] + 0.5 * dt * k2[j]
    deriv(xt, target, P, POS, SPIN, wind, R, F, k3)
    for j in range(X_LEN):
        xt[j] = X[j] + dt * k3[j]
    deriv(xt, target, P, POS, SPIN, wind, R, F, k4)
    for j in range(X_LEN):
        X[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
    q = X[X_QUAT:X_QUAT + 4]
    n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    for j in range(4):
        q[j] /= n
