"""The XBee link model: baud pacing, API frames, loss, corruption and outages."""
import random

import pytest

from hexsil.protocol import xbee_api
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.link.xbee import LinkConfig, XBeeLink
from hexsil.defaults import NS



@pytest.mark.parametrize("baud", [9600, 57600, 115200])
def test_paced_throughput_matches_the_baud_within_2_percent(baud):
    link = XBeeLink(LinkConfig(baud=baud))
    rng = random.Random(baud)
    data = bytes(rng.randrange(256) for _ in range(baud // 10 * 5))      # 5 s worth
    t, got, pushed = 0, bytearray(), 0
    while len(got) < len(data):
        if pushed < len(data):                                            # a bursty sender
            n = rng.randrange(1, 200)
            link.up.push(data[pushed:pushed + n], t)
            pushed += n
        t += 2_000_000                                                    # 2 ms steps
        got += link.up.pop_due(t)
    assert bytes(got) == data
    rate = len(data) / (t / NS)
    assert rate == pytest.approx(baud / 10, rel=0.02)


def test_bytes_never_arrive_faster_than_the_uart():
    link = XBeeLink(LinkConfig(baud=9600, latency_ms=0.0))
    link.up.push(bytes(100), 0)                           # 1.04 ms a byte at 9600
    assert link.up.pop_due(80_000_000) == b""            # the first 84-byte packet leaves at 87.5 ms
    got = link.up.pop_due(150_000_000)
    assert 50 <= len(got) <= 62                           # ...and comes out at the UART's pace again
    assert len(got) + len(link.up.pop_due(400_000_000)) == 100


@pytest.mark.parametrize("mode", [1, 2])
def test_api_frames_round_trip_with_escaping(mode):
    payload = bytes([0x7E, 0x7D, 0x11, 0x13, 0x00, 0xFF]) * 10 + b"hexsil"
    f = xbee_api.tx_request(payload, mode)
    if mode == 2:
        assert all(b not in f[1:] for b in (0x7E, 0x11, 0x13))           # escaped
    p = xbee_api.ApiParser(mode)
    frames = p.feed(b"\x00junk" + f[:10]) + p.feed(f[10:])
    assert [xbee_api.payload_of(x) for x in frames] == [payload]
    bad = bytearray(xbee_api.rx_packet(b"abc", mode))
    bad[-1] ^= 0xFF                                                       # checksum broken
    assert p.feed(bytes(bad)) == [] and p.bad_frames == 1
    assert xbee_api.frame(b"\x08\x01ID", 1)[-1] == 0xFF - ((0x08 + 0x01 + ord("I") + ord("D")) & 0xFF)


@pytest.mark.parametrize("mode", [1, 2])
def test_api_mode_on_the_ground_side_flies(mode):
    """The ground station wraps its frames in 0x10 requests and reads 0x90 packets."""
    g = ScriptedGcs(api_mode=mode)
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", link=LinkConfig(ground_api=mode)), g) as sim:
        sim.run(2.0)
        assert g.last["COMMAND_ACK"].result == 0
        assert g.last["HEARTBEAT"].base_mode & 128
        assert sim.link.down.stats.packets > 10
        assert sim.link.up.stats.api_bad_frames == 0


def test_oversize_api_payload_is_dropped_and_counted():
    link = XBeeLink(LinkConfig(ground_api=1))
    link.up.push(xbee_api.tx_request(bytes(85), 1), 0)
    link.up.push(xbee_api.tx_request(bytes(84), 1), 0)
    assert link.up.stats.oversize_dropped == 1
    assert len(link.up.pop_due(NS)) == 84


def test_air_side_api_mode_is_refused_clearly():
    with pytest.raises(ValueError, match="firmware speaks transparent mode"):
        LinkConfig(air_api=1)


def test_corrupted_and_lost_bytes_are_counted_and_crash_nothing():
    g = ScriptedGcs()
    for t in (0.5, 0.7, 0.9, 1.1, 1.3):                    # a ground station retries until it sees ACK
        g.unlock(t)
    g.hold({7}, 2.5, 0.15)
    # 1 byte in 500 lost and 1 in 200 damaged: a 44-byte frame gets through 3 times in 4. The
    # ideal world: in the realistic one the paper's board tips over in free flight within
    # seconds (docs/firmware.md, the limits), and its crash check stops it on the ground
    cfg = SimConfig.of(board="paper", mount="free",
                       backend="inproc", world="ideal", link=LinkConfig(loss=0.002, corrupt=0.005, seed=3))
    with Sim(cfg, g) as sim:
        sim.run(20.0)
        st = g.last["HEXSIL_STATE"]
        assert sim.link.up.stats.corrupted > 0 and sim.link.down.stats.corrupted > 100
        assert sim.link.down.stats.lost > 40
        assert st.parse_errors > 0                         # the firmware saw and counted damage
        assert st.phase == 4 and not sim.plant.truth().crashed    # and flies on
        assert g.dec.mav.total_receive_errors > 0          # and so did the ground side


def test_outage_drops_everything_in_its_window():
    link = XBeeLink(LinkConfig(outages=((1.0, 1.0),)))
    link.up.push(b"a" * 50, round(1.2 * NS))
    link.up.push(b"b" * 50, round(2.5 * NS))
    got = link.up.pop_due(5 * NS)
    assert got == b"b" * 50
    assert link.up.stats.outage_dropped == 50
