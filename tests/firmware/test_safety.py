"""Safety rules (DESIGN.md, as ArduPilot does them), through the host build and under ASan:
no lock in flight without touchdown or the force code, keypad bytes that noise cannot fake,
a failsafe descent that no timer ends, a parser that recovers and counts exactly. (That the
failsafe never stops the motors in the air needs the plant's accelerometer:
tests/sil/test_failsafe_in_the_air.py.)"""
import random

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from tests.support.fw_harness import Harness, in_flight, level_seat

LOCKED = (1880,) * 6
HOVER = 4985
RAW = K.RAW


def flying(fw_binary, adc=in_flight) -> Harness:
    h = Harness(fw_binary, adc=adc)
    h.fly()
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
    return h


def raw_run(h: Harness, key: int, seconds: float, gap_s: float = 0.05) -> None:
    """A held keypad key, with a ground station's heartbeat at 1 Hz in between (a good frame
    does not end a run)."""
    h.keypad(key, seconds, gap_s, heartbeats=True)


def test_a_lock_command_in_flight_is_refused_and_a_forced_one_obeyed(fw_binary):
    h = flying(fw_binary)
    try:
        h.send(K.arm_command(False))
        h.idle(0.2)
        ack = h.last("COMMAND_ACK")
        assert ack.command == 400 and ack.result == mavlink.MAV_RESULT_DENIED
        assert h.last_pulse != LOCKED and min(h.last_pulse) > 2 * 1144
        assert h.last("HEXSIL_STATE").lock_refusals == 1
        h.send(K.arm_command(False, force=True))
        h.idle(0.2)
        assert h.last("COMMAND_ACK").result == mavlink.MAV_RESULT_ACCEPTED and h.last_pulse == LOCKED
    finally:
        assert h.close() == 0


def test_a_lone_9_in_flight_changes_nothing(fw_binary):
    h = flying(fw_binary)
    try:
        before = h.last_pulse
        h.send(b"9")
        h.idle(0.3)
        assert h.last_pulse == before and h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
    finally:
        assert h.close() == 0


def test_after_touchdown_a_plain_lock_is_accepted(fw_binary):
    state = {"ground": False}
    h = flying(fw_binary, adc=lambda h: level_seat(h) if state["ground"] else in_flight(h))
    try:
        h.send(K.arm_command(False))
        h.idle(0.2)
        assert h.last("COMMAND_ACK").result == mavlink.MAV_RESULT_DENIED      # hovering: refused
        state["ground"] = True                                              # set down, descend held
        h.hold({8}, 0.6)
        h.idle(0.5)                                                         # released: still landed
        assert h.last("HEXSIL_STATE").landed == 1 and h.last("HEXSIL_STATE").phase == 4
        h.send(K.arm_command(False))
        h.idle(0.2)
        assert h.last("COMMAND_ACK").result == mavlink.MAV_RESULT_ACCEPTED and h.last_pulse == LOCKED
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("gap_s, first_gap_s", [(0.05, 0.05), (1 / 30, 0.5)], ids=["keypad", "terminal"])
def test_holding_9_on_a_keypad_or_a_terminal_unlocks(fw_binary, gap_s, first_gap_s):
    h = Harness(fw_binary)
    try:
        h.idle(0.2)
        t0 = h.t_us
        h.send(b"9")                                    # a terminal: the first byte, its repeat delay...
        h.run(first_gap_s)
        raw_run(h, 9, RAW["toggle_run_ms"] / 1000 + 2.0 - first_gap_s, gap_s)   # ...then repeats, held on
        unlocked = [m for m in h.messages("HEXSIL_STATE", since_us=t0) if m.phase != mavlink.HEXSIL_PHASE_LOCKED]
        assert unlocked, "a held 9 unlocks"
        first = next(r.t_us for r in h.rx if r.t_us >= t0 and r.msg.get_type() == "HEXSIL_STATE" and r.msg.phase)
        # after toggle_run_ms of run (+ the 10 ms quiet time), seen in the next 5 Hz state message
        assert RAW["toggle_run_ms"] * 1e3 <= first - t0 <= (RAW["toggle_run_ms"] + 260) * 1e3
        assert h.last("HEXSIL_STATE").phase != mavlink.HEXSIL_PHASE_LOCKED   # held on: toggled once only
    finally:
        assert h.close() == 0


