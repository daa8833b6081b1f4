"""The free-flight goals of issue 30, measured: the studies the tests and the benchmark share
(tests/sil/test_free_flight.py, bench/bench_free_flight.py), flown through the firmware in the
SIL on the gyro board, in the realistic world (the parts' offsets and the craft drawn from the
seed), in 1.5 m/s of turbulence, with one motor 5% weak (which one: from the seed). Each study
returns a record of the truth's figures beside its flight (vertical.Flight):

- hands_off: a climb to 5 m on 7, then no key: the tilt's peak and the height's peak error from
  10 s after the release (120 s: goal 1; 10 minutes: goal 4);
- tilt_step: a tilt key (3-6) held 2 s at 5 m and released: how soon level, how far past it;
- failsafe: the link lost at a height (10, 50, 100 m): the first touchdown's speed, the
  contacts, where the motors stopped;
- landing: 8 held from 5 m: the first touchdown's speed.

The pilot unlocks, and again each second while the craft stays locked (as a person presses 9
again when the pre-arm checks refuse), and takes off on 7 at standby: the times below are from
that takeoff. For one study (hold, keys, failsafe, hover, land) and one seed, to tune against:

    .venv/bin/python -m hexsil.sil.scenarios.free_flight hover --seed 3 [--trace 1] [--fw-param ATC_ANG_RLL_P=3]
"""
from __future__ import annotations

import argparse
import functools
import math
from dataclasses import dataclass, field, fields
from typing import ClassVar

import numpy as np

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from hexsil.protocol.params import BY_NAME
from hexsil.sil.scenarios.vertical import SAMPLE_S, TAKEOFF_CLIMB_M, TAKEOFF_S, UNLOCK_S, FailsafePlan, Flight, fly_live

TURBULENCE_MPS = 1.5
WEAK_MOTOR_MUL = 0.95
CLIMB_TO_M = 5.0
CLIMB_S = CLIMB_TO_M - TAKEOFF_CLIMB_M   # 7 held this long climbs to ~5 m at 1 m/s
SETTLE_S = 10.0              # the hold's figures count from this long after the release
HOLD_S = 120.0               # goal 1: hands off this long after the release
HOVER_S = 600.0              # goal 4
KEY_AFTER_S = 10.0           # a tilt key this long after the climb's release (settled, as SETTLE_S)
KEY_S = 2.0
KEY_WATCH_S = 6.0            # the flight goes on this long after the tilt key's release
LEVEL_DEG = 1.0              # level: the true tilt under this
OVERSHOOT_WINDOW_S = 3.0     # past level the other way, counted this long after the release (later: turbulence)
ANGLE_MAX_DEG = BY_NAME["ANGLE_MAX"].default / 100.0   # the tilt a full key asks for (firmware/config.toml)
LAND_AFTER_S = 5.0           # 8 this long after the climb's release
LAND_WITHIN_S = 60.0         # ...and held down at most this long (from 5 m: ~10 s)
FAILSAFE_HEIGHTS_M = (10.0, 50.0, 100.0)
ON_GROUND_S = 10.0           # a descent's flight ends this long on the ground (the lock comes within 1 s)
UNLOCK_EVERY_S = 1.0         # a refused unlock pressed again this often...
GIVE_UP_S = 30.0             # ...until this: a craft still locked never flies
TILT_KEYS = {3: ("roll_deg", -1), 4: ("roll_deg", 1), 5: ("pitch_deg", -1), 6: ("pitch_deg", 1)}   # protocol/keys.toml


def weak_motor(seed: int) -> int:
    """The motor (1..6) the seed weakens: each in turn, so that 6 seeds see them all."""
    return (seed - 1) % 6 + 1


def conditions(seed: int, *, board: str = "gyro", world: str = "realistic", mount: str = "free",
               turbulence_mps: float = TURBULENCE_MPS, weak_mul: float = WEAK_MOTOR_MUL) -> dict:
    """The goals' [sim] for a seed (the defaults), or another board, world or mount for checking
    the figures where the craft flies (turbulence 0 in the ideal world, which has no drag to carry it)."""
    params = [f"SIM_ENGINE_FAIL={1 << (weak_motor(seed) - 1)}", f"SIM_ENGINE_MUL={weak_mul}"] if weak_mul != 1.0 else []
    if turbulence_mps > 0:
        params.append(f"SIM_WIND_TURB={turbulence_mps}")
    return {"seed": seed, "board": board, "world": world, "mount": mount, "params": params}


