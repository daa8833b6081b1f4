"""The firmware's logic through the host build and the lockstep protocol (and under ASan/UBSan:
every test here runs on both builds)."""

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from hexsil.protocol.params import BY_NAME
from tests.support.fw_harness import Harness, in_flight, level_seat

HOVER = 4985
START, STANDBY, TAKEOFF = 940.0, 1144.0, 1608.0
LINK_TIMEOUT_US = round(BY_NAME["FS_GCS_TIMEOUT"].default * 1e6)   # the parameter's default (5 s)


def all_at(h: Harness, us: float) -> bool:
    return h.pulse_us() == (us,) * 6


def test_locked_outputs_never_leave_940(harness):
    harness.idle(2.0)
    assert all(p == (1880,) * 6 for _, p in harness.pulses)
    hb = harness.last("HEARTBEAT")
    assert hb.type == mavlink.MAV_TYPE_HEXAROTOR
    assert hb.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED == 0


def test_arming_sequence_pulses_and_timing(harness):
    h = harness
    h.idle(0.2)
    t_unlock = h.t_us
    h.unlock()
    h.idle(2.0)
    ack = h.last("COMMAND_ACK")
    assert ack.command == 400 and ack.result == mavlink.MAV_RESULT_ACCEPTED
    seq = [(t - t_unlock, p[0] / 2) for t, p in h.pulses if t > t_unlock]
    first_standby = next(t for t, us in seq if us == STANDBY)
    assert all(us == START for t, us in seq if t < first_standby)
    # esc_start_ms after the unlock has crossed the UART (its bytes, one frame each); then at
    # most a tick of the read window's push (hal/sim/uart_timing.h), the tick that reads it, the
    # PWM frame that shows standby, and the harness's 1 ms step
    line_us = len(h.enc.pack(K.arm_command(True))) * h.byte_us
    assert 1.5e6 + line_us <= first_standby <= 1.5e6 + line_us + 3 * 2500 + 1000
    assert all_at(h, STANDBY)                                       # waits for the first ascend
    assert h.last("HEARTBEAT").base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED
    t_up = h.t_us
    h.hold({7}, 0.02)
    h.idle(0.4)
    takeoff = [t - t_up for t, p in h.pulses if t > t_up and p[0] / 2 == TAKEOFF]
    assert 95e3 <= takeoff[-1] - takeoff[0] <= 105e3                 # 1608 us held ~100 ms
    state = h.last("HEXSIL_STATE")
    assert state.phase == mavlink.HEXSIL_PHASE_FLYING
    h.send(K.arm_command(False, force=True))   # in flight a lock needs the force code (test_safety.py)
    h.idle(0.3)
    assert all_at(h, START)
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_LOCKED


def test_unlock_refused_with_collective_up(harness):
    h = harness
    h.send(K.manual_control({7}))
    h.unlock()
    h.idle(2.0)
    assert h.last("COMMAND_ACK").result == mavlink.MAV_RESULT_DENIED
    assert all(p == (1880,) * 6 for _, p in h.pulses)


# the paper's patterns, at the first tick of a held key (the PD asks for more, so the
# command saturates at the paper's delta): m1..m6 offsets from hover, rpm
PATTERNS = {
    5: (-145, 0, 145, -145, 0, 145),      # forward: m3, m6 faster, m1, m4 slower (sec. 5.2)
    6: (145, 0, -145, 145, 0, -145),      # backward
    4: (0, -256, 0, 0, 256, 0),           # tilt right: m5 faster, m2 slower (sec. 5.3)
    3: (0, 256, 0, 0, -256, 0),           # tilt left
    2: (735, -735, 735, -735, 735, -735), # rotate right: m1, m3, m5 faster (sec. 5.4)
    1: (-735, 735, -735, 735, -735, 735), # rotate left
    7: (300,) * 6,                        # ascend: all six +climb delta
    8: (-300,) * 6,                       # descend
}


