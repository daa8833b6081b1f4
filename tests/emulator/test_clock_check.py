"""The firmware's clock self-check (firmware/hal/avr/clock_check.c) on the real ELF, built for
16 MHz, with the emulated part run at other clocks (hexsil-avr-board --f-cpu, the SIL's
avr_f_cpu): a board whose fuses were never set runs at 8 MHz (internal RC; CKDIV8 is undone by
the firmware's CLKPR write).

- At 16 MHz, HEXSIL_STATE says clock_hz 16,000,000 and clock_ok 1, and the craft flies.
- At 8 MHz it says 8,000,000 and clock_ok 0; every unlock (command and keypad '9') is refused
  and the six ESC outputs carry no pulse at all, for the whole run. The link still works: the
  firmware sets its UART for the clock it measured.
Both in an imperfect world (a weak motor, an accelerometer bias, turbulence, 1% of the radio's
bytes lost and 0.5% corrupted), over three seeds. The measurement against the watchdog
oscillator: one 16K-cycle period (16.384 ms) of calibration boot, exact to the 100 kHz it
reports, at 2 to 20 MHz; the one calibration reset is the only watchdog reset the board allows.
"""
import pytest

from hexsil.protocol.mav import Decoder
from hexsil.sil.backends import AvrOptions
from hexsil.sil.backends.build import build_avr
from hexsil.sil.backends.errors import FirmwareError
from hexsil.sil.backends.lockstep import EXIT_FAULT
from hexsil.sil.backends.process import FirmwareProcess
from hexsil.sil.link.uart_rate import uart_frame_cycles
from tests.emulator.conftest import SELFTEST, make

MAV_RESULT_DENIED = 2
MAV_MODE_FLAG_SAFETY_ARMED = 128
PHASE_LOCKED, PHASE_FLYING = 0, 4
STANDBY_HALFUS = 2 * 1144


def flight(seed: int, f_cpu: int | None, keypad: bool) -> dict:
    """Unlock by command (resent, as a ground station does), and with `keypad` by the keypad's
    '9' held 3 s too, then ascend; 8 s of simulated time with the faults on. Every exchange's
    pulses and bytes. (The keypad only where every unlock is refused: on a craft the command
    unlocked, a '9' run is the lock key, and since issue 27 a heartbeat no longer breaks it.)"""
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    from tests.support.faulty import record_flight
    g = ScriptedGcs()
    for t in (0.5, 0.8, 1.1, 1.4, 1.7):
        g.unlock(t)
    if keypad:
        for i in range(60):                  # a keypad's '9' every 50 ms for 3 s (its firmware
            g.raw(2.0 + 0.05 * i, b"9")      # time at 8 MHz is half: 1.5 s, past the 1 s run)
    g.hold({7}, 5.5, 0.3)
    out = record_flight(g, 8.0, backend="avr", seed=seed, avr=AvrOptions(f_cpu=f_cpu))
    msgs = list(Decoder().feed(b"".join(out["tx"])))
    out["state"] = [m for m in msgs if m.get_type() == "HEXSIL_STATE"]
    out["acks"] = [m for m in msgs if m.get_type() == "COMMAND_ACK" and m.command == 400]
    out["heartbeats"] = [m for m in msgs if m.get_type() == "HEARTBEAT"]
    return out


@pytest.fixture(scope="module")
def board():
    return build_avr()


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_at_16_mhz_the_clock_is_right_and_it_flies(board, seed):
    f = flight(seed, None, keypad=False)
    assert sum(h.lost for h in f["hops"]) > 0 and sum(h.corrupted for h in f["hops"]) > 0   # the faults were on
    assert len(f["state"]) >= 30                                            # 5 Hz, minus the lost ones
    assert {(s.clock_hz, s.clock_ok) for s in f["state"]} == {(16_000_000, 1)}
    # unlock taken (IN_PROGRESS), then accepted once the level calibration passed; never refused
    assert f["acks"] and f["acks"][0].result == 5 and 0 in {a.result for a in f["acks"]}
    assert {a.result for a in f["acks"]} <= {0, 5}
    assert max(max(p) for p in f["pwm"]) == 2 * 1608                         # the takeoff pulse
    assert f["state"][-1].phase == PHASE_FLYING
    assert min(min(p) for p in f["pwm"][-200:]) > STANDBY_HALFUS             # flying, the loops at work
    assert any(h.base_mode & MAV_MODE_FLAG_SAFETY_ARMED for h in f["heartbeats"])


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_at_8_mhz_the_mismatch_is_reported_and_it_never_unlocks(board, seed):
    f = flight(seed, 8_000_000, keypad=True)
    assert sum(h.lost for h in f["hops"]) > 0 and sum(h.corrupted for h in f["hops"]) > 0
    # the link works at the measured clock: the firmware's time runs at half speed, so HEXSIL_STATE
    # comes at 2.5 Hz (8 s minus the boot, less the lost frames)
    assert len(f["state"]) >= 15
    assert {(s.clock_hz, s.clock_ok) for s in f["state"]} == {(8_000_000, 0)}
    assert {s.phase for s in f["state"]} == {PHASE_LOCKED}
    assert f["acks"] and {a.result for a in f["acks"]} == {MAV_RESULT_DENIED}   # every unlock refused
    assert not any(h.base_mode & MAV_MODE_FLAG_SAFETY_ARMED for h in f["heartbeats"])
    # no pulse on any ESC output, ever: not even the 940 us start pulse (at 8 MHz it would be 1880 us)
    assert {p for p in f["pwm"]} == {(0,) * 6}
    assert len(f["pwm"]) > 1000