@dataclass(frozen=True)
class Goal:
    what: str
    figure: str            # the record's field
    limit: float           # met at or below (above: at or above)
    unit: str = ""
    above: bool = False

    def met(self, record) -> bool:
        v = getattr(record, self.figure)
        return v >= self.limit if self.above else v <= self.limit

    def worst(self, values: list[float]) -> float:
        return min(values) if self.above else max(values)

    def __str__(self) -> str:
        return f"{self.what} ({self.figure} {'>=' if self.above else '<='} {self.limit:g}{' ' + self.unit if self.unit else ''})"


@dataclass
class Pilot:
    """The goals' pilot (vertical.fly_live's): unlocks, takes off at standby, then holds `keys`
    ((keys,), from the takeoff, for_s), falls silent for good `silent_s` after the takeoff, and
    ends the flight `end_s` after it, or ON_GROUND_S after the craft is down from `land_from_s` on."""
    keys: tuple = ()
    end_s: float = 0.0
    silent_s: float | None = None
    land_from_s: float = math.inf
    takeoff_s: float = math.inf      # when it took off: inf until then
    _unlock_s: float = field(default=UNLOCK_S, init=False, repr=False)     # the next press of 9
    _ground_s: float = field(default=math.inf, init=False, repr=False)     # on the ground since

    @property
    def duration_s(self) -> float:
        return GIVE_UP_S + self.end_s

    def __call__(self, t: float, now: dict, gcs) -> bool:
        if math.isinf(self.takeoff_s):
            if t >= TAKEOFF_S and now["phase"] == mavlink.HEXSIL_PHASE_STANDBY:
                self.takeoff_s = t
                for keys, at, for_s in self.keys:
                    gcs.hold(set(keys), t + at, for_s)
                if self.silent_s is not None:
                    gcs.silence(t + self.silent_s, self.end_s)
            elif now["phase"] <= mavlink.HEXSIL_PHASE_LOCKED and t >= self._unlock_s:
                gcs.unlock(t)
                self._unlock_s = t + UNLOCK_EVERY_S
            return t < GIVE_UP_S
        since = t - self.takeoff_s
        self._ground_s = (min(self._ground_s, t) if now["on_ground"] and since >= self.land_from_s else math.inf)
        return since < self.end_s and t - self._ground_s < ON_GROUND_S


def _fly(name: str, pilot: Pilot, sim: dict, backend: str) -> Flight:
    return fly_live(name, pilot.duration_s, sim, pilot, backend)


@dataclass(frozen=True)
class Study:
    """What every record has: the flight, its seed, and the takeoff (s, the flight's clock; inf:
    the craft never took off, flight.texts says why). The other fields are its figures."""
    flight: Flight = field(repr=False)      # a failed assertion's repr: the figures, not the samples
    seed: int
    takeoff_s: float

    GOALS: ClassVar[tuple[Goal, ...]] = ()

    def figures(self) -> dict[str, float]:
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("flight", "seed")}

    def failed(self) -> list[Goal]:
        return [g for g in self.GOALS if not g.met(self)]

    def report(self) -> str:
        lines = [f"{type(self).__name__}, seed {self.seed}:"]
        for name, v in self.figures().items():
            lines.append(f"  {name:22s} {v:10.3f}" if isinstance(v, float) else f"  {name:22s} {v!s:>10}")
        for g in self.GOALS:
            lines.append(f"  {'ok  ' if g.met(self) else 'FAIL'} {g}: {getattr(self, g.figure):.3f}")
        if math.isinf(self.takeoff_s):
            lines.append(f"  never took off; the firmware said: {list(dict.fromkeys(self.flight.texts))}")
        return "\n".join(lines)


def _peak(values: np.ndarray) -> float:
    """The peak of a window's values; inf for an empty window (the flight ended before it)."""
    return float(np.max(values)) if len(values) else math.inf


@dataclass(frozen=True)
class HandsOff(Study):
    FOR_S: ClassVar[float]    # hands off this long after the release

    release_s: float          # 7 released at ~5 m
    from_s: float             # the figures' window: SETTLE_S after the release...
    to_s: float               # ...to the end of the hold
    height_held_m: float      # the true height over the window's first second (nan: on the ground then)
    height_error_m: float     # the true height's peak distance from it in the window (inf: no height held)
    tilt_peak_deg: float      # the true tilt's peak in the window
    estimate_error_m: float   # the firmware's height estimate's peak error in the window (its own zero: takeoff)
    contacts: int             # touchdowns since the takeoff (0: it stayed up)
    heading_drift_dps: float  # the true heading's mean rate in the window, no yaw key held (the gyro's bias left)
    ALSO: ClassVar[tuple] = (("heading drift, no goal", "heading_drift_dps", "deg/s"),)   # measured beside the goals


