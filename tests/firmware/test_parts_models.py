"""The gyro board's parts' register models (firmware/hal/sim/spi_parts.c, mpu6000_model.c,
ms5611_model.c) through the host build's SPI door (firmware/hal/host/spi_host.c) at the host
board's time, by ctypes on build/lib/libhexsil_parts.so (make partslib): the same behaviours the
emulator's bus test (tests/emulator/test_spi_bus.py) checks on the real AVR."""
from __future__ import annotations

import ctypes

from hexsil.sil.backends.lockstep import sense_block
from hexsil.sil.plant.ms5611 import crc4  # AN520's CRC-4, the one the plant gives its PROM
import subprocess
from pathlib import Path

import pytest

FW = Path(__file__).resolve().parents[2] / "firmware"
SLOW, FAST = 0, 1
MPU, BARO = 0, 1
C = [40127, 36924, 23317, 23282, 33464, 28312]  # the MS5611 datasheet's example C1..C6
D1, D2 = 9085466, 8569150
IMU = [1000, 0xF830, 16384, 0x1234, 7, 0xFFFF, 0x8000]



PROM = [0x0C4E] + C + [0x0D00]
PROM[7] |= crc4(PROM)


def configure(lib, board_id: int) -> None:
    """The host board from a HELLO's settings, as the lockstep process takes them (it attaches the
    board's parts, powered on at 0)."""
    hello = (f"baud=57600 board={board_id} prom=" + "".join(f"{w:04x}" for w in PROM)).encode()
    h = ctypes.create_string_buffer(4096)              # a lockstep_hello_t (hal/sim/lockstep_hello.h)
    assert lib.lockstep_hello_parse(h, hello, len(hello)) is None
    lib.host_board_configure(h)


class Board:
    """The host board at a time with a sense block, as a lockstep request hands it over."""

    def __init__(self, lib):
        self.lib = lib
        self.block = sense_block()                      # nothing answers until sense() says so

    def at(self, us: int) -> None:
        self.lib.host_board_input(us, self.block, None, 0)

    def sense(self, us, imu=IMU, baro=(D1, D2), alive=3):
        self.block = sense_block(imu=imu, baro=baro, parts=alive)
        self.lib.host_board_input(us, self.block, None, 0)

    def txn(self, dev, speed, out):
        self.lib.hal_spi_begin(dev, speed)
        got = [self.lib.hal_spi_transfer(b) for b in out]
        self.lib.hal_spi_end()
        return got

    def mpu_read(self, reg, speed=SLOW, n=1):
        return self.txn(MPU, speed, [0x80 | reg] + [0] * n)[1:]

    def mpu_write(self, reg, v, speed=SLOW):
        self.txn(MPU, speed, [reg, v])

    def baro(self, cmd, n=0):
        return self.txn(BARO, FAST, [cmd] + [0] * n)[1:]

    def adc_read(self):
        b = self.baro(0x00, 3)
        return b[0] << 16 | b[1] << 8 | b[2]

    def cfg(self):
        c = (ctypes.c_uint8 * 8)()
        self.lib.spi_parts_config(c)
        return list(c)


@pytest.fixture(scope="module")
def lib():
    subprocess.run(["make", "-s", "-C", str(FW), "partslib"], check=True)
    lib = ctypes.CDLL(str(FW / "build" / "lib" / "libhexsil_parts.so"))
    lib.lockstep_hello_parse.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint16]
    lib.lockstep_hello_parse.restype = ctypes.c_char_p
    lib.host_board_configure.argtypes = [ctypes.c_void_p]
    lib.host_board_input.argtypes = [ctypes.c_uint64, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16]
    lib.host_board_set_board.argtypes = [ctypes.c_uint8]
    lib.hal_board_id.restype = ctypes.c_uint8
    lib.spi_parts_attach.argtypes = [ctypes.c_uint8, ctypes.POINTER(ctypes.c_uint16 * 8)]
    lib.spi_parts_sense.argtypes = [ctypes.c_uint64, ctypes.POINTER(ctypes.c_uint16 * 7),
                                    ctypes.POINTER(ctypes.c_uint32 * 2), ctypes.c_uint8]
    lib.hal_spi_begin.argtypes = [ctypes.c_uint8, ctypes.c_uint8]
    lib.hal_spi_transfer.argtypes = [ctypes.c_uint8]
    lib.hal_spi_transfer.restype = ctypes.c_uint8
    lib.spi_parts_config.argtypes = [ctypes.POINTER(ctypes.c_uint8 * 8)]
    for f in ("spi_parts_mpu6000_rejected_writes", "spi_parts_mpu6000_fast_reads", "spi_parts_ms5611_spoiled",
              "spi_parts_ms5611_zero_reads"):
        getattr(lib, f).restype = ctypes.c_uint32
    return lib


@pytest.fixture
def board(lib):
    configure(lib, 1)
    lib.host_board_set_board(1)
    lib.spi_parts_attach(1, (ctypes.c_uint16 * 8)(*PROM))
    b = Board(lib)
    b.at(0)
    b.sense(0)
    return b


