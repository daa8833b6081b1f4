"""The link-loss failsafe never stops the motors in the air (docs/firmware.md, the failsafe: no
timer; DESCENDING -> LOCKED only on touchdown or a crash), flown through the firmware in the SIL.

Here the accelerometer is the plant's (the ADXL335 on the rigid body, with its noise, the
drawn craft's offsets and whatever wind and a weak motor do), so the touchdown check that
decides the lock compares the firmware's thrust model with what the craft really feels. In
tests/support/fw_harness.py the counts are made from the firmware's own pulses through that
same model, so there the check cannot trip in the air by construction. What "in the air" means
is the truth's: not on the ground, by the plant.

On the mast (sil/plant: a vertical stand on which the craft climbs, descends and lands but
cannot tilt) in the realistic world: the paper's accelerometer-only board cannot hold free
flight level there for more than about a second, and a craft that tips is stopped by the crash
check (a lock the failsafe allows), which is not what this is about."""
from __future__ import annotations

import numpy as np
import pytest

from hexsil.protocol.mav import mavlink
from hexsil.sil.link.xbee import LinkConfig
from hexsil.sil.plant.simparams import SimParams
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

SEEDS = (1, 2, 3)
# faults on: motor 3 at 90% thrust, a 4 m/s wind with 1 m/s of turbulence, a lossy, corrupting link
FAULTS = SimParams(SIM_ENGINE_FAIL=4, SIM_ENGINE_MUL=0.9, SIM_WIND_SPD=4.0, SIM_WIND_DIR=30.0, SIM_WIND_TURB=1.0)
LINK = LinkConfig(loss=0.002, corrupt=0.002)
TAKEOFF_S, CLIMB_S = 2.5, 9.5        # 7 held: ~10 m up at 1 m/s
SILENT_S = 15.0                      # the ground station falls silent; the failsafe starts FS_GCS_TIMEOUT (5 s) later
MAX_S = 90.0                         # 10 m at the slowest descent asked (0.4 m/s) is 25 s
IDLE_US = 1144.0                     # the ESC's standby pulse (airframe [esc] curve: 1500 rpm; 0 at 1100):
                                     # a motor at or under it is stopped or idling, no flight


def fly(seed: int):
    """The flight at every firmware exchange (time s, lowest pulse us, airborne, altitude m) and
    the HEXSIL_STATE telemetry (time s, message) that reached the silent ground station."""
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, TAKEOFF_S, CLIMB_S)
    g.silence(SILENT_S, MAX_S)
    cfg = SimConfig.of(board="paper", backend="inproc", seed=seed, mount="mast", params=FAULTS, link=LINK)
    assert cfg.plant.world == "realistic"
    rows = []
    with Sim(cfg, g) as sim:
        def record(s):
            tr = s.plant.truth()
            rows.append((s.plant.time_ns / 1e9, min(s.last_reply.pulse_halfus) / 2.0, not tr.on_ground,
                         -tr.position_ned[2]))
        sim.observers.append(record)                   # every exchange: no stop between samples goes unseen
        while sim.t_ns < MAX_S * 1e9:
            sim.run(1.0)
            st = g.last.get("HEXSIL_STATE")
            if st is not None and st.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED and sim.t_ns > (SILENT_S + 5) * 1e9:
                sim.run(1.0)                           # a second more: locked for good, on the ground
                break
        states = [(t / 1e9, m) for t, m in g.messages if m.get_type() == "HEXSIL_STATE"]
    t, pulse, air, alt = (np.array(c, dtype=float) for c in zip(*rows))
    return t, pulse, air.astype(bool), alt, states


@pytest.mark.parametrize("seed", SEEDS)
def test_the_failsafe_never_stops_the_motors_in_the_air(seed):
    """In the realistic world with faults on, per seed: from ~10 m the failsafe descends in the
    air to a touchdown, every motor running at every exchange while airborne, and locks on
    the ground soon after it."""
    t, pulse, air, alt, states = fly(seed)
    # never, over the whole flight: airborne means every motor above idle
    low = air & (pulse <= IDLE_US)
    assert not low.any(), f"a motor at {pulse[low][0]:.1f} us at {alt[low][0]:.2f} m, t={t[low][0]:.4f} s"

    # the failsafe did descend, from well up: its first report, then the craft at that moment
    fs = [(ts, m) for ts, m in states if m.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING]
    assert fs, "no failsafe descent reported"
    began = fs[0][0]
    i0 = int(np.searchsorted(t, began))
    assert air[i0] and alt[i0] > 8.0, f"the failsafe began at {alt[i0]:.2f} m"
    # in the air all the way down, to the first touchdown, a long descent
    down = np.flatnonzero(~air[i0:])
    assert down.size, "never touched down"
    i_td = i0 + int(down[0])
    t_td = t[i_td]
    assert t_td - began > 10.0
    # and the firmware reported the descent, flying, through all of it (no lock, no exit)
    during = [m for ts, m in states if began <= ts < t_td]
    assert during and all(m.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING and m.phase == mavlink.HEXSIL_PHASE_FLYING
                          for m in during)
    # on the ground the touchdown check saw it (the real accelerometer) and the failsafe locked
    stopped = np.flatnonzero((pulse <= IDLE_US) & (t > began))
    assert stopped.size and t_td <= t[stopped[0]] < t_td + 3.0, "locked only after touching down, soon after"
    end = states[-1][1]
    assert end.phase == mavlink.HEXSIL_PHASE_LOCKED and end.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
    assert end.crash == 0 and not air[-1]
