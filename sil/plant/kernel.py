"""The physics hot loop, compiled with numba: ESCs, motors, 6-DOF rigid body, ground, ADXL335.

Why numba: one RK4 step of this model is a few hundred flops. As plain numpy it costs
tens of microseconds (about 1 us per small-array call); compiled it costs about 1 us
(bench/bench_plant.py), which is what the
300x real-time target needs. All state lives in flat float64 arrays owned by sil.plant.Plant,
so one call advances many steps with no Python in between. No wall clock, no global RNG:
randomness comes from a splitmix64 stream whose state is part of the plant state.

Layout constants below are compile-time constants for numba.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

# --- state vector X (float64[19]) ---------------------------------------------------------
X_POS, X_VEL, X_QUAT, X_RATE, X_RPM, X_LEN = 0, 3, 6, 10, 13, 19

# --- ESC table (float64[6, E_LEN]) ---------------------------------------------------------
E_ARMED, E_START_S, E_LAST_GOOD, E_BAD_S, E_LATCHED, E_TARGET, E_LEN = 0, 1, 2, 3, 4, 5, 6

# --- auxiliary state (float64[A_LEN]) --------------------------------------------------------
A_ON_GROUND = 0       # 1.0 while resting on the ground
A_TOUCH_SPEED = 1     # vertical speed at the last touchdown, m/s (positive = downward)
A_TOUCH_COUNT = 2     # number of touchdowns
A_TURB = 3            # 3: turbulence velocity, NED, m/s
A_SENS = 6            # 3: ADXL335 filtered output, g (sensor axes)
A_SF = 9              # 3: true specific force, body FRD, m/s^2
A_FRAME_IDX = 12      # index of the last ESC frame processed
A_COUNTS = 13         # 3: ADC counts of the sensor's three outputs, as the AVR would read them now
A_LEN = 16

# --- parameters (float64[P_LEN]) -------------------------------------------------------------
P_DT, P_DT_NS, P_FRAME_NS = 0, 1, 2
P_MASS, P_G, P_IXX, P_IYY, P_IZZ = 3, 4, 5, 6, 7
P_CT, P_CQ, P_JR, P_TAU, P_MAXRPM = 8, 9, 10, 11, 12
P_VALID_LO, P_VALID_HI, P_START_LO, P_START_HI, P_ARM_S, P_TIMEOUT_S = 13, 14, 15, 16, 17, 18
P_DRAG_LIN, P_DRAG_QUAD = 19, 22                 # 3 each, body axes
P_WIND = 25                                      # 3: steady wind velocity, NED, m/s
P_TURB_SIGMA, P_TURB_TC = 28, 29
P_THRUST_MUL = 30                                # 6: per-motor thrust factor (SIM_ENGINE_*)
P_MOUNT = 36                                     # 0 free, 1 seat, 2/3/4 rig about x/y/z
P_DIRECT_RPM = 37                                # 1: inputs are rpm commands, ESC bypassed; 2: and ideal motors
P_SENS_ALPHA = 38                                # LPF pole per step
P_SENS_SIGMA = 39                                # 3: white noise per step before the LPF, g
P_SENS_BIAS = 42                                 # 3: g
P_SENS_FS = 45                                   # full scale, g
P_G0 = 46                                        # standard gravity, for the sensor's "g"
P_VS, P_VREF, P_ADC_FULL = 47, 48, 49            # supply, ADC reference (V), 2^bits
P_LEN = 50

MOUNT_FREE, MOUNT_SEAT, MOUNT_RIG_X, MOUNT_RIG_Y, MOUNT_RIG_Z = 0, 1, 2, 3, 4

RPM_TO_RADS = 2.0 * math.pi / 60.0


@njit(cache=True)
def _next_u64(rng):
    rng[0] += np.uint64(0x9E3779B97F4A7C15)
    z = rng[0]
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@njit(cache=True)
def gauss(rng):
    """Standard normal deviate (Box-Muller) from the plant's own splitmix64 stream."""
    u1 = (float(_next_u64(rng) >> np.uint64(11)) + 1.0) * (1.0 / 9007199254740992.0)
    u2 = float(_next_u64(rng) >> np.uint64(11)) * (1.0 / 9007199254740992.0)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