def test_board_id_and_no_parts_on_paper(lib):
    configure(lib, 0)
    lib.host_board_set_board(0)
    lib.spi_parts_attach(0, None)
    b = Board(lib)
    b.at(200_000)
    b.sense(200_000)
    assert lib.hal_board_id() == 0
    assert b.mpu_read(0x75) == [0xFF] and b.baro(0xA2, 2) == [0xFF, 0xFF]
    lib.host_board_set_board(1)
    assert lib.hal_board_id() == 1


def test_power_on_state_and_config(board):
    assert board.cfg() == [0, 0, 0, 0, 0x40, 0xFF, 0xFF, 0]


def test_mpu6000_start_up_then_who_am_i(board):
    board.at(99_000)
    assert board.mpu_read(0x75) == [0xFF]     # within the 100 ms start-up: not answering
    board.at(100_000)
    assert board.mpu_read(0x75) == [0x68]
    assert board.mpu_read(0x6B) == [0x40]     # SLEEP after power-on


def test_mpu6000_write_speed(board, lib):
    board.at(120_000)
    board.mpu_write(0x1B, 0x18, FAST)         # 8 MHz: not taken
    assert lib.spi_parts_mpu6000_rejected_writes() == 1
    assert board.mpu_read(0x1B) == [0]
    board.mpu_write(0x1B, 0x18, SLOW)         # 1 MHz: taken
    assert board.mpu_read(0x1B) == [0x18]
    assert lib.spi_parts_mpu6000_rejected_writes() == 1
    board.mpu_write(0x1C, 0x10)
    board.mpu_write(0x19, 4)
    board.mpu_write(0x1A, 3)
    assert board.cfg()[:5] == [4, 3, 0x18, 0x10, 0x40]
    board.mpu_read(0x1B, FAST)                # a configuration register read at 8 MHz: out of spec
    assert lib.spi_parts_mpu6000_fast_reads() == 1


def test_mpu6000_data_asleep_awake_and_reset(board):
    board.at(120_000)
    assert board.mpu_read(0x3B, FAST, 14) == [0] * 14   # asleep: reset values
    board.mpu_write(0x6B, 0x01)                          # awake, CLKSEL 1
    board.at(122_500)
    board.sense(122_500)
    data = board.mpu_read(0x3B, FAST, 14)
    assert [(data[2 * i] << 8) | data[2 * i + 1] for i in range(7)] == IMU
    assert board.mpu_read(0x3A, FAST) == [1] and board.mpu_read(0x3A, FAST) == [0]  # DATA_RDY, cleared by the read
    board.mpu_write(0x6B, 0x80)                          # DEVICE_RESET
    assert board.mpu_read(0x75) == [0xFF]
    board.at(222_499)
    assert board.mpu_read(0x75) == [0xFF]
    board.at(222_500)
    assert board.mpu_read(0x6B) == [0x40] and board.mpu_read(0x1B) == [0]


def test_mpu6000_not_alive_leaves_miso_high(board):
    board.at(150_000)
    board.sense(150_000, alive=2)
    assert board.mpu_read(0x75) == [0xFF]
    assert board.baro(0xA2, 2) == [C[0] >> 8, C[0] & 0xFF]


def test_ms5611_reset_and_prom_crc(board):
    board.at(2_000)
    assert board.baro(0xA2, 2) == [0xFF, 0xFF]   # power-on reload (2.8 ms)
    board.at(3_000)
    board.baro(0x1E)
    board.at(5_700)
    assert board.baro(0xA2, 2) == [0xFF, 0xFF]   # RESET's 2.8 ms reload
    board.at(5_800)
    words = []
    for w in range(8):
        hi, lo = board.baro(0xA0 + 2 * w, 2)
        words.append(hi << 8 | lo)
    assert words == PROM and crc4(words) == words[7] & 0xF


@pytest.mark.parametrize("osr,max_us", [(0, 600), (1, 1170), (2, 2280), (3, 4540), (4, 9040)])
def test_ms5611_conversion_time_and_latch(board, lib, osr, max_us):
    t = 10_000
    board.at(t)
    board.baro(0x40 + 2 * osr)                    # D1 latched now
    board.sense(t + 1, baro=(1, 2))               # a later request does not change it
    assert board.cfg()[5] == osr and board.cfg()[6] == 0xFF
    board.at(t + max_us)
    assert board.adc_read() == D1                 # at the maximum conversion time
    assert board.adc_read() == 0                  # repeated: 0
    board.baro(0x50 + 2 * osr)
    board.at(t + 2 * max_us - 1)
    assert board.adc_read() == 0                  # early: 0, and the conversion spoilt
    board.at(t + 3 * max_us)
    assert board.adc_read() == 0
    assert lib.spi_parts_ms5611_spoiled() == 1
    assert board.cfg()[6] == osr


def test_ms5611_command_during_conversion(board, lib):
    board.at(10_000)
    board.baro(0x48)
    board.at(12_000)
    board.baro(0x58)                              # a conversion command during one: result wrong (0)
    board.at(19_040)
    assert board.adc_read() == 0
    assert lib.spi_parts_ms5611_spoiled() == 1
    board.baro(0x58)                              # a fresh one latches D2
    board.at(28_080)
    assert board.adc_read() == D2
    board.at(30_000)
    assert board.adc_read() == 0                  # no conversion: 0
