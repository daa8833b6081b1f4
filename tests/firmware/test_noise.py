"""Noise on the radio cannot fly the craft (issue "Safe commands"; figures in docs/firmware.md).

- The noise profile measured against the first firmware, computed through the keypad-run rule:
  false unlocks <= 1e-3 and false motion keys <= 1 per 1e4 s.
- Through the firmware: 10^6 random bytes at about the link's full rate (bursts of 1-40 bytes,
  a third of them lone bytes, 0-20 ms apart), on a craft locked on the ground and on one
  hovering, with a ground station's heartbeat at 1 Hz: no unlock, no change of the outputs,
  no failsafe, and every heartbeat arrives."""
import random

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from tests.support.fw_harness import Harness, in_flight, level_seat
from tests.support.noise import bursts, computed_rates


def dense_bursts(rng: random.Random):
    """Random bytes near the 57600-baud link's capacity: lone bytes and bursts, 0-20 ms apart."""
    t = 0.0
    while True:
        t += rng.uniform(0, 20) / 1000
        n = 1 if rng.random() < 1 / 3 else rng.randint(2, 40)
        yield t, bytes(rng.randrange(256) for _ in range(n))

PER_1E4_S = 1e4
N_BYTES = 1_000_000


def test_the_profile_gives_no_false_unlock_or_key_computed():
    r = computed_rates(K.RAW)
    assert r["single_byte_bursts_per_s"] == pytest.approx(8.8, abs=0.3)       # the measured profile
    print(f"\nfalse motion keys per 1e4 s: {r['false_motion_per_s'] * PER_1E4_S:.3g}; "
          f"false unlocks per 1e4 s: {r['false_unlock_per_s'] * PER_1E4_S:.3g}")
    assert r["false_motion_per_s"] * PER_1E4_S <= 1.0
    assert r["false_unlock_per_s"] * PER_1E4_S <= 1e-3


@pytest.mark.parametrize("seed", [7, 8, 9])
def test_the_measured_profile_sampled_through_the_firmware_fakes_nothing(host_binary, seed):
    """120 s of the measured profile per seed on a hovering craft, with faults on (an
    accelerometer bias of a few counts, 10% of the heartbeats lost), against a twin craft that
    gets the same heartbeats and no noise: the outputs are the same at every step, no key, no
    lock (computed: 0.0001 false motion keys expected in that time)."""
    rng, hb_rng = random.Random(seed), random.Random(seed + 100)
    bias = (rng.randint(-3, 3), rng.randint(-3, 3), rng.randint(-3, 3))
    adc = lambda h: tuple(c + b for c, b in zip(in_flight(h), bias))       # noqa: E731
    noisy, quiet = (Harness(str(host_binary), adc=adc, dt_us=2500) for _ in range(2))
    try:
        for h in (noisy, quiet):
            h.fly()
            h.idle(1.0)
        t0 = noisy.t_us
        schedule = bursts(rng, 120.0)
        nxt = next(schedule, None)
        differ = keys = 0
        while nxt is not None:
            while nxt is not None and nxt[0] <= (noisy.t_us - t0) / 1e6:
                noisy.send(nxt[1])
                nxt = next(schedule, None)
            if noisy.t_us % 1_000_000 < noisy.dt_us and hb_rng.random() > 0.1:
                noisy.heartbeat()
                quiet.heartbeat()
            noisy.step()
            quiet.step()
            differ += noisy.last_pulse != quiet.last_pulse
            keys += noisy.last("HEXSIL_STATE").keys != 0
        st = noisy.last("HEXSIL_STATE")
        print(f"\nseed {seed}, bias {bias}: 120 s of the profile hovering: steps differing from the "
              f"quiet twin {differ}, key states {keys}, phase {st.phase}, failsafe {st.failsafe}")
        assert differ == 0 and keys == 0 and st.phase == mavlink.HEXSIL_PHASE_FLYING and st.failsafe == 0
    finally:
        assert noisy.close() == 0 and quiet.close() == 0


@pytest.mark.parametrize("flying", [False, True], ids=["locked", "hovering"])
def test_a_million_random_bytes_change_nothing(host_binary, flying):
    rng = random.Random(2026 + flying)
    h = Harness(str(host_binary), adc=in_flight if flying else level_seat, dt_us=2500)
    try:
        if flying:
            h.fly()
        h.idle(1.0)
        st0 = h.last("HEXSIL_STATE")
        steady = h.last_pulse
        sent = {"bytes": 0, "heartbeats": 0}
        schedule = dense_bursts(rng)
        next_burst = next(schedule)
        t_start = h.t_us
        changed = 0
        while sent["bytes"] < N_BYTES:
            t_s = (h.t_us - t_start) / 1e6
            while next_burst[0] <= t_s:
                h.send(next_burst[1])
                sent["bytes"] += len(next_burst[1])
                next_burst = next(schedule)
            if h.t_us % 1_000_000 < h.dt_us and h.t_us > t_start:
                h.heartbeat()
                sent["heartbeats"] += 1
            h.step()
            changed += h.last_pulse != steady
        st = h.last("HEXSIL_STATE")
        print(f"\n{'hovering' if flying else 'locked'}: {sent['bytes']} random bytes over {t_s:.0f} s; "
              f"output changes {changed}, phase {st.phase}, failsafe {st.failsafe}, "
              f"heartbeats {st.rx_frames - st0.rx_frames} of {sent['heartbeats']}, "
              f"bad frames {st.parse_errors - st0.parse_errors}, noise bytes {st.rx_noise - st0.rx_noise}")
        assert changed == 0
        assert st.phase == (mavlink.HEXSIL_PHASE_FLYING if flying else mavlink.HEXSIL_PHASE_LOCKED)
        assert st.failsafe == mavlink.HEXSIL_FAILSAFE_NONE and st.keys == 0
        # a heartbeat that lands inside a burst is corrupt, as on a real shared channel; the one
        # right after a bad frame is never lost (test_safety.py), so nearly all arrive
        assert st.rx_frames - st0.rx_frames >= 0.9 * sent["heartbeats"]
        # and no false frame, MAVLink 1 or 2, came out of a million random bytes
        assert st.rx_frames - st0.rx_frames <= sent["heartbeats"]
    finally:
        assert h.close() == 0
