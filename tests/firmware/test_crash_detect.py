"""The crash check (firmware/src/crash.h), through the firmware on every board (the host build,
ASan/UBSan and the AT90CAN128 ELF), with the harness's accelerometer counts:

- impact: an axis at full scale on 2 reads in a row in flight (firmware/config.toml [crash]:
  3 g, 5 ms at 400 Hz) stops the motors at once: 940 us from the PWM frame after the second
  read, LOCKED, HEXSIL_STATE.crash 1; the takeoff pulse's own saturation (~4.5 g, through
  TAKEOFF and the 250 ms watch) and a one-read glitch do not;
- tipped: past 35 deg from upright (x/y past sin 35, or on its back z past +cos 35) for 1 s,
  after a free flight or in standby, locks (crash 2); 30 deg does not, nor a craft the seat
  holds;
- the cause is reported until an unlock goes through (the level calibration passes); a crash
  in the failsafe's descent ends it FS_LOCKED;
- 120 s of free flight with noise, thrust up to 1.5 g and drag-like x/y up to 0.2 g: none.

Every step of the harness here is one control tick (dt 2.5 ms), so a count of steps is a
count of reads: the tick at time t reads the counts handed over at t, and the widths it
writes go out from the PWM frame that begins at t + 2.5 ms (the reply of the next step).
"""
from __future__ import annotations

import math
import random

import pytest

from hexsil.protocol.mav import mavlink
from tests.support.fw_harness import CONTROL_DT_US, Harness, in_flight, level_seat

TICK = CONTROL_DT_US
LOCKED = (1880,) * 6                 # 940 us on all six, half-us
TAKEOFF = (2 * 1608,) * 6
COUNTS_PER_G = 102.4                 # 0.1 Vs per g, 10 bits on AREF = Vs
IMPACT_READS = 2                     # [crash] impact_ms = 5 at 400 Hz
TIP_READS = 400                      # [crash] tip_ms = 1000
WATCH_US = 250_000                   # [timing] takeoff_watch_ms


def counts(x: float, y: float, z: float) -> tuple:
    """The ADC counts of a reading in g (body axes; the paper's mounting: level reads z -1 g)."""
    return tuple(min(1023, max(0, math.floor(512 + COUNTS_PER_G * a))) for a in (x, y, z))


def gravity_at_roll(deg: float) -> tuple:
    """Standing still rolled by deg: the ground holds it, the part reads -g in body axes."""
    r = math.radians(deg)
    return counts(0.0, -math.sin(r), -math.cos(r))


SATURATED_Z = counts(0, 0, -3.6)[2]  # the ADXL335's full scale (typ.)


class Adc:
    """The harness's counts: a base reading (a callback) that a test can replace from a step on."""

    def __init__(self, base=in_flight) -> None:
        self.base = base
        self.override = None

    def __call__(self, h: Harness) -> tuple:
        return self.override(h) if self.override is not None else self.base(h)


@pytest.fixture
def make(fw_binary):
    made = []

    def _make(adc) -> Harness:
        h = Harness(fw_binary, adc=adc, dt_us=TICK)
        made.append(h)
        return h
    yield _make
    for h in made:
        assert h.close() == 0


def state(h: Harness):
    """The newest HEXSIL_STATE after a fresh one has arrived (5 Hz)."""
    since = h.t_us
    h.idle(0.25)
    got = h.messages("HEXSIL_STATE", since_us=since)
    assert got, "no HEXSIL_STATE in 250 ms"
    return got[-1]


def fly_free(h: Harness, settle_s: float = 0.5) -> None:
    h.fly()
    h.idle(settle_s)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.held == 0 and st.crash == 0


def steps(h: Harness, n: int, reading=None) -> list:
    """n steps (n reads), with these counts if given; the pulses they reported."""
    first = len(h.pulses)
    for _ in range(n):
        if reading is not None:
            h.adc.override = lambda _h, r=reading: r
        h.step()
    return [p for _, p in h.pulses[first:]]


def first_locked_step(h: Harness, since_us: int) -> int | None:
    return next((t for t, p in h.pulses if t >= since_us and p == LOCKED), None)


# --- impact -----------------------------------------------------------------------------------

@pytest.mark.parametrize("reading", [
    None,                                             # z at the part's full scale, -3.6 g
    (880, 512, 409),                                  # x at +3.6 g
    (512, 512, 0),                                    # z pinned at the rail (a broken wire)
    (512, 1023, 409),                                 # y at the other rail
], ids=["z_full_scale", "x_full_scale", "z_rail", "y_rail"])
def test_an_impact_in_flight_stops_the_motors_in_the_frame_after_the_second_read(make, reading):
    adc = Adc()
    h = make(adc)
    fly_free(h)
    if reading is None:
        reading = (511, 512, SATURATED_Z)
    t0 = h.t_us + TICK                                 # the first step (read) at full scale
    pulses = steps(h, 4, reading)                      # 10 ms of it
    adc.override = None
    # reads at t0 and t0 + 2.5 ms; the second's tick writes 940 us, out from the next frame
    assert first_locked_step(h, t0) == t0 + IMPACT_READS * TICK
    assert all(min(p) > 2 * 1144 for p in pulses[:IMPACT_READS]), "flying until then"
    assert pulses[IMPACT_READS:] == [LOCKED] * (4 - IMPACT_READS)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_IMPACT
    assert st.crash_count == 1 and st.landed == 1 and st.lock_refusals == 0
    assert all(p == LOCKED for t, p in h.pulses if t >= t0 + IMPACT_READS * TICK)


