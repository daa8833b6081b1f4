"""The gyro board's u-blox model (firmware/hal/sim/ublox_model.c) through the host board's USART1
(firmware/hal/host/gps_host.c), by ctypes on build/lib/libhexsil_parts.so: the factory port, the
UBX framing and Fletcher checksums of the u-blox 6 protocol spec, CFG-PRT / CFG-MSG / CFG-RATE and
their answers at the next navigation epoch, the NAV messages' contents against the solution the
plant gives (NAV-SOL's ECEF against the WGS-84 formulas here), and the faults of a line: a wrong
rate, a bad checksum, a TX buffer too small for the rate. The same bytes reach the real ELF on the
emulated board (tests/sil/test_gps.py)."""
from __future__ import annotations

import ctypes
import math
from functools import reduce
import struct
import subprocess
from pathlib import Path

import pytest

from hexsil.protocol.ubx import frame as ubx, frames
from hexsil.sil.backends.lockstep import sense_block

FW = Path(__file__).resolve().parents[2] / "firmware"
GPS_BIT = 4
TICK_US = 2500
LAT, LON, ALT_MM = -353632610, 1491652300, 12345
VEL = (1230, -450, 60)                     # mm/s N E D
SOL = [LAT, LON, ALT_MM, *VEL, 0, 2121, 3000, 165, 3, 10, 12]


@pytest.fixture(scope="module")
def lib():
    subprocess.run(["make", "-s", "-C", str(FW), "partslib"], check=True, capture_output=True)
    lib = ctypes.CDLL(str(FW / "build" / "lib" / "libhexsil_parts.so"))
    lib.lockstep_hello_parse.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint16]
    lib.lockstep_hello_parse.restype = ctypes.c_char_p
    lib.host_board_configure.argtypes = [ctypes.c_void_p]
    lib.host_board_input.argtypes = [ctypes.c_uint64, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_uint16]
    lib.hal_gps_uart_begin.argtypes = [ctypes.c_uint32]
    lib.hal_gps_uart_read.argtypes = [ctypes.c_void_p, ctypes.c_uint16]
    lib.hal_gps_uart_read.restype = ctypes.c_uint16
    lib.hal_gps_uart_write.argtypes = [ctypes.c_char_p, ctypes.c_uint16]
    lib.hal_gps_uart_write.restype = ctypes.c_uint16
    lib.ublox_baud.restype = ctypes.c_uint32
    lib.ublox_stats.restype = ctypes.POINTER(ctypes.c_uint32 * 7)
    return lib


CFG_PRT_38400 = ubx(0x06, 0x00, struct.pack("<BBHIIHHHH", 1, 0, 0, 0x08D0, 38400, 1, 1, 0, 0))   # UBX in, UBX out
NAV = [ubx(0x06, 0x01, bytes((0x01, m, 1))) for m in (0x02, 0x06, 0x12)] + [ubx(0x06, 0x08, struct.pack("<HHH", 200, 1, 0))]


class Gps:
    """The host board with the gyro board's u-blox, stepped a tick at a time with a solution."""

    def __init__(self, lib, alive: bool = True):
        self.lib, self.t_us, self.alive = lib, 0, alive
        hello = b"baud=57600 board=1"
        h = ctypes.create_string_buffer(4096)
        assert lib.lockstep_hello_parse(h, hello, len(hello)) is None
        lib.host_board_configure(h)

    def block(self) -> bytes:
        epoch = self.t_us // 1000 // 200 * 200                      # the plant's 5 Hz epochs, out at once here
        return sense_block(parts=GPS_BIT if self.alive else 0, gps=[*SOL[:6], epoch, *SOL[7:]])

    def run(self, seconds: float, send: bytes = b"") -> bytes:
        """Step the ticks of `seconds`, writing `send` as the TX ring takes it; what USART1 read."""
        got, left = bytearray(), send
        for _ in range(round(seconds * 1e6 / TICK_US)):
            self.t_us += TICK_US
            self.lib.host_board_input(self.t_us, self.block(), None, 0)
            buf = ctypes.create_string_buffer(256)
            n = self.lib.hal_gps_uart_read(buf, 256)
            got += buf.raw[:n]
            if left:
                left = left[self.lib.hal_gps_uart_write(left, len(left)):]
        return bytes(got)

    def stats(self) -> dict:
        keys = ("frames_in", "bad_checksum", "wrong_rate", "acks", "naks", "epochs_out", "dropped")
        return dict(zip(keys, self.lib.ublox_stats().contents))


def test_out_of_the_box_it_speaks_nmea_gga_once_a_second_at_9600(lib):
    g = Gps(lib)
    lib.hal_gps_uart_begin(9600)
    lines = g.run(3.1).split(b"\r\n")
    gga = [x for x in lines if x.startswith(b"$GPGGA")]
    assert len(gga) == 3 and not frames(b"".join(lines))
    for line in gga:
        body, cs = line[1:].split(b"*")
        assert int(cs, 16) == reduce(lambda a, c: a ^ c, body, 0)
        f = body.split(b",")
        lat = (int(f[2][:2]) + float(f[2][2:]) / 60) * (-1 if f[3] == b"S" else 1)
        lon = (int(f[4][:3]) + float(f[4][3:]) / 60) * (1 if f[5] == b"E" else -1)
        assert lat == pytest.approx(LAT * 1e-7, abs=2e-7) and lon == pytest.approx(LON * 1e-7, abs=2e-7)
        assert (f[6], f[7], f[9]) == (b"1", b"10", b"12.3")


