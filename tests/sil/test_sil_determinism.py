"""The same scenario and seed: the same flight, bit for bit, across runs, pacings and backends."""
import numpy as np
import pytest

from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.airframe import load_airframe
from hexsil.sil.plant import Plant
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.link.xbee import LinkConfig

# noise, turbulence and a lossy, corrupting link: everything random is seeded
NOISY = dict(board="paper", mount="free", seed=7, params=SimParams(SIM_WIND_SPD=2.0, SIM_WIND_TURB=0.5),
             link=LinkConfig(loss=0.002, corrupt=0.002))


def script() -> ScriptedGcs:
    """The keys every flight here flies: unlock, take off, a pitch and roll, a yaw."""
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.05)
    g.hold({5, 4}, 4.0, 0.8)
    g.hold({2}, 5.0, 0.5)
    return g


def flight(backend: str, pacing: float, seed: int = NOISY["seed"],
           draws: list | None = None) -> tuple[list[bytes], list[tuple]]:
    """The state every 0.5 s for 7 s, and every reply's pulses and bytes; `draws` gets the
    craft the realistic world drew for the seed."""
    states, pulses = [], []
    with Sim(SimConfig.of(backend=backend, pacing=pacing, **{**NOISY, "seed": seed}), script()) as sim:
        if draws is not None:
            draws.append(sim.plant.world_draw)
        sim.observers.append(lambda s: pulses.append((s.last_reply.pulse_halfus, s.last_reply.tx)))  # + telemetry
        for _ in range(14):
            sim.run(0.5)
            states.append(sim.plant.state_vector().tobytes())
    return states, pulses


@pytest.fixture(scope="module")
def reference():
    return flight("process", 0.0)


def test_two_runs_are_bit_identical(reference):
    assert flight("process", 0.0) == reference
    states, pulses = reference
    assert len(set(pulses)) > 50                      # it really flew: many different outputs
    assert max(-np.frombuffer(s)[2] for s in states) > 0.5       # and climbed (the realistic world tips it later)


def test_pacing_does_not_change_the_flight(reference):
    assert flight("process", 20.0) == reference       # 7 s simulated in ~0.35 s of wall time


def test_both_backends_fly_the_same(reference):
    assert flight("inproc", 0.0) == reference


def test_another_seed_flies_differently(reference):
    """Only the seed changes (the same keys, backend and pacing as the reference), so a seed that
    did nothing would fly the reference bit for bit. It must reach both of its streams: the craft
    the realistic world draws, and the kernel's (turbulence moves the grounded craft by
    micrometres: the state differs at 0.5 s, before the motors run); and then the flight itself
    must differ, by more than rounding."""
    draws = []
    states, pulses = flight("process", 0.0, seed=8, draws=draws)
    ref_states, ref_pulses = reference
    assert len(states) == len(ref_states) == 14
    assert all(a != b for a, b in zip(states, ref_states)), "a state the seed did not change"
    assert pulses != ref_pulses and len(pulses) == len(ref_pulses)
    alt = [-np.frombuffer(s)[2] for s in states]
    ref_alt = [-np.frombuffer(s)[2] for s in ref_states]
    assert max(abs(a - b) for a, b in zip(alt, ref_alt)) > 0.05          # m: another flight, not noise
    ref_draw = Plant(load_airframe(), SimConfig.of(**NOISY).plant).world_draw      # the reference's craft
    assert draws[0].thrust_factor != ref_draw.thrust_factor                 # another craft


def _final_state(backend: str, fast: bool, transport: str = "shm") -> bytes:
    g = script()
    cfg = SimConfig.of(backend=backend, fast=fast, **NOISY)
    with Sim(cfg, g) as sim:
        if backend == "process" and transport == "pipe":
            from hexsil.sil.backends import FirmwareProcess, build_host
            sim.fw.close()
            sim.fw = FirmwareProcess(build_host(), transport="pipe")
            sim._fast = None
        sim.run(7.0)
        assert g.last["HEXSIL_STATE"].phase == 4
        return sim.plant.state_vector().tobytes()


def test_the_compiled_loop_flies_what_the_python_loop_flies(reference):
    want = reference[0][13]                               # the state at 7.0 s
    assert _final_state("inproc", fast=True) == want
    assert _final_state("process", fast=True) == want     # through the shared-memory mailbox
    assert _final_state("process", fast=False, transport="pipe") == want


def test_a_restarted_in_process_firmware_sends_what_a_fresh_one_sends(reference):
    """The library's second start is a cold boot too: the MAVLink send sequence included
    (telemetry.c's copy of the channel status once carried over, shifting every byte after)."""
    first = flight("inproc", 0.0)
    assert flight("inproc", 0.0) == first == reference
