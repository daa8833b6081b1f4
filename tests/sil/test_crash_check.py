"""The firmware's crash check (firmware/src/crash.h) against the plant's crashes (sil/plant/ground.py),
through the SIL: in the realistic world the paper's accelerometer-only board tips over in free
flight within seconds (docs/firmware.md, the limits) and falls; lying there past 35 degrees, the
craft is locked (HEXSIL_STATE.crash 2, tipped over) a second after it hit the ground, and its
motors stop. Before the crash check they ran on for as long as the run lasted."""
from __future__ import annotations

import pytest

from hexsil.protocol.generated import hexsil_mavlink as mavlink
from hexsil.sil.backends import BACKENDS
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

LOCKED = (1880,) * 6
TAKEOFF = (2 * 1608,) * 6


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_craft_lying_where_it_fell_is_locked_a_second_later(backend):
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.15)
    seen = {"took_off": False, "crashed_ns": None, "locked_ns": None, "cos_tilt": None}

    def watch(sim):
        tr, pulses = sim.plant.truth(), sim.last_reply.pulse_halfus
        seen["took_off"] |= pulses == TAKEOFF
        if tr.crashed and seen["crashed_ns"] is None:
            seen["crashed_ns"] = sim.t_ns
            seen["cos_tilt"] = 1 - 2 * (tr.quaternion[1] ** 2 + tr.quaternion[2] ** 2)    # body z to the vertical
        if seen["crashed_ns"] is not None and seen["locked_ns"] is None and pulses == LOCKED:
            seen["locked_ns"] = sim.t_ns
        assert not (seen["took_off"] and pulses == LOCKED and not tr.crashed), "locked in the air"

    with Sim(SimConfig.of(board="paper", mount="free",
                          backend=backend, pacing=0.0), g) as sim:       # the realistic world, seed 0
        sim.observers.append(watch)
        sim.run(15.0)
        st = g.last["HEXSIL_STATE"]
    assert seen["crashed_ns"] is not None and seen["cos_tilt"] < 0.819     # it fell, and lies past 35 deg
    # 400 reads past the tip (1 s) after the first at the crash, then the next PWM frame
    assert 1.0e9 <= seen["locked_ns"] - seen["crashed_ns"] <= 1.0e9 + 2 * 2.5e6
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    assert st.crash_count == 1


@pytest.mark.parametrize("seed", (1, 2))
def test_a_fall_is_an_impact_and_the_motors_stop_on_it(seed):
    """Every motor fails at ~10 m (ideal world, level): the craft falls, hits the ground at ~14 m/s,
    lies where it fell (the plant's crash), and the accelerometer's spike through the gear's
    stroke locks the firmware the same instant (HEXSIL_STATE.crash 1, impact), not a second on."""
    from hexsil.sil.scenarios.scenario import Event
    from hexsil.sil.scenarios.vertical import TAKEOFF_S, UNLOCK_S, fly
    fail = 2.5 + 9.5 + 2.0
    events = [Event(UNLOCK_S, "unlock"), Event(TAKEOFF_S, "hold", keys=(7,), for_s=9.5),
              Event(fail, "param", params=("SIM_ENGINE_FAIL=63", "SIM_ENGINE_MUL=0.0"))]
    f = fly("fall", fail + 4.0, events, {"world": "ideal", "seed": seed})
    assert 9.0 < f.alt[f.at(fail)] < 12.0
    t_td, speed = f.first_touchdown()
    assert speed > 12.0
    after = [s for s in f.samples if s["t"] > t_td + 0.1]
    assert all(s["crashed"] == 1 for s in after)
    # locked within a telemetry period of the touchdown (HEXSIL_STATE at 5 Hz)
    locked = [s["t"] for s in f.samples if s["t"] >= t_td and s["phase"] == 0]
    assert locked and locked[0] - t_td <= 0.25
    st = f.samples[-1]
    assert st["crash"] == mavlink.HEXSIL_CRASH_IMPACT and max(st[f"rpm{i}"] for i in range(1, 7)) < 100
