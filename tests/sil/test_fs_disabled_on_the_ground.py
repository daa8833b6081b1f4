"""FS_GCS_ENABLE 0 does nothing in the air, but motors spinning on the ground are locked whatever
its value (firmware/src/failsafe.h): a craft flown up, landed with 8 (seen landed, idling, the
phase still flying) and then left by its station is locked within FS_GCS_TIMEOUT. Over seeds in
the realistic world with faults on (a weak motor, wind and turbulence, a lossy, corrupting link),
on the mast (where the paper's board flies up and down), on the seat, and in the ideal world
free; the firmware's view is its telemetry, in simulated time."""
import pytest

from hexsil.protocol.mav import mavlink
from hexsil.sil.link.xbee import LinkConfig
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

TIMEOUT_S = 5.0                 # FS_GCS_TIMEOUT's default
# as tests/sil/test_failsafe_in_the_air.py: motor 4 at 90% thrust, wind and turbulence, a lossy link
FAULTS = SimParams(SIM_ENGINE_FAIL=4, SIM_ENGINE_MUL=0.9, SIM_WIND_SPD=4.0, SIM_WIND_DIR=30.0, SIM_WIND_TURB=1.0)
LINK = LinkConfig(loss=0.002, corrupt=0.002)
CASES = [("realistic", "mast", s, True) for s in (1, 2, 3)] + [("realistic", "seat", 1, False),
         ("ideal", None, 1, False), ("ideal", None, 2, False)]


@pytest.mark.parametrize("world,mount,seed,faults", CASES)
def test_a_landed_craft_left_by_its_station_is_locked_with_the_failsafe_disabled(world, mount, seed, faults):
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 2.0)                     # up (on the seat: the takeoff, then the hover)
    g.hold({8}, 6.0, 14.0)                    # down, held until the touchdown is seen
    kw = {"params": FAULTS, "link": LINK} if faults else {}
    cfg = SimConfig.of(board="paper", mount=mount or "free", backend="inproc", world=world, seed=seed,
                       fw_params={"FS_GCS_ENABLE": 0}, **kw)
    with Sim(cfg, g) as sim:
        while True:
            sim.run(0.05)
            st = g.last.get("HEXSIL_STATE")
            assert sim.t_ns < 20e9, "never seen landed"
            if st is not None and st.landed and st.phase == mavlink.HEXSIL_PHASE_FLYING and sim.t_ns > 6.5e9:
                break
        landed_s = sim.t_ns / 1e9
        g.silence(landed_s, 1000.0)           # the station falls silent, the craft on the ground
        sim.run(TIMEOUT_S + 1.0)
        st = g.last["HEXSIL_STATE"]
        assert st.phase == mavlink.HEXSIL_PHASE_LOCKED and st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
        assert max(sim.truth_state().rpm) < 100     # the motors have stopped