@dataclass(frozen=True)
class Hold(HandsOff):
    """Goal 1: hands off 120 s after a climb to 5 m."""
    FOR_S = HOLD_S
    GOALS = (Goal("tilt peak", "tilt_peak_deg", 2.0, "deg"), Goal("height within +-0.5 m", "height_error_m", 0.5, "m"))


@dataclass(frozen=True)
class Hover(HandsOff):
    """Goal 4: a 10-minute hover, hands off."""
    FOR_S = HOVER_S
    GOALS = (Goal("height within +-1 m", "height_error_m", 1.0, "m"),)


def hands_off(seed: int, kind: type[HandsOff] = Hold, *, sim: dict | None = None,
              backend: str = "inproc") -> HandsOff:
    """Climb to 5 m on 7, release, no key for kind.FOR_S (Hold: goal 1; Hover: goal 4).
    sim: the [sim] flown (default: conditions(seed))."""
    pilot = Pilot(keys=(((7,), 0.0, CLIMB_S),), end_s=CLIMB_S + kind.FOR_S)
    f = _fly(f"hands-off-{kind.FOR_S:g}s", pilot, sim or conditions(seed), backend)
    release = pilot.takeoff_s + CLIMB_S
    t0, t1 = release + SETTLE_S, release + kind.FOR_S
    w = f.between(t0, t1)
    first = w[f.t[w] < t0 + 1.0]
    up = len(first) > 0 and not any(f.samples[i]["on_ground"] for i in first)
    held = float(f.alt[first].mean()) if up else math.nan    # on the ground is no height held (a crash lies at 0)
    est = np.array([f.samples[i]["height_est"] - f.alt[i] for i in w])
    yaw = np.unwrap(np.radians([f.samples[i]["yaw_deg"] for i in w]))
    drift = float(np.degrees(yaw[-1] - yaw[0]) / (f.t[w[-1]] - f.t[w[0]])) if len(w) > 1 else math.nan
    return kind(f, seed, pilot.takeoff_s, release, t0, t1, held, _peak(np.abs(f.alt[w] - held)) if up else math.inf,
                _peak(f.tilt_deg[w]), _peak(np.abs(est)), f.last()["touchdowns"], drift)


@dataclass(frozen=True)
class TiltStep(Study):
    """Goal 2: a tilt key held 2 s, released: level within 1 s, overshoot at most 2 deg. The
    second counts from the key's release at the ground station: the firmware sees it when
    MANUAL_CONTROL stops coming (protocol/keys.toml hold_timeout_ms, 0.3 s), within that second.
    On the ground between the key and the end (a fall): each figure inf (-inf held_deg)."""
    key: int
    release_s: float
    held_deg: float           # the true tilt toward the key as it is released (ANGLE_MAX asked)
    level_after_s: float      # from the release until the true tilt is under LEVEL_DEG (inf: never)
    overshoot_deg: float      # the most the craft tilts past level the other way, OVERSHOOT_WINDOW_S from the release

    GOALS = (Goal("level within 1 s", "level_after_s", 1.0, "s"), Goal("overshoot", "overshoot_deg", 2.0, "deg"),
             Goal("the key tilts it (half ANGLE_MAX)", "held_deg", ANGLE_MAX_DEG / 2, "deg", above=True))


def tilt_step(key: int, seed: int, *, sim: dict | None = None, backend: str = "inproc",
              level_deg: float = LEVEL_DEG) -> TiltStep:
    """Climb to 5 m, KEY_AFTER_S later hold the tilt key (3-6) KEY_S, release, watch KEY_WATCH_S;
    level: the true tilt under level_deg."""
    angle, sign = TILT_KEYS[key]
    at = CLIMB_S + KEY_AFTER_S
    pilot = Pilot(keys=(((7,), 0.0, CLIMB_S), ((key,), at, KEY_S)), end_s=at + KEY_S + KEY_WATCH_S)
    f = _fly(f"tilt-key-{key}", pilot, sim or conditions(seed), backend)
    release = pilot.takeoff_s + at + KEY_S
    toward = sign * np.array([s[angle] for s in f.samples])     # + toward the key's side
    after = f.between(release, release + KEY_WATCH_S)
    if not len(after) or any(f.samples[j]["on_ground"] for j in f.between(release - KEY_S, f.t[after[-1]])):
        return TiltStep(f, seed, pilot.takeoff_s, key, release, -math.inf, math.inf, math.inf)  # down: nothing to see
    level = after[f.tilt_deg[after] < level_deg]
    past = f.between(release, release + OVERSHOOT_WINDOW_S)
    return TiltStep(f, seed, pilot.takeoff_s, key, release, float(toward[f.at(release) - 1]),
                    float(f.t[level[0]] - release) if len(level) else math.inf, max(0.0, _peak(-toward[past])))


