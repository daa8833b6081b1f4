"""A lost motor detected (firmware/src/motor_loss.h; issue 31's first part), through the firmware
in the SIL on the gyro board in the realistic world, turbulence 1.5 m/s: the craft hovers at
~16 m, then one motor loses all its thrust, or half of it (SIM_ENGINE_FAIL, SIM_ENGINE_MUL: the
plant's fault, which the firmware cannot read). The firmware names the motor in a STATUSTEXT
("Potential Thrust Loss (N)", ArduCopter's), within a second of the loss, from its mixer's own
commands. That no motor is ever named while all six work is asserted beside every free-flight
goal (tests/sil/test_free_flight.py: hands off, the tilt keys, the failsafe, the hover, the
landing, over seeds 1-8, one motor 5% weak). The flight on the other five is the issue's next part."""
import pytest

from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.run import run_scenario
from hexsil.sil.scenarios.scenario import Event, Scenario

FAIL_S = 30.0          # the loss, ~10 s into the hover at ~16 m
WITHIN_S = 1.0         # the goal for a 50% loss (the STATUSTEXT's arrival at the ground)


def lost_motor_texts(motor: int, mul: float, seed: int, backend: str = "inproc") -> list[tuple[float, str]]:
    events = (Event(1.5, "unlock"), Event(3.5, "hold", keys=(7,), for_s=16.0),
              Event(FAIL_S, "param", params=(f"SIM_ENGINE_FAIL={1 << (motor - 1)}", f"SIM_ENGINE_MUL={mul}")))
    sim = {"backend": backend, "seed": seed, "board": "gyro", "world": "realistic", "mount": "free",
           "params": ["SIM_WIND_TURB=1.5"]}
    r = run_scenario(Scenario("motor-loss", FAIL_S + 2.0, events, (), sim), SimConfig(pacing=0.0), sample_dt=0.1)
    assert r.samples[int(FAIL_S / 0.1) - 1]["alt"] > 12.0, "the hover before the loss"
    return [(t / 1e9, m.text) for t, m in r.gcs.messages if m.get_type() == "STATUSTEXT" and "Thrust Loss" in m.text]


CASES = [(m, mul, s) for m in range(1, 7) for mul in (0.0, 0.5) for s in (1, 2)]


@pytest.mark.parametrize("motor, mul, seed", CASES, ids=[f"m{m}-{int(100 * (1 - k))}pct-{s}" for m, k, s in CASES])
def test_a_lost_motor_is_named_within_a_second(motor, mul, seed):
    texts = lost_motor_texts(motor, mul, seed)
    assert [t for _, t in texts] == [f"Potential Thrust Loss ({motor})"], texts     # that motor, once
    assert 0.0 < texts[0][0] - FAIL_S <= WITHIN_S, texts


def test_the_avr_build_names_it_as_the_host_does():
    """The real ELF, the same flight: the same word at the same simulated time."""
    assert lost_motor_texts(4, 0.0, 1, "avr") == lost_motor_texts(4, 0.0, 1, "inproc")
