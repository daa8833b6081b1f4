"""The craft obeys one ground station (DESIGN.md's safety rules; ArduPilot's SYSID_MYGCS, 255 by
default), and answers an unlock truthfully, through the firmware on every board (the host build,
ASan/UBSan, the AT90CAN128 ELF in the emulator).

A second station, system id 66, on the same line as the bound one (255, the harness's own):
- nothing it sends commands the craft: an unlock (answered DENIED, to it), RC_CHANNELS_OVERRIDE
  throttle 1900 in standby, MANUAL_CONTROL to every system in flight, a forced lock in flight,
  PARAM_SET FS_GCS_TIMEOUT 60 (its PARAM_VALUE comes back unchanged), SET_MESSAGE_INTERVAL;
  each is counted in HEXSIL_STATE.ignored_commands;
- it may read: the parameters, and a message on request (AUTOPILOT_VERSION), which every listener
  hears anyway;
- its heartbeats do not hold off the link-loss failsafe once the bound station falls silent.
An unlock the level calibration decides is answered IN_PROGRESS at once, then ACCEPTED or DENIED
(a craft tilted on the seat) when the calibration ends, beside the STATUSTEXT that says why.
"""
from __future__ import annotations

import math

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol import params as P
from hexsil.protocol.mav import Encoder, mavlink
from tests.support.fw_harness import CONTROL_DT_US, Harness, in_flight, level_seat

BOUND, OTHER = 255, 66
ACCEPTED, DENIED, FAILED = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_DENIED, mavlink.MAV_RESULT_FAILED
IN_PROGRESS = mavlink.MAV_RESULT_IN_PROGRESS
ARM = mavlink.MAV_CMD_COMPONENT_ARM_DISARM
LOCKED = (1880,) * 6
HOVER = 4985
REAL32 = mavlink.MAV_PARAM_TYPE_REAL32
LEVEL_S = 512 * CONTROL_DT_US / 1e6          # the level calibration: 512 ticks (config.toml [level])
COUNTS_PER_G = 512 - 409                       # level_seat: z reads -1 g at 409 counts, 0 g at 512


def tilted_seat(deg: float):
    """The craft on the seat, tilted about its roll axis: the accelerometer sees gravity's tilt."""
    def adc(h: Harness) -> tuple:
        x, y, z = level_seat(h)
        r = math.radians(deg)
        return (x, y + round(COUNTS_PER_G * math.sin(r)), 512 - round(COUNTS_PER_G * math.cos(r)))
    return adc


class Station:
    """Another ground station on the harness's line: its own system id."""

    def __init__(self, h: Harness, sysid: int = OTHER) -> None:
        self.h, self.enc = h, Encoder(sysid)

    def send(self, msg) -> None:
        self.h.send(self.enc.pack(msg))

    def heartbeat(self) -> None:
        from hexsil.protocol.gcs import gcs_heartbeat
        self.send(gcs_heartbeat())


def acks(h: Harness, to: int, command: int = ARM, since_us: int = 0) -> list[int]:
    return [m.result for m in h.messages("COMMAND_ACK", since_us) if m.command == command and m.target_system == to]


def acks_timed(h: Harness, to: int, command: int = ARM, since_us: int = 0) -> list[tuple[float, int]]:
    return [(r.t_us / 1e6, r.msg.result) for r in h.rx if r.t_us >= since_us and r.msg.get_type() == "COMMAND_ACK"
            and r.msg.command == command and r.msg.target_system == to]


def texts(h: Harness, since_us: int = 0) -> list[str]:
    return [m.text for m in h.messages("STATUSTEXT", since_us)]


def ignored(h: Harness) -> int:
    return h.last("HEXSIL_STATE").ignored_commands


def rc_throttle(us: int):
    return mavlink.MAVLink_rc_channels_override_message(1, 1, 1500, 1500, us, 1500, 0, 0, 0, 0)


@pytest.fixture
def make(fw_binary):
    made = []

    def _make(**kw) -> Harness:
        h = Harness(fw_binary, **kw)
        made.append(h)
        return h
    yield _make
    for h in made:
        assert h.close() == 0


