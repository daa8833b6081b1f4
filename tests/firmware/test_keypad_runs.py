"""Keypad runs against a ground station's heartbeat (issue 27; the rule in firmware/src/input.h,
docs/firmware.md "Keys, held and released").

A keypad repeats a held key every 50 ms and a ground station sends its heartbeat once a second,
so the two keep their phase for as long as the key is held: a heartbeat that broke a run at one
phase broke every run at that phase. These sweep the heartbeat's start over a whole keypad period
in 1 ms steps, 0..49 ms after a digit. The heartbeat is 21 bytes (~3.6 ms at 57600 baud): at
0..9 ms it begins inside the digit's quiet time after; at 37..49 ms it ends inside the next
digit's quiet time before, and at 47..49 ms the two are back to back on the line (the digit waits
for the heartbeat's last byte). A good frame there must not break the run; a bad one (its CRC, or
a message outside the dialect, whose CRC cannot be checked) must, wherever it falls.

On the firmware before issue 27 (any byte within 10 ms of a digit ended the run), a held 9 never
unlocked at 21 of these 50 offsets (0..8 and 38..49 ms), and the 3 s emergency stop never came at
the same 21; a terminal's held 9 never unlocked at 20 of its 34 (0..8 and 23..33 ms)."""
import random

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.gcs import gcs_heartbeat
from hexsil.protocol.mav import Encoder, mavlink
from tests.support.fw_harness import Harness, level_seat

LOCKED = (1880,) * 6
RAW = K.RAW
PERIOD_MS = 50                              # a keypad's repeat
OFFSETS_MS = range(PERIOD_MS)               # the heartbeat's start after a digit, over one period
HB = Encoder().pack(gcs_heartbeat())
BAD_CRC = HB[:-1] + bytes([HB[-1] ^ 0xFF])
# well framed, but outside the firmware's dialect (firmware/src/mavlink_cfg.h): its CRC cannot be
# checked there, so it counts in rx_unknown, and for the keypad it is a bad frame (noise can make one)
UNKNOWN = Encoder().pack(mavlink.MAVLink_attitude_message(0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))


def first_unlocked_us(h: Harness, since_us: int):
    return next((r.t_us for r in h.rx if r.t_us >= since_us and r.msg.get_type() == "HEXSIL_STATE"
                 and r.msg.phase != mavlink.HEXSIL_PHASE_LOCKED), None)


def first_locked_pulse_us(h: Harness, since_us: int):
    return next((t for t, p in h.pulses if t >= since_us and p == LOCKED), None)


@pytest.mark.parametrize("offset_ms", OFFSETS_MS)
def test_a_held_9_unlocks_whatever_the_heartbeat_s_phase(host_binary, offset_ms):
    h = Harness(str(host_binary), adc=level_seat)
    try:
        h.idle(0.2)
        st0 = h.last("HEXSIL_STATE")
        t0 = h.t_us
        h.keypad(9, RAW["toggle_run_ms"] / 1000 + 0.5, heartbeat_after_s=offset_ms / 1000)
        t = first_unlocked_us(h, t0)
        assert t is not None, f"heartbeat {offset_ms} ms after a digit: a held 9 never unlocked"
        # after toggle_run_ms of run (+ the quiet time, + a frame whose outcome it waits for),
        # seen in the next 5 Hz state message
        assert RAW["toggle_run_ms"] * 1e3 <= t - t0 <= (RAW["toggle_run_ms"] + 260) * 1e3
        st = h.last("HEXSIL_STATE")
        assert st.phase != mavlink.HEXSIL_PHASE_LOCKED                    # held on: toggled once only
        assert st.rx_frames - st0.rx_frames == 2 and st.parse_errors == st0.parse_errors   # both heartbeats good
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("offset_ms", range(34))
def test_a_terminal_s_held_9_unlocks_whatever_the_heartbeat_s_phase(host_binary, offset_ms):
    """A terminal: the first byte, its repeat delay (0.5 s), then 30 a second, which keeps its
    phase against a 1 Hz heartbeat too; offset_ms over its whole period (33.3 ms)."""
    h = Harness(str(host_binary), adc=level_seat)
    try:
        h.idle(0.2)
        t0 = h.t_us
        h.send(b"9")
        h.run(0.5)
        h.keypad(9, RAW["toggle_run_ms"] / 1000, gap_s=1 / 30, heartbeat_after_s=offset_ms / 1000)
        t = first_unlocked_us(h, t0)
        assert t is not None, f"heartbeat {offset_ms} ms after a digit: a terminal's held 9 never unlocked"
        assert RAW["toggle_run_ms"] * 1e3 <= t - t0 <= (RAW["toggle_run_ms"] + 260) * 1e3
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("offset_ms", OFFSETS_MS)
def test_a_3_s_run_stops_the_motors_in_flight_whatever_the_heartbeat_s_phase(host_binary, offset_ms):
    h = Harness(str(host_binary))
    try:
        h.fly()
        assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
        t0 = h.t_us
        h.keypad(9, RAW["estop_run_ms"] / 1000 + 0.1, heartbeat_after_s=offset_ms / 1000)
        refused = [m for r in h.rx if r.t_us >= t0 + (RAW["toggle_run_ms"] + 250) * 1000
                   and (m := r.msg).get_type() == "HEXSIL_STATE"]
        assert refused and refused[0].phase == mavlink.HEXSIL_PHASE_FLYING and refused[0].lock_refusals == 1
        t = first_locked_pulse_us(h, t0)
        assert t is not None, f"heartbeat {offset_ms} ms after a digit: 3 s of 9 never stopped the motors"
        # the digit at estop_run_ms, its quiet time (and a frame it waits for), the next PWM frame
        assert RAW["estop_run_ms"] * 1e3 <= t - t0 <= (RAW["estop_run_ms"] + 25) * 1e3
        assert all(min(p) > 2 * 1144 for tp, p in h.pulses if t0 <= tp < t)   # flying until then
        assert h.last_pulse == LOCKED
    finally:
        assert h.close() == 0