def takeoff_saturating(until_after_watch_us: int):
    """Free flight whose counts read the takeoff pulse's ~4.5 g (beyond full scale) from the
    takeoff pulse on, until this long after the phase FLYING began (the watch is 250 ms), then
    the flight's own. FLYING begins at the tick whose widths are the first non-takeoff ones:
    the step before the reply that first shows them."""
    seen = {"takeoff": False, "flying_us": None}

    def adc(h: Harness) -> tuple:
        if h.last_pulse == TAKEOFF:
            seen["takeoff"] = True
        elif seen["takeoff"] and seen["flying_us"] is None:
            seen["flying_us"] = h.t_us - 2 * TICK          # that reply came at the previous step
        f = seen["flying_us"]
        if seen["takeoff"] and (f is None or h.t_us <= f + until_after_watch_us):
            return counts(0, 0, -4.5)
        return in_flight(h)
    return adc, seen


@pytest.mark.parametrize("last_read_us, trips", [
    (WATCH_US - TICK, False),          # the takeoff and the watch, all of it saturated: no crash
    (WATCH_US, False),                 # and one read past the watch: a glitch's length
    (WATCH_US + TICK, True),           # two reads past it: an impact
])
def test_the_takeoff_pulses_own_saturation_does_not_trip_it(make, last_read_us, trips):
    adc, seen = takeoff_saturating(last_read_us)
    h = make(adc)
    h.unlock()
    h.idle(1.6)
    h.hold({7}, 0.05)
    h.idle(0.6)
    assert seen["flying_us"] is not None
    st = state(h)
    if trips:
        assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_IMPACT
        assert first_locked_step(h, seen["flying_us"]) == seen["flying_us"] + WATCH_US + 2 * TICK
    else:
        assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.crash == 0 and st.crash_count == 0
        assert st.held == 0                            # the 4.5 g told it free
        assert first_locked_step(h, seen["flying_us"]) is None


def test_a_one_read_glitch_at_full_scale_does_not_trip_it(make):
    adc = Adc()
    h = make(adc)
    fly_free(h)
    rail, ok = (512, 512, 0), (511, 512, 409)
    t0 = h.t_us
    for _ in range(3):                                 # single reads, a normal one between
        steps(h, 1, rail)
        steps(h, 1, ok)
    adc.override = None
    h.idle(0.3)
    assert first_locked_step(h, t0) is None
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.crash == 0 and st.crash_count == 0
    t1 = h.t_us + TICK
    steps(h, 2, rail)                                  # two in a row: an impact
    steps(h, 1, ok)
    adc.override = None
    assert first_locked_step(h, t1) == t1 + IMPACT_READS * TICK


# --- tipped -----------------------------------------------------------------------------------

@pytest.mark.parametrize("roll_deg", [60, -100, 180], ids=["60", "on_its_side", "on_its_back"])
def test_tipped_on_the_ground_after_a_free_flight_locks_after_a_second(make, roll_deg):
    """60 deg: x/y past sin 35; on its back (a flip in free flight, unseen, then the ground):
    x/y read nothing, z reads +1 g, which thrust never does."""
    adc = Adc()
    h = make(adc)
    fly_free(h)
    t0 = h.t_us + TICK
    pulses = steps(h, TIP_READS + 4, gravity_at_roll(roll_deg))
    # the 400th read (t0 + 997.5 ms) locks; its 940 us go out from the next frame
    assert first_locked_step(h, t0) == t0 + TIP_READS * TICK
    assert all(min(p) > 2 * 1144 for p in pulses[:TIP_READS])
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    assert st.crash_count == 1 and st.landed == 1


def test_30_degrees_on_the_ground_for_5_s_is_no_crash(make):
    adc = Adc()
    h = make(adc)
    fly_free(h)
    t0 = h.t_us
    adc.override = lambda _h: gravity_at_roll(30)      # 0.5 g on y: under sin 35 deg
    h.idle(5.0)
    assert first_locked_step(h, t0) is None
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.crash == 0 and min(h.last_pulse) > 2 * 1144


def test_a_craft_the_seat_holds_is_not_tipped(make):
    adc = Adc(level_seat)                              # the takeoff reads 1 g: held
    h = make(adc)
    h.fly()
    assert state(h).held == 1
    t0 = h.t_us
    adc.override = lambda _h: gravity_at_roll(60)      # the seat holds it at 60 deg
    h.idle(3.0)
    assert first_locked_step(h, t0) is None
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.crash == 0 and st.held == 1


