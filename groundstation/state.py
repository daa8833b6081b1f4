"""What the ground station knows, as one snapshot the UI draws from, and what the pilot is
warned of (pure functions of a snapshot, so the tests can ask them directly)."""
from __future__ import annotations

import math
import threading
from collections import deque
from dataclasses import dataclass, field

from hexsil.protocol.generated.gyro_board import GYRO_LSB_PER_DPS
from hexsil.protocol.geodesy import distance_bearing
from hexsil.protocol.sim_control import text_of
from hexsil.sil.airframe.board import list_boards, load_board

PHASES = {0: "LOCKED", 1: "ESC START", 2: "STANDBY", 3: "TAKEOFF", 4: "FLYING"}
FAILSAFES = {0: "none", 1: "DESCENDING (link lost)", 2: "LOCKED by failsafe"}
CRASHES = {1: "impact", 2: "tipped over"}    # HEXSIL_CRASH (firmware/src/crash.h); 0: none
RESULTS = {0: "ACCEPTED", 1: "TEMPORARILY REJECTED", 2: "DENIED", 3: "UNSUPPORTED", 4: "FAILED", 5: "IN PROGRESS"}
IN_PROGRESS = 5          # MAV_RESULT_IN_PROGRESS: an unlock the level calibration decides; its outcome follows
SIM_COMMANDS = {1: "reset", 2: "param", 3: "keys"}      # HEXSIL_SIM_CMD (protocol/sim_control.py)
BOARDS = {b.id: b.name for b in map(load_board, list_boards())}   # HEXSIL_STATE.board (sil/airframe/boards)
GYRO_BOARD = load_board("gyro").id   # its RAW_IMU carries the MPU-6000
PAPER_BOARD = load_board("paper").id  # the accelerometer alone: blind to its tilt in free flight
# SYS_STATUS's sensor bits (MAV_SYS_STATUS_SENSOR_*): the gyro board's MPU-6000 and MS5611
SENSOR_GYRO, SENSOR_ACCEL, SENSOR_BARO = 1, 2, 8
SENSOR_IMU = SENSOR_GYRO | SENSOR_ACCEL
VERT_STATES = {0: "brake", 1: "hold", 2: "climb", 3: "descent", 4: "landed"}   # HEXSIL_VERT_STATE

# A value is fresh while its message came within this many seconds (the slowest telemetry, the
# 1 Hz heartbeat aside, is HEXSIL_STATE at 5 Hz, slower at 9600 baud: docs/firmware.md).
FRESH_S = 1.5
# Fast descent near the ground: sinking faster than SINK_MS with impact in under IMPACT_S.
# 3 m/s is the crash check's impact speed (docs/firmware.md, the crash check).
SINK_MS, IMPACT_S, CRASH_SPEED_MS = 1.0, 4.0, 3.0
# Free flight on the paper's board: time until the tilt first passes 5 degrees, measured
# hands off over 16 seeds (docs/firmware.md, the limits): realistic world median 1.0 s (the
# earliest 0.6 s); ideal world the first of 16 at 14.3 s. Yellow from WARN_SHARE of the first,
# red past each.
TIME_TO_5DEG_S = ((0.6, "realistic, earliest"), (1.0, "realistic, median"), (14.3, "ideal, first"))
WARN_SHARE = 0.8