@njit(cache=True)
def rotation(q, R):
    """Body-to-world rotation matrix of unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    R[0, 0] = 1 - 2 * (y * y + z * z); R[0, 1] = 2 * (x * y - w * z); R[0, 2] = 2 * (x * z + w * y)
    R[1, 0] = 2 * (x * y + w * z); R[1, 1] = 1 - 2 * (x * x + z * z); R[1, 2] = 2 * (y * z - w * x)
    R[2, 0] = 2 * (x * z - w * y); R[2, 1] = 2 * (y * z + w * x); R[2, 2] = 1 - 2 * (x * x + y * y)


@njit(cache=True)
def body_force(x, P, wind, R, F):
    """Thrust plus drag in body axes, N. R must already hold rotation(x quat)."""
    T = 0.0
    for i in range(6):
        w = x[X_RPM + i]
        T += P[P_CT] * P[P_THRUST_MUL + i] * w * w
    # air-relative velocity in body axes
    for a in range(3):
        va = 0.0
        for b in range(3):
            va += R[b, a] * (x[X_VEL + b] - wind[b])
        F[a] = -P[P_DRAG_LIN + a] * va - P[P_DRAG_QUAD + a] * abs(va) * va
    F[2] -= T


@njit(cache=True)
def deriv(x, target, P, POS, SPIN, wind, R, F, dx):
    q = x[X_QUAT:X_QUAT + 4]
    rotation(q, R)
    mount = int(P[P_MOUNT])
    body_force(x, P, wind, R, F)
    # translation (world NED)
    for a in range(3):
        dx[X_POS + a] = x[X_VEL + a]
        if mount == MOUNT_FREE:
            dx[X_VEL + a] = (R[a, 0] * F[0] + R[a, 1] * F[1] + R[a, 2] * F[2]) / P[P_MASS]
        else:
            dx[X_VEL + a] = 0.0
    if mount == MOUNT_FREE:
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
    tx = 0.0; ty = 0.0; tz = 0.0
    for i in range(6):
        w2 = x[X_RPM + i] * x[X_RPM + i]
        Ti = P[P_CT] * P[P_THRUST_MUL + i] * w2
        tx += -POS[i, 1] * Ti
        ty += POS[i, 0] * Ti
        tz += -SPIN[i] * P[P_CQ] * P[P_THRUST_MUL + i] * w2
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
    dx[X_RATE] = dp; dx[X_RATE + 1] = dq; dx[X_RATE + 2] = dr
    # quaternion kinematics: q' = 1/2 q (x) (0, w)
    qw, qx, qy, qz = q[0], q[1], q[2], q[3]
    dx[X_QUAT] = 0.5 * (-qx * p - qy * qr - qz * r)
    dx[X_QUAT + 1] = 0.5 * (qw * p + qy * r - qz * qr)
    dx[X_QUAT + 2] = 0.5 * (qw * qr - qx * r + qz * p)
    dx[X_QUAT + 3] = 0.5 * (qw * r + qx * qr - qy * p)


@njit(cache=True)
def esc_frame(ESC, pulse, P, CURVE_US, CURVE_RPM, period):
    """One 400 Hz ESC frame for all six ESCs: latch the pulse, arm, map to a target rpm."""
    for i in range(6):
        p = pulse[i]
        valid = (p == p) and P[P_VALID_LO] <= p <= P[P_VALID_HI]
        ESC[i, E_LATCHED] = p
        if valid:
            ESC[i, E_BAD_S] = 0.0
            ESC[i, E_LAST_GOOD] = p
        else:
            ESC[i, E_BAD_S] += period
            if ESC[i, E_BAD_S] > P[P_TIMEOUT_S] or ESC[i, E_LAST_GOOD] == 0.0:
                # signal lost: stop the motor and disarm, as a real ESC does
                ESC[i, E_ARMED] = 0.0
                ESC[i, E_START_S] = 0.0
                ESC[i, E_TARGET] = 0.0
                continue
            p = ESC[i, E_LAST_GOOD]  # hold the last good pulse for a short while
        if ESC[i, E_ARMED] == 0.0:
            ESC[i, E_TARGET] = 0.0
            if valid and P[P_START_LO] <= p <= P[P_START_HI]:
                ESC[i, E_START_S] += period
                if ESC[i, E_START_S] >= P[P_ARM_S]:
                    ESC[i, E_ARMED] = 1.0
            elif valid:
                ESC[i, E_START_S] = 0.0
        else:
            rpm = np.interp(p, CURVE_US, CURVE_RPM)
            ESC[i, E_TARGET] = min(rpm, P[P_MAXRPM])


@njit(cache=True)
def _level_keep_yaw(q):
    yaw = math.atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]))
    q[0] = math.cos(0.5 * yaw); q[1] = 0.0; q[2] = 0.0; q[3] = math.sin(0.5 * yaw)


@njit(cache=True)
def workspace():
    """Scratch arrays for run_with: allocate once, step many times."""
    return np.empty((5, X_LEN)), np.empty((3, 3)), np.empty((3, 6))


@njit(cache=True)
def run(nsteps, X, ESC, AUX, STEP, RNG, P, POS, SPIN, CURVE_US, CURVE_RPM, MIS, inputs):
    """Advance the plant by nsteps fixed RK4 steps with the given six inputs held."""
    K4, R, V = workspace()
    run_with(nsteps, X, ESC, AUX, STEP, RNG, P, POS, SPIN, CURVE_US, CURVE_RPM, MIS, inputs, K4, R, V)


@njit(cache=True)
def run_with(nsteps, X, ESC, AUX, STEP, RNG, P, POS, SPIN, CURVE_US, CURVE_RPM, MIS, inputs, K4, R, V):
    """run() with caller-owned scratch arrays (the compiled SIL loop calls this 400 times a second)."""
    dt = P[P_DT]
    k1, k2, k3, k4, xt = K4[0], K4[1], K4[2], K4[3], K4[4]
    F, wind, target = V[0, :3], V[1, :3], V[2]
    g0 = P[P_G0]
    turb_a = math.exp(-dt / P[P_TURB_TC]) if P[P_TURB_TC] > 0 else 0.0
    turb_b = P[P_TURB_SIGMA] * math.sqrt(max(0.0, 1.0 - turb_a * turb_a))
    for _ in range(nsteps):
        k = STEP[0]
        # ESC frames that began in (t - dt, t]
        fidx = float((k * int(P[P_DT_NS])) // int(P[P_FRAME_NS]))
        if P[P_DIRECT_RPM] != 0.0:
            for i in range(6):
                v = inputs[i]
                ESC[i, E_TARGET] = min(max(v, 0.0), P[P_MAXRPM]) if v == v else 0.0
                if P[P_DIRECT_RPM] == 2.0:
                    X[X_RPM + i] = ESC[i, E_TARGET]   # ideal motors: no lag (the paper's model)
        elif fidx != AUX[A_FRAME_IDX]:
            n_frames = fidx - AUX[A_FRAME_IDX] if AUX[A_FRAME_IDX] >= 0 else 1.0
            esc_frame(ESC, inputs, P, CURVE_US, CURVE_RPM, n_frames * P[P_FRAME_NS] * 1e-9)
        AUX[A_FRAME_IDX] = fidx
        for i in range(6):
            target[i] = ESC[i, E_TARGET]
        # wind: steady plus first-order Gauss-Markov turbulence
        for a in range(3):
            if turb_b > 0.0:
                AUX[A_TURB + a] = turb_a * AUX[A_TURB + a] + turb_b * gauss(RNG)
            wind[a] = P[P_WIND + a] + AUX[A_TURB + a]
        # classic RK4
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
        n = math.sqrt(X[6] * X[6] + X[7] * X[7] + X[8] * X[8] + X[9] * X[9])
        for j in range(4):
            X[X_QUAT + j] /= n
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
        # ADXL335: specific force (acceleration minus gravity) in body axes
        rotation(X[X_QUAT:X_QUAT + 4], R)
        if constrained:
            for a in range(3):
                AUX[A_SF + a] = -R[2, a] * P[P_G]     # a = 0, so f = R^T (0, 0, -g)
        else:
            body_force(X, P, wind, R, F)
            for a in range(3):
                AUX[A_SF + a] = F[a] / P[P_MASS]
        alpha = P[P_SENS_ALPHA]
        for a in range(3):
            m = P[P_SENS_BIAS + a]
            for b in range(3):
                m += MIS[a, b] * AUX[A_SF + b] / g0
            m += P[P_SENS_SIGMA + a] * gauss(RNG)
            fs = P[P_SENS_FS]
            m = min(max(m, -fs), fs)
            AUX[A_SENS + a] = alpha * AUX[A_SENS + a] + (1.0 - alpha) * m
            AUX[A_COUNTS + a] = adc_counts(AUX[A_SENS + a], P)
        STEP[0] = k + 1


@njit(cache=True)
def adc_counts(accel_g, P):
    """Ratiometric output V = Vs/2 + 0.1 Vs a; the AVR's ADC = floor(V 2^bits / Vref), clamped."""
    v = P[P_VS] * (0.5 + 0.1 * accel_g)
    n = math.floor(v * P[P_ADC_FULL] / P[P_VREF])
    return min(max(n, 0.0), P[P_ADC_FULL] - 1.0)
