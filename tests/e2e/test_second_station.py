"""A second ground station (system id 66) beside the pilot's (255), end to end: `hexsil sim` as a
process, the pilot on its pty, the second station both on the same pty (its frames on the pilot's
serial line, as through a router onto the one radio) and over the SIL's UDP endpoint. The craft
obeys SYSID_MYGCS (255) only: nothing the second station sends is obeyed, its frames are counted
(HEXSIL_STATE.ignored_commands), its COMMAND_LONGs answered DENIED to it, and its heartbeats do
not hold off the failsafe once the pilot's station falls silent. Over seeds, in the realistic
world (the default) on the mast: it climbs and holds a height, it cannot tip (docs/firmware.md,
the limits). Waits are in simulated time (the truth channel's clock)."""
from __future__ import annotations

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from tests.e2e.test_udp_endpoint import PACING, Ear, connect, sim_time, wait_until
from tests.support.sil_process import PAPER, PAPER_FREE, SilProcess, free_udp_port

OTHER = 66
ARM = mavlink.MAV_CMD_COMPONENT_ARM_DISARM
DENIED, ACCEPTED, IN_PROGRESS = mavlink.MAV_RESULT_DENIED, mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_IN_PROGRESS


def gcs_heartbeat_msg():
    return mavlink.MAVLink_heartbeat_message(6, 8, 0, 0, 4, 3)     # MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID


def acks(ear: Ear, to: int, since: int = 0) -> list[int]:
    return [m.result for m in ear.heard[since:] if m.get_type() == "COMMAND_ACK" and m.command == ARM
            and m.target_system == to]


@pytest.mark.parametrize("seed", (1, 2, 3))
def test_a_second_station_on_the_pty_and_over_udp_is_not_obeyed(tmp_path, seed):
    port = free_udp_port()
    udp = Ear(connect(f"udpin:127.0.0.1:{port}", sysid=OTHER))
    sil = SilProcess(tmp_path, *PAPER, "--backend", "process", "--udp-out", f"127.0.0.1:{port}", "--mount", "mast",
                     "--seed", str(seed), pacing=PACING)
    pilot = Ear(connect(str(sil.pty)))                                  # 255: the bound station
    on_pty = mavlink.MAVLink(pilot.c, srcSystem=OTHER, srcComponent=190)  # 66's frames on the same line
    ears = (pilot, udp)
    state = {"pilot_beats": True, "pilot_hb_sim": None}

    def beats():
        if state["pilot_beats"]:
            pilot.c.mav.send(gcs_heartbeat_msg())
            state["pilot_hb_sim"] = sim_time(sil)
        udp.c.mav.send(gcs_heartbeat_msg())                 # the second station's, over UDP and on the pty
        on_pty.send(gcs_heartbeat_msg())

    def run_for(seconds: float, every=None) -> None:
        t0 = sim_time(sil)

        def done():
            if every is not None:
                every()
            return sim_time(sil) - t0 >= seconds
        wait_until(sil, done, ears, sim_s=seconds + 5.0, beat=beats)

    def st():
        return pilot.last["HEXSIL_STATE"]

    sent = 0
    try:
        wait_until(sil, lambda: pilot.count["HEXSIL_STATE"] and udp.count["HEXSIL_STATE"], ears, first_contact=True,
                   beat=beats)
        # an unlock from 66, on the pty and over UDP: DENIED to it, twice; the craft stays locked
        n0 = len(pilot.heard)
        on_pty.send(K.arm_command(True))
        udp.c.mav.send(K.arm_command(True))
        sent += 2
        wait_until(sil, lambda: len(acks(pilot, OTHER, n0)) == 2, ears, sim_s=3.0, beat=beats)
        run_for(0.5)
        assert acks(pilot, OTHER, n0) == [DENIED, DENIED] and acks(pilot, 255, n0) == []
        assert st().phase == mavlink.HEXSIL_PHASE_LOCKED and not pilot.last["HEARTBEAT"].base_mode & 128
        # the pilot's unlock: IN_PROGRESS, then ACCEPTED when the level calibration has passed
        n1 = len(pilot.heard)
        pilot.c.mav.send(K.arm_command(True))
        wait_until(sil, lambda: ACCEPTED in acks(pilot, 255, n1), ears, sim_s=5.0, beat=beats)
        assert acks(pilot, 255, n1) == [IN_PROGRESS, ACCEPTED]
        wait_until(sil, lambda: st().phase == mavlink.HEXSIL_PHASE_STANDBY, ears, sim_s=3.0, beat=beats)
        # 66's throttle up (RC_CHANNELS_OVERRIDE 1900) in standby, over UDP: no takeoff
        for _ in range(5):
            udp.c.mav.send(mavlink.MAVLink_rc_channels_override_message(1, 1, 1500, 1500, 1900, 1500, 0, 0, 0, 0))
            sent += 1
            run_for(0.2)
        run_for(1.0)
        assert st().phase == mavlink.HEXSIL_PHASE_STANDBY and st().keys == 0
        assert -sil.poll_truth().z < 0.05
        # the pilot climbs (7 held, 1 m/s) about 3 m, then the height holds
        run_for(3.0, every=lambda: pilot.c.mav.send(K.manual_control({7})))
        run_for(2.0)
        assert st().phase == mavlink.HEXSIL_PHASE_FLYING
        h0 = -sil.poll_truth().z
        assert h0 > 2.0, h0
        # 66's descend to every system, on the pty, ~25 Hz for 2 s: the height holds
        n_mc = {"n": 0}

        def descend():
            on_pty.send(K.manual_control({8}, target=0))
            n_mc["n"] += 1
        run_for(2.0, every=descend)
        sent += n_mc["n"]
        run_for(0.3)
        h1 = -sil.poll_truth().z
        assert abs(h1 - h0) < 0.5, (h0, h1)                            # asked for 2 m down
        # 66's forced lock, over UDP: DENIED to it, and it flies on
        n2 = len(pilot.heard)
        udp.c.mav.send(K.arm_command(False, force=True))
        sent += 1
        wait_until(sil, lambda: acks(pilot, OTHER, n2), ears, sim_s=2.0, beat=beats)
        run_for(0.5)
        assert acks(pilot, OTHER, n2) == [DENIED]
        assert st().phase == mavlink.HEXSIL_PHASE_FLYING and pilot.last["HEARTBEAT"].base_mode & 128
        # 66's PARAM_SET FS_GCS_TIMEOUT 60, over UDP: the value it keeps comes back to it
        nu = len(udp.heard)
        udp.c.mav.send(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 60.0, mavlink.MAV_PARAM_TYPE_REAL32))
        sent += 1
        wait_until(sil, lambda: any(m.get_type() == "PARAM_VALUE" for m in udp.heard[nu:]), ears, sim_s=3.0,
                   beat=beats)
        assert [(m.param_id, m.param_value) for m in udp.heard[nu:] if m.get_type() == "PARAM_VALUE"] == \
            [("FS_GCS_TIMEOUT", 5.0)]
        run_for(0.5)
        assert st().ignored_commands == sent, (st().ignored_commands, sent)
        # the pilot's station falls silent; 66 goes on sending its heartbeat (5 Hz of wall time)
        state["pilot_beats"] = False
        last_hb = state["pilot_hb_sim"]
        frames0 = st().rx_frames
        wait_until(sil, lambda: st().failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING, ears, sim_s=10.0, beat=beats)
        t_fs = sim_time(sil)
        first = next(m for m in pilot.heard if m.get_type() == "HEXSIL_STATE" and m.failsafe == 1)
        assert 5000 <= first.link_age_ms <= 5300, first.link_age_ms      # FS_GCS_TIMEOUT, by the firmware's clock
        assert 5.0 <= t_fs - last_hb <= 5.6, t_fs - last_hb              # ...and by the truth channel's
        assert st().rx_frames - frames0 >= 10                           # 66's heartbeats arrived all along
        run_for(2.0)
        assert st().failsafe == mavlink.HEXSIL_FAILSAFE_DESCENDING      # 66's frames do not end it
    finally:
        udp.c.close()
        pilot.c.close()
        status, out = sil.stop()
    assert status == 0, out