@dataclass
class Snapshot:
    connected: bool = False
    port_error: str = ""
    link_lost: bool = True
    heartbeat_age: float | None = None
    packets_per_s: float = 0.0
    rx_errors: int = 0
    fc_parse_errors: int = 0
    quality: float = 0.0                 # % of the vehicle's messages that arrived (sequence numbers)
    armed: bool = False
    phase: int | None = None
    failsafe: int = 0
    last_ack: str = ""
    ack_seq: int = 0                     # COMMAND_ACKs heard so far
    ack_command: int | None = None
    ack_result: int | None = None
    sil_told: bool = False               # GsConfig.sil: `hexsil run` said this is a SIL
    sim_ack_seq: int = 0                 # the SIL's control answers (HEXSIL_SIM_COMMAND_ACK) heard so far
    sim_ack_command: int | None = None
    sim_ack_result: int | None = None
    sim_ack_text: str = ""
    landed: bool = True                  # HEXSIL_STATE.landed: touchdown detected
    clock_hz: int | None = None          # HEXSIL_STATE.clock_hz: the CPU clock the board measured
    clock_ok: bool = True                # ...is the one its firmware was built for (else no unlock)
    held: bool = True                    # HEXSIL_STATE.held: the accelerometer sees gravity (seat, ground)
    level_refusals: int = 0              # HEXSIL_STATE.level_refusals: unlocks refused, not level
    level_refused: bool = False          # ...one more since the last unlock that went through
    level_refusals_ok: int = 0           # the count when an unlock last went through
    crash: int = 0                       # HEXSIL_STATE.crash: the crash check stopped the motors (CRASHES)
    crash_count: int = 0                 # HEXSIL_STATE.crash_count: crashes since the craft started
    board: int | None = None             # HEXSIL_STATE.board (BOARDS); None: a firmware without it
    sensors_present: int = 0             # SYS_STATUS onboard_control_sensors_present / _health
    sensors_health: int = 0
    sensors_enabled: int = 0             # ...enabled: in use (a part still coming up is present, not enabled)
    press_hpa: float | None = None       # SCALED_PRESSURE: the MS5611's, hPa and degC
    gps: object | None = None            # GPS_RAW_INT, the last (the gyro board's u-blox: gps_lines)
    home: object | None = None           # HOME_POSITION, the last: where the flight began
    position: object | None = None       # GLOBAL_POSITION_INT, the last
    baro_temp_c: float | None = None
    gyro_dps: tuple[float, float, float] | None = None   # RAW_IMU on the gyro board: the MPU-6000's, sensor axes
    roll: float = 0.0                    # rad, telemetry
    pitch: float = 0.0
    yaw: float = 0.0
    rpm: tuple[int, ...] = (0,) * 6
    pulse_us: tuple[int, ...] = (0,) * 6
    truth: object | None = None          # HEXSIL_TRUTH
    # what the pilot's link adds (app.PilotLink.snapshot, from PilotTelemetry)
    ages: dict = field(default_factory=dict)   # message type -> s since it was heard (absent: never)
    climb_est: float | None = None       # HEXSIL_STATE.climb_est_cms, m/s up
    height_est: float | None = None      # HEXSIL_STATE.height_est_dm, m above takeoff
    vert_state: int | None = None
    vert_mode: int | None = None
    trim_rpm: int | None = None
    load_pct: float | None = None        # SYS_STATUS.load: the board's main-loop load (firmware/src/scheduler.h)
    craft_keys: frozenset = frozenset()  # HEXSIL_STATE.keys: what the craft takes as held
    ground_keys: frozenset = frozenset() # what this ground station is sending
    roll_est: float | None = None        # HEXSIL_STATE roll/pitch estimate, rad
    pitch_est: float | None = None
    free_flight_s: float | None = None   # firmware time since free flight began (held 0, flying)
    motor_lost: int | None = None        # HEXSIL_STATE.motor_lost: the motor the craft named lost, this flight
    motor_loss_ms: int | None = None     # ...and how long it took to name it (firmware/src/motor_loss.h)
    log: list = field(default_factory=list)    # (wall time, text): the rolling command log
    hb_armed: bool | None = None         # what the last heartbeat said (armed: the fastest source)
    commands: deque = field(default_factory=lambda: deque(maxlen=8))
    history: deque = field(default_factory=lambda: deque(maxlen=240))   # (t, roll, pitch, alt)
    trail: deque = field(default_factory=lambda: deque(maxlen=400))     # (n, e, alt)

    @property
    def altitude(self) -> float | None:
        return -self.truth.z if self.truth is not None else None

    @property
    def in_flight(self) -> bool:
        """Flying or taking off, and not on the ground: the craft refuses a plain lock."""
        return self.phase in (3, 4) and not self.landed

    @property
    def flies_sil(self) -> bool:
        """The craft is the SIL's: `hexsil run` said so, or its truth channel is heard now (a real
        craft has none). Only then is its control channel (the reset) offered."""
        return self.sil_told or not self.stale_truth

    @property
    def crash_name(self) -> str | None:
        """What the crash check saw, until the next unlock that goes through; None: no crash."""
        return CRASHES.get(self.crash, f"cause {self.crash}") if self.crash else None

    @property
    def board_name(self) -> str:
        return "unknown" if self.board is None else BOARDS.get(self.board, f"id {self.board}")

    @property
    def phase_name(self) -> str:
        return PHASES.get(self.phase, "unknown") if self.phase is not None else "no data"

    def age(self, kind: str) -> float | None:
        return self.ages.get(kind)

    def stale(self, kind: str) -> bool:
        """The value from this message is not current: the link is lost, or the message is late."""
        a = self.ages.get(kind)
        if kind == "HEXSIL_TRUTH":           # the SIL's own socket, not the radio link
            return a is None or a > FRESH_S
        return a is None or not self.connected or a > FRESH_S

    @property
    def stale_truth(self) -> bool:
        return self.stale("HEXSIL_TRUTH")

    @property
    def true_climb(self) -> float | None:
        return -self.truth.vz if self.truth is not None else None

    @property
    def true_euler(self) -> tuple[float, float, float] | None:
        return euler_from_quat(self.truth.q) if self.truth is not None else None


