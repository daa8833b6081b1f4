"""One ground station obeyed (firmware parameter SYSID_MYGCS, 255), flown through the SIL with a
second station (system id 66) on the same ground-side dongle, over seeds, in the realistic world
with the faults on (a 3% weak motor, an accelerometer bias, wind and turbulence, 1% of the radio's
bytes lost and 0.5% corrupted). On the mast (it climbs and lands, it cannot tip: in free flight
the paper's board tips within a second in this world, docs/firmware.md, the limits).

The second station tries, as a ground station resends: an unlock before the pilot's; the throttle
up (RC_CHANNELS_OVERRIDE 1900) in standby; MANUAL_CONTROL descend to every system at 20 Hz while
the craft holds its height; a forced lock in flight; PARAM_SET FS_GCS_TIMEOUT 60. Then the pilot's
station falls silent and the second one goes on sending its heartbeat: the failsafe still descends
FS_GCS_TIMEOUT (5 s) after the pilot's last frame, lands and locks. Timed in simulated time."""
from __future__ import annotations

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.generated import hexsil_mavlink as mavlink
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import GroundStations, ScriptedGcs
from tests.support.faulty import FAULTS

SEEDS = (1, 2, 3)
LOCKED = (1880,) * 6
TAKEOFF = (2 * 1608,) * 6
SAMPLE_S = 0.05

PILOT_UNLOCK = (1.5, 1.8, 2.1)          # resent, as a station resends an unanswered command
RC_FROM, RC_TO = 3.5, 6.5               # the other's throttle up, in standby
TAKEOFF_S, CLIMB_S = 7.0, 5.0           # the pilot's 7 key: about 5 m
MC_FROM, MC_TO = 15.0, 18.0             # the other's descend to every system, hovering
FORCE_AT = (18.5, 18.7, 18.9, 19.1, 19.3, 19.5)
PARAM_AT = (19.8, 20.0, 20.2, 20.4, 20.6, 20.8)
SILENT_S = 21.0                         # the pilot's station falls silent for good
END_S = 60.0                            # the descent from ~5-8 m (the estimate drifts with the faults) and the lock


def script() -> tuple[ScriptedGcs, ScriptedGcs, int]:
    pilot, other = ScriptedGcs(), ScriptedGcs(sysid=66)
    sent = 0
    for t in (0.2, 0.4, 0.6, 0.8, 1.0, 1.2):
        other.at(t, "send", K.arm_command(True))
        sent += 1
    for t in PILOT_UNLOCK:
        pilot.unlock(t)
    t = RC_FROM
    while t < RC_TO:
        other.at(t, "send", mavlink.MAVLink_rc_channels_override_message(1, 1, 1500, 1500, 1900, 1500, 0, 0, 0, 0))
        sent += 1
        t += 0.2
    pilot.hold({7}, TAKEOFF_S, CLIMB_S)
    t = MC_FROM
    while t < MC_TO:
        other.at(t, "send", K.manual_control({8}, target=0))
        sent += 1
        t += 0.05
    for t in FORCE_AT:
        other.at(t, "send", K.arm_command(False, force=True))
        sent += 1
    for t in PARAM_AT:
        other.at(t, "send", mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 60.0,
                                                              mavlink.MAV_PARAM_TYPE_REAL32))
        sent += 1
    pilot.silence(SILENT_S, END_S)
    return pilot, other, sent


def fly(seed: int) -> dict:
    pilot, other, sent = script()
    samples = []
    cfg = SimConfig.of(board="paper", backend="inproc", pacing=0.0, seed=seed, mount="mast", **FAULTS)
    with Sim(cfg, GroundStations(pilot, other)) as sim:
        while sim.t_ns < END_S * 1e9:
            sim.run(SAMPLE_S)
            tr = sim.plant.truth()
            samples.append(dict(t=sim.t_ns / 1e9, alt=tr.altitude, pulses=sim.last_reply.pulse_halfus,
                                on_ground=tr.on_ground, crashed=tr.crashed))
        hops = (sim.link.up.stats, sim.link.down.stats)
    states = [(t / 1e9, m) for t, m in pilot.messages if m.get_type() == "HEXSIL_STATE"]
    return dict(samples=samples, states=states, pilot=pilot, other=other, sent=sent, hops=hops)


@pytest.fixture(scope="module", params=SEEDS, ids=[f"seed{s}" for s in SEEDS])
def flight(request):
    return fly(request.param)


def alt_at(f: dict, t_s: float) -> float:
    return next(s["alt"] for s in f["samples"] if s["t"] >= t_s - 1e-9)


def test_the_faults_were_on(flight):
    up, down = flight["hops"]
    assert up.lost > 0 and down.lost > 0 and up.corrupted + down.corrupted > 0


