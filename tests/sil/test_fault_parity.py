"""Every SIM_* parameter, set mid-flight, flies the same flight through both SIL loops (the
compiled one and the Python one) on every backend, bit for bit: the plant state (its sensor's
too), the pulses and the telemetry. The parameters come from SimParams itself, so a new one is
covered as it is added; they are grouped by family (SIM_ENGINE_*, SIM_WIND_*, SIM_ACC1_*), one
family switched on after another in one short flight, and each family alone must change the
flight; so must each parameter alone (else it is not wired), with the one it acts through where
it needs one (NEEDS: SIM_WIND_TURB_TC acts only with SIM_WIND_TURB > 0, and so on)."""
from dataclasses import fields

import numpy as np
import pytest

from hexsil.sil.airframe import load_airframe
from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.backends import BACKENDS
from hexsil.sil.plant import gps, parts
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from tests.support.golden_trace import mask_measured
from tests.support.helpers import airborne

CHUNK_S = 0.25          # the flight is sampled (and parameters set) at these boundaries
FIRST_SET_S = 3.0       # after the takeoff (unlock 0.5 s, ascend 2.5 s): in the air
GAP_S = 0.5             # between one family and the next
SEED = 5


def non_default(name: str):
    """A value inside the parameter's range and away from its default: a tenth of the range."""
    f = next(f for f in fields(SimParams) if f.name == name)
    lo, hi = f.metadata["range"]
    v = f.default + 0.1 * (hi - lo)
    if v > hi:
        v = f.default - 0.1 * (hi - lo)
    if f.type in (int, "int"):
        v = max(int(round(v)), f.default + 1)
    return v


def board_of(name: str) -> str:
    """The board a parameter's part is on ("": every board; the SIL flights here fly the paper's)."""
    return next(f for f in fields(SimParams) if f.name == name).metadata["board"]


def families() -> dict[str, list[str]]:
    out: dict[str, list[str]] = {}
    for name in SimParams.names():
        if board_of(name):                 # a gyro-board part's: flown by the plant alone, below
            continue
        out.setdefault(name.split("_")[1], []).append(name)
    return out


FAMILIES = families()
END_S = FIRST_SET_S + GAP_S * len(FAMILIES) + CHUNK_S


def schedule(only: str | None = None) -> dict[float, list[str]]:
    """{time: NAME=VALUE pairs}: every family in turn, or just one (at its own time)."""
    out = {}
    for k, (family, names) in enumerate(sorted(FAMILIES.items())):
        if only in (None, family):
            out[round(FIRST_SET_S + GAP_S * k, 6)] = [f"{n}={non_default(n)}" for n in names]
    return out


def plant_state(plant) -> bytes:
    """The plant's whole state: the rigid body and the motors (state_vector) and the sensor's
    (filter, held axes, the ADC counts the firmware is handed: AUX), and the GPS's words the
    firmware is handed (its satellites and pDOP come from a parameter, not from AUX). A sensor
    fault the firmware's gates ignore still changes the latter."""
    words = np.zeros(13, dtype=np.int64)
    gps.sense(plant._AUX, plant._P, words)
    return plant.state_vector().tobytes() + plant._AUX.tobytes() + words.tobytes()


def flight(backend: str, fast: bool, sets: dict[float, list[str]]) -> dict:
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.05)
    down = []
    feed = g.feed
    g.feed = lambda data, t: (down.append(bytes(data)), feed(data, t))[1]
    states, pulses = [], []
    with Sim(SimConfig.of(board="paper", mount="free", backend=backend, fast=fast, seed=SEED, pacing=0.0), g) as sim:
        assert (sim._fast is not None) == fast                      # the loop asked for is the loop flown
        for k in range(round(END_S / CHUNK_S)):
            sim.run(CHUNK_S)
            t = round((k + 1) * CHUNK_S, 6)
            if t in sets:
                sim.plant.set_params(sim.plant.params.with_pairs(sets[t]))
            states.append(plant_state(sim.plant))
            pulses.append(sim.last_reply.pulse_halfus)
        exchanges = sim.exchanges
    return {"states": states, "pulses": pulses, "telemetry": b"".join(down), "exchanges": exchanges}