def test_tipped_in_standby_locks(make):
    adc = Adc(level_seat)
    h = make(adc)
    h.unlock()
    h.idle(1.7)
    assert state(h).phase == mavlink.HEXSIL_PHASE_STANDBY
    steps(h, TIP_READS // 2, gravity_at_roll(60))      # half a second: it rights itself
    steps(h, 4, level_seat(h))
    adc.override = None
    assert state(h).phase == mavlink.HEXSIL_PHASE_STANDBY
    t0 = h.t_us + TICK
    steps(h, TIP_READS + 4, gravity_at_roll(-60))      # fallen over the other way
    assert first_locked_step(h, t0) == t0 + TIP_READS * TICK
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    assert st.crash_count == 1


def test_the_cause_is_reported_until_an_unlock_goes_through(make):
    adc = Adc()
    h = make(adc)
    fly_free(h)
    adc.override = lambda _h: gravity_at_roll(60)
    h.idle(1.5)
    assert state(h).crash == mavlink.HEXSIL_CRASH_TIPPED
    h.idle(3.0)                                        # locked, lying there: still reported
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    h.unlock()                                         # still lying tipped: the calibration refuses
    h.idle(2.0)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.level_refusals == 1
    assert st.crash == mavlink.HEXSIL_CRASH_TIPPED
    adc.override = level_seat                          # set back on its skids, level
    h.unlock()
    h.idle(1.0)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_ESC_START and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    h.idle(0.8)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_STANDBY and st.crash == 0 and st.crash_count == 1


def test_a_crash_in_the_failsafe_descent_ends_it_locked(make):
    adc = Adc()
    h = make(adc)
    fly_free(h)
    h.run(5.5)                                         # no heartbeats: link lost, descending
    st = h.last("HEXSIL_STATE")
    assert st.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING and st.phase == mavlink.HEXSIL_PHASE_FLYING
    t0 = h.t_us + TICK
    steps(h, 4, (511, 512, SATURATED_Z))
    adc.override = None
    assert first_locked_step(h, t0) == t0 + IMPACT_READS * TICK
    h.run(0.5)                                         # still no link
    st = h.last("HEXSIL_STATE")
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
    assert st.crash == mavlink.HEXSIL_CRASH_IMPACT and st.landed == 1
    h.idle(3.0)                                        # the link is back: locked it stays
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
    assert all(p == LOCKED for t, p in h.pulses if t >= t0 + IMPACT_READS * TICK)
    adc.override = level_seat
    h.unlock()
    h.idle(1.8)
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_STANDBY and st.failsafe == mavlink.HEXSIL_FAILSAFE_NONE
    assert st.crash == 0


# --- no false crash ---------------------------------------------------------------------------

class RealisticFlight:
    """Counts of a free flight: thrust over mass on z (a slow random walk between 0.9 and 1.5 g,
    the takeoff pulse's 4.5 g through it), drag-like x/y (a slow walk within 0.2 g of
    magnitude) and the part's noise (1.5 counts rms a read), seeded."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)
        self.z, self.x, self.y = 1.0, 0.0, 0.0
        self.peak_z = self.peak_xy = 0.0

    def __call__(self, h: Harness) -> tuple:
        if h.last_pulse == TAKEOFF:
            return counts(0, 0, -4.5)
        r = self.rng
        self.z = min(1.5, max(0.9, self.z + r.gauss(0, 0.01)))
        self.x, self.y = self.x + r.gauss(0, 0.004), self.y + r.gauss(0, 0.004)
        m = math.hypot(self.x, self.y)
        if m > 0.2:
            self.x, self.y = self.x * 0.2 / m, self.y * 0.2 / m
        self.peak_z, self.peak_xy = max(self.peak_z, self.z), max(self.peak_xy, m)
        return counts(self.x + r.gauss(0, 0.015), self.y + r.gauss(0, 0.015), -self.z + r.gauss(0, 0.015))


# the slower boards (ASan, the emulated AVR) fly one seed; the host build flies all three (the
# same code). The list holds only what runs: a skip on every run would hide a new one.
FREE_FLIGHTS = [("host", 1), ("host", 2), ("host", 3), ("asan", 1), ("avr", 1)]


@pytest.mark.parametrize("fw_binary, seed", FREE_FLIGHTS, indirect=["fw_binary"],
                         ids=[f"{b}-{s}" for b, s in FREE_FLIGHTS])
def test_no_false_crash_in_two_minutes_of_free_flight(make, seed):
    flight = RealisticFlight(seed)
    h = make(flight)
    keys = random.Random(seed + 100)
    h.unlock()
    h.idle(1.6)
    h.hold({7}, 0.05)
    t0 = h.t_us
    for _ in range(120):                               # a key held now and then, a heartbeat a second
        key = keys.choice([None, None, 3, 4, 5, 6, 7, 8])
        if key is None:
            h.idle(1.0)
        else:
            h.hold({key}, 1.0)
    assert flight.peak_z > 1.4 and flight.peak_xy > 0.19          # the flight went where it says
    assert first_locked_step(h, t0) is None
    st = state(h)
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.held == 0
    assert st.crash == 0 and st.crash_count == 0
