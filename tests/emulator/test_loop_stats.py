"""The loop statistics the board measures of itself (firmware/src/scheduler.h, sent as HEXSIL_PM
and SYS_STATUS.load) against the emulator's own cycle counts (firmware/emulator/board.c: the
GPIOR0 markers, stamped with the core's cycle), on the real ELF through the SIL; and the host
build's figures, its model of the nominal budgets."""
import os

import pytest

from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from tests.support.board_stats import board_figures

SIM_S = 12.5        # the last HEXSIL_PM (~22 ms after 12 s) reports the windows through tick 4,800
FAST_BUDGET, TASK_BUDGETS, STATS_HZ = 12000, (8400, 8400, 530, 1300), 50


def script() -> ScriptedGcs:           # bench/bench_sil.py's kind of flight, in 12.5 s: unlock, take off, forward, yaw
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.05)
    g.hold({5}, 6.0, 2.0)
    g.hold({2}, 9.0, 2.0)
    return g


def flight(backend: str) -> tuple:
    os.environ["HEXSIL_AVR_STATS"] = "1"
    g = script()
    with Sim(SimConfig.of(board="paper", mount="free", backend=backend, world="ideal"), g) as sim:
        sim.run(SIM_S)
        fw = sim.fw
    pms = [m for _, m in g.messages if m.get_type() == "HEXSIL_PM"]
    loads = [m.load for _, m in g.messages if m.get_type() == "SYS_STATUS"]
    parts = {}
    if backend == "avr":
        parts = board_figures(fw.stderr_text)
    return pms, loads, parts


def weighted(pms, mean, runs):
    n = sum(runs(m) for m in pms)
    return sum(mean(m) * runs(m) for m in pms) / n, n


@pytest.fixture(scope="module")
def avr():
    return flight("avr")


def test_the_board_measures_what_the_emulator_counts(avr):
    pms, _, emu = avr
    assert len(pms) >= SIM_S - 1
    fast, n = weighted(pms, lambda m: m.fast_mean, lambda m: m.fast_runs)
    # the windows reported: the ticks through the last whole second, as the emulator counted them
    assert n == emu["sec_ticks"] == 400 * 12 + 1
    # the board's window is the emulator's but for a cycle-count read and a marker (20-80
    # cycles), in Timer1's 8-cycle steps, each window's mean rounded down
    emu_fast = emu["sec_fast_sum"] / n
    assert emu_fast - 100 <= fast <= emu_fast, (fast, emu_fast)
    # the worst tick may also hold an interrupt that came between the emulator's marker and the
    # board's counter read (a UART or ADC vector, ~100 cycles with its entry and exit): it is in
    # the emulator's window alone
    assert emu["sec_fast_max"] - 250 <= max(m.fast_max for m in pms) <= emu["sec_fast_max"]
    # the whole tick's windows close 40 ticks later (the statistics task's run 5 of 50); the
    # emulator's figure holds the last half second too, flown (dearer than the ground's ticks)
    tick, _ = weighted(pms, lambda m: m.tick_mean, lambda m: m.fast_runs)
    assert fast + 1000 < tick <= emu["tick_mean_cycles"]
    assert max(m.tick_max for m in pms) <= emu["tick_max_cycles"]
    assert max(m.tick_max for m in pms) >= 0.9 * emu["tick_max_cycles"]
    # each task: the board's figure holds the scheduler's checks before it, the emulator's starts
    # at the task's own marker; their sum with the fast loop's and the rest is the whole tick
    for i in range(4):
        mean, _ = weighted(pms, lambda m: m.task_mean[i], lambda m: m.task_runs[i])
        assert emu[f"task{i}_mean_cycles"] <= mean <= emu[f"task{i}_mean_cycles"] + 250, i
    # the emulator's own clock: no tick marker more than 100 us after its frame's start
    assert emu["tick_late_over_100us"] == 0 and all(m.late_ticks == 0 for m in pms)
    # (the board reads its clock after the emulator's marker: by the same 20-80 cycles, in whole us)
    assert emu["tick_late_max_cycles"] - 16 <= max(m.late_max_us for m in pms) * 16 <= emu["tick_late_max_cycles"] + 80


def test_the_load_is_the_whole_ticks_share_of_the_period(avr):
    pms, loads, emu = avr
    assert len(loads) >= SIM_S - 1
    for m in pms[2:]:
        assert m.load == m.tick_mean // 40                      # permille of the 40,000-cycle tick
    assert set(loads[2:]) <= {m.load for m in pms}              # SYS_STATUS carries the same figure
    assert 200 <= sum(loads[2:]) / len(loads[2:]) <= 600        # the board is busy 20-60% of its ticks
    # ...the CPU awake (cycles not asleep) holds the interrupts between the ticks too
    assert sum(loads[2:]) / len(loads[2:]) / 10 <= 100 - emu["sleep_pct"]


@pytest.mark.parametrize("backend", ["process", "inproc"])
def test_the_host_builds_report_their_model(backend):
    pms, loads, _ = flight(backend)
    full = pms[2:]                      # every row has closed a whole window (each at its own tick)
    assert len(full) >= SIM_S - 2
    for m in full:
        assert (m.fast_mean, m.fast_max) == (FAST_BUDGET, FAST_BUDGET)
        assert list(m.task_mean[:4]) == list(TASK_BUDGETS) == list(m.task_max[:4])
        assert list(m.task_runs) == [400, 400, 400, STATS_HZ, 0] and m.n_tasks == 4
        assert m.task_overruns == [0] * 5 and m.late_ticks == 0
    tick = FAST_BUDGET + sum(TASK_BUDGETS[:3]) + TASK_BUDGETS[3] * STATS_HZ / 400
    assert all(m.tick_mean == int(tick) for m in full[1:])
    assert loads[-1] == int(tick) // 40 and 0 < loads[-1] < 1000


def test_hexsil_pm_decodes_with_pymavlinks_own_dialect_module():
    from pymavlink import mavutil
    from hexsil.protocol.mav import install_dialect
    install_dialect()
    mav = mavutil.mavlink_connection("udpin:127.0.0.1:0", dialect="hexsil").mav
    import pymavlink.dialects.v20.hexsil as dialect
    out = dialect.MAVLink_hexsil_pm_message(1000, 354, 11000, 12400, 400, 14000, 21000, 0, 26,
                                            [400, 1100, 140, 250, 0], [5500, 7700, 220, 940, 0],
                                            [400, 400, 400, 50, 0], [0] * 5, 4)
    sender = dialect.MAVLink(None, srcSystem=1, srcComponent=1)
    m = mav.decode(bytearray(out.pack(sender)))
    assert m.get_type() == "HEXSIL_PM" and m.load == 354 and m.task_runs == [400, 400, 400, 50, 0]