def gyro_dps(m) -> tuple[float, float, float]:
    """RAW_IMU's gyro counts (the gyro board: the MPU-6000's, at the drivers' full scale) in deg/s."""
    return (m.xgyro / GYRO_LSB_PER_DPS, m.ygyro / GYRO_LSB_PER_DPS, m.zgyro / GYRO_LSB_PER_DPS)


def ack_text(m, sysid: int) -> str:
    """A COMMAND_ACK as the log shows it; one addressed to another station says so (the craft
    answers a station it does not obey DENIED, and every listener hears it)."""
    to = "" if m.target_system in (0, sysid) else f" (to station {m.target_system})"
    return f"{m.command}: {RESULTS.get(m.result, m.result)}{to}"


def quat_from_euler(roll: float, pitch: float, yaw: float):
    """roll, pitch, yaw (rad, ZYX) -> (w, x, y, z), body FRD to world NED."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy)


def euler_from_quat(q) -> tuple[float, float, float]:
    """(w, x, y, z) body FRD -> world NED: roll, pitch, yaw in rad (ZYX)."""
    w, x, y, z = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def age_style(age: float | None) -> str:
    """Grey that darkens with the age of a stale value."""
    if age is None:
        return "grey35"
    return "grey70" if age < 3 else "grey50" if age < 10 else "grey35"


def stale_note(s: Snapshot, kind: str) -> str:
    a = s.ages.get(kind)
    return "never heard" if a is None else f"{a:.0f} s old" if a >= 10 else f"{a:.1f} s old"


GPS_FIXES = {0: "no GPS", 1: "no fix", 2: "2D fix", 3: "3D fix"}   # GPS_FIX_TYPE, as the firmware reports it


def gps_lines(s: Snapshot) -> list[str]:
    """The GPS as GPS_RAW_INT says: the fix, satellites, HDOP and accuracy; then where it is."""
    g = s.gps
    if g is None:
        return []
    fix = GPS_FIXES.get(g.fix_type, f"fix {g.fix_type}")
    if g.fix_type < 3:
        return [f"GPS    {fix}"]
    lines = [f"GPS    {fix} {g.satellites_visible} sats hdop {g.eph / 100:.1f} +-{g.h_acc / 1000:.1f} m",
             f"       {g.lat * 1e-7:.7f} {g.lon * 1e-7:.7f} {g.alt / 1000:.1f} m"]
    if s.home is not None and s.position is not None:
        dist, bearing = distance_bearing(s.home.latitude, s.home.longitude, s.position.lat, s.position.lon)
        lines.append(f"home   {dist:.1f} m at {bearing:03.0f}\N{DEGREE SIGN}, {s.position.relative_alt / 1000:+.1f} m")
    return lines


def motor_lost_warning(s: Snapshot) -> str | None:
    """A motor the craft named lost: which, how soon, and what it does about it, from what its
    vertical law is doing (firmware/src/motor_loss.h; HX_ML_ACTION 0 lands, 1 holds)."""
    if s.motor_lost is None:
        return None
    if not s.armed or s.landed or s.vert_state == 4:
        doing = "down on the other four"
    elif s.vert_state == 3:
        doing = "landing on the other four, yaw given up"
    else:
        doing = "holding on the other four, yaw given up: 8 lands"
    named = f" (named in {s.motor_loss_ms / 1000:.2f} s)" if s.motor_loss_ms else ""
    return f"MOTOR m{s.motor_lost} LOST{named}: {doing}"


def descent_warning(s: Snapshot) -> str | None:
    """Sinking fast near the ground: the truth when the SIL sends it, else the craft's estimates."""
    if s.truth is not None and not s.stale_truth:
        climb, height, src = s.true_climb, s.altitude, ""
    else:
        climb, height, src = s.climb_est, s.height_est, " (estimated)"
    if climb is None or height is None or s.landed or s.phase not in (3, 4) or climb > -SINK_MS:
        return None
    impact_s = max(height, 0.0) / -climb
    if impact_s > IMPACT_S:
        return None
    hard = " HARD" if -climb > CRASH_SPEED_MS else ""
    return f"SINKING{hard} {-climb:.1f} m/s at {max(height, 0.0):.1f} m: ground in {impact_s:.1f} s{src}"


