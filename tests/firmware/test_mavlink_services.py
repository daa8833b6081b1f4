"""What ArduPilot users' tools expect of the link, through the firmware on every board: honest
modes in HEARTBEAT, STATUSTEXT on events, VFR_HUD, AUTOPILOT_VERSION, the motor test refused,
RC_CHANNELS_OVERRIDE onto the keys (never an unlock), SET_MESSAGE_INTERVAL, and the frames of
messages outside the dialect counted apart from errors."""
import random
import subprocess

import pytest
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as apm

from hexsil.protocol.mav import mavlink
from hexsil.sil.airframe import load_airframe
from tests.support.fw_harness import Harness, in_flight, level_seat

TOP = __import__("pathlib").Path(__file__).resolve().parents[2]
TOP_RPM = load_airframe("paper_table1").motor.max_rpm
ACCEPTED, DENIED, UNSUPPORTED = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_DENIED, mavlink.MAV_RESULT_UNSUPPORTED


def texts(h: Harness, since_us: int = 0) -> list[str]:
    return [m.text for m in h.messages("STATUSTEXT", since_us)]


def command(h: Harness, cmd: int, *p: float) -> None:
    p = (list(p) + [0.0] * 7)[:7]
    h.send(mavlink.MAVLink_command_long_message(1, 1, cmd, 0, *p))


def acks(h: Harness, cmd: int, since_us: int = 0) -> list[int]:
    return [a.result for a in h.messages("COMMAND_ACK", since_us) if a.command == cmd]


def mode_name(hb) -> str:
    return mavutil.mode_string_v10(hb)


@pytest.mark.parametrize("vert_mode, mode, name", [("rate", 2, "ALT_HOLD"), ("paper", 0, "STABILIZE")])
def test_the_heartbeat_says_the_mode_arducopter_would(fw_binary, vert_mode, mode, name):
    h = Harness(fw_binary, vert_mode=vert_mode)
    try:
        h.idle(2.2)
        hb = h.last("HEARTBEAT")
        assert hb.type == mavlink.MAV_TYPE_HEXAROTOR and hb.custom_mode == mode and mode_name(hb) == name
        assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_LOCKED    # the phase is apart
    finally:
        assert h.close() == 0


def test_a_craft_held_on_the_seat_flies_stabilize_in_rate_mode(fw_binary):
    """vert_mode rate, but held (the seat): the paper's collective flies (app.c), and the mode says so."""
    h = Harness(fw_binary, vert_mode="rate", adc=level_seat)
    try:
        h.fly()
        h.idle(1.5)
        assert h.last("HEXSIL_STATE").held == 1 and h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
        assert mode_name(h.last("HEARTBEAT")) == "STABILIZE"
    finally:
        assert h.close() == 0


def test_statustext_tells_unlock_refusals_lock_and_the_failsafe(harness):
    h = harness
    h.idle(0.3)
    h.send(__import__("hexsil.protocol.keys", fromlist=["K"]).manual_control({7}))   # ascend held
    h.unlock()
    h.idle(1.0)
    assert acks(h, 400) == [DENIED] and texts(h) == ["Unlock refused: ascend"]
    t0 = h.t_us
    h.fly()
    assert texts(h, t0) == ["Unlocked: calibrating", "Calibrated: standby"]
    assert {m.severity for m in h.messages("STATUSTEXT", t0)} == {mavlink.MAV_SEVERITY_NOTICE, mavlink.MAV_SEVERITY_INFO}
    t1 = h.t_us
    h.unlock(False)                                      # in flight: refused
    h.idle(1.0)
    assert texts(h, t1) == ["Lock refused: flying"]
    t2 = h.t_us
    command(h, 400, 0, 21196)                            # forced
    h.idle(1.0)
    assert texts(h, t2) == ["Locked in flight"]
    t3 = h.t_us
    h.fly()
    h.run(6.0)                                           # silence: the link-loss failsafe
    assert texts(h, t3)[-1] == "Failsafe: landing"
    assert h.messages("STATUSTEXT", t3)[-1].severity == mavlink.MAV_SEVERITY_CRITICAL


def test_statustext_tells_a_refused_level_calibration_and_a_crash(fw_binary):
    tilted = {"on": True}

    def adc(h):
        x, y, z = in_flight(h)
        if tilted["on"]:
            return (x + 80, y, z)                        # 0.78 g on x: past the level limit
        return (x, y, 0) if h.t_us > crash_at["us"] else (x, y, z)   # z at the rail: an impact
    crash_at = {"us": 10 ** 12}
    h = Harness(fw_binary, adc=adc)
    try:
        h.idle(0.3)
        h.unlock()
        h.idle(2.0)
        assert texts(h) == ["Unlocked: calibrating", "Unlock refused: not level"]
        assert h.last("HEXSIL_STATE").level_refusals == 1
        tilted["on"] = False
        t0 = h.t_us
        h.fly()
        h.idle(1.0)
        crash_at["us"] = h.t_us
        h.idle(1.0)
        assert texts(h, t0) == ["Unlocked: calibrating", "Calibrated: standby", "Crash: impact"]
        assert h.last("HEXSIL_STATE").crash == mavlink.HEXSIL_CRASH_IMPACT
    finally:
        assert h.close() == 0


