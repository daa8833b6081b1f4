"""The real AT90CAN128 ELF reboots in the emulator (firmware/emulator/board.c): on
MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN its hal_reboot marks HAL_MARK_REBOOT and waits in the clock
check's calibration loop with the watchdog at WDTO_15MS; the watchdog's reset is then no fault,
the part boots from its reset vector and its clock's 0 falls on the first control tick after the
reset, as on the host build. The SIL's reset (lockstep REBOOT) resets the part at once.
Host and AVR give the same pulses and the same bytes through either."""
import pytest

from hexsil.protocol.mav import Decoder, mavlink
from hexsil.sil.backends.build import build_host
from hexsil.sil.backends.process import FirmwareProcess
from tests.emulator.test_board import avr, hovering  # noqa: F401  (the module's fixture)
from tests.support.fw_harness import CONTROL_DT_US, Harness
from tests.support.board_stats import board_line
from tests.support.golden_trace import mask_measured

LEVEL = [511, 512, 409, 0, 0, 0, 0, 0]


def reboot_command(force: bool = False):
    return mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN, 0, 1.0, 0, 0, 0, 0,
                                                20190226.0 if force else 0.0, 0)


def locked_reboot(fw, baud):
    h = Harness(fw, baud=baud, dt_us=CONTROL_DT_US)
    try:
        h.idle(0.7)
        h.send(reboot_command())
        h.idle(1.0)
        return [p for _, p in h.pulses], mask_measured(b"".join(h.tx_log)), h
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("baud", [9600, 57600, 115200])
def test_host_and_avr_reboot_alike(avr, baud):  # noqa: F811
    host_p, host_b, host_h = locked_reboot(build_host(), baud)
    avr_p, avr_b, avr_h = locked_reboot(avr, baud)
    assert avr_p == host_p
    assert (0,) * 6 in host_p                                  # the reboot happened: the boot's frame
    assert len(avr_b) > 0.9 * len(host_b) and host_b.startswith(avr_b)
    for h in (host_h, avr_h):
        acks = [m for m in h.messages("COMMAND_ACK") if m.command == mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN]
        assert [a.result for a in acks] == [mavlink.MAV_RESULT_ACCEPTED]
        assert h.last("HEXSIL_STATE").time_boot_ms < 1000        # the new boot's clock


def forced_in_flight(fw):
    h = Harness(fw, adc=hovering, dt_us=CONTROL_DT_US)
    try:
        h.fly()
        h.idle(0.5)
        h.send(reboot_command(force=True))
        h.idle(0.6)
        return h.pulses
    finally:
        assert h.close() == 0


def test_a_forced_reboot_in_flight_stops_the_motors_alike(avr):  # noqa: F811
    """The outputs hold up to the watchdog's reset, then none: on both boards, but for the frame
    the reset falls in, whose pulse the AVR's reset cuts where it comes (1.38 ms and a little
    into the frame) and the host reports whole (docs/firmware.md, the reboot)."""
    host, part = forced_in_flight(build_host()), forced_in_flight(avr)
    assert [t for t, _ in host] == [t for t, _ in part]
    differ = [(t, a, b) for (t, a), (_, b) in zip(host, part) if a != b]
    assert len(differ) <= 1
    for t, whole, cut in differ:
        assert all(1384 * 2 <= c < w for c, w in zip(cut, whole) if c != w)
    zero = [t for t, p in host if p == (0,) * 6]
    assert len(zero) >= 1 and max(max(p) for _, p in host) > 2 * 1144   # it flew; then no pulse
    assert all(p == (1880,) * 6 for t, p in host if t > zero[-1])      # the new boot: locked, 940 us


def test_the_board_counts_its_reboots(avr):  # noqa: F811
    h = Harness(avr.__class__(avr.binary, ("--stats", *avr.args)), dt_us=CONTROL_DT_US)
    h.idle(0.5)
    h.send(reboot_command())
    h.idle(0.5)
    t = h.t_us + CONTROL_DT_US
    h.fw.reboot(t)                                              # and the SIL's reset
    h.t_us = t
    h.idle(0.3)
    assert h.close() == 0
    stats = board_line(h.fw.stderr_text)
    assert stats["reboots"] == "2"


def test_the_sils_reset_reboots_every_board_alike(avr):  # noqa: F811
    """lockstep REBOOT at 1.0 s: the same replies from the host build and the AVR ELF after it,
    the firmware's clock from 0 at the reset, no pulse in the reset's frame."""
    def run(fw):
        out, t, done = [], 0, False
        dec = Decoder()
        while t < 1_600_000:
            t = max(fw.wake_us, t + 500)
            if not done and t >= 1_000_000:
                r, done = fw.reboot(t), True
            else:
                r = fw.step(t, LEVEL)
            out.append((t, r.wake_us, r.pulse_halfus, r.tx))
            for m in dec.feed(r.tx):
                if m.get_type() == "ATTITUDE" and t > 1_000_000:
                    assert m.time_boot_ms <= (t - 1_000_000) // 1000
        assert fw.close() == 0
        return out
    host = run(FirmwareProcess(build_host()))
    part = run(FirmwareProcess(avr.binary, args=avr.args))
    assert [x[:3] for x in host] == [x[:3] for x in part]
    assert mask_measured(b"".join(x[3] for x in host)) == mask_measured(b"".join(x[3] for x in part))
    at = [x for x in host if x[0] >= 1_000_000]
    assert at[0][1:3] == (1_000_000, (0,) * 6)                 # REBOOT_ACK: wakes at once, no pulse
    assert at[1][2] == (0,) * 6 and at[2][2] == (1880,) * 6     # the boot's frame, then 940 us