def tilt_warning(s: Snapshot) -> tuple[str, bool] | None:
    """Free flight on the paper's board (held 0): the tilt is unseen, and the measured time to 5
    degrees runs out. (text, past): yellow from WARN_SHARE of the first figure, red once past one.
    Not on another board (the gyro board sees its tilt; the figures are the paper board's); a
    firmware that does not say its board (board None) is taken for the paper's, as before."""
    t = s.free_flight_s
    if t is None or s.board not in (None, PAPER_BOARD):
        return None
    passed = [(limit, what) for limit, what in TIME_TO_5DEG_S if t >= limit]
    if passed:
        limit, what = passed[-1]
        return f"free flight {t:.1f} s > {limit:g} s to 5\N{DEGREE SIGN} ({what})", True
    limit, what = TIME_TO_5DEG_S[0]
    if t >= WARN_SHARE * limit:
        return f"free flight {t:.1f} s: nearing {limit:g} s to 5\N{DEGREE SIGN} ({what})", False
    return None


class PilotTelemetry:
    """What the pilot's screen needs beyond RadioLink's snapshot: when each message was heard,
    HEXSIL_STATE's vertical fields and keys, the free-flight clock, and the rolling command log.
    Fed on the link thread (feed), read on the UI thread (fill)."""

    def __init__(self, log_len: int = 64, sysid: int = 255) -> None:
        self.sysid = sysid               # this station's: an ACK to another is marked as such
        self._lock = threading.Lock()
        self.heard: dict[str, float] = {}
        self.state = None
        self.load = None                 # SYS_STATUS.load, permille
        self._free_from_ms: int | None = None
        self._free_ms: int | None = None
        self.log: deque = deque(maxlen=log_len)
        self._truth_obj = None

    def feed(self, m, now: float) -> None:
        kind = m.get_type()
        with self._lock:
            self.heard[kind] = now
            if kind == "HEXSIL_STATE":
                self.state = m
                free = m.phase == 4 and not m.held and not m.landed and m.clock_hz != 0
                if free:
                    if self._free_from_ms is None:
                        self._free_from_ms = m.time_boot_ms
                    self._free_ms = m.time_boot_ms - self._free_from_ms
                else:
                    self._free_from_ms = self._free_ms = None
            elif kind == "SYS_STATUS":
                self.load = m.load
            elif kind == "COMMAND_ACK":
                self._ack(now, m)
            elif kind == "HEXSIL_SIM_COMMAND_ACK":
                what = SIM_COMMANDS.get(m.command, f"command {m.command}")
                verdict = "ok" if m.result == 0 else "REFUSED" if m.result == 2 else RESULTS.get(m.result, m.result)
                self._add(now, f"SIL {what}: {verdict}: {text_of(m.text)}")
            elif kind == "STATUSTEXT":
                self._add(now, f"craft: {m.text}")

    def _ack(self, now: float, m) -> None:
        """One line per answer; an outcome after IN PROGRESS (the unlock's, once the level
        calibration has decided) replaces that line, with how long it took."""
        text = "ACK " + ack_text(m, self.sysid)
        if m.result != IN_PROGRESS and m.target_system in (0, self.sysid):
            waiting = f"ACK {m.command}: {RESULTS[IN_PROGRESS]}"
            for i in range(len(self.log) - 1, -1, -1):
                t0, _, key, old, n = self.log[i]
                if old == waiting:
                    self.log[i] = (t0, now, key, f"{text} ({now - t0:.1f} s)", 1)
                    return
        self._add(now, text)

    def sent(self, now: float, text: str, key: int | None = None, hold_s: float = 0.6) -> None:
        """A command went out. A key pressed again (or repeated) within its hold time extends
        the line it has, so a held key is one line with its duration, and each new press is a line."""
        with self._lock:
            if key is not None and self.log:
                t0, t1, k, txt, n = self.log[-1]
                if k == key and now - t1 <= hold_s:
                    self.log[-1] = (t0, now, k, txt, n + 1)
                    return
            self.log.append((now, now, key, text, 1))

    def _add(self, now: float, text: str) -> None:
        self.log.append((now, now, None, text, 1))

    def truth_seen(self, truth, now: float) -> None:
        with self._lock:
            if truth is not None and truth is not self._truth_obj:
                self._truth_obj = truth
                self.heard["HEXSIL_TRUTH"] = now

    def fill(self, s: Snapshot, now: float) -> Snapshot:
        with self._lock:
            s.ages = {k: now - t for k, t in self.heard.items()}
            s.log = list(self.log)
            m = self.state
            free = self._free_ms
            load = self.load
        s.hb_armed = s.armed if "HEARTBEAT" in s.ages else None
        st_age, hb_age = s.ages.get("HEXSIL_STATE"), s.ages.get("HEARTBEAT")
        if m is not None and s.phase is not None and (hb_age is None or st_age <= hb_age):
            s.armed = s.phase != 0           # the phase comes 5x as often as the heartbeat
        if m is not None:
            s.craft_keys = frozenset(k + 1 for k in range(9) if m.keys >> k & 1)
            s.roll_est, s.pitch_est = math.radians(m.roll_est_cdeg / 100), math.radians(m.pitch_est_cdeg / 100)
            if m.clock_hz:                   # the extensions are there
                s.climb_est, s.height_est = m.climb_est_cms / 100, m.height_est_dm / 10
                s.vert_state, s.vert_mode, s.trim_rpm = m.vert_state, m.vert_mode, m.trim_rpm
            if lost := getattr(m, "motor_lost", 0):     # a firmware from before the field: none
                s.motor_lost, s.motor_loss_ms = lost, m.motor_loss_ms
        s.free_flight_s = None if free is None else free / 1000
        s.load_pct = None if load is None else load / 10
        return s
