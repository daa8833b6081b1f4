"""What the ground station knows, as one snapshot the UI draws from."""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

PHASES = {0: "LOCKED", 1: "ESC START", 2: "STANDBY", 3: "TAKEOFF", 4: "FLYING"}
FAILSAFES = {0: "none", 1: "DESCENDING (link lost)", 2: "LOCKED by failsafe"}
CRASHES = {1: "impact", 2: "tipped over"}    # HEXSIL_CRASH (firmware/src/crash.h); 0: none
RESULTS = {0: "ACCEPTED", 1: "TEMPORARILY REJECTED", 2: "DENIED", 3: "UNSUPPORTED", 4: "FAILED"}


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
    landed: bool = True                  # HEXSIL_STATE.landed: touchdown detected
    clock_hz: int | None = None          # HEXSIL_STATE.clock_hz: the CPU clock the board measured
    clock_ok: bool = True                # ...is the one its firmware was built for (else no unlock)
    held: bool = True                    # HEXSIL_STATE.held: the accelerometer sees gravity (seat, ground)
    level_refusals: int = 0              # HEXSIL_STATE.level_refusals: unlocks refused, not level
    level_refused: bool = False          # ...one more since the last unlock that went through
    level_refusals_ok: int = 0           # the count when an unlock last went through
    crash: int = 0                       # HEXSIL_STATE.crash: the crash check stopped the motors (CRASHES)
    crash_count: int = 0                 # HEXSIL_STATE.crash_count: crashes since the craft started
    roll: float = 0.0                    # rad, telemetry
    pitch: float = 0.0
    yaw: float = 0.0
    rpm: tuple[int, ...] = (0,) * 6
    pulse_us: tuple[int, ...] = (0,) * 6
    truth: object | None = None          # HEXSIL_TRUTH
    truth_age: float | None = None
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
    def crash_name(self) -> str | None:
        """What the crash check saw, until the next unlock that goes through; None: no crash."""
        return CRASHES.get(self.crash, f"cause {self.crash}") if self.crash else None

    @property
    def phase_name(self) -> str:
        return PHASES.get(self.phase, "unknown") if self.phase is not None else "no data"