@dataclass(frozen=True)
class Descent(Study):
    began_s: float            # the descent began (the failsafe: the link timeout after the silence; 8 pressed)
    from_height_m: float      # the true height then
    contact_s: float          # the first touchdown since the takeoff (inf: none)
    contact_after_s: float    # ...from the descent's start (below 0: it was down before)
    touchdown_mps: float      # its speed, down (inf: none)
    contacts: int
    stops_in_air: int         # 1: the motors stopped (the firmware locked) before the first touchdown
    locked_on_ground: int     # 1: ended locked, on the ground, not crashed
    crashed: int


# not itself a goal: what makes the touchdown's figures the descent's (not a fall before it)
DOWN_FROM_THE_DESCENT = Goal("down only once the descent began", "contact_after_s", 0.0, "s", above=True)


@dataclass(frozen=True)
class Failsafe(Descent):
    """Goal 3: the link lost at a height: touchdown <= 1 m/s at the first contact, one contact,
    the motors stopping only on the ground."""
    GOALS = (Goal("first touchdown", "touchdown_mps", 1.0, "m/s"), Goal("one contact", "contacts", 1),
             Goal("motors stop only on the ground", "stops_in_air", 0), DOWN_FROM_THE_DESCENT)


@dataclass(frozen=True)
class Landing(Descent):
    """Goal 5: 8 held from 5 m: touchdown <= 0.5 m/s."""
    GOALS = (Goal("first touchdown", "touchdown_mps", 0.5, "m/s"), DOWN_FROM_THE_DESCENT)


def _descent(kind: type, f: Flight, seed: int, takeoff_s: float, began_s: float) -> Descent:
    contact_s, speed = f.first_touchdown()
    if math.isinf(contact_s):
        speed = math.inf
    stopped = [s["t"] for s in f.samples if s["t"] > takeoff_s and s["phase"] == mavlink.HEXSIL_PHASE_LOCKED]
    end = f.last()
    i = f.at(began_s)
    return kind(f, seed, takeoff_s, began_s, float(f.alt[i]) if i < len(f.t) else math.nan, contact_s,
                contact_s - began_s, speed,
                end["touchdowns"], int(bool(stopped) and stopped[0] < contact_s),
                int(end["phase"] == mavlink.HEXSIL_PHASE_LOCKED and end["on_ground"] == 1 and not end["crashed"]),
                end["crashed"])


def failsafe(height_m: float, seed: int, *, sim: dict | None = None, backend: str = "inproc",
             margin_s: float = 60.0) -> Failsafe:
    """Climb to height_m on 7, hold 3 s, then the ground station silent for good
    (vertical.FailsafePlan's times): the failsafe descends, lands and locks."""
    plan = FailsafePlan.of(height_m, margin_s)
    pilot = Pilot(keys=(((7,), 0.0, plan.climb_s),), end_s=plan.end_s, silent_s=plan.silent_s,
                  land_from_s=plan.began_s)
    f = _fly(f"failsafe-from-{height_m:g}m", pilot, sim or conditions(seed), backend)
    return _descent(Failsafe, f, seed, pilot.takeoff_s, pilot.takeoff_s + plan.began_s)


def landing(seed: int, *, sim: dict | None = None, backend: str = "inproc") -> Landing:
    """Climb to 5 m, LAND_AFTER_S later hold 8 down until on the ground."""
    at = CLIMB_S + LAND_AFTER_S
    pilot = Pilot(keys=(((7,), 0.0, CLIMB_S), ((8,), at, LAND_WITHIN_S)), end_s=at + LAND_WITHIN_S,
                  land_from_s=at)
    f = _fly("landing", pilot, sim or conditions(seed), backend)
    return _descent(Landing, f, seed, pilot.takeoff_s, pilot.takeoff_s + at)


