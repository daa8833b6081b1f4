"""The physics hot loop, compiled with numba: the layout of the plant's arrays, the handle
compiled code takes, and `run_with`, which steps the models in order:

    esc.py         ESC frames (400 Hz, arming, the curve) or direct rpm commands
    wind.py        steady wind plus Gauss-Markov turbulence
    rigid_body.py  motors' lag and the 6-DOF rigid body, one classic RK4 step
    ground.py      the mount or the ground: contact, friction, skids, the touchdown's pulse
    adxl335.py     the ADXL335: specific force (and that pulse), noise, RC filter, the AVR's ADC counts (with
                   the SIM_ACC1_RND read noise and SIM_ACC1_STUCK held axes)
    parts.py       the gyro board's parts, only on a board with them: the board temperature,
                   mpu6000.py (gyro and accelerometer registers), ms5611.py (raw D1, D2),
                   gps.py (the u-blox's navigation solution at its epochs)
    (rng.py        the splitmix64 streams the models draw from, one per model)

Why numba: one RK4 step of this model is a few hundred flops. As plain numpy it costs
tens of microseconds (about 1 us per small-array call); compiled it costs about 1 us
(bench/bench_plant.py), which is what the
300x real-time target needs. All state lives in flat float64 arrays owned by hexsil.sil.plant.Plant,
so one call advances many steps with no Python in between. No wall clock, no global RNG:
randomness comes from splitmix64 streams whose states are part of the plant state, one per
model (RNG_*), so turning one model on never changes another's draws.

The offsets below are built once, when this module loads, from ordered (name, width) lists,
into plain module-level ints (X_POS, X_VEL, ..., X_LEN; P_DT, ..., P_LEN): compile-time
constants for numba.
"""
from __future__ import annotations

import numpy as np
from numba.core import types
from numba.experimental import structref

from hexsil.sil.plant.jit import borrow, kernel_jit


def _layout(prefix: str, fields: tuple[tuple[str, int], ...]) -> dict[str, int]:
    """{prefix + name: offset} for fields laid end to end, and prefix + "LEN": the total."""
    out, offset = {}, 0
    for name, width in fields:
        key = prefix + name
        if key in out or width < 1:
            raise ValueError(f"layout {prefix}: {name!r} repeated or of width {width}")
        out[key] = offset
        offset += width
    out[prefix + "LEN"] = offset
    return out


