"""fixmath.h's inline asm gives what the C gives: the constant shifts (fix_asr32, fix_lsr32: byte
moves and unrolled bits) C's shift for every count, the multiply-accumulate (fix_mac_ss) the
32-bit sum of the product, the 32x16 product's high bits (fix_mul_s32u16_hi) the 64-bit product's,
the six-term dot product (fix_dot6_ss, and fix_dot6_ks with constant factors) C's sum, at both optimisation levels the firmware builds with
(-Os, and -O2 for the fast loop's files): tests/firmware/avr_shift_check.c on simavr's ATmega1281
core (the AT90CAN128's CPU core)."""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SRC = Path(__file__).with_name("avr_shift_check.c")

pytestmark = pytest.mark.skipif(not (shutil.which("avr-gcc") and shutil.which("simavr")), reason="avr-gcc and simavr")


@pytest.mark.parametrize("opt", ["-Os", "-O2"])
def test_inline_asm_matches_c(tmp_path, opt):
    elf = tmp_path / "shift.elf"
    subprocess.run(["avr-gcc", "-mmcu=atmega1281", "-DF_CPU=16000000UL", opt, "-std=gnu11", "-Wall", "-Wextra", "-Werror",
                    f"-I{ROOT / 'firmware' / 'src'}", "-o", str(elf), str(SRC)], check=True)
    r = subprocess.run(["simavr", "-m", "atmega1281", "-f", "16000000", str(elf)], capture_output=True, text=True, timeout=120)
    m = re.search(r"fixmath check: (\d+) bad of (\d+)", re.sub(r"\x1b\[[0-9;]*m", "", r.stdout + r.stderr))
    assert m, r.stdout + r.stderr
    assert int(m.group(1)) == 0 and int(m.group(2)) == 4000 * 67 + 81 + 8 * 9 + 7 * 7 + (500 + 7) * 8
