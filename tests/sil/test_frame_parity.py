"""The plus frame, flown alike by the host build and the real ELF: the golden traces fly the X
frame only, and the model's torque sums take a path of their own per frame mode on the AVR
(fix_dot6_ks: the generated matrices' constants, zero terms left out). On the lab seat in the
realistic world, with the tilt and yaw keys, the attitude model and the balance law run every
tick: the pulses and the plant's states must agree bit for bit."""
import pytest

from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

SIM_S, CHUNK_S = 12.0, 0.25


def _flight(backend: str, frame: str) -> tuple[list, list]:
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.05)                      # the takeoff pulse; on the seat it balances
    for k, key in enumerate((5, 3, 6, 4, 1, 2)):
        g.hold({key}, 4.0 + 1.2 * k, 0.8)
    states, pulses = [], []
    with Sim(SimConfig.of(board="paper", backend=backend, frame=frame, mount="seat", seed=3), g) as sim:
        for _ in range(round(SIM_S / CHUNK_S)):
            sim.run(CHUNK_S)
            states.append(sim.plant.state_vector().tobytes())
            pulses.append(sim.last_reply.pulse_halfus)
    return states, pulses


@pytest.mark.parametrize("frame", ["plus", "x"])
def test_the_host_and_the_avr_fly_each_frame_alike(frame):
    host_states, host_pulses = _flight("inproc", frame)
    avr_states, avr_pulses = _flight("avr", frame)
    assert len(set(tuple(p) for p in host_pulses)) > 20            # the law moved the motors
    for k, (a, b) in enumerate(zip(avr_states, host_states)):
        assert a == b, f"{frame}: the plant state differs at t = {(k + 1) * CHUNK_S:g} s"
    assert avr_pulses == host_pulses
