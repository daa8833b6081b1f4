"""The AVR build really builds, with no warnings, inside its budgets; so do the host builds."""
import re
import subprocess
from pathlib import Path

FW = Path(__file__).resolve().parents[2] / "firmware"


def make(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "-C", str(FW), *args], capture_output=True, text=True)


def test_avr_build_no_warnings_within_budget():
    r = make("-B", "avr")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "warning" not in out.lower()
    budget = (FW / "build" / "avr" / "budget.txt").read_text()
    flash, ram = (int(v) for v in re.findall(r"=(\d+)", budget))
    budgets = dict(re.findall(r"^(FLASH_BUDGET|RAM_BUDGET)\s*\?=\s*(\d+)", (FW / "Makefile").read_text(), re.M))
    assert budgets == {"FLASH_BUDGET": "49152", "RAM_BUDGET": "2048"}    # under 64 KB: no ELPM (Makefile)
    assert 4000 < flash <= 49152
    assert 500 < ram <= 2048
    hexfile = (FW / "build" / "avr" / "hexsil.hex").read_text().splitlines()
    assert hexfile[-1] == ":00000001FF"
    for line in hexfile:                               # every Intel HEX record checksums to 0
        data = bytes.fromhex(line[1:])
        assert sum(data) % 256 == 0
    data_bytes = sum(int(l[1:3], 16) for l in hexfile if l[7:9] == "00")
    assert data_bytes == flash
    assert (FW / "build" / "avr" / "hexsil.map").exists()


def test_budget_is_enforced_at_build_time():
    r = make("size", "RAM_BUDGET=256")
    assert r.returncode != 0
    assert "static RAM over budget" in r.stderr
    r = make("size", "FLASH_BUDGET=1024")
    assert r.returncode != 0 and "flash over budget" in r.stderr


def test_avr_build_has_no_dynamic_allocation_and_uses_the_real_registers():
    elf = FW / "build" / "avr" / "hexsil.elf"
    syms = subprocess.run(["avr-nm", str(elf)], capture_output=True, text=True).stdout
    assert not re.search(r"\b(malloc|free|calloc|realloc)\b", syms)
    assert "__vector_15" in syms           # TIMER1_OVF on the AT90CAN128
    assert "__vector_21" in syms           # USART0_RX
    assert "__vector_22" in syms           # USART0_UDRE


def test_host_builds_warning_free_with_werror():
    for target in ("host", "host-asan"):
        r = make("-B", target)
        assert r.returncode == 0, r.stdout + r.stderr
        assert "warning" not in (r.stdout + r.stderr).lower()
    mk = (FW / "Makefile").read_text()
    assert "-Werror" in mk and "-fsanitize=address,undefined" in mk


def test_flash_target_runs_avrdude_for_the_at90can128():
    r = make("-n", "flash", "PORT=/dev/ttyUSB7", "PROGRAMMER=avrisp2")
    assert r.returncode == 0
    assert "avrdude -p c128 -c avrisp2 -P /dev/ttyUSB7 -U flash:w:build/avr/hexsil.hex:i" in r.stdout
    parts = subprocess.run(["avrdude", "-p", "?"], capture_output=True, text=True)
    assert re.search(r"c128\s+=\s+AT90CAN128", parts.stdout + parts.stderr)
