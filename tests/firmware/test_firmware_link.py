"""Telemetry within the baud budget, decoded by pymavlink; garbage and foreign traffic harmless."""
import random
from collections import Counter

import pytest
from pymavlink.dialects.v20 import ardupilotmega as apm

from hexsil.protocol import keys as K
from hexsil.protocol import params as P
from hexsil.protocol.mav import Encoder, mavlink
from tests.support.fw_harness import Harness, in_flight


def rates(h: Harness, since_us: int) -> dict[str, float]:
    span = (h.t_us - since_us) / 1e6
    c = Counter(r.msg.get_type() for r in h.rx if r.t_us >= since_us)
    return {k: v / span for k, v in c.items()}


# at 9600 baud the rates fall to a quarter, which leaves a tenth of the budget spare (telemetry.c)
@pytest.mark.parametrize("baud,att_hz", [(57600, 10.0), (115200, 10.0), (9600, 10.0 / 4)])
def test_telemetry_rates_fit_the_baud(host_binary, baud, att_hz):
    h = Harness(str(host_binary), baud=baud, adc=in_flight)
    try:
        h.fly()
        t0 = h.t_us
        h.idle(20.0)
        r = rates(h, t0)
        bytes_per_s = h.tx_bytes / (h.t_us / 1e6)
        assert bytes_per_s <= 0.6 * baud / 10            # the scheduler's budget
        assert r["HEARTBEAT"] == pytest.approx(1.0, abs=0.06)   # 1 Hz at every baud
        assert r["ATTITUDE"] == pytest.approx(att_hz, rel=0.05)
        assert r["HEXSIL_ROTORS"] == pytest.approx(att_hz, rel=0.05)
        for kind in ("SYS_STATUS", "RAW_IMU", "SERVO_OUTPUT_RAW", "HEXSIL_STATE"):
            assert r[kind] > 0.2
        assert h.last("HEXSIL_STATE").tx_dropped == 0
    finally:
        assert h.close() == 0


def test_telemetry_decodes_with_mavutil_and_the_dialect(host_binary, tmp_path):
    """pymavlink's mavutil (what MAVProxy uses) reads a log of the firmware's bytes."""
    from hexsil.protocol.mav import install_dialect
    install_dialect()
    from pymavlink import mavutil
    h = Harness(str(host_binary))
    raw = bytearray()
    orig = h.fw.step
    def capture(t, adc, rx=b""):
        r = orig(t, adc, rx)
        raw.extend(r.tx)
        return r
    h.fw.step = capture
    h.fly()
    h.hold({5}, 0.5)
    h.close()
    path = tmp_path / "fw.raw"
    path.write_bytes(bytes(raw))
    conn = mavutil.mavlink_connection(str(path), dialect="hexsil", notimestamps=True, robust_parsing=True)
    kinds = Counter()
    while (m := conn.recv_match()) is not None:
        kinds[m.get_type()] += 1
        if m.get_type() == "HEARTBEAT":
            assert m.type == mavutil.mavlink.MAV_TYPE_HEXAROTOR
    assert {"HEARTBEAT", "ATTITUDE", "HEXSIL_ROTORS", "HEXSIL_STATE", "SERVO_OUTPUT_RAW", "RAW_IMU",
            "SYS_STATUS", "COMMAND_ACK"} <= set(kinds)
    assert "BAD_DATA" not in kinds


def _valid_frames(rng: random.Random) -> list[bytes]:
    enc = Encoder()
    return [enc.pack(K.arm_command(True)), enc.pack(K.manual_control({7})),
            enc.pack(mavlink.MAVLink_heartbeat_message(6, 8, 0, 0, 0, 3))]


