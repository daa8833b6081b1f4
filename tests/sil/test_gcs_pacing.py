"""One pacer and one heartbeat for both ground stations (protocol/gcs.py)."""
from hexsil.protocol.gcs import MAVLINK_VERSION, GcsPacer, gcs_heartbeat
from hexsil.protocol.mav import Decoder, mavlink
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

NS = 1_000_000_000


def test_the_heartbeat_says_what_a_ground_station_is():
    hb = gcs_heartbeat()
    assert (hb.type, hb.autopilot, hb.base_mode, hb.custom_mode) == (mavlink.MAV_TYPE_GCS,
                                                                     mavlink.MAV_AUTOPILOT_INVALID, 0, 0)
    assert hb.system_status == mavlink.MAV_STATE_ACTIVE and hb.mavlink_version == MAVLINK_VERSION == 3


def test_the_pacer_keeps_its_rates_on_any_clock():
    for unit, step in ((1000, 1), (NS, NS // 1000)):              # integer ms, integer ns
        p = GcsPacer(unit)
        hb = [i for i in range(5000) if p.heartbeat_due(i * step)]
        assert hb == [0, 1000, 2000, 3000, 4000]
        keys = lambda i: 500 <= i < 700 or i >= 900                # noqa: E731
        mc = [i for i in range(1000) if p.manual_due(i * step, keys(i))]
        assert mc == [500, 550, 600, 650, 900, 950]                  # at once on a press, then 20 Hz


def test_a_clock_that_moves_in_steps_keeps_the_rate():
    # the link clock is the newest truth sample's time: at 5x pacing a 10 ms read pass moves it
    # 40-70 ms at once. Stepping a period from now lost a send whenever a short step followed
    # (16.5 Hz with 10-30 ms steps, 13.6 with 40-70); a period from when it was due keeps 20 Hz,
    # less only where steps are over a period long (one send a step at most), and a long gap
    # starts over instead of sending a burst.
    import random
    rng = random.Random(5)
    for lo, hi, want in ((0.010, 0.030, 20.0), (0.040, 0.070, 16.7)):
        p, t, sent = GcsPacer(1.0), 0.0, []
        while t < 60.0:
            if p.manual_due(t, True):
                sent.append(t)
            t += rng.uniform(lo, hi)
        assert len(sent) / t >= want - 0.2, (lo, hi, len(sent) / t)
        assert len(sent) / t <= 20.0 + 0.1
    p = GcsPacer(1.0)
    assert p.manual_due(0.0, True) and p.manual_due(0.05, True)
    assert p.manual_due(5.0, True) and not p.manual_due(5.02, True) and p.manual_due(5.05, True)


def test_the_scripted_station_sends_that_heartbeat_on_that_schedule():
    g = ScriptedGcs()
    sent = []
    for ms in range(0, 3001, 5):
        for m in Decoder().feed(g.poll(ms * 1_000_000)):
            sent.append((ms, m.get_type(), m.mavlink_version if m.get_type() == "HEARTBEAT" else None))
    assert sent == [(0, "HEARTBEAT", 3), (1000, "HEARTBEAT", 3), (2000, "HEARTBEAT", 3), (3000, "HEARTBEAT", 3)]
