"""The link compares the firmware UART's real (UBRR-quantised) rate with the XBee's nominal one:
the mismatch on both hops, judged against the AT90CAN128 datasheet's receiver tolerance
(sil/link/uart_rate.py): clean, marginal (a warning, still clean) or framing errors (dropped)."""
import random

import pytest

from hexsil.defaults import NS
from hexsil.ranges import XBEE_BAUDS
from hexsil.sil.link.xbee import LinkConfig, XBeeLink
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs


def _both_ways(link: XBeeLink, n: int = 500, until_s: float = 5.0) -> tuple[bytes, bytes, bytes]:
    data = bytes(random.Random(n).randrange(256) for _ in range(n))
    link.up.push(data, 0)
    link.down.push(data, 0)
    return data, link.up.pop_due(round(until_s * NS)), link.down.pop_due(round(until_s * NS))


@pytest.mark.parametrize("baud, up_pct, down_pct", [(9600, -0.16, 0.16), (57600, 0.80, -0.79)])
def test_9600_and_57600_are_clean(baud, up_pct, down_pct):
    link = XBeeLink(LinkConfig(baud=baud))
    assert (round(link.up.rate_error_pct, 2), round(link.down.rate_error_pct, 2)) == (up_pct, down_pct)
    assert link.up.rate_verdict == link.down.rate_verdict == "clean"
    assert link.rate_warning is None
    data, up, down = _both_ways(link)
    assert up == down == data
    assert link.up.stats.framing_errors == link.down.stats.framing_errors == 0


def test_115200_is_marginal_both_ways_but_clean():
    """117,647 baud (+2.12%): the AT90CAN128 gets the XBee's bytes 2.08% slow (recommended
    +-1.5%, limit -4.00%), the XBee the firmware's 2.12% fast (+-2.0%, limit +4.58%)."""
    link = XBeeLink(LinkConfig(baud=115200))
    assert round(link.cfg.fw_error_pct, 2) == 2.12
    assert (round(link.up.rate_error_pct, 2), round(link.down.rate_error_pct, 2)) == (-2.08, 2.12)
    assert link.up.rate_verdict == link.down.rate_verdict == "marginal"
    w = link.rate_warning
    assert w and "117,647" in w and "UBRR 16" in w and w.count("marginal") == 2 and "framing" not in w
    data, up, down = _both_ways(link)
    assert up == down == data
    assert link.up.stats.framing_errors == link.down.stats.framing_errors == 0


def test_every_xbee_rate_has_a_verdict_and_none_is_framing():
    for baud in XBEE_BAUDS:
        link = XBeeLink(LinkConfig(baud=baud))
        verdicts = {link.up.rate_verdict, link.down.rate_verdict}
        assert verdicts == ({"marginal"} if baud in (115200, 230400) else {"clean"}), baud


def test_the_firmwares_bytes_leave_at_its_real_rate():
    """57600 is 57,143 baud: a byte is 175 us on the firmware's UART, 173.6 us on the XBees'."""
    link = XBeeLink(LinkConfig(baud=57600, latency_ms=8.0))
    assert (link.down.in_bt, link.down.bt, link.up.in_bt, link.up.bt) == (175_000, 173_611, 173_611, 173_611)
    link.down.push(bytes(84), 0)                         # a full RF payload: sent on its last byte
    times, got = link.down.pop_due_timed(NS)
    assert len(got) == 84
    air = 84 * 8 * NS // 250_000
    assert times[0] == 84 * 175_000 + 8_000_000 + air + 173_611
    assert times[-1] - times[0] == 83 * 173_611          # the ground XBee sends at the nominal rate


def test_beyond_the_hard_limit_every_byte_is_a_framing_error():
    link = XBeeLink(LinkConfig(uart_error_pct=5.0))       # e.g. a crystal 5% fast
    assert link.up.rate_verdict == link.down.rate_verdict == "framing"
    w = link.rate_warning
    assert w and "uart_error_pct" in w and w.count("framing error") == 2
    data, up, down = _both_ways(link)
    assert up == b"" and down == b""                     # nothing delivered, intact or not
    assert link.up.stats.framing_errors == link.down.stats.framing_errors == len(data)
    assert link.up.stats.bytes_out == link.down.stats.bytes_out == 0
    assert link.down.stats.packets == 0                  # the air XBee framed nothing to send


def test_one_direction_can_fail_alone():
    """+4.2%: the AT90CAN128 (U2X = 1) takes the XBee's bytes at 95.97% of its rate, below its
    Rslow of 96.00%; the XBee (16 samples a bit) takes the firmware's at 104.2%, within 104.58%."""
    link = XBeeLink(LinkConfig(uart_error_pct=4.2))
    assert (link.up.rate_verdict, link.down.rate_verdict) == ("framing", "marginal")
    data, up, down = _both_ways(link)
    assert up == b"" and down == data
    assert (link.up.stats.framing_errors, link.down.stats.framing_errors) == (len(data), 0)


def test_the_override_is_checked():
    with pytest.raises(ValueError, match="uart_error_pct"):
        LinkConfig(uart_error_pct=80.0)
    assert XBeeLink(LinkConfig(uart_error_pct=0.0)).rate_warning is None


def test_a_sil_run_with_a_broken_rate_hears_nothing():
    """Through the whole SIL (a flat setting, as a scenario's [sim] table gives it)."""
    g = ScriptedGcs()
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", uart_error_pct=-6.0), g) as sim:
        sim.run(2.0)
        assert "HEARTBEAT" not in g.last
        assert sim.link.down.stats.framing_errors > 100 and sim.link.up.stats.framing_errors > 0
        assert sim.link.down.stats.bytes_out == 0
