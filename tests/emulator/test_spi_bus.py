"""The SPI master of the emulated AT90CAN128 and the gyro board's parts on its bus
(firmware/emulator/spi_bus.c over the register models in firmware/hal/sim/), driven by the
selftest ELF firmware/emulator/selftest/spi.c on hexsil-avr-probe --parts 1."""
from __future__ import annotations

import pytest

from .conftest import F_CPU

# the MS5611 datasheet's example calibration (C1..C6), word 0 a factory word, word 7's low nibble the CRC-4
C = [40127, 36924, 23317, 23282, 33464, 28312]
D1, D2 = 9085466, 8569150
IMU = [1000, -2000 & 0xFFFF, 16384, 0x1234, 7, -1 & 0xFFFF, 0x8000]


def crc4(words: list[int]) -> int:
    """The MS5611's PROM CRC-4 (MEAS application note AN520): over the 16 PROM bytes with word 7's
    low byte zeroed, the remainder shifted through 0x3000; the CRC is its top nibble."""
    n = list(words)
    n[7] &= 0xFF00
    rem = 0
    for cnt in range(16):
        w = n[cnt >> 1]
        rem ^= (w & 0xFF) if cnt & 1 else (w >> 8)
        for _ in range(8):
            rem = ((rem << 1) ^ 0x3000) if rem & 0x8000 else (rem << 1)
            rem &= 0xFFFF
    return (rem >> 12) & 0xF


def prom_words() -> list[int]:
    w = [0x0C4E] + C + [0x0D00]
    w[7] = (w[7] & 0xFFF0) | crc4(w)
    return w


@pytest.fixture(scope="module")
def run(probe):
    prom = "".join(f"{w:04x}" for w in prom_words())
    r = probe("spi", "--parts", "1", "--us", "400000", "--prom", prom,
              "--imu", ",".join(map(str, IMU)), "--baro", f"{D1},{D2}")
    assert r.returncode == 0, r.stderr
    return r


def steps(run) -> dict[int, list[tuple]]:
    """The spi bytes after each script step's marker (1-15), as (part, mosi, miso, sck)."""
    marks = sorted((c, v) for v, c in run.gpior0 if 1 <= v <= 15)
    out: dict[int, list[tuple]] = {v: [] for _, v in marks}
    for part, mosi, miso, start, end, sck in run.spi:
        step = [v for c, v in marks if c <= start]
        if step:
            out[step[-1]].append((part, mosi, miso, sck))
    return out


SETTINGS = [(s, [4, 16, 64, 128][s & 3] // (2 if s >> 2 else 1)) for s in range(8)]


@pytest.mark.parametrize("s,div", SETTINGS)
def test_spif_after_exactly_8_sck_periods(run, s, div):
    """SPIF rises 8 SCK periods after the SPDR write, SCK = f_cpu / div from SPR1:0 and SPI2X."""
    start_mark, end_mark = run.marker(0x10 + s), run.marker(0x20 + s)
    bytes_ = [b for b in run.spi if start_mark < b[3] < end_mark]
    assert len(bytes_) == 1
    part, mosi, miso, start, end, sck = bytes_[0]
    assert (part, mosi, miso) == (-1, 0xA5, 0xFF)  # nothing selected: MISO undriven
    assert end - start == 8 * div
    assert sck == F_CPU // div
    # the firmware sees it so too: SPSR read 8*div - 2 cycles after the OUT has no SPIF (not early),
    # 4 cycles later it has
    assert any(v == 0xD0 + s for v, _ in run.gpior0), "SPIF was set before the transfer's end"
    assert any(v == 0xF0 + s for v, _ in run.gpior0), "SPIF was not set after the transfer's end"


def test_measured_figures(run):
    cycles = {}
    for s, div in SETTINGS:
        sm, em = run.marker(0x10 + s), run.marker(0x20 + s)
        (b,) = [b for b in run.spi if sm < b[3] < em]
        cycles[s] = b[4] - b[3]
    assert cycles == {0: 32, 1: 128, 2: 512, 3: 1024, 4: 16, 5: 64, 6: 256, 7: 512}


def test_strap_reads_the_gyro_board(run):
    assert run.marker(0x40 | 0b10)  # PA0 tied low (bit 0 of id 1), PA1 pulled up


def test_mpu6000_starting_up_does_not_answer(run):
    st = steps(run)
    assert st[1] == [(0, 0xF5, 0xFF, 1_000_000), (0, 0x00, 0xFF, 1_000_000)]


def test_mpu6000_who_am_i_and_asleep_data(run):
    st = steps(run)
    assert st[9][:2] == [(0, 0xF5, 0xFF, 1_000_000), (0, 0x00, 0x68, 1_000_000)]
    burst = st[9][2:]
    assert burst[0][1] == 0xBB and len(burst) == 15
    assert [b[2] for b in burst[1:]] == [0] * 14  # asleep: the reset values


def test_mpu6000_write_at_8mhz_rejected_at_1mhz_taken(run):
    st = steps(run)
    assert [b[2] for b in st[10]] == [0xFF, 0xFF, 0xFF, 0x00]  # GYRO_CONFIG still 0
    assert [b[2] for b in st[11]] == [0xFF, 0xFF, 0xFF, 0x18]


def test_mpu6000_awake_burst_gives_the_words(run):
    st = steps(run)
    burst = st[12][2:17]
    data = [b[2] for b in burst[1:]]
    words = [(data[2 * i] << 8) | data[2 * i + 1] for i in range(7)]
    assert words == IMU


def test_mpu6000_device_reset(run):
    st = steps(run)
    assert [b[2] for b in st[13]] == [0xFF] * 4  # WHO_AM_I at once after DEVICE_RESET: starting up
    assert [b[2] for b in st[14]] == [0xFF, 0x00, 0xFF, 0x40, 0xFF, 0x68]


def test_ms5611_prom_words_and_crc(run):
    st = steps(run)
    assert st[2] == [(1, 0x1E, 0xFF, 8_000_000)]
    got = []
    b = st[3]
    for w in range(8):
        cmd, hi, lo = b[3 * w:3 * w + 3]
        assert cmd[1] == 0xA0 + 2 * w
        got.append((hi[2] << 8) | lo[2])
    assert got == prom_words()
    assert crc4(got) == got[7] & 0xF


def test_ms5611_early_read_gives_0_and_spoils(run):
    st = steps(run)
    assert [b[2] for b in st[4]] == [0xFF, 0xFF, 0, 0, 0]  # read 0.3 ms into a 0.60 ms conversion
    assert [b[2] for b in st[5]] == [0xFF, 0, 0, 0]        # after its end: spoiled, 0


def test_ms5611_conversion_value_at_the_right_time(run):
    st = steps(run)
    v = st[6][2:]
    assert [b[2] for b in v] == [D1 >> 16 & 0xFF, D1 >> 8 & 0xFF, D1 & 0xFF]
    assert [b[2] for b in st[7]] == [0xFF, 0, 0, 0]        # the read repeated: 0
    v = st[8][2:]
    assert [b[2] for b in v] == [D2 >> 16 & 0xFF, D2 >> 8 & 0xFF, D2 & 0xFF]


def test_no_slave_answered_early(run):
    """The bus answers at the transfer's timed end: the core counted no answer while shifting."""
    assert run.end["spi_early"] == "0"