# --- state vector X (float64[X_LEN]) ------------------------------------------------------------
X_FIELDS = (
    ("POS", 3),           # position, NED, m
    ("VEL", 3),           # velocity, NED, m/s
    ("QUAT", 4),          # attitude, body to NED, (w, x, y, z)
    ("RATE", 3),          # body rates p, q, r, rad/s
    ("RPM", 6),           # rotor speeds, rpm
)
# --- ESC table (float64[6, E_LEN]), one row per ESC ----------------------------------------------
E_FIELDS = (
    ("ARMED", 1), ("START_S", 1), ("LAST_GOOD", 1), ("BAD_S", 1), ("LATCHED", 1), ("TARGET", 1),
)
# --- auxiliary state (float64[A_LEN]) ---------------------------------------------------------------
A_FIELDS = (
    ("ON_GROUND", 1),     # 1.0 while resting on the ground
    ("TOUCH_SPEED", 1),   # vertical speed at the last touchdown, m/s (positive = downward)
    ("TOUCH_COUNT", 1),   # number of contacts: touchdowns after a lift-off of HOP_M or more (or the first)
    ("TOUCH_FIRST", 1),   # vertical speed at the first touchdown, m/s (a bounce's soft second one hides none)
    ("TOUCH_WORST", 1),   # the fastest touchdown's vertical speed, m/s
    ("AIR_TOP", 1),       # the highest altitude since the craft last left the ground, m
    ("CRASHED", 1),       # 1.0 once a touchdown was a crash: the craft lies as it fell, for good
    ("CRASH_POSE", 7),    # ...where and how: position NED (3) and attitude quaternion (4)
    ("IMPACT_ACC", 1),    # the last pulse's deceleration over the gear's stroke, m/s^2 (v^2 / 2 s at a touchdown)
    ("IMPACT_LEFT", 1),   # how long the ADXL335 still feels it, s (0: not at all)
    ("TURB", 3),          # turbulence velocity, NED, m/s
    ("SENS", 3),          # ADXL335 filtered output, g (sensor axes)
    ("STUCK", 3),         # SIM_ACC1_STUCK: the held ADC count per axis, -1 while not held
    ("SF", 3),            # true specific force, body FRD, m/s^2
    ("FRAME_IDX", 1),     # index of the last ESC frame processed
    ("COUNTS", 3),        # ADC counts of the sensor's three outputs, as the AVR would read them now
    # the gyro board's parts (sil/plant/parts.py; untouched on a board without them)
    ("BOARD_T", 1),       # board temperature, degC: ambient + self-heating + drift
    ("BOARD_HEAT", 1),    # ...its self-heating so far, K
    ("BOARD_DRIFT", 1),   # ...its slow drift, K
    ("MPU_G", 3),         # MPU-6000 gyro DLPF output, deg/s (sensor axes)
    ("MPU_GPREV", 3),     # ...its previous internal sample (the DLPF's one-sample delay)
    ("MPU_A", 3),         # MPU-6000 accelerometer DLPF output, g (sensor axes)
    ("MPU_APREV", 3),
    ("MPU_REG", 7),       # the data registers 0x3B-0x48: accel x y z, temp, gyro x y z (int16 values)
    ("BARO_D", 2),        # MS5611 D1, D2: what a conversion started now would return
    ("ALIVE", 1),         # bit 0 the MPU-6000 answers, bit 1 the MS5611, bit 2 the GPS (fitted and not failed)
    # the gyro board's GPS (sil/plant/gps.py): a solution is measured at each epoch, published after the latency
    ("GPS_ERR", 3),       # the position error, NED, m (first-order Gauss-Markov)
    ("GPS_PEND", 8),      # the last epoch's solution (gps.SOL_*), waiting for its latency
    ("GPS_PEND_AT", 1),   # ...when it is out, ns (-1: none waiting)
    ("GPS_SOL", 8),       # the solution the receiver puts out now (gps.SOL_*; all 0 before the first)
)
# --- parameters (float64[P_LEN]) ------------------------------------------------------------------
P_FIELDS = (
    ("DT", 1), ("DT_NS", 1), ("FRAME_NS", 1),
    ("MASS", 1), ("G", 1), ("IXX", 1), ("IYY", 1), ("IZZ", 1),
    ("KT", 6), ("KQ", 6),                           # per-motor c_T, c_Q: the airframe's times the world's draw
    ("JR", 1), ("TAU", 1), ("MAXRPM", 1),
    ("VALID_LO", 1), ("VALID_HI", 1), ("START_LO", 1), ("START_HI", 1), ("ARM_S", 1), ("TIMEOUT_S", 1),
    ("ESC_OFFSET", 6),                              # per-ESC pulse offset before the curve, us (world draw)
    ("DRAG_LIN", 3), ("DRAG_QUAD", 3),              # frame drag, body axes
    ("ROTOR_DRAG", 1),                              # in-plane rotor drag, N/(m/s) per rpm of each rotor
    ("WIND", 3),                                    # steady wind velocity, NED, m/s
    ("TURB_SIGMA", 1), ("TURB_TC", 1),
    ("THRUST_MUL", 6),                              # per-motor thrust and torque factor (SIM_ENGINE_*)
    ("CRASH_SPEED", 1), ("TIP_COS", 1),             # a crash: faster than this, or cos(tilt) below this
    ("GEAR_STROKE", 1),                             # the landing gear's stroke, m: what a touchdown's stop is felt over
    ("MOUNT", 1),                                   # one of MOUNT_*
    ("SENS_ALPHA", 1),                              # LPF pole per step
    ("SENS_SIGMA", 3),                              # white noise per step before the LPF, g
    ("SENS_BIAS", 3),                               # g
    ("SENS_FS", 1),                                 # full scale, g
    ("READ_SIGMA", 1),                              # SIM_ACC1_RND: white noise on each reading, g
    ("STUCK_MASK", 1),                              # SIM_ACC1_STUCK: held axes, bit 0 = x
    ("G0", 1),                                      # standard gravity, for the sensor's "g"
    ("VS", 1), ("VREF", 1), ("ADC_FULL", 1),        # supply, ADC reference (V), 2^bits
    ("HOME", 3), ("HOME_RAD", 2),                   # home lat, lon (deg), alt (m); m per rad of lat, of lon (gps.py)
    # the gyro board's parts (sil/plant/parts.py): all 0 on the paper board
    ("PARTS", 1),                                   # parts fitted: bit 0 MPU-6000, bit 1 MS5611, bit 2 GPS
    ("PART_FAIL", 1),                               # SIM_GYR_FAIL_MSK / SIM_BARO_DISABLE / SIM_GPS_DISABLE: bit as PARTS
    ("BARO_FREEZE", 1),                             # SIM_BARO_FREEZE: the MS5611's results stop changing
    ("TB_AMBIENT", 1), ("TB_HEAT", 1),              # board temperature: ambient (degC), self-heating (K)
    ("TB_K", 1), ("TB_DRIFT_A", 1), ("TB_DRIFT_B", 1),  # ...per step: heating's 1 - exp(-dt/tau), the drift's pole and kick
    ("PART_CFG", 8),                                # the last reply's part_cfg (the spec's byte order)
    ("MPU_GM", 9), ("MPU_AM", 9),                   # body -> sensor axes: mounting, scale, cross-axis (row-major)
    ("MPU_GOFF", 3), ("MPU_GTC", 3),                # gyro zero-rate offset at 25 degC (deg/s), its tempco (/K)
    ("MPU_AOFF", 3), ("MPU_ATC", 3),                # accel zero-g offset at 25 degC (g), its tempco (/K)
    ("MPU_GND", 1), ("MPU_AND", 1),                 # noise densities: deg/s/rtHz, g/rtHz
    ("MPU_GLSB", 4), ("MPU_ALSB", 4),               # LSB per deg/s (FS_SEL 0-3), per g (AFS_SEL 0-3)
    ("MPU_TLSB", 1), ("MPU_TZERO", 1),              # temperature: LSB/K, degC at 0 LSB
    ("MPU_GBW", 8), ("MPU_GDLY", 8),                # DLPF_CFG 0-7: gyro -3 dB Hz, delay in internal samples
    ("MPU_ABW", 8), ("MPU_ADLY", 8),                # ...accelerometer (1 kHz samples)
    ("MPU_SEL", 8),                                 # configure()'s: GLSB, ALSB, galpha, aalpha, gdly, adly, div, dlpf
    ("MS_C", 6),                                    # MS5611 PROM C1..C6
    ("MS_PSIG", 5), ("MS_TSIG", 5),                 # RMS noise per OSR index: Pa, K
    ("MS_POFF", 1), ("MS_TOFF", 1),                 # the part's errors: Pa, K (realistic world)
    ("HOME_ALT", 1), ("QNH", 1),                    # home altitude above mean sea level (m), QNH (Pa)
    # the GPS (sil/plant/gps.py)
    ("GPS_PERIOD_NS", 1), ("GPS_LATENCY_NS", 1),    # its navigation epochs' period; a solution's latency
    ("GPS_GM_A", 3), ("GPS_GM_B", 3),               # the position error's pole and kick per epoch, NED
    ("GPS_VSIG", 3),                                # the velocity's white noise per epoch, NED, m/s
    ("GPS_TTFF_NS", 1),                             # the first fix's time after power-on
    ("GPS_SATS", 1), ("GPS_GLITCH", 3),             # SIM_GPS_NUMSATS; SIM_GPS_GLITCH_* in NED metres
    ("GPS_ACC", 3),                                 # its accuracy estimates with a fix: hAcc, vAcc (m), sAcc (m/s)
)

