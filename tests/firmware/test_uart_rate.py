"""The UART's real rate is one definition: firmware/hal/uart_rate.h and its Python twin
sil/link/uart_rate.py give the same UBRR, cycles, rate and frame time for every XBee baud and
more; the board's f_cpu and U2X come from firmware/config.toml, as fw_config.h says too; and
the receiver tolerance is the AT90CAN128 datasheet's (Tables 77/78, D = 8)."""
import subprocess
from fractions import Fraction

import pytest

from hexsil.ranges import XBEE_BAUDS
from hexsil.sil.link import uart_rate as U
from tests.support import TOP

MORE_BAUDS = (300, 600, 14400, 28800, 31250, 76800, 250000, 500000, 1000000, 2000000)
F_CPUS = (16_000_000, 8_000_000, 14_745_600, 20_000_000, 1_000_000)


def _cases():
    for f in F_CPUS:
        for b in sorted(set(XBEE_BAUDS) | set(MORE_BAUDS)):
            if f // 8 // 4096 <= b <= f // 8:                 # UBRR in 0..4095
                yield f, b


@pytest.fixture(scope="module")
def c_values(tmp_path_factory):
    """What the C helpers say for every case, compiled as the host build compiles (-Wundef, ...)."""
    cases = list(_cases())
    tmp = tmp_path_factory.mktemp("uart_rate")
    src = ["#include <stdio.h>", '#include "generated/fw_config.h"', '#include "hal/uart_rate.h"', "",
           "static const unsigned long cases[][2] = {",
           *(f"    {{{f}UL, {b}UL}}," for f, b in cases), "};", "",
           "int main(void)", "{",
           '    printf("F_CPU %lu U2X %d\\n", (unsigned long)FW_F_CPU, FW_UART_U2X);',
           "    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {",
           "        uint32_t f = (uint32_t)cases[i][0], b = (uint32_t)cases[i][1];",
           '        printf("%lu %lu %u %lu %lu %lu %lu\\n", (unsigned long)f, (unsigned long)b, uart_ubrr(f, b),',
           "               (unsigned long)uart_cycles_per_bit(f, b), (unsigned long)uart_actual_baud(f, b),",
           "               (unsigned long)uart_frame_cycles(f, b), (unsigned long)uart_frame_ns(f, b));",
           "    }", "    return 0;", "}", ""]
    (tmp / "probe.c").write_text("\n".join(src))
    exe = tmp / "probe"
    subprocess.run(["cc", "-std=c11", "-Wall", "-Wextra", "-Werror", "-Wundef", "-Wconversion",
                    "-I", str(TOP / "firmware"), "-I", str(TOP / "firmware" / "src"), "-I", str(TOP / "firmware" / "common"),
                    "-o", str(exe), str(tmp / "probe.c")], check=True)
    lines = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.splitlines()
    head = lines[0].split()
    return {"f_cpu": int(head[1]), "u2x": int(head[3]),
            "rows": {(int(r[0]), int(r[1])): tuple(int(v) for v in r[2:]) for r in map(str.split, lines[1:])}}


def test_c_and_python_agree_for_every_baud(c_values):
    rows = c_values["rows"]
    assert set(rows) == set(_cases())
    for (f, b), got in rows.items():
        want = (U.uart_ubrr(f, b), U.uart_cycles_per_bit(f, b), U.uart_actual_baud(f, b),
                U.uart_frame_cycles(f, b), U.uart_frame_ns(f, b))
        assert got == want, f"{b} baud at {f} Hz: C {got}, Python {want}"


def test_the_board_is_read_from_config_toml_as_fw_config_h_says(c_values):
    assert (c_values["f_cpu"], c_values["u2x"]) == (U.F_CPU, int(U.U2X)) == (16_000_000, 1)
    assert U.FIRMWARE_RX is U.AVR_DOUBLE


@pytest.mark.parametrize("baud, ubrr, actual, error_pct", [
    (9600, 207, 9615, 0.16), (57600, 34, 57143, -0.79), (115200, 16, 117647, 2.12), (230400, 8, 222222, -3.55)])
def test_the_datasheets_16_mhz_rates(baud, ubrr, actual, error_pct):
    """As the datasheet's UBRR tables give them (f_osc = 16 MHz, U2X = 1)."""
    assert U.uart_ubrr(U.F_CPU, baud) == ubrr
    assert U.uart_actual_baud(U.F_CPU, baud) == actual
    assert round(U.uart_error_pct(U.F_CPU, baud), 2) == error_pct
    assert U.uart_frame_ns(U.F_CPU, baud) == 5000 * (ubrr + 1)                  # whole microseconds
    assert U.uart_frame_cycles(U.F_CPU, baud) * 1_000_000_000 == U.uart_frame_ns(U.F_CPU, baud) * U.F_CPU   # exact


def test_normal_speed_uses_16_samples_a_bit():
    assert U.uart_ubrr(16_000_000, 57600, u2x=False) == 16                       # 58,824 (+2.1%)
    assert U.uart_actual_baud(16_000_000, 57600, u2x=False) == 58824
    assert U.uart_actual_baud(16_000_000, 115200, u2x=False) == 111111           # -3.5%
    with pytest.raises(ValueError, match="UBRR"):
        U.uart_ubrr(16_000_000, 10)


def test_tolerance_is_the_datasheets_table():
    """Rslow and Rfast from the datasheet's formulas round to its Tables 77/78, D = 8."""
    for tol, slow, fast, rec in ((U.AVR_NORMAL, 95.36, 104.58, 2.0), (U.AVR_DOUBLE, 96.00, 103.90, 1.5)):
        assert round(float(tol.r_slow) * 100, 2) == slow
        assert round(float(tol.r_fast) * 100, 2) == fast
        assert tol.recommended_pct == rec
    assert U.AVR_DOUBLE.r_slow == Fraction(72, 75) and U.AVR_DOUBLE.r_fast == Fraction(80, 77)
    v = U.AVR_DOUBLE.verdict
    assert v(Fraction(1)) == v(Fraction(1015, 1000)) == v(Fraction(985, 1000)) == "clean"
    assert v(Fraction(1016, 1000)) == v(Fraction(96, 100)) == v(Fraction(80, 77)) == "marginal"
    assert v(Fraction(959, 1000)) == v(Fraction(1040, 1000)) == "framing"
