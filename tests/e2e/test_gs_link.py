"""The ground station's radio link over a real pty. It reads the port a pass at a time (all that
has arrived, parsed at once): a frame split across passes, garbage, a bad checksum and a sequence
gap give what mavutil's own message-by-message reading gives. Its sends keep their rates on the
SIL's clock at any pacing, though it reads the truth channel only every 10 ms."""
import os
import socket
import threading
import time

import pytest

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from hexsil.protocol.generated import hexsil_mavlink as mavlink


def wait_until(cond, timeout: float = 10.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.005)
    return cond()


def test_split_frames_garbage_and_gaps_are_read_as_mavutil_would(tmp_path):
    master, slave = os.openpty()
    craft = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)

    def attitude(roll: float) -> bytes:
        frame = mavlink.MAVLink_attitude_message(0, roll, 0.0, 0.0, 0.0, 0.0, 0.0).pack(craft)
        craft.seq = (craft.seq + 1) % 256          # (as MAVLink.send counts; pack alone does not)
        return frame

    link = RadioLink(GsConfig(port=os.ttyname(slave), tlog=tmp_path / "t.tlog", truth_port=None))
    link.start()
    try:
        assert wait_until(lambda: link.snapshot().connected)
        # a burst of 40 in one write, then a frame whose second half comes in a later pass
        os.write(master, b"".join(attitude(0.01 * i) for i in range(40)))
        first, split = attitude(0.41), attitude(0.5)
        os.write(master, first + split[:7])
        assert wait_until(lambda: abs(link.snapshot().roll - 0.41) < 1e-6)   # that pass took the half too
        os.write(master, split[7:])
        assert wait_until(lambda: abs(link.snapshot().roll - 0.5) < 1e-6)
        # garbage, a frame with a broken checksum, then a gap of 3 in the sequence
        bad = bytearray(attitude(0.6))
        bad[-1] ^= 0xFF
        os.write(master, b"\x00\x13garbage!" + bytes(bad))
        for _ in range(3):
            attitude(0.0)                     # packed, never sent: the sequence skips them
        os.write(master, attitude(0.7))
        assert wait_until(lambda: abs(link.snapshot().roll - 0.7) < 1e-6)
        conn = link.connection
        assert conn.mav_count == 43                                  # 40 + 0.41 + 0.5 + 0.7
        assert conn.mav_loss == 1 + 3                                # the broken frame and the 3 skipped
        # a run of garbage is one error, the broken frame another (mavutil's recv_msg, reading a
        # few bytes a call, counts one per read of the garbage: more, for the same bytes)
        assert link.snapshot().rx_errors == 2
        assert link.snapshot().roll == 0.699999988079071             # float32 on the wire
        assert conn.sysid_state[1].messages["ATTITUDE"].roll == link.snapshot().roll   # mavutil's own
    finally:
        link.stop()
        os.close(master)
        os.close(slave)
    # every message heard is in the log, after what the link itself sent
    from pymavlink import mavutil
    log = mavutil.mavlink_connection(str(tmp_path / "t.tlog"), dialect="hexsil")
    heard = []
    while (m := log.recv_match(type="ATTITUDE")) is not None:
        heard.append(round(m.roll, 4))
    assert heard == [round(0.01 * i, 4) for i in range(40)] + [0.41, 0.5, 0.7]


@pytest.mark.parametrize("pacing", [1.0, 10.0])
def test_manual_control_keeps_20_hz_of_sim_time_at_any_pacing(tmp_path, pacing):
    master, slave = os.openpty()
    os.set_blocking(master, False)
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    link = RadioLink(GsConfig(port=os.ttyname(slave), tlog=tmp_path / "t.tlog", truth_port=port, key_hold_s=60.0))
    sim = {"t": 0.0}
    stop = threading.Event()

    def truth():                      # the SIL's truth channel: 50 Hz of sim time, at this pacing
        enc = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        k, t0 = 0, time.monotonic()
        while not stop.is_set():
            sim["t"] = k * 0.02
            m = mavlink.MAVLink_hexsil_truth_message(k * 20000, [1, 0, 0, 0], 0, 0, -1, 0, 0, 0, 0, 0, 0, [0] * 6, 0)
            tx.sendto(m.pack(enc), ("127.0.0.1", port))
            k += 1
            time.sleep(max(0.0, t0 + k * 0.02 / pacing - time.monotonic()))
        tx.close()

    dec = mavlink.MAVLink(None)
    dec.robust_parsing = True

    def manual_controls() -> int:
        n = 0
        while True:
            try:
                data = os.read(master, 65536)
            except BlockingIOError:
                return n
            n += sum(m.get_type() == "MANUAL_CONTROL" for m in dec.parse_buffer(data) or [])

    sender = threading.Thread(target=truth)
    sender.start()
    link.start()
    try:
        assert wait_until(lambda: link.snapshot().truth is not None)
        link.press(7)                                 # held (key_hold_s) for the whole test
        assert wait_until(lambda: manual_controls() > 0 and sim["t"] > 1.0)
        manual_controls()                             # what went out before the window
        s0 = sim["t"]
        n = 0
        end = s0 + 6.0 * pacing                       # 6 s of wall time
        while sim["t"] < end:
            n += manual_controls()
            time.sleep(0.01)
        rate = n / (sim["t"] - s0)
        assert 18.0 <= rate <= 21.0, rate             # 20 Hz on the SIL's clock
    finally:
        stop.set()
        sender.join()
        link.stop()
        os.close(master)
        os.close(slave)