# --- random streams (uint64[RNG_LEN]): one splitmix64 state per model ----------------------------
RNG_FIELDS = (
    ("SENSOR", 1),        # the ADXL335's white noise
    ("TURB", 1),          # the turbulence
    ("READ", 1),          # SIM_ACC1_RND, the extra noise on each reading
    ("GYRO", 1),          # the MPU-6000's gyro noise (new streams go after: the ones above keep their bits)
    ("ACCEL", 1),         # ...its accelerometer noise
    ("BARO", 1),          # the MS5611's noise
    ("BOARD_T", 1),       # the board temperature's drift
    ("GPS", 1),           # the GPS's position error and velocity noise
)

LAYOUT: dict[str, int] = {**_layout("X_", X_FIELDS), **_layout("E_", E_FIELDS),
                          **_layout("A_", A_FIELDS), **_layout("P_", P_FIELDS), **_layout("RNG_", RNG_FIELDS)}
globals().update(LAYOUT)           # X_POS = 0, ..., P_LEN: plain ints, so numba folds them

MOUNT_FREE, MOUNT_SEAT, MOUNT_RIG_X, MOUNT_RIG_Y, MOUNT_RIG_Z, MOUNT_MAST = 0, 1, 2, 3, 4, 5
HOP_M = 0.01          # a lift-off under 1 cm is the same contact (thrust near weight chatters on the skids)

