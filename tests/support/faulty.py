"""A flight through the SIL in an imperfect world, recorded exchange by exchange: the faults
the firmware tests fly with (m1 3% weak, an accelerometer bias, wind and turbulence, 1% of the
radio's bytes lost and 0.5% corrupted)."""
from __future__ import annotations

from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.runner import Sim, SimConfig

FAULTS = dict(params=SimParams(SIM_ENGINE_FAIL=1, SIM_ENGINE_MUL=0.97, SIM_ACC1_BIAS_X=0.2, SIM_WIND_SPD=3.0,
                               SIM_WIND_TURB=1.0),
              loss=0.01, corrupt=0.005)


def record_flight(gcs, seconds: float, **settings) -> dict:
    """Fly `gcs`'s script for `seconds` with the faults on (and `settings`, SimConfig.of's flat
    names; the paper's board in free flight unless they say, as these tests were written): every
    exchange's pulses and bytes and whether the craft lay crashed then (the plant's truth), the
    link's hop statistics, the final plant state."""
    out = {"pwm": [], "tx": [], "crashed": []}

    def watch(sim):
        out["pwm"].append(sim.last_reply.pulse_halfus)
        out["tx"].append(sim.last_reply.tx)
        out["crashed"].append(sim.plant.truth().crashed)
    with Sim(SimConfig.of(**{"pacing": 0.0, "board": "paper", "mount": "free", **FAULTS, **settings}), gcs) as sim:
        sim.observers.append(watch)
        sim.run(seconds)
        out["plant"] = sim.plant.state_vector().copy()
        out["hops"] = (sim.link.up.stats, sim.link.down.stats)
    return out