def telemetry(run) -> list:
    data = bytes(b for b, _ in run.tx[0])
    return [m for m in Decoder().feed(data) if m.get_type() == "HEXSIL_STATE"]


@pytest.mark.parametrize("mhz", [2, 4, 6, 8, 10, 12, 16, 20])
def test_the_clock_measured_to_100_khz_and_the_uart_set_for_it(probe_firmware, mhz):
    """On the pins, edge to edge in cycles: the reported clock; the ESC outputs only at 16 MHz;
    the UART's UBRR for 57600 baud computed for the clock the part really runs at: exactly the
    candidate at 2, 4, 8 and 16 MHz, from the measurement (0.05% low) at the others. What that
    rate is depends on the clock: within 2.2% of 57600 at 6-20 MHz, 3.5% at 4 MHz, 8.5% at 2."""
    f = mhz * 1_000_000
    # 500 ms: at 2 MHz the part's 400 ms are 50 ms of the firmware's clock, and the scheduler sends
    # a message once its credit (8.6 B a tick at 57600) covers its longest frame: HEXSIL_STATE's
    # grew from 73 to 75 B with issue 27's ignored_commands, and its first no longer fitted by then
    r = probe_firmware("--us", "500000", "--adc", "0=1650", "--adc", "1=1650", "--adc", "2=1980", f_cpu=f)
    assert r.end["fault"] == "ok", r.stderr
    states = telemetry(r)
    assert states, "no HEXSIL_STATE"
    ok = mhz == 16
    assert {(s.clock_hz, s.clock_ok) for s in states} == {(f, int(ok))}
    pulses = sum(len(r.rises(ch)) for ch in range(6))
    assert (pulses > 0) == ok
    done = [d for _, d in r.tx[0]]
    frame = min(b - a for a, b in zip(done, done[1:]))             # cycles, back to back
    uart_hz = f if mhz in (2, 4, 8, 16) else round(f * 0.9995)     # a likely clock, or the measurement
    assert frame == uart_frame_cycles(uart_hz, 57600)
    if mhz >= 6:
        assert abs(10 * f / frame / 57600 - 1) < 0.022


def test_the_calibration_boot_takes_one_watchdog_period(probe_firmware):
    """16,384 watchdog cycles of 1 us after the C start-up; the firmware's clock (Timer1) starts
    within a millisecond of the reset."""
    r = probe_firmware("--us", "50000")
    reset = r.resets[0][1]
    t1 = int(r.end["timer1_start"])
    assert 16_384 * 16 < reset < 17_500 * 16
    assert 0 < t1 - reset < 1000 * 16


def test_a_second_watchdog_reset_before_the_clock_starts_is_a_fault(board):
    """selftest/wdt.elf never starts Timer1 and lets the watchdog reset it twice: the board takes
    the first as a calibration boot and stops at the second."""
    make("selftest")
    with pytest.raises(FirmwareError) as e:
        fw = FirmwareProcess(board[0], args=[SELFTEST / "wdt.elf"])
        fw.step(2500, [512] * 8)
    assert e.value.status == EXIT_FAULT and "second watchdog reset before Timer1" in str(e.value)


def test_at_8_mhz_statustext_says_the_clock_is_wrong(board):
    """A clean link (no faults): the mismatch at start and each refused unlock, told as STATUSTEXT."""
    from hexsil.sil.runner import Sim, SimConfig
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    g = ScriptedGcs()
    g.unlock(1.0)
    tx = []
    with Sim(SimConfig.of(board="paper", mount="free",
                          pacing=0.0, backend="avr", avr=AvrOptions(f_cpu=8_000_000)), g) as sim:
        sim.observers.append(lambda s: tx.append(s.last_reply.tx))
        sim.run(3.0)
    texts = [(m.severity, m.text) for m in Decoder().feed(b"".join(tx)) if m.get_type() == "STATUSTEXT"]
    assert texts[:2] == [(3, "Clock mismatch"), (3, "Unlock refused: clock")], texts    # MAV_SEVERITY_ERROR