def test_a_usart1_at_another_rate_hears_nothing_and_is_not_heard(lib):
    g = Gps(lib)
    lib.hal_gps_uart_begin(38400)
    assert g.run(2.1, CFG_PRT_38400) == b""
    assert g.stats()["wrong_rate"] == len(CFG_PRT_38400) and g.stats()["acks"] == 0 and lib.ublox_baud() == 9600


def test_the_configuration_of_a_driver_takes_at_the_next_epoch_and_is_answered(lib):
    """CFG-PRT at 9600: from the next epoch the port runs at 38400, its ACK-ACK already at the new
    rate; then CFG-MSG for NAV-POSLLH, -SOL, -VELNED and CFG-RATE 200 ms: four ACK-ACKs at the next
    epoch, and the three NAV messages at every epoch from then (5 Hz)."""
    g = Gps(lib)
    lib.hal_gps_uart_begin(9600)
    g.run(1.05)                                            # the first GGA heard: the quiet after it
    assert g.run(0.04, CFG_PRT_38400).count(b"$GPGGA") == 0      # 28 bytes at 9600: 29 ms
    lib.hal_gps_uart_begin(38400)
    got = frames(g.run(0.3))
    assert got == [(0x05, 0x01, bytes((0x06, 0x00)))] and lib.ublox_baud() == 38400
    got = frames(g.run(1.0, b"".join(NAV)))
    acks = [f for f in got if f[0] == 0x05]
    assert acks == [(0x05, 0x01, bytes((0x06, i))) for i in (0x01, 0x01, 0x01, 0x08)]
    nav = [f[1] for f in got if f[0] == 0x01]
    assert len(nav) >= 12 and nav[:3] == [0x02, 0x06, 0x12] and nav[:12] == [0x02, 0x06, 0x12] * 4


def configured(lib) -> tuple[Gps, list]:
    g = Gps(lib)
    lib.hal_gps_uart_begin(9600)
    g.run(1.05)
    g.run(0.04, CFG_PRT_38400)
    lib.hal_gps_uart_begin(38400)
    g.run(0.3)
    g.run(0.5, b"".join(NAV))
    return g, frames(g.run(1.0))


def test_the_nav_messages_carry_the_solution(lib):
    _, got = configured(lib)
    by = {}
    for cls, mid, p in got:
        by.setdefault(mid, p)
    itow, lon, lat, h, hmsl, hacc, vacc = struct.unpack("<IiiiiII", by[0x02])
    assert (lon, lat, h, hmsl, hacc, vacc) == (LON, LAT, ALT_MM, ALT_MM, 2121, 3000) and itow % 200 == 0
    itow_v, vn, ve, vd, speed, gspeed, hdg, sacc, cacc = struct.unpack("<IiiiIIiII", by[0x12])
    assert (vn, ve, vd) == (123, -45, 6) and itow_v == itow and sacc == 17
    assert gspeed == round(math.hypot(123, 45)) and speed == round(math.sqrt(123 ** 2 + 45 ** 2 + 36))
    assert hdg == round((math.degrees(math.atan2(-45, 123)) + 360) * 1e5)
    s = struct.unpack("<IiHBBiiiIiiiIHBBI", by[0x06])
    assert s[3] == 3 and s[4] & 0x0D == 0x0D and s[13] == 120 and s[15] == 10 and s[2] == 2400   # fix 3D, OK, pDOP, numSV, week
    phi, lam, hh = math.radians(LAT * 1e-7), math.radians(LON * 1e-7), ALT_MM * 1e-3
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    n = a / math.sqrt(1 - e2 * math.sin(phi) ** 2)
    ecef = ((n + hh) * math.cos(phi) * math.cos(lam), (n + hh) * math.cos(phi) * math.sin(lam),
            (n * (1 - e2) + hh) * math.sin(phi))
    assert all(abs(got_cm - round(want * 100)) <= 1 for got_cm, want in zip(s[5:8], ecef))


def test_a_bad_checksum_is_dropped_and_an_unknown_cfg_refused(lib):
    g, _ = configured(lib)
    before = g.stats()
    bad = bytearray(ubx(0x06, 0x08, struct.pack("<HHH", 1000, 1, 0)))
    bad[-1] ^= 0xFF
    got = frames(g.run(0.5, bytes(bad) + ubx(0x06, 0x24, bytes(36))))       # and a CFG-NAV5: not modelled
    after = g.stats()
    assert after["bad_checksum"] == before["bad_checksum"] + 1 and after["naks"] == before["naks"] + 1
    assert (0x05, 0x00, bytes((0x06, 0x24))) in got and lib.ublox_meas_ms() == 200


def test_a_rate_too_low_for_the_messages_drops_what_the_buffer_cannot_hold(lib):
    """At 4800 baud (480 B/s) the three NAV messages at 5 Hz (700 B/s) overflow the receiver's
    buffer: whole messages are dropped, every one that goes out is whole."""
    g, _ = configured(lib)
    g.run(0.3, ubx(0x06, 0x00, struct.pack("<BBHIIHHHH", 1, 0, 0, 0x08D0, 4800, 1, 1, 0, 0)))
    lib.hal_gps_uart_begin(4800)
    data = g.run(5.0)
    assert g.stats()["dropped"] > 0
    got = frames(data)
    whole = sum(8 + len(p) for *_, p in got)
    assert len(got) > 10 and 0 <= len(data) - whole < 60          # but for the last, cut by the run's end


def test_a_silent_receiver_sends_nothing(lib):
    g = Gps(lib, alive=False)
    lib.hal_gps_uart_begin(9600)
    assert g.run(2.1) == b""