def standby(h: Harness) -> None:
    h.unlock()
    h.idle(1.8)
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_STANDBY


def test_another_stations_unlock_is_denied_to_it_and_counted(make):
    h = make(adc=level_seat)
    other = Station(h)
    h.idle(0.3)
    assert ignored(h) == 0
    t0 = h.t_us
    other.send(K.arm_command(True))
    h.idle(2.0)
    assert acks(h, OTHER, since_us=t0) == [DENIED] and acks(h, BOUND, since_us=t0) == []
    assert all(p == LOCKED for t, p in h.pulses if t >= t0) and h.last("HEXSIL_STATE").phase == 0
    assert ignored(h) == 1 and texts(h, t0) == []          # no STATUSTEXT for a stranger's command
    t1 = h.t_us
    h.unlock()                                              # the bound station's: obeyed
    h.idle(2.0)
    assert acks(h, BOUND, since_us=t1) == [IN_PROGRESS, ACCEPTED] and acks(h, OTHER, since_us=t1) == []
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_STANDBY and ignored(h) == 1


def test_another_stations_rc_override_does_not_take_off(make):
    h = make(adc=in_flight)
    other = Station(h)
    standby(h)
    for _ in range(10):                                     # throttle 1900 (key 7 held) at 5 Hz, 2 s
        other.send(rc_throttle(1900))
        h.run(0.2)
    st = h.last("HEXSIL_STATE")
    assert st.phase == mavlink.HEXSIL_PHASE_STANDBY and st.keys == 0 and st.ignored_commands == 10
    assert h.last_pulse == (2 * 1144,) * 6                  # the idle spin, never the takeoff pulse
    h.send(rc_throttle(1900))                               # the same frame from the bound station: it flies
    h.run(0.2)
    assert h.last("HEXSIL_STATE").phase in (mavlink.HEXSIL_PHASE_TAKEOFF, mavlink.HEXSIL_PHASE_FLYING)
    assert ignored(h) == 10


def test_in_flight_another_stations_manual_control_and_forced_lock_change_nothing(make):
    h = make(adc=in_flight)
    other = Station(h)
    h.fly()
    h.idle(0.5)                                             # the takeoff's ascend key released
    st0 = h.last("HEXSIL_STATE")
    assert st0.phase == mavlink.HEXSIL_PHASE_FLYING and st0.collective_rpm == HOVER
    t0 = h.t_us
    # descend (8) to every system (target 0) at 20 Hz for 1 s: 20 frames
    h.run(1.0, every=lambda _: other.send(K.manual_control({8}, target=0)), period_s=0.05)
    states = h.messages("HEXSIL_STATE", t0)
    assert all(s.keys == 0 and s.collective_rpm == HOVER for s in states), [(s.keys, s.collective_rpm) for s in states]
    assert ignored(h) == 20
    other.send(K.arm_command(False, force=True))            # the force code: the motors would stop, it would fall
    h.idle(0.5)
    assert acks(h, OTHER, since_us=t0) == [DENIED]
    st = h.last("HEXSIL_STATE")
    assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.lock_refusals == 0 and st.ignored_commands == 21
    assert min(h.last_pulse) > 2 * 1144
    # the bound station's descent is obeyed (the open-loop collective under hover)
    t1 = h.t_us
    h.hold({8}, 0.3)
    st = h.last("HEXSIL_STATE")
    assert st.keys == 1 << 7 and st.collective_rpm < HOVER and ignored(h) == 21
    assert acks(h, BOUND, since_us=t1) == []


