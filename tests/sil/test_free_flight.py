"""Issue 30's goals for free flight, each over seeds 1-8: the gyro board in the realistic world
(the craft and the parts' offsets drawn from the seed), turbulence 1.5 m/s, one motor 5% weak
(the seed's), through the firmware in the SIL (sil/scenarios/free_flight.py; the figures:
bench/bench_free_flight.py). Each test asserts the study's figures against the goal and prints
the record when one is missed.

The goals' board has its gyro's temperature calibration (INS_TCAL1_GYR1_*), learnt once per seed
by its own firmware on the ground (free_flight.calibrated; tests/sil/test_gyro_tcal.py), as an
owner calibrates a board once. Uncalibrated, the bias drifts as the board warms and the hands-off
tilt is held to the envelope it reaches (UNCALIBRATED_TILT_PEAK_DEG). The harness's own tests at
the end fly the paper board where it flies (the ideal world, the mast)."""
import pytest

from hexsil.sil.scenarios.free_flight import (ANGLE_MAX_DEG, FAILSAFE_HEIGHTS_M, GIVE_UP_S, TILT_KEYS, Hover,
                                              calibrated, conditions, failsafe, hands_off, landing, tilt_step)

SEEDS = range(1, 9)

# Without the temperature calibration the gyro's bias follows the warming board (8 K, tau 300 s,
# up to 0.31 deg/s per K) faster than the accelerometer can show it: the hands-off tilt peaks at
# 1.2-2.2 deg over these seeds (goal 2 deg, met calibrated). Held to that envelope so that a
# regression of the uncalibrated board fails too.
UNCALIBRATED_TILT_PEAK_DEG = 2.6


def assert_met(r, *, open_figures: dict[str, float] | None = None) -> None:
    """Every goal met; a figure in open_figures against its envelope instead of the goal's limit."""
    missed = [g for g in r.failed() if g.figure not in (open_figures or {})]
    missed += [f"{k} <= {v:g} (the envelope reached)" for k, v in (open_figures or {}).items()
               if not getattr(r, k) <= v]
    assert not missed, f"missed: {'; '.join(map(str, missed))}\n{r.report()}"
    lost = [t for t in r.flight.texts if t.startswith("Potential Thrust Loss")]
    assert not lost, f"a motor named lost with all six working: {lost}\n{r.report()}"   # motor_loss.h


@pytest.mark.parametrize("seed", SEEDS)
def test_hands_off_two_minutes_level_and_at_the_height_held(seed):
    """Goal 1: from 10 s after the release of 7 at 5 m, 110 s: the true tilt's peak <= 2 deg and
    the true height within +-0.5 m of the height held."""
    assert_met(hands_off(seed, sim=calibrated(seed)))


@pytest.mark.parametrize("seed", SEEDS)
def test_hands_off_uncalibrated_stays_within_its_envelope(seed):
    """Goal 1 on a board never temperature-calibrated (INS_TCAL1_GYR1_* 0): the height as the
    goal; the tilt within the envelope the bias's warming drift leaves."""
    assert_met(hands_off(seed), open_figures={"tilt_peak_deg": UNCALIBRATED_TILT_PEAK_DEG})


KEYS = [(k, s) for k in TILT_KEYS for s in SEEDS]


@pytest.mark.parametrize("key, seed", KEYS, ids=[f"key{k}-{s}" for k, s in KEYS])
def test_a_tilt_key_released_levels_within_a_second(key, seed):
    """Goal 2: the key held 2 s tilts the craft (ANGLE_MAX asked); released, the true tilt is
    under 1 deg within 1 s, and never more than 2 deg past level the other way."""
    assert_met(tilt_step(key, seed, sim=calibrated(seed)))


FAILSAFES = [(h, s) for h in FAILSAFE_HEIGHTS_M for s in SEEDS]


@pytest.mark.parametrize("height, seed", FAILSAFES, ids=[f"{h:g}m-{s}" for h, s in FAILSAFES])
def test_the_failsafe_lands_softly_from_a_height(height, seed):
    """Goal 3: the link lost at 10, 50, 100 m: the first touchdown <= 1 m/s, one contact, the
    motors stopped only on the ground, and locked there."""
    r = failsafe(height, seed, sim=calibrated(seed))
    assert_met(r)
    assert r.from_height_m > 0.8 * height, f"the climb on 7 reached {r.from_height_m:.1f} m\n{r.report()}"
    assert r.locked_on_ground, r.report()


@pytest.mark.parametrize("seed", SEEDS)
def test_a_ten_minute_hover_holds_the_height(seed):
    """Goal 4: hands off 10 minutes: the true height within +-1 m of the height held (the
    barometer's drift, not the accelerometer's)."""
    assert_met(hands_off(seed, Hover, sim=calibrated(seed)))


@pytest.mark.parametrize("seed", SEEDS)
def test_landing_on_8_touches_down_softly(seed):
    """Goal 5: 8 held down from 5 m: the first touchdown <= 0.5 m/s."""
    assert_met(landing(seed, sim=calibrated(seed)))


# --- the harness itself, where the craft flies today: the paper board ---------------------

