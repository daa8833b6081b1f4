"""The emulated board (firmware/emulator/board.c): the real ELF speaking lockstep. Host and AVR
give the same pulses and the same telemetry bytes at every baud; faults end the run with what,
where and when; bad input gets a clear error."""
import bisect
import itertools

import pytest

from hexsil.protocol.mav import Decoder
from hexsil.sil.backends.build import build_avr, build_host
from hexsil.sil.backends.errors import FirmwareError
from hexsil.sil.backends.lockstep import EXIT_FAULT, EXIT_LOAD
from hexsil.sil.backends.process import FirmwareProcess
from tests.emulator.conftest import SELFTEST, make
from tests.support.fw_harness import Firmware, Harness
from tests.support.board_stats import board_line
from tests.support.golden_trace import mask_measured


@pytest.fixture(scope="module")
def avr():
    board, elf = build_avr()
    return Firmware(board, (str(elf),))


@pytest.fixture(scope="module")
def selftests():
    make("selftest")
    return SELFTEST


def hovering(h):
    """The ADXL335 in free flight at hover thrust, with a count of dither on x and y. Not from
    the telemetry (as fw_harness.in_flight is): the two boards' bytes reach the harness up to
    an exchange apart, and the inputs must not depend on that."""
    d = (h.t_us // h.dt_us) % 2
    return (511 + d, 512 - d, 380)


def flight(fw, baud):
    """Unlock, take off, fly a pitch key and a climb, idle: steps at the firmware's tick."""
    h = Harness(fw, baud=baud, adc=hovering, dt_us=2500)
    try:
        h.fly()
        h.hold({5}, 0.5)
        h.hold({7}, 0.2)
        h.idle(3.0)
        return h, [p for _, p in h.pulses], h.tx_log
    finally:
        assert h.close() == 0


@pytest.mark.parametrize("baud", [9600, 57600, 115200])
def test_host_and_avr_send_the_same_pulses_and_bytes(avr, baud):
    host_h, host_pulses, host_tx = flight(build_host(), baud)
    avr_h, avr_pulses, avr_tx = flight(avr, baud)
    assert avr_pulses == host_pulses
    assert len({p for p in avr_pulses}) > 20                # it flew: many distinct outputs
    # the same bytes: the AVR's, which leave later (below), are the host's up to where the flight ends
    avr_all, host_all = mask_measured(b"".join(avr_tx)), mask_measured(b"".join(host_tx))
    assert len(avr_all) > 0.9 * len(host_all) and host_all.startswith(avr_all)
    # The AVR writes each message as it packs it, after the control law (~1.5 ms into the tick
    # and later), the host all at the tick: a byte reaches the plant later, by at most two
    # exchanges.
    host_at = list(itertools.accumulate(len(x) for x in host_tx))
    avr_at = list(itertools.accumulate(len(x) for x in avr_tx))
    lags = [bisect.bisect_left(avr_at, k) - bisect.bisect_left(host_at, k) for k in range(1, host_at[-1] + 1)]
    assert 0 <= min(lags) and max(lags) <= 2
    kinds = {m.get_type() for m in Decoder().feed(b"".join(avr_tx))}
    assert {"HEARTBEAT", "ATTITUDE", "HEXSIL_STATE", "COMMAND_ACK"} <= kinds
    assert avr_h.last("HEXSIL_STATE").tx_dropped == 0


def test_a_watchdog_reset_is_a_fault_with_pc_and_cycle(selftests):
    board, _ = build_avr()
    fw = FirmwareProcess(board, args=[selftests / "board_wdt.elf"])
    with pytest.raises(FirmwareError) as e:
        t = 0
        for _ in range(200):                               # 0.5 s: the ELF stalls after 40 ms
            t = fw.step(t, [512] * 8).wake_us
    err = e.value
    assert err.status == EXIT_FAULT
    assert "watchdog" in str(err) and "PC 0x" in str(err) and "cycle" in str(err)
    # WDTO_60MS (65.5 ms) after the last kick at ~40 ms
    ms = float(str(err).split("(")[-1].split(" ms")[0])
    assert 100 < ms < 112
    fw.close()


def test_a_firmware_that_stops_ticking_is_a_fault(selftests):
    board, _ = build_avr()
    fw = FirmwareProcess(board, args=[selftests / "board_hang.elf"])
    with pytest.raises(FirmwareError) as e:
        t = 0
        for _ in range(200):
            t = fw.step(t, [512] * 8).wake_us
    assert e.value.status == EXIT_FAULT and "no control tick for 100 ms" in str(e.value)
    assert "PC 0x" in str(e.value) and "cycle" in str(e.value)
    fw.close()


def test_a_missing_elf_is_a_clear_load_error(tmp_path):
    board, _ = build_avr()
    with pytest.raises(FirmwareError) as e:
        FirmwareProcess(board, args=[tmp_path / "nowhere.elf"])
    assert e.value.status == EXIT_LOAD and "nowhere.elf" in str(e.value)


def test_the_board_reports_its_figures(avr, tmp_path):
    """--stats: the control step's cycles (from the tick markers), sleep, stack, static RAM."""
    fw = FirmwareProcess(avr.binary, args=["--stats", *avr.args])
    t = 0
    for _ in range(400):                                   # 1 s, locked
        t = fw.step(t, [511, 512, 409, 0, 0, 0, 0, 0]).wake_us
    assert fw.close() == 0
    stats = board_line(fw.stderr_text)
    assert int(stats["ticks"]) >= 398
    assert 0 < float(stats["tick_mean_cycles"]) <= int(stats["tick_max_cycles"]) < 40_000
    assert 30 < float(stats["sleep_pct"]) < 100
    assert 0 < int(stats["stack_peak"]) < 4096 - int(stats["static_ram"])


def test_hexsil_sim_flies_a_scenario_on_the_avr_backend():
    """The command line a user types: the real ELF, the link, the scenario's checks."""
    import subprocess
    import sys
    from pathlib import Path
    top = Path(__file__).resolve().parents[2]
    r = subprocess.run([sys.executable, "-m", "hexsil", "sim", "--backend", "avr", "--scenario", "paper_5_1_takeoff",
                        "--pacing", "0", "--no-pty", "--truth-port", "0"], cwd=top, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "scenario paper-5.1-takeoff: PASS (backend avr)" in r.stdout


def faulty_flight(backend: str, seed: int) -> dict:
    """A flight in an imperfect world: m1 3% weak, an accelerometer bias, 1% of the radio's
    bytes lost and 0.5% corrupted, turbulence, per seed; unlock, take off, a pitch and a yaw
    key. Recorded exchange by exchange."""
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    from tests.support.faulty import record_flight
    g = ScriptedGcs()
    g.unlock(0.5)
    g.unlock(0.8)                       # as a ground station resends an unanswered command
    g.unlock(1.1)
    g.hold({7}, 2.5, 0.3)                # six frames at 20 Hz: one gets through
    g.hold({5}, 3.5, 1.0)
    g.hold({2}, 5.0, 1.0)
    return record_flight(g, 7.0, backend=backend, seed=seed)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_with_faults_on_the_real_elf_flies_the_host_builds_flight(seed):
    import numpy as np
    host, avr = faulty_flight("process", seed), faulty_flight("avr", seed)
    assert avr["pwm"] == host["pwm"]
    assert mask_measured(b"".join(avr["tx"])) == mask_measured(b"".join(host["tx"]))
    assert np.array_equal(avr["plant"], host["plant"])
    # the faults were there, and the firmware flew through them
    assert sum(h.lost for h in host["hops"]) > 0 and sum(h.corrupted for h in host["hops"]) > 0
    pwm = host["pwm"]
    assert max(max(p) for p in pwm) == 2 * 1608             # the takeoff pulse: it unlocked and took off
    # the last second in the air: flying, the loops at work. In the realistic world the paper's
    # board tips over within seconds (docs/firmware.md, the limits): where the craft fell and
    # lies crashed, its crash check (firmware/src/crash.h) may stop the motors, but only there
    fell = host["crashed"].index(True) if True in host["crashed"] else len(pwm)
    last = pwm[fell - 400:fell]
    assert min(min(p) for p in last) > 2 * 1144
    assert len({p[0] for p in last}) > 10 and len({p[1] for p in last}) > 10
    takeoff = next(i for i, p in enumerate(pwm) if max(p) == 2 * 1608)
    assert all(host["crashed"][i] for i in range(takeoff, len(pwm)) if pwm[i] == (1880,) * 6)