def test_another_station_may_read_the_parameters_not_set_them(make):
    h = make()
    other = Station(h)
    h.idle(0.3)
    t0 = h.t_us
    other.send(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 60.0, REAL32))
    h.idle(0.6)
    got = [(m.param_id, m.param_value) for m in h.messages("PARAM_VALUE", t0)]
    assert got == [("FS_GCS_TIMEOUT", 5.0)]                 # the value it keeps, back to every listener
    assert texts(h, t0) == [] and ignored(h) == 1
    t1 = h.t_us
    other.send(mavlink.MAVLink_param_request_list_message(1, 1))
    h.idle(1.5)
    assert {m.param_id: m.param_value for m in h.messages("PARAM_VALUE", t1)} == P.defaults()
    assert ignored(h) == 1                                  # a read is not a command
    # a message on request is a read too; a change of the rates every listener gets is not
    t2 = h.t_us
    other.send(mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_REQUEST_MESSAGE, 0,
                                                    mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION, 0, 0, 0, 0, 0, 0))
    other.send(mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, 0,
                                                    mavlink.MAVLINK_MSG_ID_ATTITUDE, -1, 0, 0, 0, 0, 0))
    h.idle(1.0)
    assert acks(h, OTHER, mavlink.MAV_CMD_REQUEST_MESSAGE, t2) == [ACCEPTED] and h.messages("AUTOPILOT_VERSION", t2)
    assert acks(h, OTHER, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, t2) == [DENIED] and ignored(h) == 2
    t3 = h.t_us
    h.idle(1.0)
    assert 9 <= len(h.messages("ATTITUDE", t3)) <= 11       # still 10 Hz


def test_another_stations_heartbeats_do_not_hold_off_the_failsafe(make):
    """The bound station falls silent in flight; the other sends its heartbeat at 1 Hz and a
    PARAM_SET of FS_GCS_TIMEOUT 60 (refused): the failsafe descends FS_GCS_TIMEOUT (5 s) after
    the bound station's last frame all the same."""
    h = make(adc=in_flight)
    other = Station(h)
    h.fly()
    h.idle(1.0)
    last = h.last_send_us                                   # the bound station's last frame
    other.send(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 60.0, REAL32))
    frames0 = h.last("HEXSIL_STATE").rx_frames
    began, n = None, 0
    while h.t_us - last < 8e6:
        if n % 20 == 0:
            other.heartbeat()                               # 1 Hz
        n += 1
        h.run(0.05)
        if h.last("HEXSIL_STATE").failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING:
            began = (h.t_us - last) / 1e6
            break
    assert began is not None, "no failsafe"
    st = h.last("HEXSIL_STATE")
    # the frame reaches the firmware a tick or two after it is handed over; HEXSIL_STATE comes at 5 Hz
    assert 5.0 < began <= 5.25, began
    assert 5000 <= st.link_age_ms <= 5250 and st.rx_frames - frames0 >= 5    # the other's frames kept coming
    assert st.ignored_commands == 1 and "Failsafe: landing" in texts(h, last)


def test_sysid_mygcs_binds_another_station(make):
    h = make(adc=level_seat)
    other = Station(h)
    h.idle(0.3)
    for bad in (0.0, 256.0, 66.5, math.nan):               # out of range, or not a whole id: refused
        t = h.t_us
        h.send(mavlink.MAVLink_param_set_message(1, 1, b"SYSID_MYGCS", bad, REAL32))
        h.idle(0.6)
        assert [m.param_value for m in h.messages("PARAM_VALUE", t)] == [255.0]
        assert texts(h, t) == ["Out of range: SYSID_MYGCS"]
    t0 = h.t_us
    h.send(mavlink.MAVLink_param_set_message(1, 1, b"SYSID_MYGCS", float(OTHER), REAL32))
    h.idle(0.6)
    assert [m.param_value for m in h.messages("PARAM_VALUE", t0)] == [66.0]
    # from now on 66 is obeyed and 255 is the stranger
    t1 = h.t_us
    h.unlock()
    other.send(mavlink.MAVLink_heartbeat_message(6, 8, 0, 0, 4, 3))
    h.idle(0.5)
    assert acks(h, BOUND, since_us=t1) == [DENIED] and h.last("HEXSIL_STATE").phase == 0 and ignored(h) == 1
    other.send(K.arm_command(True))
    h.idle(2.0)
    assert acks(h, OTHER, since_us=t1) == [IN_PROGRESS, ACCEPTED]
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_STANDBY