CALM_IDEAL = dict(board="paper", world="ideal", turbulence_mps=0.0, weak_mul=1.0)
MAST = dict(board="paper", mount="mast")


@pytest.mark.parametrize("seed", (1, 6))
def test_the_harness_passes_a_failsafe_that_meets_the_goal(seed):
    """On the mast (it climbs and lands, cannot tilt), in the goals' turbulence with the weak
    motor, the paper board's failsafe from 10 m meets goal 3 on these seeds (0.42 and 0.25 m/s;
    its accelerometer's estimate drifts, 1.89 m/s on seed 2): the figures can pass."""
    r = failsafe(10.0, seed, sim=conditions(seed, **MAST))
    assert_met(r)
    assert r.locked_on_ground and r.contact_after_s > 5.0 and 8.0 < r.from_height_m < 12.0


@pytest.mark.parametrize("key", TILT_KEYS)
def test_the_harness_measures_a_tilt_step(key):
    """In the ideal world, calm, the paper board's model flies the key's ANGLE_MAX (10 deg) and
    levels without overshoot, 1.15-1.3 s after the key's release (0.3 s of it the key's hold
    timeout): the figures see the key's side and the level."""
    r = tilt_step(key, 2, sim=conditions(2, **CALM_IDEAL))
    assert ANGLE_MAX_DEG * 0.9 < r.held_deg < ANGLE_MAX_DEG * 1.1, r.report()
    assert 0.5 < r.level_after_s < 2.0 and r.overshoot_deg < 0.5, r.report()


def test_the_harness_holds_a_fall_to_no_height_held():
    """The paper board in the realistic world tips and falls within seconds: no height is held
    (inf, not the 0 m error of a craft lying where it fell), the tilt's peak is the fall's."""
    r = hands_off(1, sim=conditions(1, board="paper"))
    assert r.height_error_m == float("inf") and r.tilt_peak_deg > 45.0 and r.contacts >= 1
    assert {g.figure for g in r.failed()} == {"height_error_m", "tilt_peak_deg"}


def test_the_harness_presses_unlock_again_and_says_why_it_never_flew():
    """The gyro board's firmware on the paper board refuses every unlock: the pilot presses 9
    each second, gives up at GIVE_UP_S, and the record fails every goal with the firmware's reasons."""
    sim = dict(conditions(1, **MAST), firmware_board="gyro")
    r = hands_off(1, sim=sim)
    assert r.takeoff_s == float("inf") and r.flight.t[-1] >= GIVE_UP_S - 0.1
    assert len(r.failed()) == len(r.GOALS)
    assert r.flight.texts.count("Board mismatch: built for gyro") > GIVE_UP_S / 2, "one refusal per press"
    assert "MPU6000: not found" in r.flight.texts and "never took off" in r.report()


# --- the barometer lost in flight: a degraded mode, its safety held --------------------------

@pytest.mark.parametrize("seed", (1, 2, 4))
def test_a_barometer_lost_in_flight_never_stops_the_motors_in_the_air(seed):
    """SIM_BARO_DISABLE at ~28 m in a hover, the link silent 20 s later: the height filter runs on the
    accelerometer alone, the failsafe's descent takes the thrust model's fallback again (vertical.c),
    and the touchdown needs the filter's climb rate still (touchdown.c; without it a probe push read as
    the ground stopped the motors at 26 m, seed 1). Wherever the craft is at the end, its motors have
    not stopped above the ground, and it has not crashed."""
    from hexsil.sil.scenarios.run import run_scenario
    from hexsil.sil.scenarios.scenario import Event, Scenario
    from hexsil.sil.runner import SimConfig
    events = (Event(1.5, "unlock"), Event(3.5, "hold", keys=(7,), for_s=28.0),
              Event(40.0, "param", params=("SIM_BARO_DISABLE=1",)), Event(60.0, "silence", for_s=200.0))
    sim = {"backend": "inproc", "seed": seed, "board": "gyro", "world": "realistic", "mount": "free",
           "params": ["SIM_WIND_TURB=1.5", f"SIM_ENGINE_FAIL={1 << (seed - 1) % 6}", "SIM_ENGINE_MUL=0.95"],
           "fw_params": calibrated(seed)["fw_params"]}                # the goals' board (temperature-calibrated)
    r = run_scenario(Scenario("baro-lost", 200.0, events, (), sim), SimConfig(pacing=0.0), sample_dt=0.1)
    s = r.samples
    at_loss = next(x for x in s if x["t"] >= 40.0)
    assert at_loss["alt"] > 20.0, f"the climb reached {at_loss['alt']:.1f} m"
    in_air_stopped = [x["t"] for x in s if x["t"] > 40.0 and x["alt"] > 0.3 and max(x[f"rpm{i}"] for i in range(1, 7)) < 100]
    assert not in_air_stopped, f"motors stopped at {in_air_stopped[0]:.1f} s in the air"
    assert s[-1]["crashed"] == 0
    if s[-1]["touchdowns"]:
        assert s[-1]["first_touchdown_speed"] < 1.5, f"touchdown {s[-1]['first_touchdown_speed']:.2f} m/s"