def test_the_other_stations_unlock_and_throttle_are_not_obeyed(flight):
    s = flight["samples"]
    moved = next(x["t"] for x in s if x["pulses"] != LOCKED)
    assert moved >= PILOT_UNLOCK[0]                     # the ESC start's standby pulse: the pilot's unlock
    # standby through the other's throttle 1900: no takeoff pulse, still on the ground
    assert all(x["pulses"] != TAKEOFF and x["alt"] < 0.05 for x in s if x["t"] < TAKEOFF_S)
    assert all(m.phase == mavlink.HEXSIL_PHASE_STANDBY and m.keys == 0
               for t, m in flight["states"] if RC_FROM + 0.5 <= t < TAKEOFF_S)
    # its unlocks, and every other command it sent, answered DENIED to it; never anything else
    to_other = [m for _, m in flight["other"].messages if m.get_type() == "COMMAND_ACK" and m.target_system == 66]
    assert to_other and all(m.result == mavlink.MAV_RESULT_DENIED for m in to_other)
    assert {m.command for m in to_other} <= {mavlink.MAV_CMD_COMPONENT_ARM_DISARM}


def test_the_other_stations_descend_and_forced_lock_are_not_obeyed(flight):
    before, after = alt_at(flight, MC_FROM), alt_at(flight, MC_TO)
    assert before > 3.5                                  # hovering, about 5 m up
    # asked to descend at 1 m/s for 3 s (3 m): the height holds
    low = min(x["alt"] for x in flight["samples"] if MC_FROM <= x["t"] <= MC_TO)
    assert abs(after - before) < 0.5 and low > before - 0.5, (before, after, low)
    # the craft's own view: no key held, the vertical law holding its height (not descending)
    held = [m for t, m in flight["states"] if MC_FROM + 0.1 <= t <= MC_TO + 0.3]
    assert held and all(m.keys == 0 and m.vert_state == mavlink.HEXSIL_VERT_HOLD for m in held)
    # its forced locks: the motors ran on until the failsafe's touchdown
    flying = [x for x in flight["samples"] if FORCE_AT[0] <= x["t"] < SILENT_S + 5.0]
    assert all(min(x["pulses"]) > 2 * 1144 and not x["on_ground"] for x in flying)


def test_every_refused_frame_is_counted_and_the_parameter_kept(flight):
    last = flight["states"][-1][1]
    # some of its frames were lost on the air (1% of the bytes): counted are those that arrived
    assert flight["sent"] // 3 <= last.ignored_commands <= flight["sent"], (last.ignored_commands, flight["sent"])
    # FS_GCS_TIMEOUT still 5 s: any PARAM_VALUE that came back says so (the failsafe's time, below, too)
    kept = [m.param_value for _, m in flight["pilot"].messages
            if m.get_type() == "PARAM_VALUE" and m.param_id == "FS_GCS_TIMEOUT"]
    assert set(kept) <= {5.0}


def silence(flight: dict) -> tuple[list, float]:
    """The HEXSIL_STATEs from the pilot's silence on (their firmware time, s), and when the pilot's
    last frame reached the firmware: each state's time less its link_age_ms (the same for all)."""
    quiet = [(m.time_boot_ms / 1e3, m) for _, m in flight["states"] if m.time_boot_ms / 1e3 >= SILENT_S]
    last_rx = {round(t - m.link_age_ms / 1e3, 3) for t, m in quiet if m.link_age_ms < 65535}
    assert max(last_rx) - min(last_rx) <= 0.0015, last_rx          # one frame: the ms of the age rounds
    return quiet, min(last_rx)


def test_the_failsafe_comes_5_s_after_the_pilots_station_falls_silent(flight):
    quiet, last_rx = silence(flight)
    # the pilot's last frame reached the craft before its silence (lost bytes may make it an earlier
    # one: a heartbeat is lost or corrupted one time in four here), and no failsafe came before it
    assert SILENT_S - 5.0 < last_rx <= SILENT_S, last_rx
    assert all(m.failsafe == mavlink.HEXSIL_FAILSAFE_NONE for t, m in flight["states"] if t < SILENT_S)
    # DESCENDING exactly when that frame is FS_GCS_TIMEOUT (5 s) old, in every state the ground heard
    # (most of HEXSIL_STATE's 5 Hz are lost on this link), though the other's heartbeats kept coming
    # and its PARAM_SET of 60 s was refused
    for t, m in quiet:
        assert (m.failsafe != mavlink.HEXSIL_FAILSAFE_NONE) == (m.link_age_ms > 5000), (t, m.link_age_ms, m.failsafe)
    t_fs = next(t for t, m in quiet if m.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING)
    assert quiet[-1][1].rx_frames - quiet[0][1].rx_frames >= 10     # the other station's heartbeats arrived
    # descending from then on (the other's frames never end it), down, locked on the ground
    after = [m for t, m in quiet if t >= t_fs]
    reached = next(i for i, m in enumerate(after) if m.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED)
    assert all(m.failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING for m in after[:reached])
    end = after[-1]
    assert end.phase == mavlink.HEXSIL_PHASE_LOCKED and end.failsafe == mavlink.HEXSIL_FAILSAFE_LOCKED
    last = flight["samples"][-1]
    assert last["on_ground"] and not last["crashed"]


def test_a_scripted_station_sends_as_its_sysid():
    from hexsil.protocol.mav import Decoder
    for sysid in (255, 66):
        g = ScriptedGcs(sysid=sysid)
        g.unlock(0.0)
        assert {m.get_srcSystem() for m in Decoder().feed(g.poll(0))} == {sysid}
    with pytest.raises(ValueError, match="sysid = 256"):
        ScriptedGcs(sysid=256)