def test_the_ground_station_flies_with_another_id_once_the_craft_is_bound_to_it(tmp_path):
    """docs/groundstation.md's way: the SIL started with SYSID_MYGCS 66 (`--params FILE`), the
    ground station with `sysid=66` (`hexsil gs --sysid 66`) unlocks it; a tool at the default 255
    (pymavlink over UDP) is refused, and its answer is not taken for the station's."""
    from hexsil.groundstation.config import GsConfig
    from hexsil.groundstation.link import RadioLink
    from tests.e2e.test_gs_udp import FIRST_CONTACT_S, wait_for
    params = tmp_path / "bound66.parm"
    params.write_text("SYSID_MYGCS 66\n")
    port = free_udp_port()
    udp = Ear(connect(f"udpin:127.0.0.1:{port}"))                        # 255: now a stranger
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--udp-out", f"127.0.0.1:{port}", "--params", str(params),
                     pacing=PACING, listen_truth=False)
    link = RadioLink(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, tlog=tmp_path / "g.tlog", sysid=OTHER))
    link.start()
    try:
        assert wait_for(lambda: not link.snapshot().link_lost and link.snapshot().phase == 0, FIRST_CONTACT_S)

        def heard() -> bool:                   # (udpin answers whom it has heard from)
            udp.pump()
            return udp.count["HEARTBEAT"] > 0
        assert wait_for(heard, 30)
        udp.c.mav.send(K.arm_command(True))

        def refused() -> bool:
            udp.pump()
            return acks(udp, 255) == [DENIED]
        assert wait_for(refused, 30), udp.heard[-5:]
        s = link.snapshot()
        assert s.phase == 0 and s.ack_seq == 0 and s.commands == ["COMMAND_ACK 400: DENIED (to station 255)"]
        link.arm(True)                                                   # 9, from the bound station
        assert wait_for(lambda: link.snapshot().last_ack == "COMMAND_ACK 400: ACCEPTED", 30), link.snapshot()
        s = link.snapshot()
        assert s.armed and s.ack_seq == 2 and s.commands[-1] == "COMMAND_ACK 400: ACCEPTED"
        udp.pump()
        assert acks(udp, OTHER) == [IN_PROGRESS, ACCEPTED]               # every listener hears them
        assert udp.last["HEXSIL_STATE"].ignored_commands == 1
    finally:
        link.stop()
        udp.c.close()
        status, out = sil.stop()
    assert status == 0, out