def test_a_truth_datagram_is_decoded_whole_or_not_at_all():
    from hexsil.protocol.mav import Decoder, Encoder
    dec, enc = Decoder(), Encoder(1, 1)
    frame = enc.pack(mavlink.MAVLink_hexsil_truth_message(123, [1, 0, 0, 0], 1.5, 0, -2.0, 0, 0, 0, 0, 0, 0,
                                                          [0] * 6, 0))
    m = dec.frame(frame)
    assert m.get_type() == "HEXSIL_TRUTH" and (m.time_usec, m.x, m.z) == (123, 1.5, -2.0)
    broken = bytearray(frame)
    broken[-1] ^= 0xFF
    for bad in (frame[:-1], bytes(broken), frame + frame, b"garbage", b""):
        assert dec.frame(bad) is None
    assert dec.frame(frame).time_usec == 123            # and nothing was left behind


def test_the_sils_pace_is_measured_through_bursts_and_the_link_clock_never_turns_back(tmp_path, monkeypatch):
    # a busy machine: the SIL at 5x, its samples (50 Hz of sim time) read in bursts of 25 every
    # 100 ms of wall time, a burst's wall times a few us apart: a pace from two samples is
    # thousands within a burst and 0.2 across the gap
    import hexsil.groundstation.link as link_mod
    wall = {"t": 100.0}
    monkeypatch.setattr(link_mod.time, "monotonic", lambda: wall["t"])
    link = RadioLink(GsConfig(port=str(tmp_path / "none"), tlog=tmp_path / "t.tlog", truth_port=None))
    shown, k = [], 0
    for burst in range(40):
        for i in range(25):
            wall["t"] += 1e-5
            link._heard_truth(k * 0.02)
            k += 1
        for _ in range(10):                      # the radio thread's passes until the next burst
            wall["t"] += 0.01 - 2.5e-5
            shown.append(link._link_clock()[0])
    assert abs(link._link_clock()[1] - 5.0) < 0.1
    assert all(b >= a for a, b in zip(shown, shown[1:]))
    assert max(s - (k - 1) * 0.02 for s in shown[-10:]) <= 0.1 + 1e-9   # at most 20 ms of wall past the newest
    link.tlog.close()


def ack(result: int, to: int = 255):
    return mavlink.MAVLink_command_ack_message(400, result, 0, 0, to, 190)


@pytest.mark.parametrize("sysid", [255, 66])
def test_the_link_takes_its_own_answers_and_an_outcome_replaces_in_progress(tmp_path, sysid):
    """An unlock is answered IN PROGRESS, then its outcome, which takes that line's place in the
    commands; an answer to another station is shown as such and never taken as this one's (the
    app's lock-in-flight dialog waits on ack_seq). The station's own id is GsConfig.sysid."""
    link = RadioLink(GsConfig(port=str(tmp_path / "none"), tlog=tmp_path / "t.tlog", truth_port=None, sysid=sysid))
    other = 66 if sysid == 255 else 255
    link._on_message(ack(5, to=sysid))
    s = link.snapshot()
    assert (s.last_ack, s.ack_seq, s.ack_result) == ("COMMAND_ACK 400: IN PROGRESS", 1, 5)
    link._on_message(ack(2, to=other))
    s = link.snapshot()
    assert (s.last_ack, s.ack_seq) == ("COMMAND_ACK 400: IN PROGRESS", 1)
    link._on_message(ack(0, to=sysid))
    s = link.snapshot()
    assert (s.last_ack, s.ack_seq, s.ack_result) == ("COMMAND_ACK 400: ACCEPTED", 2, 0)
    assert s.commands == ["COMMAND_ACK 400: ACCEPTED", f"COMMAND_ACK 400: DENIED (to station {other})"]
    link._on_message(ack(0, to=0))                   # to every station (a tool that leaves it 0): this one's
    assert link.snapshot().ack_seq == 3
    link.tlog.close()
    with pytest.raises(ValueError, match="sysid = 0"):
        GsConfig(sysid=0)