def test_garbage_truncated_and_bit_flipped_frames_never_arm(fw_binary):
    rng = random.Random(1234)
    h = Harness(fw_binary)
    try:
        arm = Encoder().pack(K.arm_command(True))
        junk = bytearray()
        for i in range(3000):
            kind = i % 3
            if kind == 0:                                    # random bytes, sometimes with magic
                junk += bytes(rng.randrange(256) for _ in range(rng.randrange(1, 40)))
                if rng.random() < 0.3:
                    junk += b"\xfd"
            elif kind == 1:                                  # truncated valid frame
                f = rng.choice(_valid_frames(rng))
                junk += f[: rng.randrange(1, len(f))]
            else:                                            # one bit flipped in an unlock
                f = bytearray(arm)
                bit = rng.randrange(len(f) * 8)
                f[bit // 8] ^= 1 << (bit % 8)
                junk += f
        for i in range(0, len(junk), 200):
            h.send(bytes(junk[i:i + 200]))
            h.wait_line()                            # no faster than the UART carries it
        h.run(0.5)
        assert all(p == (1880,) * 6 for _, p in h.pulses)
        assert all(m.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED == 0 for m in h.messages("HEARTBEAT"))
        st = h.last("HEXSIL_STATE")
        assert st.phase == mavlink.HEXSIL_PHASE_LOCKED
        assert st.parse_errors > 1000
        # the parser has recovered: a clean unlock works
        h.idle(0.1)
        h.unlock()
        h.idle(0.3)
        # taken: its outcome is the level calibration's, to come (test_one_station.py)
        assert h.last("COMMAND_ACK").result == mavlink.MAV_RESULT_IN_PROGRESS
        assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_ESC_START
    finally:
        assert h.close() == 0


def test_garbage_in_flight_does_not_change_the_outputs(host_binary):
    """Same flight with and without line noise between the frames: same pulses."""
    def flight(noise: bool):
        rng = random.Random(99)
        h = Harness(str(host_binary), adc=in_flight)
        h.fly()
        for _ in range(200):
            # the noise after each command, where it takes line time but delays nothing
            h.send(K.manual_control({5}) if _ < 20 else K.manual_control(set()))
            if noise:
                h.send(bytes(rng.randrange(256) for _ in range(30)))
            h.run(0.01)
        pulses = [p for _, p in h.pulses]
        h.close()
        return pulses
    assert flight(True) == flight(False)


def test_mavproxy_traffic_is_answered_harmlessly(fw_binary):
    """PARAM_REQUEST_LIST, REQUEST_DATA_STREAM, FTP and COMMAND_LONG 512 from MAVProxy: the
    parameters come back, AUTOPILOT_VERSION is sent, FTP (outside the dialect) is counted apart."""
    ap = apm.MAVLink(None, srcSystem=255, srcComponent=190)
    foreign = [
        apm.MAVLink_param_request_list_message(1, 1).pack(ap),
        apm.MAVLink_request_data_stream_message(1, 1, 0, 4, 1).pack(ap),
        apm.MAVLink_file_transfer_protocol_message(0, 1, 1, bytes(251)).pack(ap),
        apm.MAVLink_command_long_message(1, 1, 512, 0, 148, 0, 0, 0, 0, 0, 0).pack(ap),
        apm.MAVLink_system_time_message(0, 0).pack(ap),
    ]
    h = Harness(fw_binary)
    try:
        for _ in range(20):
            for f in foreign:
                h.send(f)
            h.run(0.1)
        h.wait_line()
        h.run(0.6)                                       # the next HEXSIL_STATE (5 Hz) counts them; the list's rest goes out
        assert all(p == (1880,) * 6 for _, p in h.pulses)
        acks = h.messages("COMMAND_ACK")
        assert len(acks) == 20 and all(a.command == 512 and a.result == mavlink.MAV_RESULT_ACCEPTED for a in acks)
        assert h.messages("AUTOPILOT_VERSION") and {m.param_index for m in h.messages("PARAM_VALUE")} == set(range(len(P.PARAMS)))
        st = h.last("HEXSIL_STATE")
        # all in the dialect now but FTP, which cannot be checked here: counted apart, not an error
        assert st.rx_frames >= 4 * 20
        assert st.parse_errors == 0 and st.rx_unknown == 20
        h.unlock()
        h.idle(0.3)
        assert h.last("HEXSIL_STATE").phase == mavlink.HEXSIL_PHASE_ESC_START
    finally:
        assert h.close() == 0