@pytest.mark.parametrize("key", sorted(PATTERNS))
def test_each_key_gives_the_papers_pattern(harness, key):
    h = harness
    h.fly()
    since = h.t_us + 2 * 2500      # the tick after the key crossed the UART (hal/sim/uart_timing.h)
    att = h.last("ATTITUDE")       # the estimate as the key comes
    h.hold({key}, 0.12)
    rot = h.messages("HEXSIL_ROTORS", since)[0]
    offsets = tuple(r - HOVER for r in rot.rpm_cmd)
    # The balance law's own answer on top: the tilt estimate holds a residue of the takeoff, under
    # 1e-4 rad, as the harness's level readings dither a count between ticks (which parity a
    # phase change meets moves with a frame's tick: MAVLink acts from the tick after its parse).
    # It is at most 2 rpm on a motor, and cancels over the six (the thrust stays).
    assert abs(att.roll) < 1e-4 and abs(att.pitch) < 1e-4
    rest = [o - p for o, p in zip(offsets, PATTERNS[key])]
    # all six drop together by sum(d^2) / 12c, which keeps the thrust (sum of squares): -54 rpm
    # for the yaw pattern, -1 or -2 for pitch and roll (docs/firmware.md)
    comp = round(sum(rest) / 6)
    if key in (3, 4):
        # m2 against m5 as the paper says, saturated at its 256 rpm; on top, the yaw loop
        # cancels the yaw torque this pattern makes (c_Q (w5^2 - w2^2), docs/plant.md): a
        # few rpm on the yaw pattern (m1, m3, m5 against m2, m4, m6), opposing the roll's yaw
        yaw = round((sum(rest[0::2]) - sum(rest[1::2])) / 6)
        assert 0 < abs(yaw) <= 20 and (yaw > 0) == (key == 3)
        assert -4 <= comp <= 0
        balance = [r - comp - yaw * s for r, s in zip(rest, (1, -1, 1, -1, 1, -1))]
    else:
        if key in (7, 8):
            assert comp == 0
        else:
            d = PATTERNS[key]
            assert comp == -((sum(x * x for x in d) + 6 * HOVER) // (12 * HOVER))
            w = [HOVER + comp + x for x in d]
            assert abs(sum(v * v for v in w) / (6 * HOVER ** 2) - 1) < 2 / HOVER   # thrust kept, to 1 rpm
        balance = [r - comp for r in rest]
    assert max(abs(b) for b in balance) <= 2 and abs(sum(balance)) <= 3, (offsets, balance)
    # pulses follow the rpm through the ESC curve: faster motor, longer pulse
    order = sorted(range(6), key=lambda i: rot.rpm_cmd[i])
    assert [rot.pulse_us[i] for i in order] == sorted(rot.pulse_us)


@pytest.mark.parametrize("key", [5, 4, 2])
def test_released_key_returns_to_level_hover(harness, key):
    h = harness
    h.fly()
    h.hold({key}, 0.5)
    assert h.last("HEXSIL_ROTORS").rpm_cmd != (HOVER,) * 6
    h.idle(4.0)
    rot = h.last("HEXSIL_ROTORS")
    att = h.last("ATTITUDE")
    assert max(abs(att.roll), abs(att.pitch)) < 0.1 * 3.1416 / 180 and abs(att.yawspeed) < 0.01
    # what is left is the PD's answer to that last tenth of a degree: Kp x 0.1 deg ~ 4 rpm
    assert all(abs(r - HOVER) <= 5 for r in rot.rpm_cmd)


def test_held_key_expires_after_the_hold_timeout(harness):
    h = harness
    h.fly()
    h.send(K.manual_control({7}))
    h.step()
    t0 = h.t_us
    h.run(0.5)          # no more MANUAL_CONTROL: released 300 ms later, in simulated time
    states = [(r.t_us - t0, r.msg.keys) for r in h.rx if r.msg.get_type() == "HEXSIL_STATE" and r.t_us > t0]
    held = [t for t, k in states if k == 1 << 6]
    released = [t for t, k in states if k == 0]
    assert held and max(held) <= 300e3 + 2500
    assert released and min(released) >= 300e3


def test_raw_keypad_bytes_fly_it(harness):
    """A plain keypad (or a serial terminal) on the radio: no MAVLink at all."""
    h = harness
    h.run(0.1)
    h.keypad(9, 1.1)                  # the paper's keypad: 9 held for a second unlocks
    h.run(1.8)
    assert all_at(h, STANDBY)
    h.keypad(7, 0.125)                # a run of three 7s (and its quiet time): first ascend, takeoff
    assert all_at(h, TAKEOFF)
    h.run(0.5)
    h.keypad(5, 0.2)                  # forward, while held
    rot = h.last("HEXSIL_ROTORS")
    assert rot.rpm_cmd[2] - rot.rpm_cmd[0] == 290
    h.run(1.0)
    h.keypad(9, 1.2)                  # in flight a 9 run is refused...
    assert not all_at(h, START)
    h.keypad(9, 2.0)                  # ...until it has lasted 3 s: the emergency stop
    assert all_at(h, START)


def test_raw_key_bytes_inside_a_burst_are_not_keys(harness):
    h = harness
    h.idle(0.1)
    for _ in range(40):               # 2 s of 9s, each with noise beside it: never a run
        h.send(b"x9y")
        h.run(0.05)
    for _ in range(40):
        h.send(b"99")
        h.run(0.05)
    h.idle(0.5)
    assert all(p == (1880,) * 6 for _, p in h.pulses)


def test_link_loss_failsafe_descends_then_locks_on_touchdown(fw_binary):
    # accelerometer: in flight it reads what the thrust gives; on the ground, 1 g
    state = {"ground": False}
    h = Harness(fw_binary, adc=lambda h: level_seat(h) if state["ground"] else in_flight(h))
    try:
        h.fly()
        t_lost = h.last_send_us
        h.run((t_lost + LINK_TIMEOUT_US - 0.1e6 - h.t_us) / 1e6)   # silence, just under the timeout
        assert h.last("HEXSIL_STATE").failsafe == mavlink.HEXSIL_FAILSAFE_NONE
        h.run(0.3)
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING
        assert st.collective_rpm < HOVER and st.vert_state == mavlink.HEXSIL_VERT_DESCENT   # the vertical law's descent
        first_fs = min(r.t_us for r in h.rx if r.msg.get_type() == "HEXSIL_STATE" and r.msg.failsafe == 1)
        assert LINK_TIMEOUT_US <= first_fs - t_lost <= LINK_TIMEOUT_US + 200e3 + 2500   # state message at 5 Hz
        assert not all_at(h, START)
        state["ground"] = True
        t_ground = h.t_us
        h.run(0.5)
        h.run(1.0)
        locked = [t for t, p in h.pulses if t > t_ground and p == (1880,) * 6]
        # the touchdown's 300 ms, once the law has taken the collective under the trim by the margin
        assert 300e3 <= locked[0] - t_ground <= 1.0e6
        assert h.last("HEXSIL_STATE").failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
    finally:
        assert h.close() == 0


def test_link_back_ends_the_failsafe(fw_binary):
    h = Harness(fw_binary, adc=in_flight)
    try:
        h.fly()
        h.run(LINK_TIMEOUT_US / 1e6 + 0.3)
        assert h.last("HEXSIL_STATE").failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING
        h.idle(0.5)
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_NONE and st.collective_rpm == HOVER
    finally:
        assert h.close() == 0


def test_a_held_craft_failsafe_descends_and_locks_on_its_mount(fw_binary):
    """The seat (held: the accelerometer sees gravity through the takeoff): link lost, the open-loop
    descent (hover - FW_DESCENT_DELTA_RPM) reads under 1 g by more than the touchdown's margin, so
    on its mount, which holds it as the ground would, it locks."""
    h = Harness(fw_binary, adc=level_seat)
    try:
        h.fly()
        st = h.last("HEXSIL_STATE")
        assert st.phase == mavlink.HEXSIL_PHASE_FLYING and st.held == 1
        t_lost = h.last_send_us
        h.run((t_lost + LINK_TIMEOUT_US + 0.3e6 - h.t_us) / 1e6)       # and a state message (5 Hz)
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING and st.collective_rpm == HOVER - 160
        h.run(1.0)
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED and st.phase == mavlink.HEXSIL_PHASE_LOCKED
    finally:
        assert h.close() == 0
