"""The firmware bench's profile (hexsil-avr-board --profile, firmware/emulator/profile.c): where
the real ELF's control step spends its cycles, per function, adding up to what the board's own
tick markers measure."""
import re

import pytest

from hexsil.sil.backends.build import build_avr
from hexsil.sil.backends.process import FirmwareProcess
from tests.emulator.conftest import SELFTEST, make
from tests.support.fw_harness import Firmware, Harness

ROW = re.compile(r"^(\S+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)%$")


@pytest.fixture(scope="module")
def selftests():
    make("selftest")
    return SELFTEST


@pytest.fixture(scope="module")
def profiled(tmp_path_factory):
    path = tmp_path_factory.mktemp("profile") / "step.txt"
    board, elf = build_avr()
    h = Harness(Firmware(board, ("--profile", str(path), "--stats", str(elf))), dt_us=2500,
                adc=lambda h: (511 + (h.t_us // 2500) % 2, 512 - (h.t_us // 2500) % 2, 380))
    h.fly()
    h.hold({5}, 0.5)
    h.idle(1.0)
    assert h.close() == 0
    stats = dict(kv.split("=") for kv in re.search(r"stats: (.*)", h.fw.stderr_text).group(1).split())
    text = path.read_text()
    head = re.search(r"profile: (\d+) control steps, mean (\d+) cycles \(([\d.]+)% of the (\d+)-cycle tick\)", text)
    rows = {m[1]: tuple(float(x) for x in m.groups()[1:]) for m in map(ROW.match, text.splitlines()) if m}
    return stats, head, rows


def test_the_profile_accounts_for_the_whole_step(profiled):
    stats, head, rows = profiled
    steps, mean, pct, tick = int(head[1]), int(head[2]), float(head[3]), int(head[4])
    assert tick == 40000 and steps == int(stats["ticks"]) > 1300
    assert abs(mean - float(stats["tick_mean_cycles"])) <= 1          # the same steps, the same cycles
    assert abs(pct - 100 * mean / tick) < 0.1
    self_total = sum(r[2] for r in rows.values())
    assert self_total == pytest.approx(mean, rel=0.01)                  # every cycle has a function


def test_calls_and_inclusive_cycles_follow_the_call_tree(profiled):
    _, head, rows = profiled
    mean = int(head[2])
    for fn in ("app_control_tick", "telemetry_tick", "parser_task", "hal_pwm_write", "input_poll"):
        assert rows[fn][0] == pytest.approx(1.0, abs=0.01), fn          # once a step
    calls, incl, self_, _ = rows["app_control_tick"]                    # the fast loop
    children = ("hal_pwm_write", "arming_step", "failsafe_step", "touchdown_step", "input_poll")
    assert incl >= self_ + sum(rows[c][1] for c in children)           # it called them
    # (sched_tick, the scheduler, marks the tick itself: the profile opens inside it, and counts
    # no call to it, only its own cycles and what it calls: the fast loop and the tasks)
    assert incl < mean


def test_a_known_call_tree_with_interrupts_in_it(selftests, tmp_path):
    """selftest/board_calls.c: outer() calls deep() (a 300-byte frame: SP crosses a 256-byte
    boundary, half written in between) and leaf() three times, with a Timer0 interrupt every 256
    cycles landing anywhere, right after a CALL too."""
    board, _ = build_avr()
    path = tmp_path / "calls.txt"
    fw = FirmwareProcess(board, args=["--profile", str(path), "--stats", str(selftests / "board_calls.elf")])
    t = 0
    for _ in range(400):                                   # 1 s of ticks
        t = fw.step(t, [512] * 8).wake_us
    assert fw.close() == 0
    text = path.read_text()
    mean = int(re.search(r"mean (\d+) cycles", text)[1])
    rows = {m[1]: tuple(float(x) for x in m.groups()[1:]) for m in map(ROW.match, text.splitlines()) if m}
    assert rows["outer"][0] == 1.0 and rows["deep"][0] == 1.0 and rows["leaf"][0] == 3.0
    outer, leaf, deep, isr = rows["outer"], rows["leaf"], rows["deep"], rows["__vector_17"]
    assert outer[1] == pytest.approx(outer[2] + leaf[1] + deep[1], abs=0.5)   # the tree adds up exactly
    assert leaf[1] > leaf[2] + 0.8 * isr[2] * leaf[2] / mean        # the interrupts that land in leaf count in it
    assert abs(isr[0] - mean / 256) < 1                             # an overflow every 256 cycles
    assert sum(r[2] for r in rows.values()) == pytest.approx(mean, rel=0.02)
    peak = int(re.search(r"stack_peak=(\d+)", fw.stderr_text)[1])
    assert 300 < peak < 330                                         # deep's frame, not a half-written SP