@pytest.fixture(scope="module")
def reference():
    return flight("inproc", True, schedule())


def test_every_parameter_is_in_a_family_and_set_away_from_its_default():
    named = [n for names in FAMILIES.values() for n in names] + [n for n in SimParams.names() if board_of(n)]
    assert sorted(named) == sorted(SimParams.names()) and len(FAMILIES) >= 3
    sp = SimParams().with_pairs([p for pairs in schedule().values() for p in pairs])   # in range, all of them
    for f in fields(SimParams):
        assert getattr(sp, f.name) != f.default or board_of(f.name), f.name


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("fast", [True, False], ids=["compiled-loop", "python-loop"])
def test_faults_fly_the_same_in_both_loops_on_every_backend(reference, backend, fast):
    got = flight(backend, fast, schedule())
    assert got["exchanges"] == reference["exchanges"] > 1000
    for k, (a, b) in enumerate(zip(got["states"], reference["states"])):
        assert a == b, f"the plant state differs at t = {(k + 1) * CHUNK_S:g} s"
    assert got["pulses"] == reference["pulses"]
    # the board's own measurements (HEXSIL_PM, SYS_STATUS.load) differ by board, by design
    assert mask_measured(got["telemetry"]) == mask_measured(reference["telemetry"]) and len(reference["telemetry"]) > 1000


@pytest.fixture(scope="module")
def calm():
    return flight("inproc", True, {})


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_each_family_changes_the_flight(calm, family):
    alone = flight("inproc", True, schedule(only=family))
    t_set = min(schedule(only=family))
    k = round(t_set / CHUNK_S)                                      # the sample when it was set
    assert alone["states"][:k] == calm["states"][:k]                 # the same flight until then...
    assert alone["states"][-1] != calm["states"][-1]                 # ...and another one after


# A parameter that acts only through another: it is checked with that one set in both flights
# (the one without it and the one with it), so what differs is the parameter alone.
NEEDS = {
    "SIM_ENGINE_FAIL": "SIM_ENGINE_MUL",     # failed motors at the default factor 1: as they were
    "SIM_ENGINE_MUL": "SIM_ENGINE_FAIL",     # a factor of no motor
    "SIM_WIND_DIR": "SIM_WIND_SPD",          # the direction of no wind
    "SIM_WIND_TURB_TC": "SIM_WIND_TURB",     # the correlation time of SIM_WIND_TURB's own turbulence (> 0)
}


def test_what_a_parameter_needs_is_a_parameter_and_needs_nothing_itself():
    assert set(NEEDS) <= set(SimParams.names()) and set(NEEDS.values()) <= set(SimParams.names())
    assert non_default("SIM_WIND_TURB") > 0 and non_default("SIM_ENGINE_FAIL") != 0


def plant_flight(pairs: list[str], board: str = "paper", lead_s: float = 0.5) -> tuple[bytes, bytes]:
    """The plant alone (no firmware: cheap), in the air at hover speeds in the realistic world:
    lead_s, then the pairs set, then 0.5 s more; its whole state at the set and at the end."""
    af = load_airframe()
    p = airborne(af, hover_rpm(af), seed=SEED, board=board)
    p.advance(lead_s)
    at_set = plant_state(p)
    p.set_params(SimParams().with_pairs(pairs))
    p.advance(0.5)
    return at_set, plant_state(p)


@pytest.mark.parametrize("name", SimParams.names())
def test_each_parameter_alone_changes_the_flight(name):
    """Set alone (with what it acts through, NEEDS, in both flights), away from its default."""
    need = NEEDS.get(name)
    base = [f"{need}={non_default(need)}"] if need else []
    board = board_of(name) or "paper"
    # a GPS parameter past the receiver's cold start: its satellites count only in a fix
    lead = parts.load_table().gps_cold_start_s + 1.0 if name.startswith("SIM_GPS") else 0.5
    set_ref, end_ref = plant_flight(base, board, lead)
    set_alone, end_alone = plant_flight(base + [f"{name}={non_default(name)}"], board, lead)
    assert set_alone == set_ref                                        # the same flight until the set...
    assert end_alone != end_ref, f"{name} = {non_default(name)} changed nothing"      # ...then not