def test_the_motor_test_is_refused_in_flight_and_not_built_on_the_ground(harness):
    h = harness
    h.idle(0.3)
    command(h, mavlink.MAV_CMD_DO_MOTOR_TEST, 1, mavlink.MOTOR_TEST_THROTTLE_PERCENT, 50, 2)
    h.idle(0.5)
    assert acks(h, mavlink.MAV_CMD_DO_MOTOR_TEST) == [UNSUPPORTED] and texts(h) == ["Motor test: none"]
    assert all(p == (1880,) * 6 for _, p in h.pulses)    # locked: 940 us, nothing spun
    h.fly()
    flying = h.pulse_us()
    t0 = h.t_us
    command(h, mavlink.MAV_CMD_DO_MOTOR_TEST, 1, mavlink.MOTOR_TEST_THROTTLE_PERCENT, 100, 5)
    h.idle(0.5)
    assert acks(h, mavlink.MAV_CMD_DO_MOTOR_TEST, t0) == [DENIED] and texts(h, t0) == ["Motor test refused"]
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
    assert max(h.pulse_us()) < 1608 and abs(sum(h.pulse_us()) - sum(flying)) < 60   # still the flight's


def test_vfr_hud_carries_the_estimates_and_autopilot_version_the_build(harness):
    h = harness
    h.fly()
    h.hold({7}, 1.0)
    h.idle(0.3)
    # each VFR_HUD against the HEXSIL_STATE just before and just after it (2 Hz and 5 Hz)
    states = [r for r in h.rx if r.msg.get_type() == "HEXSIL_STATE"]
    huds = [r for r in h.rx if r.msg.get_type() == "VFR_HUD" and states[0].t_us < r.t_us < states[-1].t_us]
    assert len(huds) >= 4
    for r in huds:
        v = r.msg
        a = max((s for s in states if s.t_us <= r.t_us), key=lambda s: s.t_us).msg
        b = min((s for s in states if s.t_us > r.t_us), key=lambda s: s.t_us).msg
        assert v.airspeed == 0 and v.groundspeed == 0 and 0 <= v.heading < 360
        lo, hi = sorted((a.climb_est_cms / 100, b.climb_est_cms / 100))
        assert lo - 0.011 <= v.climb <= hi + 0.011
        lo, hi = sorted((a.height_est_dm / 10, b.height_est_dm / 10))
        assert lo - 0.11 <= v.alt <= hi + 0.11
        lo, hi = sorted((a.collective_rpm, b.collective_rpm))
        assert lo * 100 / TOP_RPM - 1 <= v.throttle <= hi * 100 / TOP_RPM + 1   # percent of the top speed
    assert max(r.msg.climb for r in huds) > 0.3                                  # it did climb
    t0 = h.t_us
    command(h, mavlink.MAV_CMD_REQUEST_MESSAGE, mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION)
    command(h, mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES, 1)
    h.idle(1.0)
    assert acks(h, mavlink.MAV_CMD_REQUEST_MESSAGE, t0) == [ACCEPTED]
    assert acks(h, mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES, t0) == [ACCEPTED]
    av = h.messages("AUTOPILOT_VERSION", t0)
    assert av
    # the commit the firmware was built from (make's stamp: HEAD at build time), a commit of this repository
    built = bytes(av[0].flight_custom_version).rstrip(b"\0").decode()
    assert built == (TOP / "firmware" / "build" / "build_hash").read_text().strip()
    assert len(built) == 8 and subprocess.run(["git", "cat-file", "-e", f"{built}^{{commit}}"], cwd=TOP).returncode == 0
    assert bytes(av[0].os_custom_version).rstrip(b"\0").decode() in ("HOST", "AT90C128")
    assert av[0].capabilities & mavlink.MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT
    assert av[0].flight_sw_version == 0x00010000      # pyproject's 0.1.0


def rc(h: Harness, ch3: int, ch1: int = 1500, target: int = 1) -> None:
    h.send(mavlink.MAVLink_rc_channels_override_message(target, 1, ch1, 1500, ch3, 1500, 0, 0, 0, 0))


