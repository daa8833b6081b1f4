"""Issue 31's goals for a lost motor, through the firmware in the SIL on the gyro board in the
realistic world, turbulence 1.5 m/s, seeds 1-4 (sil/scenarios/motor_loss.py; the figures:
bench/bench_motor_loss.py): the craft hovers at ~20 m, then one motor loses all its thrust, or
half of it (the plant's fault: the firmware cannot read it). The firmware names the motor
("Potential Thrust Loss (N)", ArduCopter's words), stops it and its opposite, holds level on the
other four with yaw given up, and lands (firmware/src/motor_loss.h, mixer.h).

That no motor is ever named while all six work is asserted beside every free-flight goal
(tests/sil/test_free_flight.py: hands off, the tilt keys, the failsafe, the hover, the landing,
over seeds 1-8, one motor 5% weak, 1.5 m/s of turbulence)."""
import math

import pytest

from hexsil.sil.scenarios.motor_loss import lost_motor, paper_board

SEEDS = range(1, 5)
OPPOSITE = {1: 6, 6: 1, 2: 5, 5: 2, 3: 4, 4: 3}     # across the hub (DESIGN.md's azimuths)
CASES = [(m, mul, s) for mul in (0.0, 0.5) for m in range(1, 7) for s in SEEDS]


@pytest.mark.parametrize("motor, mul, seed", CASES, ids=[f"m{m}-{int(100 * (1 - k))}pct-{s}" for m, k, s in CASES])
def test_a_lost_motor_is_named_and_the_craft_lands_on_the_other_four(motor, mul, seed):
    """Named within 1 s (the goal for half a motor's loss; a full loss within 0.5 s), the right
    motor, once; in the air the tilt within 30 deg and the yaw rate within 60 deg/s; one touchdown
    at most 2 m/s (the landing's 0.4); upright on the ground, not crashed."""
    r = lost_motor(motor, mul, seed)
    assert r.alt_at_loss_m > 17.0, r.report()
    assert r.named == (motor,), r.report()
    assert r.stopped == tuple(sorted((motor, OPPOSITE[motor]))), r.report()       # it and its opposite
    assert 0.0 < r.named_after_s <= (0.5 if mul == 0.0 else 1.0), r.report()
    # the firmware's own count (HEXSIL_STATE), from its first sign: at least the decision's 0.2 s,
    # and no longer than the station's from the fault itself
    assert r.fw_motor == motor and 0.2 <= r.fw_named_s <= r.named_after_s, r.report()
    assert r.tilt_peak_deg <= 30.0 and r.yaw_rate_peak_dps <= 60.0, r.report()
    assert r.touchdown_mps <= 2.0 and r.contacts == 1 and not r.crashed and r.tilt_end_deg < 5.0, r.report()


@pytest.mark.parametrize("motor", (1, 4))
def test_the_avr_build_flies_it_as_the_host_does(motor):
    """The real ELF, the same loss: the same flight, bit for bit (the plant's state is the same
    floats); the naming's arrival may fall an exchange apart (the AVR's bytes leave at its cycles)."""
    avr, host = lost_motor(motor, 0.0, 1, backend="avr"), lost_motor(motor, 0.0, 1)
    assert abs(avr.named_after_s - host.named_after_s) <= 0.05
    assert {**vars(avr), "named_after_s": 0} == {**vars(host), "named_after_s": 0}


@pytest.mark.parametrize("motor", (2, 6))
def test_in_the_papers_vertical_mode_too_the_descent_is_the_laws(motor):
    """vert_mode paper (7 and 8 the paper's open-loop collective): the descent after a loss is
    still the climb-rate law's, as the failsafe's (else a fixed collective under hover sinks
    faster all the way down). 7 held 0.5 s: the open-loop collective coasts it up to ~20 m."""
    r = lost_motor(motor, 0.0, 1, sim={"vert_mode": "paper"}, climb_s=0.5, fail_s=12.0, down_s=120.0)
    assert r.alt_at_loss_m > 10.0, r.report()
    assert r.named == (motor,) and r.touchdown_mps <= 2.0 and not r.crashed and r.tilt_end_deg < 5.0, r.report()


@pytest.mark.parametrize("motor, seed", [(1, 1), (2, 2), (3, 3), (4, 4), (5, 1), (6, 2)])
def test_with_hx_ml_action_1_it_holds_its_height_until_the_pilot_lands_it(motor, seed):
    """HX_ML_ACTION 1: named and flown on four as before, but the height holds (within 1 m, from
    SETTLE_S after the loss to HOLD_S) until the pilot holds 8; then the same landing."""
    r = lost_motor(motor, 0.0, seed, hold=True)
    assert r.named == (motor,) and r.fw_motor == motor, r.report()
    assert r.held_span_m <= 1.0, r.report()
    assert r.tilt_peak_deg <= 30.0 and r.yaw_rate_peak_dps <= 60.0, r.report()
    assert r.touchdown_mps <= 2.0 and r.contacts == 1 and not r.crashed and r.tilt_end_deg < 5.0, r.report()


@pytest.mark.parametrize("seed", (1, 2))
def test_the_papers_board_cannot_see_it_and_its_crash_check_stops_the_motors(seed):
    """No gyro: in free flight the estimate reads level while the craft rolls over (past 90 deg
    within 1 s), and no motor is named; its crash check stops every motor within 0.5 s of the
    ground (docs/firmware.md, a lost motor)."""
    r = paper_board(seed)
    assert r.tilt_90_after_s <= 1.0 and r.est_tilt_peak_deg < 5.0 and r.named == 0, r
    assert r.crashed and r.ground_after_s < r.stopped_after_s <= r.ground_after_s + 0.5, r
