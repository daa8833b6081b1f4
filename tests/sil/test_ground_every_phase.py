"""The ground, in every phase (issue 27; DESIGN.md: "a craft resting on the ground is seen as
landed in every phase"), on the paper's board through the real firmware and the plant:

- a hands-off hold that sinks unseen to the ground (the ideal world's unseen tilt) is seen as
  landed within 1 s of the contact, its motors go to idle and a lock is accepted; before issue 27
  it sat at 84% of hover, FLYING, for as long as it was let;
- a failsafe landing from 50 m on the mast (the realistic world) touches down once: no lift-off
  after the contact (before, seed 2 rose back to 9 m and its motors ran 52 s more);
- a turbulent hold with faults is never seen as landed in the air (what the longer ground time
  outside a descent is for);
- in the paper's vertical mode a landed craft stays down when 8 is released (its hover collective
  would lift it): nothing but the pilot's 7 lifts it.
Times are simulated; the truth is the plant's, the firmware's view its telemetry."""
from __future__ import annotations

import pytest

from hexsil.protocol.mav import mavlink
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

IDLE_RPM = 1500                 # FW_IDLE_RPM (firmware/config.toml)
FLYING = mavlink.HEXSIL_PHASE_FLYING
LOCKED = mavlink.HEXSIL_PHASE_LOCKED


def _state(g: ScriptedGcs):
    return g.last.get("HEXSIL_STATE")


# Seed 2 (since MAVLink acts a tick after its parse, issue 28's scheduler) drifts 3.5 km and meets
# the ground at 2.7 m/s after 285 s: an impact, the next test's
@pytest.mark.parametrize("seed", [0, 1, 3, 4, 5])
def test_a_hands_off_hold_that_sinks_is_seen_landed_and_can_be_locked(seed):
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 3.0, 7.0)                     # to ~8 m, then hands off
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", world="ideal", seed=seed), g) as sim:
        contact = None
        while contact is None:
            sim.run(0.05)
            tr = sim.truth_state()
            assert tr.t < 300, "it never came down (the unseen tilt sinks it: seeds 0-2 touch at 75-200 s)"
            if tr.touchdowns:
                contact = tr.t
                assert _state(g).phase == FLYING and not _state(g).landed
        landed_at = None
        while sim.truth_state().t < contact + 3.0:
            sim.run(0.05)
            st = _state(g)
            if landed_at is None and st.landed:
                landed_at = sim.truth_state().t
        tr = sim.truth_state()
        assert landed_at is not None and landed_at - contact <= 1.0, (contact, landed_at)
        assert tr.touchdowns == 1 and not tr.crashed and tr.on_ground
        assert max(tr.rpm) < IDLE_RPM + 50 and st.collective_rpm == IDLE_RPM   # idle, not 84% of hover
        g.lock(tr.t + 0.1)
        sim.run(1.0)
        ack = [m for _, m in g.messages if m.get_type() == "COMMAND_ACK" and m.command == 400][-1]
        assert ack.result == mavlink.MAV_RESULT_ACCEPTED and _state(g).phase == LOCKED
        assert max(sim.truth_state().rpm) < 100


