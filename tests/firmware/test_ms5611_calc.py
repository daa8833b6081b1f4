"""The MS5611's arithmetic (firmware/src/ms5611_calc.c) against the datasheet (MS5611-01BA03,
"Pressure and temperature calculation", its typical values as the worked example, and the second
order below 20 degC) and AN520's CRC-4, on the host (ctypes) and on the AVR core (the gyro
board's driver bench on simavr, firmware/bench/avr_drivers.c, which also runs the drivers over a modelled
bus to the datasheet's example)."""
import ctypes
import random
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from hexsil.sil.plant.ms5611 import crc4

FW = Path(__file__).resolve().parents[2] / "firmware"
# the datasheet's typical values: C1..C6, D1, D2 -> dT 2366, TEMP 2007 (20.07 degC), P 100009 (1000.09 mbar)
C = [0, 40127, 36924, 23317, 23282, 33464, 28312, 0]
D1, D2 = 9085466, 8569150


# the CRC-4 of AN520, the one the plant gives its PROM (the firmware is checked against it)
ref_crc4 = crc4



def ref(prom, d1, d2):
    """The datasheet's equations, "/ 2^n" as a floor (>>), as the firmware does."""
    dt = d2 - (prom[5] << 8)
    temp = 2000 + ((dt * prom[6]) >> 23)
    off = (prom[2] << 16) + ((prom[4] * dt) >> 7)
    sens = (prom[1] << 15) + ((prom[3] * dt) >> 8)
    if temp < 2000:
        t2 = (dt * dt) >> 31
        off2 = (5 * (temp - 2000) ** 2) >> 1
        sens2 = (5 * (temp - 2000) ** 2) >> 2
        if temp < -1500:
            off2 += 7 * (temp + 1500) ** 2
            sens2 += (11 * (temp + 1500) ** 2) >> 1
        temp -= t2
        off -= off2
        sens -= sens2
    p = (((d1 * sens) >> 21) - off) >> 15
    return temp, off, sens, p


@pytest.fixture(scope="module")
def calc(tmp_path_factory):
    so = tmp_path_factory.mktemp("ms5611") / "libms5611.so"
    subprocess.run(["cc", "-O2", "-std=c11", "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC", "-o", str(so),
                    str(FW / "src" / "ms5611_calc.c")], check=True)
    lib = ctypes.CDLL(str(so))
    lib.ms5611_crc4.restype = ctypes.c_uint8
    lib.ms5611_crc4.argtypes = [ctypes.POINTER(ctypes.c_uint16 * 8)]
    lib.ms5611_prom_ok.restype = ctypes.c_uint8
    lib.ms5611_prom_ok.argtypes = [ctypes.POINTER(ctypes.c_uint16 * 8)]
    lib.ms5611_temperature.restype = ctypes.c_int16
    lib.ms5611_temperature.argtypes = [ctypes.POINTER(ctypes.c_uint16 * 8), ctypes.c_uint32,
                                       ctypes.POINTER(ctypes.c_int64), ctypes.POINTER(ctypes.c_int64)]
    lib.ms5611_pressure.restype = ctypes.c_int32
    lib.ms5611_pressure.argtypes = [ctypes.c_uint32, ctypes.c_int64, ctypes.c_int64]
    return lib


def run(lib, prom, d1, d2):
    p = (ctypes.c_uint16 * 8)(*prom)
    off, sens = ctypes.c_int64(), ctypes.c_int64()
    t = lib.ms5611_temperature(ctypes.byref(p), d2, ctypes.byref(off), ctypes.byref(sens))
    return t, off.value, sens.value, lib.ms5611_pressure(d1, off.value, sens.value)


def test_the_datasheet_example(calc):
    t, off, sens, p = run(calc, C, D1, D2)
    assert t == 2007 and p == 100009
    # the datasheet rounds its OFF and SENS; the floor is within one count of them
    assert abs(off - 2420281617) <= 1 and abs(sens - 1315097036) <= 1