# a bad CRC at every offset; a message outside the dialect at the quiet times' edges and between
BAD_CASES = [("bad_crc", o) for o in OFFSETS_MS] + [("unknown", o) for o in (0, 4, 9, 10, 25, 36, 40, 46, 49)]


@pytest.mark.parametrize("frame, offset_ms", BAD_CASES, ids=[f"{f}-{o}" for f, o in BAD_CASES])
def test_a_bad_frame_between_the_digits_ends_the_run_wherever_it_falls(host_binary, offset_ms, frame):
    """One bad frame 300 ms into a held 9, offset_ms after a digit: the run starts again after
    it, so the unlock comes toggle_run_ms after the frame, not after the run's first digit."""
    h = Harness(str(host_binary), adc=level_seat)
    data = BAD_CRC if frame == "bad_crc" else UNKNOWN
    try:
        h.idle(0.2)
        st0 = h.last("HEXSIL_STATE")
        t0 = h.t_us
        bad_at_ms = 300 + offset_ms
        h.keypad(9, 0.3)                                                # the digits go on from call to call
        h.keypad(9, 0.95, heartbeat_after_s=offset_ms / 1000, frame=data)   # one frame, in its first period
        h.keypad(9, 0.6)
        st = h.last("HEXSIL_STATE")
        if frame == "bad_crc":
            assert st.parse_errors - st0.parse_errors == 1
        else:
            assert st.rx_unknown - st0.rx_unknown == 1 and st.parse_errors == st0.parse_errors
        t = first_unlocked_us(h, t0)
        assert t is not None
        assert t - t0 >= (bad_at_ms + RAW["toggle_run_ms"]) * 1e3, \
            f"a {frame} frame {offset_ms} ms after a digit did not end the run"
        assert t - t0 <= (bad_at_ms + PERIOD_MS + RAW["toggle_run_ms"] + 260) * 1e3
    finally:
        assert h.close() == 0


def test_random_bursts_between_the_digits_of_a_held_9_never_unlock(host_binary):
    """A 9 held for 60 s at the keypad's cadence, locked on the ground, and between every two
    digits a random burst that begins like a frame (STX, then random bytes; or a real heartbeat
    with one byte changed), at a random time: no burst is a good frame, so none lets the run
    through, and the craft never unlocks. The same schedule with the bursts good heartbeats
    unlocks (the control)."""
    for bursts_good in (False, True):
        rng = random.Random(27)
        h = Harness(str(host_binary), adc=level_seat)
        try:
            h.idle(0.2)
            st0 = h.last("HEXSIL_STATE")
            t0, n_key, sent = h.t_us, 0, 0
            burst_at = burst = None
            while h.t_us - t0 < (60_000 if not bursts_good else 2_000) * 1000:
                t = h.t_us - t0
                if t >= n_key * PERIOD_MS * 1000:
                    h.send(b"9")
                    n_key += 1
                    burst_at = t + rng.randrange(0, PERIOD_MS) * 1000
                    if bursts_good:
                        burst = HB
                    elif rng.random() < 0.5:
                        burst = bytes([rng.choice((0xFD, 0xFE))]) + bytes(rng.randrange(256) for _ in range(rng.randint(1, 40)))
                    else:
                        i = rng.randrange(len(HB))
                        burst = HB[:i] + bytes([HB[i] ^ rng.randrange(1, 256)]) + HB[i + 1:]
                if burst is not None and t >= burst_at:
                    h.send(burst)
                    sent += 1
                    burst = None
                h.step()
            h.run(0.3)                                                  # the last counts reported
            unlocked = first_unlocked_us(h, t0)
            st = h.last("HEXSIL_STATE")
            if bursts_good:
                assert unlocked is not None and st.rx_frames - st0.rx_frames >= sent
            else:
                print(f"\n{sent} random frame-like bursts between the digits of a held 9 over 60 s: "
                      f"bad frames {st.parse_errors - st0.parse_errors}, unknown {st.rx_unknown - st0.rx_unknown}, "
                      f"noise bytes {st.rx_noise - st0.rx_noise}, good frames {st.rx_frames - st0.rx_frames}, "
                      f"phase {st.phase}")
                assert unlocked is None and all(p == LOCKED for _, p in h.pulses)
                assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.keys == 0
                assert st.rx_frames == st0.rx_frames                   # not one good frame among them
        finally:
            assert h.close() == 0