def test_a_run_started_with_sysid_mygcs_obeys_that_station_and_the_keypad(make):
    """--params FILE (the HELLO's block): SYSID_MYGCS 66 from the start. The harness's own
    station (255) is refused; the paper's keypad, which has no system id, still unlocks."""
    h = make(adc=level_seat, params=P.block({"SYSID_MYGCS": 66}))
    h.idle(0.3)
    t0 = h.t_us
    h.unlock()
    h.idle(0.5)
    assert acks(h, BOUND, since_us=t0) == [DENIED] and h.last("HEXSIL_STATE").phase == 0
    h.keypad(9, 1.3)                                        # a '9' run of 1.3 s: the keypad's unlock
    h.idle(0.3)
    assert h.last("HEXSIL_STATE").phase != mavlink.HEXSIL_PHASE_LOCKED
    assert acks(h, BOUND, since_us=t0) == [DENIED] and acks(h, OTHER, since_us=t0) == []   # nobody to answer


def test_an_unlock_is_in_progress_until_the_level_calibration_accepts_it(make):
    h = make(adc=level_seat)
    h.idle(0.3)
    t0 = h.t_us
    h.unlock()
    h.idle(2.0)
    (t_wait, r_wait), (t_done, r_done) = acks_timed(h, BOUND, since_us=t0)
    assert (r_wait, r_done) == (IN_PROGRESS, ACCEPTED)
    # IN_PROGRESS at once: the frame's 45 B on the line (7.8 ms at 57600 baud), read within two
    # ticks of its stop bit (hal/sim/uart_timing.h), the answer's 22 B back (3.8 ms)
    assert t_wait - t0 / 1e6 < 0.025, t_wait - t0 / 1e6
    # ACCEPTED when the 512 readings are in: 1.28 s after the unlock, with its STATUSTEXT beside it
    assert LEVEL_S - 0.01 <= t_done - t_wait <= LEVEL_S + 0.02, t_done - t_wait
    said = [(r.t_us / 1e6, r.msg.text) for r in h.rx if r.t_us >= t0 and r.msg.get_type() == "STATUSTEXT"]
    assert [x for _, x in said] == ["Unlocked: calibrating", "Calibrated: standby"]
    assert abs(said[1][0] - t_done) < 0.02
    # an unlock when already through the calibration: ACCEPTED at once, no second answer
    t1 = h.t_us
    h.unlock()
    h.idle(1.0)
    assert acks(h, BOUND, since_us=t1) == [ACCEPTED] and h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_STANDBY


def test_an_unlock_on_a_tilted_seat_is_in_progress_then_denied(make):
    h = make(adc=tilted_seat(45.0))                         # 0.71 g on y: past the 0.6 g limit
    h.idle(0.3)
    t0 = h.t_us
    h.unlock()
    h.idle(2.0)
    (t_wait, r_wait), (t_done, r_done) = acks_timed(h, BOUND, since_us=t0)
    assert (r_wait, r_done) == (IN_PROGRESS, DENIED)
    assert LEVEL_S - 0.01 <= t_done - t_wait <= LEVEL_S + 0.02, t_done - t_wait
    assert texts(h, t0) == ["Unlocked: calibrating", "Unlock refused: not level"]
    st = h.last("HEXSIL_STATE")
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.level_refusals == 1
    assert all(p == LOCKED for t, p in h.pulses if t >= t0)


def test_an_unlock_locked_before_the_calibration_ends_failed(make):
    """A second unlock during the calibration is IN_PROGRESS too; a lock then stops it: the lock
    ACCEPTED, the unlock FAILED (one final answer, to the station that waits)."""
    h = make(adc=level_seat)
    h.idle(0.3)
    t0 = h.t_us
    h.unlock()
    h.idle(0.3)
    h.unlock()
    h.idle(0.3)
    h.unlock(False)
    h.idle(2.0)
    assert acks(h, BOUND, since_us=t0) == [IN_PROGRESS, IN_PROGRESS, ACCEPTED, FAILED]
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_LOCKED
    assert texts(h, t0) == ["Unlocked: calibrating", "Locked"]