TCAL_PARAMS = tuple(f"INS_TCAL1_GYR1_{a}" for a in "XYZ")
TCAL_COMMAND_S = 1.0       # the command this long after power-on: the board still cold (it warms ~8 K in 10 min)
TCAL_WITHIN_S = 900.0      # firmware/config.toml [gyro_flight] tcal_give_up_s: it has said by then
TCAL_TEXTS = ("TCAL: learnt", "TCAL: failed")


@dataclass
class TcalPilot:
    """The temperature calibration's person: MAV_CMD_PREFLIGHT_CALIBRATION param1 3 at
    TCAL_COMMAND_S, the craft left locked and still; ends once the firmware has said how it went
    and sent the three parameters (PARAM_VALUE), or a second after it failed."""
    said_s: float = math.inf
    said: str = ""
    slopes: dict = field(default_factory=dict)
    _seen: int = field(default=0, init=False, repr=False)

    def __call__(self, t: float, now: dict, gcs) -> bool:
        if t == 0.0:
            gcs.at(TCAL_COMMAND_S, "send", K.gyro_tcal_command())
        messages = gcs.messages
        for _, m in messages[self._seen:]:
            if m.get_type() == "STATUSTEXT" and m.text.startswith(TCAL_TEXTS) and not self.said:
                self.said, self.said_s = m.text, t
            elif m.get_type() == "PARAM_VALUE" and m.param_id in TCAL_PARAMS:
                self.slopes[m.param_id] = float(m.param_value)
        self._seen = len(messages)
        done = len(self.slopes) == len(TCAL_PARAMS) or (self.said.startswith(TCAL_TEXTS[1]) and t > self.said_s + 1.0)
        return not (self.said and done) and t < TCAL_COMMAND_S + TCAL_WITHIN_S + 5.0


def true_gyro_tempco(seed: int, world: str = "realistic") -> tuple[float, float, float]:
    """The seed's MPU-6000 bias tempco as the plant drew it, in body axes (the firmware's), deg/s per degC."""
    from hexsil.sil.airframe.board import load_board
    from hexsil.sil.plant import parts, world as worlds
    draw = worlds.draw_parts(parts.load_table(), world, worlds.parts_seed(seed))
    signs = load_board("gyro").part("mpu6000").axis_signs
    return tuple(float(sg * tc) for sg, tc in zip(signs, draw.gyro_offset_tempco_dps_per_c))


@dataclass(frozen=True)
class TempCal(Study):
    """The gyro's temperature calibration learnt by the firmware on the ground (gyro_tcal.h): the
    slopes it stored against the part's own (the plant's draw)."""
    said: str                 # the firmware's last word on it ("TCAL: learnt ...")
    learnt_after_s: float     # from the command to that word (inf: never)
    slopes: tuple             # INS_TCAL1_GYR1_X, _Y, _Z as the firmware sent them (nan: not sent)
    true_slopes: tuple        # the part's, body axes
    slope_error: float        # the largest |learnt - true|, deg/s per degC

    GOALS = (Goal("learnt", "learnt_after_s", TCAL_WITHIN_S, "s"),
             Goal("slopes within 0.01 deg/s/degC of the part's", "slope_error", 0.01, "deg/s/degC"))

    @property
    def fw_params(self) -> tuple[tuple[str, float], ...]:
        """The learnt calibration, as a board keeps it in its EEPROM (a [sim]'s fw_params)."""
        return tuple(zip(TCAL_PARAMS, self.slopes))


def temperature_calibration(seed: int, *, sim: dict | None = None, backend: str = "inproc") -> TempCal:
    """Power on cold, send the temperature calibration's command, leave the craft locked and still
    until the firmware says it has learnt (or failed)."""
    pilot = TcalPilot()
    f = fly_live("gyro-temperature-calibration", TCAL_COMMAND_S + TCAL_WITHIN_S + 5.0, sim or conditions(seed),
                 pilot, backend)
    slopes = tuple(pilot.slopes.get(n, math.nan) for n in TCAL_PARAMS)
    true = true_gyro_tempco(seed, (sim or {}).get("world", "realistic"))
    err = math.inf if any(math.isnan(x) for x in slopes) else max(abs(a - b) for a, b in zip(slopes, true))
    ok = pilot.said.startswith(TCAL_TEXTS[0])
    return TempCal(f, seed, math.inf, pilot.said, pilot.said_s - TCAL_COMMAND_S if ok else math.inf, slopes, true, err)


@functools.lru_cache(maxsize=None)
def learnt_calibration(seed: int, backend: str = "inproc") -> TempCal:
    """temperature_calibration(seed) in the goals' conditions, once per seed and backend in a process."""
    return temperature_calibration(seed, backend=backend)