def test_first_and_second_order_match_the_equations(calc):
    rng = random.Random(29)
    cold = 0
    for _ in range(3000):
        prom = [0] + [rng.randrange(20000, 60000) for _ in range(6)] + [0]
        d2 = (prom[5] << 8) + rng.randrange(-2_000_000, 500_000)  # about -60..+30 degC for these
        d1 = rng.randrange(4_000_000, 10_000_000)
        want = ref(prom, d1, d2)
        if not -4000 <= want[0] <= 8500:
            continue  # outside the part's -40..85 degC
        cold += want[0] < 2000
        assert run(calc, prom, d1, d2) == want, (prom, d1, d2)
    assert cold > 300  # the second order was exercised, below -15 degC too
    assert run(calc, [0, 40127, 36924, 23317, 23282, 33464, 28312, 0], D1, (33464 << 8) - 1_500_000)[0] < -1500


def test_crc4_and_the_prom_check(calc):
    rng = random.Random(4)
    for _ in range(500):
        prom = [rng.randrange(65536) for _ in range(8)]
        assert calc.ms5611_crc4(ctypes.byref((ctypes.c_uint16 * 8)(*prom))) == ref_crc4(prom)
        prom[7] = (prom[7] & 0xFFF0) | ref_crc4(prom)
        assert calc.ms5611_prom_ok(ctypes.byref((ctypes.c_uint16 * 8)(*prom)))
        bad = list(prom)
        bad[rng.randrange(1, 7)] ^= 1 << rng.randrange(16)
        assert not calc.ms5611_prom_ok(ctypes.byref((ctypes.c_uint16 * 8)(*bad)))
    # no part (MISO undriven) and an all-zero PROM (whose CRC would pass) are refused
    for w in (0x0000, 0xFFFF):
        assert not calc.ms5611_prom_ok(ctypes.byref((ctypes.c_uint16 * 8)(*([w] * 8))))


@pytest.mark.skipif(not (shutil.which("avr-gcc") and shutil.which("simavr")), reason="avr-gcc and simavr")
def test_the_drivers_on_the_avr_core_over_a_modelled_bus():
    """The gyro build's drivers on simavr's ATmega1281 core (the AT90CAN128's CPU): the MPU-6000
    comes up (WHO_AM_I, the configuration read back) and bursts; the MS5611's PROM passes its CRC
    and the D2/D1 cycle gives the datasheet's 2007 cdegC and 100009 Pa; every call within its budget."""
    r = subprocess.run(["make", "-s", "-C", str(FW), "BOARD=gyro", "avr-bench-drivers"], capture_output=True, text=True,
                       timeout=600)
    out = re.sub(r"\x1b\[[0-9;]*m", "", r.stdout + r.stderr)
    assert r.returncode == 0, out
    m = re.search(r"mpu6000 step: bring-up worst (\d+) cycles, burst worst (\d+); ready (\d) fail (\d)", out)
    b = re.search(r"ms5611 task: reset (\d+), prom (\d+), check (\d+), d2 (\d+), d1 (\d+) cycles; P (-?\d+) Pa, T (-?\d+) cdegC, fail (\d)", out)
    bus = re.search(r"model bus byte: (\d+) cycles at 8 MHz", out)
    assert m and b and bus, out
    assert m.group(3) == "1" and m.group(4) == "0"
    assert int(b.group(6)) == 100009 and int(b.group(7)) == 2007 and b.group(8) == "0"
    # less the model's own cost a byte over the AVR's polled transfer (~28 cycles at 8 MHz)
    extra = int(bus.group(1)) - 28
    assert int(m.group(2)) - 15 * extra < 1200                       # the burst in the fast loop
    calls = {"reset": (1, 1), "prom": (2, 24), "check": (3, 1), "d2": (4, 5), "d1": (5, 5)}
    for name, (g, nbytes) in calls.items():
        cold = 900 if name == "d2" else 0   # the second order below 20 degC (~890 cycles more)
        assert int(b.group(g)) - nbytes * extra + cold <= 2700, name   # tasks.c's budget for ms5611_task