def test_rc_override_throttle_up_takes_off_and_climbs_like_key_7(harness):
    """MAVProxy's `rc 3 1900` resends every second; RC_OVERRIDE_TIME (3 s) holds it between."""
    h = harness
    h.idle(0.3)
    h.unlock()
    h.idle(1.8)
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_STANDBY
    seen = []
    for _ in range(4):
        rc(h, 1900)
        for _ in range(10):
            h.run(0.1)
            seen.append(h.last("HEXSIL_STATE").keys)
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_FLYING
    assert all(k == 1 << 6 for k in seen[5:])            # key 7, held across the 1 s gaps
    rc(h, 1500)                                          # centred: hold
    h.run(0.5)
    assert h.last("HEXSIL_STATE").keys == 0
    rc(h, 1500, ch1=1100)                                # roll stick left: key 3
    h.run(0.5)
    assert h.last("HEXSIL_STATE").keys == 1 << 2
    h.run(3.5)                                           # no override for RC_OVERRIDE_TIME: released
    assert h.last("HEXSIL_STATE").keys == 0


def test_rc_override_never_unlocks(harness):
    """Random overrides (any channels, any target) on a locked craft: it stays locked."""
    h = harness
    rng = random.Random(16)
    for _ in range(300):
        chans = [rng.choice([0, 65535, rng.randrange(800, 2200)]) for _ in range(8)]
        h.send(mavlink.MAVLink_rc_channels_override_message(rng.choice([0, 1, 2]), rng.randrange(256), *chans))
        h.run(0.02)
    h.idle(0.5)
    assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_LOCKED
    assert all(p == (1880,) * 6 for _, p in h.pulses)
    rc(h, 1900)                                          # and throttle up refuses the unlock, as key 7 does
    h.unlock()
    h.idle(0.5)
    assert acks(h, 400) == [DENIED]


def rate(h: Harness, kind: str, seconds: float) -> float:
    t0 = h.t_us
    h.idle(seconds)
    return len(h.messages(kind, t0)) / seconds


def test_set_message_interval_slows_or_stops_a_message_never_the_heartbeat(harness):
    h = harness
    h.idle(0.5)
    assert rate(h, "ATTITUDE", 3.0) == pytest.approx(10.0, rel=0.1)
    command(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_ATTITUDE, 500000)
    h.idle(0.5)
    assert rate(h, "ATTITUDE", 4.0) == pytest.approx(2.0, rel=0.15)
    command(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_ATTITUDE, 1000)   # faster than fits: the fit
    h.idle(0.5)
    assert rate(h, "ATTITUDE", 3.0) == pytest.approx(10.0, rel=0.1)
    command(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_VFR_HUD, -1)        # off
    h.idle(0.5)
    assert rate(h, "VFR_HUD", 2.0) == 0
    command(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_HEARTBEAT, -1)
    command(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, 148, 100000)                               # not periodic here
    h.idle(1.0)
    assert acks(h, mavlink.MAV_CMD_SET_MESSAGE_INTERVAL) == [ACCEPTED, ACCEPTED, ACCEPTED, DENIED, UNSUPPORTED]
    assert rate(h, "HEARTBEAT", 3.0) == pytest.approx(1.0, abs=0.34)


def test_tools_requests_are_known_and_unknown_frames_counted_apart(fw_binary):
    """MAVProxy's start-up traffic: answered or taken; what is not in the dialect (FTP, 254 B;
    a message id the dialect lacks) is counted in rx_unknown, not as a parse error."""
    ap = apm.MAVLink(None, srcSystem=255, srcComponent=190)
    ap.robust_parsing = True
    known = [apm.MAVLink_request_data_stream_message(1, 1, 0, 4, 1).pack(ap),
             apm.MAVLink_system_time_message(0, 0).pack(ap),
             apm.MAVLink_timesync_message(0, 1).pack(ap),
             apm.MAVLink_mission_request_list_message(1, 1).pack(ap),
             apm.MAVLink_command_long_message(1, 1, 410, 0, 0, 0, 0, 0, 0, 0, 0).pack(ap)]
    unknown = [apm.MAVLink_file_transfer_protocol_message(0, 1, 1, bytes([1] * 251)).pack(ap),
               apm.MAVLink_set_mode_message(1, 1, 0).pack(ap),
               apm.MAVLink_file_transfer_protocol_message(0, 1, 1, bytes([1] * 251)).pack(ap)[:100]]   # cut short: an error
    h = Harness(fw_binary)
    try:
        for _ in range(10):
            for f in known + unknown:
                h.send(f)
                h.run(0.03)
            h.run(0.05)
        h.heartbeat()                                    # a byte after the last cut frame: now it is one
        h.wait_line()
        h.run(1.1)
        st, ss = h.last("HEXSIL_STATE"), h.last("SYS_STATUS")
        assert st.rx_unknown == 20 and ss.errors_count1 == 20
        assert st.parse_errors == 10 and ss.errors_comm == 10
        assert st.rx_frames >= 50 and acks(h, 410) == [UNSUPPORTED] * 10
        assert all(p == (1880,) * 6 for _, p in h.pulses)
    finally:
        assert h.close() == 0