def test_a_9_run_in_flight_is_refused_and_only_3_s_of_it_stops_the_motors(fw_binary):
    h = flying(fw_binary)
    try:
        raw_run(h, 9, RAW["toggle_run_ms"] / 1000 + 0.3)
        assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING and h.last_pulse != LOCKED
        assert h.last("HEXSIL_STATE").lock_refusals == 1
        raw_run(h, 9, (RAW["estop_run_ms"] - RAW["toggle_run_ms"]) / 1000 + 0.1)
        assert h.last_pulse == LOCKED, "9 held for 3 s is the emergency stop"
    finally:
        assert h.close() == 0


def test_a_motion_key_needs_a_run_of_three(fw_binary):
    h = flying(fw_binary)
    try:
        h.idle(0.5)
        for _ in range(RAW["motion_run"] - 1):
            h.send(b"7")
            h.run(0.05)
        h.idle(0.25)
        assert h.last("HEXSIL_STATE").collective_rpm == HOVER and h.last("HEXSIL_STATE").keys == 0
        raw_run(h, 7, 0.3)
        assert h.last("HEXSIL_STATE").keys == 1 << 6                    # ascend active while the run goes on
        h.idle(RAW["gap_max_ms"] / 1000 + 0.3)
        assert h.last("HEXSIL_STATE").keys == 0                         # and released after it
    finally:
        assert h.close() == 0


def test_no_timer_ends_the_failsafe_descent(fw_binary):
    """30 s of failsafe (the old timer cut the motors at 20 s) and the descent goes on, motors
    well above standby. Only the timer: in_flight makes the counts from the firmware's pulses
    through the thrust model its touchdown check compares them with, so nothing here (no drag,
    no weak motor, no noise) can make that check take the air for the ground. In the air, with
    the plant's accelerometer: tests/sil/test_failsafe_in_the_air.py."""
    h = flying(fw_binary)
    try:
        h.run(30.0)                                                     # link lost: no timer
        st = h.last("HEXSIL_STATE")
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING and h.last_pulse != LOCKED
        assert min(h.last_pulse) > 2 * 1144
    finally:
        assert h.close() == 0


def test_a_cut_frame_does_not_swallow_the_next_and_every_bad_frame_counts_once(fw_binary):
    h = Harness(fw_binary)
    try:
        h.idle(0.5)
        base = h.last("HEXSIL_STATE")
        hb = h.enc.pack(mavlink.MAVLink_heartbeat_message(6, 8, 0, 0, 0, 3))
        bad_crc = hb[:-1] + bytes([hb[-1] ^ 0xFF])
        oversize = bytes([0xFD, 200]) + bytes(10)                       # longer than any message here
        cut = hb[:7]                                                    # a frame cut short
        expect = {"crc": (bad_crc, 1), "oversize": (oversize, 1), "cut": (cut, 1)}
        errors, frames = base.parse_errors, base.rx_frames
        for name, (data, n) in expect.items():
            h.send(data)
            h.run(0.03)                                                 # past the inter-byte timeout
            h.heartbeat()                                               # the very next frame
            h.run(0.3)
            st = h.last("HEXSIL_STATE")
            assert st.parse_errors - errors == n, name
            assert st.rx_frames - frames == 1, f"the heartbeat after a {name} frame was lost"
            errors, frames = st.parse_errors, st.rx_frames
    finally:
        assert h.close() == 0


def test_random_bytes_never_unlock_move_or_trip_the_failsafe(fw_binary):
    """Locked on the ground and heartbeats alive: 200 kB of random bytes, in bursts and alone."""
    rng = random.Random(11)
    h = Harness(fw_binary)
    try:
        def noise(h):
            h.heartbeat()
            for _ in range(rng.randint(1, 3)):
                h.send(bytes(rng.randrange(256) for _ in range(rng.choice((1, 1, 2, 8, 40)))))
        h.run(60.0, every=noise, period_s=0.02)
        assert all(p == LOCKED for _, p in h.pulses)
        st = h.last("HEXSIL_STATE")
        assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.keys == 0 and st.failsafe == 0
    finally:
        assert h.close() == 0