def calibrated(seed: int, sim: dict | None = None, backend: str = "inproc") -> dict:
    """A [sim] (default: conditions(seed)) whose board has its gyro's temperature calibration, learnt
    once per seed by its own firmware on the ground (as an owner does once per board) and kept
    in its EEPROM: the goals' board."""
    r = learnt_calibration(seed, backend)
    if r.failed():
        raise AssertionError(f"seed {seed}: the temperature calibration did not learn\n{r.report()}")
    sim = dict(sim or conditions(seed))
    sim["fw_params"] = tuple((dict(r.fw_params) | dict(sim.get("fw_params", ()))).items())   # the sim's own win
    return sim


STUDIES = {
    "hold": lambda seed, a, sim: hands_off(seed, sim=sim, backend=a.backend),
    "hover": lambda seed, a, sim: hands_off(seed, Hover, sim=sim, backend=a.backend),
    "keys": lambda seed, a, sim: tilt_step(a.key, seed, sim=sim, backend=a.backend),
    "failsafe": lambda seed, a, sim: failsafe(a.height, seed, sim=sim, backend=a.backend),
    "land": lambda seed, a, sim: landing(seed, sim=sim, backend=a.backend),
    "tcal": lambda seed, a, sim: temperature_calibration(seed, sim=sim, backend=a.backend),
}
TRACE = ("t", "phase", "alt", "height_est", "climb", "tilt", "roll_deg", "roll_est_deg", "pitch_deg",
         "pitch_est_deg", "touchdowns")


def trace(f: Flight, every_s: float) -> str:
    """The flight every every_s: the truth beside the firmware's estimates."""
    step = max(1, round(every_s / SAMPLE_S))
    rows = [" ".join(f"{c:>12s}" for c in TRACE)]
    for i in range(0, len(f.samples), step):
        s = dict(f.samples[i], climb=f.climb[i], tilt=f.tilt_deg[i])
        rows.append(" ".join(f"{s[c]:12.3f}" if isinstance(s[c], float) else f"{s[c]:12d}" for c in TRACE))
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="One free-flight study (issue 30's goals) for one seed: its figures.")
    ap.add_argument("study", choices=sorted(STUDIES))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--key", type=int, choices=sorted(TILT_KEYS), default=5, help="keys: the tilt key")
    ap.add_argument("--height", type=float, default=FAILSAFE_HEIGHTS_M[0], help="failsafe: the height lost at, m")
    ap.add_argument("--board", default="gyro")
    ap.add_argument("--world", default="realistic", help="ideal: no turbulence (no drag to carry it)")
    ap.add_argument("--mount", default="free")
    ap.add_argument("--calm", action="store_true", help="no turbulence, no weak motor")
    ap.add_argument("--param", action="append", default=[], metavar="SIM_NAME=VALUE", help="a plant parameter more")
    ap.add_argument("--fw-param", action="append", default=[], metavar="NAME=VALUE",
                    help="a firmware parameter (its EEPROM), e.g. ATC_ANG_RLL_P=3")
    ap.add_argument("--uncalibrated", action="store_true",
                    help="fly without the gyro's temperature calibration (the goals' board has it: calibrated())")
    ap.add_argument("--backend", default="inproc")
    ap.add_argument("--trace", type=float, default=0.0, metavar="S", help="print the flight every S seconds")
    a = ap.parse_args(argv)
    turbulence = 0.0 if a.calm or a.world == "ideal" else TURBULENCE_MPS
    sim = conditions(a.seed, board=a.board, world=a.world, mount=a.mount, turbulence_mps=turbulence,
                     weak_mul=1.0 if a.calm else WEAK_MOTOR_MUL)
    sim["params"] += a.param
    if a.fw_param:
        sim["fw_params"] = tuple((n, float(v)) for n, _, v in (p.partition("=") for p in a.fw_param))
    try:
        if a.study != "tcal" and a.board == "gyro" and a.world == "realistic" and not a.uncalibrated:
            sim = calibrated(a.seed, sim, a.backend)
        r = STUDIES[a.study](a.seed, a, sim)
    except ValueError as exc:            # a setting or parameter refused (ScenarioError is one)
        ap.error(str(exc))
    if a.trace > 0:
        print(trace(r.flight, a.trace))
    print(f"[sim] {sim}")
    print(r.report())
    return 0 if not r.failed() else 1


if __name__ == "__main__":
    raise SystemExit(main())
