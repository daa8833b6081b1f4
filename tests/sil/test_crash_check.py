"""The firmware's crash check (firmware/src/crash.h) against the plant's crashes (sil/plant/ground.py),
through the SIL: in the realistic world the paper's accelerometer-only board tips over in free
flight within seconds (docs/firmware.md, the limits) and falls; lying there past 45 degrees, the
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

    with Sim(SimConfig.of(backend=backend, pacing=0.0), g) as sim:       # the realistic world, seed 0
        sim.observers.append(watch)
        sim.run(15.0)
        st = g.last["HEXSIL_STATE"]
    assert seen["crashed_ns"] is not None and seen["cos_tilt"] < 0.707     # it fell, and lies past 45 deg
    # 400 reads past the tip (1 s) after the first at the crash, then the next PWM frame
    assert 1.0e9 <= seen["locked_ns"] - seen["crashed_ns"] <= 1.0e9 + 2 * 2.5e6
    assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.crash == mavlink.HEXSIL_CRASH_TIPPED
    assert st.crash_count == 1
