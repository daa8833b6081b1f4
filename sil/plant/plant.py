"""The plant API the firmware backends call once per tick.

    plant = Plant(load_airframe(), PlantConfig(seed=1))      # world="realistic": a craft drawn from the seed
    plant.world_draw.summary()       # what was drawn: per-motor c_T, c_Q, ESC offsets, sensor errors
    plant.set_pulses([940] * 6)      # six ESC pulse widths, us
    plant.advance_steps(1)           # or plant.advance(0.01): a whole number of physics steps
    plant.adc_counts()               # ADXL335 x, y, z as the AT90CAN128 ADC reads them
    plant.part_words()               # the gyro board's parts: (imu 7 words, baro D1 D2, alive bits)
    plant.set_part_config(cfg)       # a reply's part_cfg (8 bytes): the parts' registers and OSRs
    plant.truth()                    # true state, for analysis and the truth channel
    plant.reset()                    # back to the initial state (the SIL's reset), time going on

Time is the integer step count times dt: nothing here reads a wall clock.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from hexsil.sil.airframe import Airframe
from hexsil.sil.airframe.board import DEFAULT_BOARD, load_board
from hexsil.sil.airframe.geometry import rotor_positions, spin_signs
from hexsil.sil.plant import adxl335, gps, kernel as K, ms5611, parts, rigid_body, world as worlds
from hexsil.sil.plant.gps import DEFAULT_HOME, check_home_items, parse_home
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.plant.world import PartsDraw, WorldDraw

MOUNTS = {"free": K.MOUNT_FREE, "seat": K.MOUNT_SEAT, "rig-roll": K.MOUNT_RIG_X,
          "rig-pitch": K.MOUNT_RIG_Y, "rig-yaw": K.MOUNT_RIG_Z, "mast": K.MOUNT_MAST}
FLYING_MOUNTS = ("free", "mast")     # the ones that climb and touch down


@dataclass(frozen=True)
class PlantConfig:
    dt: float = 0.0005                 # physics step, s (2 kHz): it divides the firmware's 2.5 ms tick, so
                                       # every wake-up falls on a step and each board ticks on the same state
    mount: str = ""                    # free | seat (paper Fig. 16) | rig-roll | rig-pitch | rig-yaw | mast;
                                       # "": the board's home (effective_mount: the gyro board's free, the paper's seat)
    seed: int = 0
    params: SimParams = field(default_factory=SimParams)
    initial_position_ned: tuple[float, float, float] = (0.0, 0.0, 0.0)
    initial_velocity_ned: tuple[float, float, float] = (0.0, 0.0, 0.0)  # m/s (a descent, a drop)
    initial_euler_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)   # roll, pitch, yaw
    initial_rates: tuple[float, float, float] = (0.0, 0.0, 0.0)       # body p, q, r, rad/s
    initial_rpm: tuple[float, ...] = (0.0,) * 6
    ideal_motors: bool = False         # with set_rpm: rotor speeds jump to the command (paper's model)
    world: str = worlds.DEFAULT_WORLD   # realistic | ideal (the paper's): sil/plant/world.py
    board: str = DEFAULT_BOARD         # gyro | paper (sil/airframe/boards): which parts the plant models
    ambient_c: float = 20.0            # air temperature at the board, degC (the board runs warmer)
    # home: latitude, longitude (deg), altitude above mean sea level (m: the MS5611's pressure, the GPS's
    # height), the craft's heading at the start (deg from north; initial_euler_deg's yaw adds), as ArduPilot's
    # -L LAT,LON,ALT,HEADING (--home; a string "LAT,LON,ALT,HEADING" is taken too). DEFAULT_HOME: ArduPilot
    # SITL's own site (CMAC, Canberra), but at sea level and facing north, as every flight began before it
    home: tuple[float, float, float, float] = DEFAULT_HOME
    qnh_hpa: float = 1013.25           # sea-level pressure, hPa (ISA's by default)

    def __post_init__(self) -> None:
        worlds.check_world(self.world)
        load_board(self.board)                          # BoardError (a ValueError) naming the boards
        if self.effective_mount not in MOUNTS:
            raise ValueError(f"mount {self.effective_mount!r} unknown; choose one of {', '.join(MOUNTS)}")
        if not (1e-6 <= self.dt <= 0.01):
            raise ValueError(f"dt = {self.dt} s is out of range [1e-06, 0.01]")
        if round(self.dt * 1e9) != self.dt * 1e9 and abs(round(self.dt * 1e9) - self.dt * 1e9) > 1e-6:
            raise ValueError(f"dt = {self.dt} s must be a whole number of nanoseconds")
        object.__setattr__(self, "home", parse_home(self.home) if isinstance(self.home, str) else
                           tuple(float(v) for v in check_home_items(self.home)))

    @property
    def home_alt_m(self) -> float:
        return self.home[2]

    @property
    def effective_mount(self) -> str:
        """The mount flown: the one given, else the board's home (its TOML's `home`), so that a
        board chosen anywhere (the command line, a scenario's [sim], here) brings its home along
        unless a mount is given too, at any level: the precedence is the mount's own."""
        return self.mount or load_board(self.board).home


@dataclass(frozen=True)
class Truth:
    t: float
    position_ned: tuple[float, float, float]
    velocity_ned: tuple[float, float, float]
    quaternion: tuple[float, float, float, float]
    euler_rad: tuple[float, float, float]          # roll, pitch, yaw (ZYX)
    rates_body: tuple[float, float, float]
    rpm: tuple[float, ...]
    specific_force_body: tuple[float, float, float]
    on_ground: bool
    touchdown_speed: float                         # last touchdown's downward speed, m/s (after a bounce: the
                                                   # soft second contact; see first_ and worst_touchdown_speed)
    touchdown_decel: float                         # ...its deceleration over the gear's stroke (v^2 / 2 s), m/s^2;
                                                   # a hop landing within a stronger pulse keeps that one's
    touchdowns: int                                # contacts: a lift-off under 1 cm (kernel.HOP_M) is the same one
    first_touchdown_speed: float                   # the first touchdown's downward speed, m/s (0: none yet)
    worst_touchdown_speed: float                   # the fastest touchdown's, m/s
    crashed: bool                                  # a touchdown was a crash (airframe [landing])
    esc_armed: tuple[bool, ...]
    geodetic: tuple[float, float, float]           # latitude, longitude (deg), altitude above mean sea level (m):
                                                   # position_ned from home, as the GPS converts it (gps.geodetic)

    @property
    def altitude(self) -> float:
        return -self.position_ned[2]


def euler_from_quaternion(q: Sequence[float]) -> tuple[float, float, float]:
    w, x, y, z = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def quaternion_from_euler(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


class Plant:
    """Six ESCs and motors, the rigid body, its mount and the ADXL335, in fixed steps, in the
    configured world (sil/plant/world.py): `world_draw` is the craft that world drew."""

    def __init__(self, airframe: Airframe, config: PlantConfig = PlantConfig()) -> None:
        self.airframe = airframe
        self.config = config
        self.mount = config.effective_mount             # the one given, else the board's home
        af, sp = worlds.in_world(airframe, config.world), config.params      # ideal: no drag, calm air
        self._af = af
        worlds.check_wind(af, config.world, sp)
        # one child per kernel stream, in the kernel's RNG_* order (the sensor's first: the same
        # bits as when it was the only stream); the world's set-up draw has its own fixed spawn
        # key (world.world_seed), whatever the number of kernel streams
        streams = np.random.SeedSequence(config.seed).spawn(K.RNG_LEN)
        self.world_draw: WorldDraw = worlds.draw(af, config.world, worlds.world_seed(config.seed))
        wd = self.world_draw
        self.dt_ns = int(round(config.dt * 1e9))
        frame_ns = int(round(1e9 / af.esc.frame_hz))
        P = np.zeros(K.P_LEN)
        P[K.P_DT] = self.dt_ns * 1e-9
        P[K.P_DT_NS] = self.dt_ns
        P[K.P_FRAME_NS] = frame_ns
        P[K.P_MASS] = af.body.mass_kg
        P[K.P_G] = af.body.gravity_mps2
        P[K.P_IXX], P[K.P_IYY], P[K.P_IZZ] = af.body.inertia_kgm2
        P[K.P_KT:K.P_KT + 6] = [af.rotor.thrust_coeff_N_per_rpm2 * f for f in wd.thrust_factor]
        P[K.P_KQ:K.P_KQ + 6] = [af.rotor.torque_coeff_Nm_per_rpm2 * f for f in wd.torque_factor]
        P[K.P_JR] = af.rotor.inertia_kgm2
        P[K.P_TAU] = af.motor.time_constant_s
        P[K.P_MAXRPM] = af.motor.max_rpm
        P[K.P_VALID_LO], P[K.P_VALID_HI] = af.esc.valid_pulse_us
        P[K.P_START_LO], P[K.P_START_HI] = af.esc.start_pulse_us
        P[K.P_ARM_S] = af.esc.arm_time_s
        P[K.P_TIMEOUT_S] = af.esc.signal_timeout_s
        P[K.P_ESC_OFFSET:K.P_ESC_OFFSET + 6] = wd.esc_offset_us
        P[K.P_DRAG_LIN:K.P_DRAG_LIN + 3] = af.aero.drag_linear_N_per_mps
        P[K.P_DRAG_QUAD:K.P_DRAG_QUAD + 3] = af.aero.drag_quadratic_N_per_mps2
        P[K.P_ROTOR_DRAG] = af.aero.rotor_drag_N_per_mps_per_rpm
        P[K.P_MOUNT] = MOUNTS[self.mount]
        P[K.P_CRASH_SPEED] = af.landing.crash_speed_mps
        P[K.P_TIP_COS] = math.cos(math.radians(af.landing.tip_angle_deg))
        P[K.P_GEAR_STROKE] = af.landing.gear_stroke_m
        s = af.adxl335
        P[K.P_SENS_ALPHA] = math.exp(-2 * math.pi * s.bandwidth_hz * P[K.P_DT])
        P[K.P_SENS_SIGMA:K.P_SENS_SIGMA + 3] = [d * 1e-6 * math.sqrt(0.5 / P[K.P_DT]) for d in s.noise_density_ug_rthz]
        P[K.P_SENS_FS] = s.full_scale_g
        P[K.P_G0] = adxl335.STANDARD_G
        P[K.P_VS], P[K.P_VREF], P[K.P_ADC_FULL] = s.supply_v, s.adc_vref_v, float(1 << s.adc_bits)
        gps.set_home(P, config.home[:3])
        self._P = P
        self.board = board = load_board(config.board)     # what the craft carries (sil/airframe/boards)
        fitted = ((parts.MPU6000 if board.has("mpu6000") else 0) | (parts.MS5611 if board.has("ms5611") else 0)
                  | (parts.GPS if board.has("neo6m") else 0))
        # the parts' own draw (its own stream): None on a board without them, which draws nothing new
        self.parts_draw: PartsDraw | None = None
        if fitted:
            table = parts.load_table()
            self.parts_draw = worlds.draw_parts(table, config.world, worlds.parts_seed(config.seed))
            signs = board.part("mpu6000").axis_signs if board.has("mpu6000") else (1, 1, 1)
            parts.set_up(P, fitted, table, self.parts_draw, signs, P[K.P_DT], config.ambient_c,
                         config.home[:3], 100.0 * config.qnh_hpa,
                         config.world)
        self._POS = rotor_positions(af)
        self._SPIN = spin_signs(af)
        self._CURVE_US = np.array(af.esc.curve_us, dtype=float)
        self._CURVE_RPM = np.array(af.esc.curve_rpm, dtype=float)
        self.params = sp
        self._MIS = np.zeros((3, 3))
        self._apply_params(sp)

        self._X = np.zeros(K.X_LEN)
        self._X[K.X_POS:K.X_POS + 3] = config.initial_position_ned
        self._X[K.X_VEL:K.X_VEL + 3] = config.initial_velocity_ned
        roll, pitch, yaw = config.initial_euler_deg
        self._X[K.X_QUAT:K.X_QUAT + 4] = quaternion_from_euler(*(math.radians(a) for a in
                                                                 (roll, pitch, yaw + config.home[3])))
        self._X[K.X_RATE:K.X_RATE + 3] = config.initial_rates
        self._X[K.X_RPM:K.X_RPM + 6] = config.initial_rpm
        self._ESC = np.zeros((6, K.E_LEN))
        self._AUX = np.zeros(K.A_LEN)
        self._AUX[K.A_FRAME_IDX] = -1.0
        self._AUX[K.A_STUCK:K.A_STUCK + 3] = -1.0                      # no axis held
        self._AUX[K.A_ON_GROUND] = 1.0 if (self.mount in FLYING_MOUNTS and self._X[K.X_POS + 2] >= 0.0) else 0.0
        self._STEP = np.zeros(1, dtype=np.int64)
        self._RNG = np.array([c.generate_state(1, dtype=np.uint64)[0] for c in streams], dtype=np.uint64)
        self._inputs = np.zeros(6)
        self._MODE = np.array([K.INPUT_PULSES], dtype=np.int64)    # what the inputs are: K.INPUT_*
        # prime the sensor filter with the initial specific force so it starts settled
        self._AUX[K.A_SENS:K.A_SENS + 3] = self._initial_sensor_g()
        adxl335.output(self._AUX, self._RNG, self._P)               # and its counts (the kernel's own)
        if fitted:
            self._prime_parts()
        # the one handle compiled code takes (kernel.run, the SIL's loop): these same arrays,
        # shared, so they are only ever changed in place
        self._state = K.KernelState(X=self._X, ESC=self._ESC, AUX=self._AUX, STEP=self._STEP, RNG=self._RNG,
                                    MODE=self._MODE, P=self._P, POS=self._POS, SPIN=self._SPIN,
                                    CURVE_US=self._CURVE_US, CURVE_RPM=self._CURVE_RPM, MIS=self._MIS,
                                    inputs=self._inputs)

    @property
    def kernel_state(self) -> K.KernelState:
        """The plant's arrays as one handle for compiled code (see sil/plant/kernel.py)."""
        return self._state

    def _apply_params(self, sp: SimParams) -> None:
        P, s, g0, wd = self._P, self.airframe.adxl335, adxl335.STANDARD_G, self.world_draw
        P[K.P_WIND:K.P_WIND + 3] = sp.wind_ned()
        P[K.P_TURB_SIGMA], P[K.P_TURB_TC] = worlds.turbulence(self._af, sp)
        P[K.P_THRUST_MUL:K.P_THRUST_MUL + 6] = sp.thrust_multipliers()
        P[K.P_SENS_BIAS:K.P_SENS_BIAS + 3] = [b + d + fb / g0 for b, d, fb in zip(
            s.bias_g, wd.accel_offset_g, (sp.SIM_ACC1_BIAS_X, sp.SIM_ACC1_BIAS_Y, sp.SIM_ACC1_BIAS_Z))]
        self._MIS[:] = adxl335.misalignment_matrix(s, wd.accel_sensitivity_error,
                                                   (sp.SIM_ACC1_SCAL_X, sp.SIM_ACC1_SCAL_Y, sp.SIM_ACC1_SCAL_Z))
        P[K.P_READ_SIGMA] = sp.SIM_ACC1_RND / g0
        P[K.P_STUCK_MASK] = sp.SIM_ACC1_STUCK
        P[K.P_PART_FAIL] = ((parts.MPU6000 if sp.SIM_GYR_FAIL_MSK & 1 else 0)
                            | (parts.MS5611 if sp.SIM_BARO_DISABLE else 0) | (parts.GPS if sp.SIM_GPS_DISABLE else 0))
        if int(P[K.P_PARTS]) & parts.GPS:
            gps.set_faults(P, sp)
        P[K.P_BARO_FREEZE] = float(sp.SIM_BARO_FREEZE)

    def check_params(self, sp: SimParams) -> None:
        """ValueError if this plant cannot fly these parameters (wind in the ideal world)."""
        worlds.check_wind(self._af, self.config.world, sp)

    def set_params(self, sp: SimParams) -> None:
        """Change environment and fault parameters mid-flight (a scenario's fault injection).
        Everything acts in the kernel from its next step on: the same in every loop."""
        self.check_params(sp)
        self.params = sp
        self._apply_params(sp)

    def reset(self) -> None:
        """Back to the initial state, as at construction: the configured initial pose and motion
        (by default home, level, at rest, on the ground), the ESCs unarmed, the motors still, the
        sensor's filter settled, no touchdown or crash recorded, and every random stream drawn
        again from the seed (the same draws as at the start). The SIM_* parameters in force stay
        (set mid-flight, they are the environment, as ArduPilot's SIM_ parameters outlive a
        reboot); the world's draw is the seed's, so the same. Time goes on: the step count is
        kept, so simulated time never goes back (the SIL's reset, sil/runner/sim.py)."""
        fresh = Plant(self.airframe, replace(self.config, params=self.params))
        for name in ("_X", "_ESC", "_AUX", "_RNG", "_inputs", "_MODE", "_P", "_MIS"):
            getattr(self, name)[:] = getattr(fresh, name)          # in place: the kernel's handle holds these

    # --- inputs ------------------------------------------------------------------------------
    def set_pulses(self, pulses_us: Sequence[float]) -> None:
        """Six ESC pulse widths in us (400 Hz frames). NaN or 0 means no pulse; never raises."""
        self._MODE[0] = K.INPUT_PULSES
        try:
            self._inputs[:] = pulses_us            # the common case: six numbers
            return
        except (TypeError, ValueError):
            pass
        for i in range(6):
            try:
                self._inputs[i] = float(pulses_us[i])
            except (TypeError, ValueError, IndexError):
                self._inputs[i] = math.nan

    def set_rpm(self, rpm: Sequence[float]) -> None:
        """Bypass the ESCs and command six rotor speeds directly (open-loop replays)."""
        self._MODE[0] = K.INPUT_RPM_IDEAL if self.config.ideal_motors else K.INPUT_RPM
        self._inputs[:] = [float(v) for v in rpm]

    # --- time ----------------------------------------------------------------------------------
    @property
    def step_count(self) -> int:
        return int(self._STEP[0])

    @property
    def time_ns(self) -> int:
        return self.step_count * self.dt_ns

    @property
    def time(self) -> float:
        return self.time_ns * 1e-9

    def steps_for(self, duration_s: float) -> int:
        n = duration_s * 1e9 / self.dt_ns
        if abs(n - round(n)) > 1e-6:
            raise ValueError(f"{duration_s} s is not a whole number of {self.dt_ns * 1e-9} s steps")
        return int(round(n))

    def advance(self, duration_s: float) -> None:
        self.advance_steps(self.steps_for(duration_s))

    def advance_steps(self, n: int) -> None:
        if n > 0:
            K.run(n, self._state)

    # --- outputs -------------------------------------------------------------------------------
    def accel_g(self) -> np.ndarray:
        """The ADXL335's filtered output on its three axes, in g (before the ADC)."""
        return self._AUX[K.A_SENS:K.A_SENS + 3].copy()

    def adc_counts(self) -> tuple[int, int, int]:
        """ADC counts on the three accelerometer channels, as the firmware reads them now: the
        kernel's (faults included), the same the compiled SIL loop reads."""
        c = self._AUX
        return (int(c[K.A_COUNTS]), int(c[K.A_COUNTS + 1]), int(c[K.A_COUNTS + 2]))

    def part_words(self) -> tuple[tuple[int, ...], tuple[int, int], int]:
        """The gyro board's parts for the lockstep frame: (the MPU-6000's seven data registers
        0x3B-0x48 as u16, the MS5611's D1 and D2, the alive bitmask: bit 0 MPU-6000, bit 1 MS5611).
        All zero on a board without them. The kernel's own parts.sense: it draws nothing."""
        imu, baro = np.zeros(7, dtype=np.uint16), np.zeros(2, dtype=np.uint32)
        alive = parts.sense(self._AUX, self._P, imu, baro)
        return tuple(int(v) for v in imu), (int(baro[0]), int(baro[1])), int(alive)

    def set_part_config(self, cfg: bytes) -> None:
        """A reply's part_cfg (8 bytes, the spec's order): acts from the parts' next sample on."""
        if len(cfg) != 8:
            raise ValueError(f"part_cfg is 8 bytes, got {len(cfg)}")
        parts.configure(self._P, np.frombuffer(bytes(cfg), dtype=np.uint8), False)

    def ms5611_prom(self) -> tuple[int, ...]:
        """The MS5611's eight PROM words (word 0 first; the CRC-4 in word 7's low nibble)."""
        if self.parts_draw is None:
            raise ValueError(f"board {self.config.board!r} has no MS5611")
        return ms5611.prom_words(self.parts_draw.prom_c, self.parts_draw.prom_serial)

    def truth(self) -> Truth:
        X, A = self._X, self._AUX
        q = tuple(float(v) for v in X[K.X_QUAT:K.X_QUAT + 4])
        return Truth(
            t=self.time,
            position_ned=tuple(float(v) for v in X[K.X_POS:K.X_POS + 3]),
            velocity_ned=tuple(float(v) for v in X[K.X_VEL:K.X_VEL + 3]),
            quaternion=q,
            euler_rad=euler_from_quaternion(q),
            rates_body=tuple(float(v) for v in X[K.X_RATE:K.X_RATE + 3]),
            rpm=tuple(float(v) for v in X[K.X_RPM:K.X_RPM + 6]),
            specific_force_body=tuple(float(v) for v in A[K.A_SF:K.A_SF + 3]),
            on_ground=bool(A[K.A_ON_GROUND]),
            touchdown_speed=float(A[K.A_TOUCH_SPEED]),
            touchdown_decel=float(A[K.A_IMPACT_ACC]),
            touchdowns=int(A[K.A_TOUCH_COUNT]),
            first_touchdown_speed=float(A[K.A_TOUCH_FIRST]),
            worst_touchdown_speed=float(A[K.A_TOUCH_WORST]),
            crashed=bool(A[K.A_CRASHED]),
            esc_armed=tuple(bool(v) for v in self._ESC[:, K.E_ARMED]),
            geodetic=gps.geodetic(self._P, X[K.X_POS], X[K.X_POS + 1], X[K.X_POS + 2]),
        )

    def state_vector(self) -> np.ndarray:
        """A copy of the raw state (pos, vel, quat, rates, rpm), for bit-exact comparisons."""
        return self._X.copy()

    def _prime_parts(self) -> None:
        """The parts at power-on: the board at ambient, the MPU-6000's filters settled on the
        initial rates and specific force (its registers 0 until it is woken), the MS5611's D1, D2."""
        A, P = self._AUX, self._P
        A[K.A_BOARD_T] = P[K.P_TB_AMBIENT]
        tb = A[K.A_BOARD_T] - 25.0
        gm, am = P[K.P_MPU_GM:K.P_MPU_GM + 9].reshape(3, 3), P[K.P_MPU_AM:K.P_MPU_AM + 9].reshape(3, 3)
        g = gm @ np.degrees(self._X[K.X_RATE:K.X_RATE + 3]) + P[K.P_MPU_GOFF:K.P_MPU_GOFF + 3] \
            + P[K.P_MPU_GTC:K.P_MPU_GTC + 3] * tb
        a = am @ (self._initial_specific_force() / P[K.P_G0]) + P[K.P_MPU_AOFF:K.P_MPU_AOFF + 3] \
            + P[K.P_MPU_ATC:K.P_MPU_ATC + 3] * tb
        A[K.A_MPU_G:K.A_MPU_G + 3] = A[K.A_MPU_GPREV:K.A_MPU_GPREV + 3] = g
        A[K.A_MPU_A:K.A_MPU_A + 3] = A[K.A_MPU_APREV:K.A_MPU_APREV + 3] = a
        if int(P[K.P_PARTS]) & parts.MS5611:
            ms5611.raw(self._X, A, self._RNG, P)
        if int(P[K.P_PARTS]) & parts.GPS:
            gps.power_on(A, self._RNG, P)
        A[K.A_ALIVE] = parts.alive(P)

    def _initial_specific_force(self) -> np.ndarray:
        """The specific force at the start, body axes, m/s^2."""
        q = self._X[K.X_QUAT:K.X_QUAT + 4]
        R = np.empty((3, 3))
        rigid_body.rotation(q, R)
        if self.mount in FLYING_MOUNTS and not self._AUX[K.A_ON_GROUND]:
            F = np.empty(3)                          # in the air: thrust and drag over mass
            rigid_body.body_force(self._X, self._P, self._POS, self._P[K.P_WIND:K.P_WIND + 3], R, F)
            if self.mount == "mast":                 # the rod takes the horizontal force
                F = R[2, :] * (R[2, :] @ F)
            sf = F / self.airframe.body.mass_kg
        else:                                        # at rest: a = 0, so f = R^T (0, 0, -g)
            sf = -R[2, :] * self.airframe.body.gravity_mps2
        return sf

    def _initial_sensor_g(self) -> np.ndarray:
        """The ADXL335 filter starts settled on the initial specific force."""
        sf = self._initial_specific_force()
        g = self._MIS @ (sf / adxl335.STANDARD_G) + self._P[K.P_SENS_BIAS:K.P_SENS_BIAS + 3]
        return np.clip(g, -self._P[K.P_SENS_FS], self._P[K.P_SENS_FS])
