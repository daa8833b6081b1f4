"""The firmware bench's debugger (hexsil sim --backend avr --gdb PORT): avr-gdb attaches to the
real ELF in the emulator, breaks in a control tick, steps, and reads variables by name, while the
plant waits in lockstep; after gdb lets go the flight goes on, the same flight to the last digit
as one nobody stopped."""
import re
import socket
import subprocess
import sys

import pytest

from hexsil.sil.backends.build import build_avr

SCENARIO = "paper_5_1_takeoff"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def sim(*extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "hexsil", "sim", "--backend", "avr", "--pacing", "0", "--scenario", SCENARIO, *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def report(out: str) -> list[str]:
    return [line for line in out.splitlines() if line.startswith(("scenario", "  t="))]


@pytest.fixture(scope="module")
def elf():
    return build_avr()[1]


def test_gdb_breaks_in_a_tick_steps_and_reads_variables_while_the_plant_waits(elf):
    port = free_port()
    p = sim("--gdb", str(port))
    gdb_cmds = [
        "set pagination off",
        "set tcp auto-retry on", "set tcp connect-timeout 120",   # the SIL starts the board first
        f"target remote :{port}",
        "tbreak attitude_control",        # the first control tick in flight
        "continue",
        "print fc->phase",
        "print fc->ticks",
        "print fc->now_us",
        "next", "next",                   # by source line, in the control law
        "finish",                         # back in app_control_tick
        "finish",                         # ...and out of it, in sched_tick (the fast loop first): the tick is counted
        "print fc.ticks",
        "print/d fc.pulse_halfus",
    ]
    try:
        g = subprocess.run(["avr-gdb", "-batch", "-nx", str(elf), *[a for c in gdb_cmds for a in ("-ex", c)]],
                           capture_output=True, text=True, timeout=300)
        out, err = p.communicate(timeout=300)
    finally:
        p.kill()
    text = g.stdout + g.stderr
    assert "Temporary breakpoint 1, attitude_control (fc=" in text, text
    assert re.search(r"at src/attitude\.c:\d+", text), text
    values = [int(v) for v in re.findall(r"^\$\d+ = (\d+)", g.stdout, re.M)]
    phase, ticks, now_us, ticks_after = values[:4]
    assert phase == 4                                  # PHASE_FLYING
    # the first tick in flight: the takeoff key at 2.5 s (the scenario), a tick every 2.5 ms
    assert 2.0e6 < now_us < 3.5e6 and now_us == 2500 * (ticks + 1)
    assert ticks_after == ticks + 1                    # finish ran the rest of that tick
    assert re.search(r"app_control_tick \(f=.*\) at src/app\.c:\d+", text) and re.search(r"sched_tick \(fc=.*\) at src/scheduler\.c:\d+", text), text
    assert re.search(r"^\$\d+ = \{(\d+, ){5}\d+\}", g.stdout, re.M)   # six pulses, in half-microseconds
    assert p.returncode == 0, err[-2000:]
    # the plant waited while gdb held the core: the flight is the same as an undisturbed one
    plain = sim()
    plain_out, plain_err = plain.communicate(timeout=300)
    assert plain.returncode == 0, plain_err[-2000:]
    assert report(out) == report(plain_out) and "PASS" in report(out)[0]
