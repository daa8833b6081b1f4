"""The scheduler (firmware/src/scheduler.h) on the real AT90CAN128 ELF in the emulator and on the
host build: a task made to overrun on purpose (a test build, `make avr-overrun host-overrun`:
src/scheduler.c's SCHED_TEST_OVERRUN_*) is counted, and the next tick's fast loop starts on time
while the overrun fits in the tick's slack; past the tick's end the next fast loop is late, and
that is counted too. The emulator's own clock (the tick markers against the PWM frames' starts)
says the same as the board's."""
import os
import subprocess

import pytest

from hexsil.sil.backends.build import BUILD_DIR, FIRMWARE_DIR, build_avr
from tests.support.fw_harness import CONTROL_DT_US, Firmware, Harness
from tests.support.board_stats import board_figures

TELEMETRY = 1           # the task made to overrun (src/tasks.c: the table's second row)
EVERY = 40              # ...every 40 ticks: 10 times a second


def overrun_build(cycles: int) -> tuple:
    env = dict(os.environ)
    subprocess.run(["make", "-s", "-C", str(FIRMWARE_DIR), f"B={BUILD_DIR}", "avr-overrun", "host-overrun",
                    f"OVR_TASK={TELEMETRY}", f"OVR_CYCLES={cycles}", f"OVR_EVERY={EVERY}"], check=True, env=env,
                   capture_output=True)
    d = BUILD_DIR / f"overrun-{cycles}"
    return d / "hexsil.elf", d / "hexsil-fw"


def fly(fw: Firmware, seconds: float = 3.0) -> tuple:
    h = Harness(fw, dt_us=CONTROL_DT_US)     # a request at every tick, as the SIL asks
    try:
        h.fly()
        h.idle(seconds)
    finally:
        assert h.close() == 0
    return h, h.last("HEXSIL_PM")


def parts(h) -> dict:
    return board_figures(h.fw.stderr_text, "parts")


@pytest.fixture(scope="module")
def board():
    os.environ["HEXSIL_AVR_STATS"] = "1"
    return build_avr()[0]


def injections(h) -> int:
    """Ticks at which the test build added its overrun, up to the last HEXSIL_PM."""
    pm = h.last("HEXSIL_PM")
    ticks = pm.time_boot_ms * 1000 // CONTROL_DT_US
    return ticks // EVERY + 1           # the first at the first tick


def test_an_overrun_in_the_slack_is_counted_and_the_next_tick_starts_on_time(board):
    elf, host = overrun_build(6000)
    h, pm = fly(Firmware(board, (str(elf),)))
    n = injections(h)
    # every injected overrun is counted (a few more of telemetry's own may come), no tick is late
    assert n >= 30 and n <= pm.task_overruns[TELEMETRY] <= n + 5, (n, pm)
    assert pm.late_ticks == 0 and pm.late_max_us < 50, pm
    assert 8400 + 6000 <= pm.task_max[TELEMETRY] < 8400 + 6000 + 200
    p = parts(h)     # the emulator's clock: every tick marker within 50 us of its frame's start
    assert p["tick_late_over_100us"] == 0 and p["tick_late_max_cycles"] < 50 * 16, p
    assert p["task1_max_cycles"] >= 8400 + 6000 - 200   # from its own marker: the checks before it are not in it
    # the host build's model: the same overruns, counted from its nominal budgets
    hh, hpm = fly(Firmware(host))
    assert abs(hpm.task_overruns[TELEMETRY] - injections(hh)) <= 1 and hpm.late_ticks == 0
    assert hpm.task_max[TELEMETRY] == 8400 + 6000 and hpm.task_mean[TELEMETRY] == 8400 + 6000 // EVERY


def test_an_overrun_past_the_tick_makes_the_next_fast_loop_late_and_it_is_counted(board):
    elf, host = overrun_build(30000)
    h, pm = fly(Firmware(board, (str(elf),)))
    n = injections(h)
    # on the AVR each overrun (the fast loop's ~12,000, then the task spins to 8,400 + 30,000 past it)
    # runs ~11,000 cycles into the next tick:
    # that fast loop is late, once; the tick after it is on time again
    assert n >= 30 and pm.task_overruns[TELEMETRY] >= n
    assert n <= pm.late_ticks <= n + 1 and 100 < pm.late_max_us < 1000, pm
    p = parts(h)
    # the emulator saw them too, and those of the flight's last second, after the last HEXSIL_PM
    assert pm.late_ticks <= p["tick_late_over_100us"] <= pm.late_ticks + 12, p
    assert p["tick_late_max_cycles"] > 100 * 16
    # the host build's model spends its nominal budgets (30,630 a tick): 60,630 with the
    # overrun, and the lateness takes a few ticks to drain; counted as late as well
    hh, hpm = fly(Firmware(host))
    assert hpm.late_ticks >= injections(hh) - 1 and abs(hpm.task_overruns[TELEMETRY] - injections(hh)) <= 1