# --- what the six inputs are (int64 MODE[0]) --------------------------------------------------------
INPUT_PULSES = 0      # ESC pulse widths, us: the ESCs' frames, arming and curve
INPUT_RPM = 1         # rotor speed commands, rpm: the ESCs bypassed, the motors' lag kept
INPUT_RPM_IDEAL = 2   # rotor speed commands, and ideal motors: no lag (the paper's model)

# The sub-steps import the offsets above from here, so they come after them.
from hexsil.sil.plant import adxl335, esc, ground, parts, rigid_body, wind  # noqa: E402


# --- the handle ------------------------------------------------------------------------------------
STATE_FIELDS = ("X", "ESC", "AUX", "STEP", "RNG", "MODE", "P", "POS", "SPIN", "CURVE_US", "CURVE_RPM",
                "MIS", "inputs")


@structref.register
class KernelStateType(types.StructRef):
    def preprocess_fields(self, fields):
        return tuple((name, types.unliteral(t)) for name, t in fields)


class KernelState(structref.StructRefProxy):
    """The plant's arrays as one object compiled code takes: a numba structref, passed as one
    pointer, the arrays shared, not copied (so they are only ever changed in place).
    KernelState(X=..., ESC=..., ...): every field of STATE_FIELDS, by name."""

    def __new__(cls, **arrays):
        if set(arrays) != set(STATE_FIELDS):
            raise TypeError(f"KernelState takes {', '.join(STATE_FIELDS)}; got {', '.join(arrays)}")
        return _new_state(*(arrays[name] for name in STATE_FIELDS))


structref.define_proxy(KernelState, KernelStateType, list(STATE_FIELDS))


@kernel_jit
def _new_state(*arrays):
    # compiled and cached: numba's own constructor would compile afresh in every process
    return KernelState(*arrays)


# --- the loop ----------------------------------------------------------------------------------------
@kernel_jit
def workspace():
    """Scratch arrays for run_with: allocate once, step many times."""
    return np.empty((5, X_LEN)), np.empty((3, 3)), np.empty((3, 6))


@kernel_jit
def run(nsteps, S):
    """Advance the plant S (a KernelState) by nsteps fixed RK4 steps with its six inputs held."""
    run_with(nsteps, S, workspace())


@kernel_jit
def run_with(nsteps, S, W):
    """run() with caller-owned scratch arrays W = workspace() (the compiled SIL loop calls this
    400 times a second). S and W are held by the caller for the whole call, so their arrays
    are borrowed: the sub-steps get them with no reference counting (sil/plant/jit.py)."""
    X, ESC, AUX, STEP, RNG, P = borrow(S.X), borrow(S.ESC), borrow(S.AUX), borrow(S.STEP), borrow(S.RNG), borrow(S.P)
    POS, SPIN, MIS, inputs = borrow(S.POS), borrow(S.SPIN), borrow(S.MIS), borrow(S.inputs)
    CURVE_US, CURVE_RPM = borrow(S.CURVE_US), borrow(S.CURVE_RPM)
    mode = S.MODE[0]
    K4, R, V = borrow(W[0]), borrow(W[1]), borrow(W[2])
    dt = P[P_DT]
    k1, k2, k3, k4, xt = K4[0], K4[1], K4[2], K4[3], K4[4]
    F, wind_ned, target = V[0, :3], V[1, :3], V[2]
    turb_a, turb_b = wind.turbulence_coefficients(P, dt)
    for _ in range(nsteps):
        k = STEP[0]
        esc.step(k, mode, inputs, ESC, AUX, X, P, CURVE_US, CURVE_RPM, target)
        wind.step(AUX, RNG, P, turb_a, turb_b, wind_ned)
        rigid_body.rk4_step(X, target, P, POS, SPIN, wind_ned, R, F, k1, k2, k3, k4, xt, dt)
        constrained = ground.constrain(X, AUX, P)
        adxl335.measure(X, AUX, RNG, P, POS, MIS, wind_ned, R, F, constrained)
        if P[P_PARTS] != 0.0:                           # the gyro board's parts (paper board: never)
            parts.step(k + 1, X, AUX, RNG, P)           # at the step's end time, after A_SF is set
        STEP[0] = k + 1
