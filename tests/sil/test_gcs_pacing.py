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


def test_the_scripted_station_sends_that_heartbeat_on_that_schedule():
    g = ScriptedGcs()
    sent = []
    for ms in range(0, 3001, 5):
        for m in Decoder().feed(g.poll(ms * 1_000_000)):
            sent.append((ms, m.get_type(), m.mavlink_version if m.get_type() == "HEARTBEAT" else None))
    assert sent == [(0, "HEARTBEAT", 3), (1000, "HEARTBEAT", 3), (2000, "HEARTBEAT", 3), (3000, "HEARTBEAT", 3)]