def test_a_hands_off_sink_that_meets_the_ground_hard_is_stopped_by_the_crash_check():
    """Seed 2's sink ends in an impact (2.7 m/s after 285 s, past the crash check's 3 g): the
    motors stop at once, as ArduPilot's crash check disarms, and the craft is locked."""
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 3.0, 7.0)
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", world="ideal", seed=2), g) as sim:
        while not sim.truth_state().touchdowns:
            sim.run(0.05)
            assert sim.truth_state().t < 300, "it never came down"
        contact = sim.truth_state()
        sim.run(1.0)
        st, tr = _state(g), sim.truth_state()
        assert contact.worst_touchdown_speed > 2.0
        assert st.phase == LOCKED and st.crash == mavlink.HEXSIL_CRASH_IMPACT and st.crash_count == 1
        assert max(tr.rpm) < 100


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_a_failsafe_landing_from_50_m_on_the_mast_touches_down_once(seed):
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 3.0, 50.0)
    g.silence(55.0, 1000.0)                   # the station falls silent at ~50 m: the failsafe lands it
    with Sim(SimConfig.of(board="paper", backend="inproc", seed=seed, mount="mast"), g) as sim:
        sim.run(55.0)
        assert -sim.truth_state().position_ned[2] > 40.0        # the estimate's climb: 43-52 m
        first = None
        top_after = 0.0
        while sim.truth_state().t < (first or 300.0) + 5.0:
            sim.run(0.05)
            tr = sim.truth_state()
            assert tr.t < 300.0, "no touchdown in 245 s of failsafe"
            if first is None and tr.touchdowns:
                first = tr.t
            if first is not None:
                top_after = max(top_after, -tr.position_ned[2])
        assert tr.touchdowns == 1 and top_after < 0.01, (tr.touchdowns, top_after)    # one contact, no lift
        assert tr.first_touchdown_speed < 1.5 and not tr.crashed
        assert max(tr.rpm) < 100                                 # the failsafe locked it once down
        st = _state(g)
        assert st.phase == LOCKED and st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_turbulent_hold_with_faults_is_never_landed_in_the_air(seed):
    """On the mast (the realistic world's free craft tips: docs/firmware.md), wind 5 m/s with
    2 m/s turbulence, motor 2 at 95%: a 60 s hands-off hold at ~10 m, then 8 held 3 s (a descent:
    the touchdown judged after 300 ms) and released. Never landed while the truth is airborne."""
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 3.0, 10.0)
    g.hold({8}, 75.0, 3.0)
    params = SimParams(SIM_WIND_SPD=5.0, SIM_WIND_TURB=2.0, SIM_ENGINE_FAIL=2, SIM_ENGINE_MUL=0.95)
    with Sim(SimConfig.of(board="paper", backend="inproc", seed=seed, mount="mast", params=params), g) as sim:
        sim.run(14.0)
        airborne_checked = 0
        while sim.truth_state().t < 85.0:
            sim.run(0.05)
            tr, st = sim.truth_state(), _state(g)
            if -tr.position_ned[2] > 0.5:
                assert not st.landed and st.phase == FLYING, (tr.t, -tr.position_ned[2])
                airborne_checked += 1
        assert airborne_checked > 1300                           # in the air for nearly all of the 71 s
        assert sim.truth_state().touchdowns == 0


def _pilot(g: ScriptedGcs, sim: Sim, seconds: float, want_vz: float) -> None:
    """A pilot on the paper's open-loop collective: 7 or 8 a tenth of a second at a time, for a
    climb rate (up positive) near want_vz."""
    for _ in range(round(seconds / 0.1)):
        vz = -sim.truth_state().velocity_ned[2]
        if abs(vz - want_vz) > 0.1:
            g.hold({7} if vz < want_vz else {8}, sim.truth_state().t, 0.1)
        sim.run(0.1)


def test_in_the_paper_mode_a_landed_craft_stays_down_until_7():
    """The paper's open-loop collective (hover +-300 rpm): flown up and down by a pilot, 8 held on
    the ground until the touchdown is seen; released, the hover collective would lift it again."""
    g = ScriptedGcs()
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", world="ideal", vert_mode="paper"), g) as sim:
        sim.run(3.0)
        _pilot(g, sim, 4.0, 0.5)
        assert -sim.truth_state().position_ned[2] > 1.0
        while -sim.truth_state().position_ned[2] > 0.3:
            _pilot(g, sim, 0.1, -0.5)
            assert sim.truth_state().t < 60.0
        g.hold({8}, sim.truth_state().t, 2.0)   # the last 30 cm on 8, held on the ground a while
        sim.run(2.2)
        assert _state(g).landed and sim.truth_state().touchdowns == 1 and not sim.truth_state().crashed
        sim.run(5.0)                          # 8 released
        tr = sim.truth_state()
        assert tr.on_ground and tr.touchdowns == 1 and max(tr.rpm) < IDLE_RPM + 50
        assert _state(g).landed and _state(g).phase == FLYING
        g.hold({7}, tr.t + 0.1, 1.0)          # the pilot climbs: it lifts
        sim.run(1.5)
        assert -sim.truth_state().position_ned[2] > 0.1 and not _state(g).landed
