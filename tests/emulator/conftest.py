"""Fixtures for the emulated AT90CAN128 (firmware/emulator): build the probe and the selftest
ELFs once per session, and run the probe on an ELF, parsing its event lines."""
from __future__ import annotations

import dataclasses
import re
import subprocess
from collections import defaultdict
from pathlib import Path

import pytest

FW = Path(__file__).resolve().parents[2] / "firmware"
BUILD = FW / "build"
PROBE = BUILD / "emulator" / "hexsil-avr-probe"
SELFTEST = BUILD / "selftest"
F_CPU = 16_000_000


def make(*targets: str) -> None:
    r = subprocess.run(["make", "-C", str(FW), *targets], capture_output=True, text=True)
    assert r.returncode == 0, f"make {' '.join(targets)} failed:\n{r.stdout}\n{r.stderr}"


@dataclasses.dataclass
class Run:
    """One probe run: its events by kind, the end line's fields, exit status and stderr."""
    returncode: int
    stdout: str
    stderr: str
    pwm: dict = dataclasses.field(default_factory=lambda: defaultdict(list))      # ch -> [(level, cycle)]
    tx: dict = dataclasses.field(default_factory=lambda: defaultdict(list))       # uart -> [(byte, done)]
    gpior0: list = dataclasses.field(default_factory=list)                        # [(value, cycle)]
    adc: list = dataclasses.field(default_factory=list)                           # [(channel, cycle)]
    resets: list = dataclasses.field(default_factory=list)                        # [(pc, cycle)]
    spi: list = dataclasses.field(default_factory=list)  # [(part, mosi, miso, start, end, sck_hz)] (--parts)
    end: dict = dataclasses.field(default_factory=dict)

    def rises(self, ch: int) -> list[int]:
        return [c for level, c in self.pwm[ch] if level == 1]

    def falls(self, ch: int) -> list[int]:
        return [c for level, c in self.pwm[ch] if level == 0]

    def marker(self, value: int) -> int:
        """The cycle of the first GPIOR0 write of `value`."""
        for v, c in self.gpior0:
            if v == value:
                return c
        raise AssertionError(f"GPIOR0 was never written {value:#04x}: {self.gpior0[:20]}")


def parse(r: subprocess.CompletedProcess) -> Run:
    run = Run(r.returncode, r.stdout, r.stderr)
    for line in r.stdout.splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "pwm":
            run.pwm[int(f[1])].append((int(f[2]), int(f[3])))
        elif f[0] == "tx":
            run.tx[int(f[1])].append((int(f[2]), int(f[3])))
        elif f[0] == "gpior0":
            run.gpior0.append((int(f[1]), int(f[2])))
        elif f[0] == "adc":
            run.adc.append((int(f[1]), int(f[2])))
        elif f[0] == "spi_early":
            run.end["spi_early"] = f[1]
        elif f[0] == "spi":
            run.spi.append(tuple(int(x) for x in f[1:7]))
        elif f[0] == "reset" and f[1] == "watchdog":
            run.resets.append((int(f[2], 16), int(f[3])))
        elif f[0] == "end":
            run.end["cycle"] = int(f[1])
            for kv in f[2:]:
                k, v = kv.split("=", 1)
                run.end[k] = v
        else:
            raise AssertionError(f"unexpected probe line {line!r}")
    return run


@pytest.fixture(scope="session")
def probe_bin() -> Path:
    make(str(PROBE.relative_to(FW)), "selftest")
    return PROBE


@pytest.fixture(scope="session")
def probe(probe_bin):
    """probe(elf_or_selftest_name, *options) -> Run. A bare name is a selftest ELF."""
    def run(elf, *args: str) -> Run:
        path = Path(elf) if "/" in str(elf) else SELFTEST / f"{elf}.elf"
        r = subprocess.run([str(probe_bin), *map(str, args), str(path)], capture_output=True, text=True,
                           timeout=120)
        return parse(r)
    return run


@pytest.fixture(scope="session")
def firmware_elf() -> Path:
    make("build/avr/hexsil.elf")
    return BUILD / "avr" / "hexsil.elf"


def symbol(elf: Path, name: str) -> tuple[int, int]:
    """(address, size) of a symbol, from avr-nm."""
    out = subprocess.run(["avr-nm", "-S", str(elf)], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        f = line.split()
        if f[-1] == name:
            return int(f[0], 16), (int(f[1], 16) if len(f) == 4 else 0)
    raise AssertionError(f"no symbol {name} in {elf}")


def us(cycles: int) -> float:
    return cycles * 1e6 / F_CPU


def ms(cycles: int) -> float:
    return cycles * 1e3 / F_CPU


@pytest.fixture(scope="session")
def probe_firmware(probe, firmware_elf):
    """probe_firmware(*options) -> Run: the real ELF, whose clock check (hal/avr/clock_check.c)
    ends its first run in a watchdog reset. Exactly that one reset is allowed: before the
    firmware starts Timer1 (its clock), 16K watchdog cycles (16.384 ms) into the run."""
    def run(*args: str, f_cpu: int = F_CPU) -> Run:
        r = probe(firmware_elf, "--allow-resets", "--f-cpu", str(f_cpu), *args)
        assert r.end["resets"] == "1" and len(r.resets) == 1, (r.resets, r.stderr)
        reset = r.resets[0][1]
        assert 0 < reset < int(r.end["timer1_start"]), (reset, r.end)
        # the watchdog period (16K cycles of its 1 MHz oscillator) after the C start-up's cycles
        assert 0 < reset - 16.384e-3 * f_cpu < 20_000
        return r
    return run
