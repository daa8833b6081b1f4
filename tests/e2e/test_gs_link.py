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
from tests.support.sil_process import free_udp_port


def wait_until(cond, timeout: float = 10.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.005)
    return cond()


def _pty_and_truth_port() -> tuple[int, int, int]:
    """A pty for the radio (its master end non-blocking, as the fake SIL's side) and a free UDP
    port for the truth channel."""
    master, slave = os.openpty()
    os.set_blocking(master, False)
    return master, slave, free_udp_port()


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


# The window the rate is counted over, in the SIL's simulated seconds (its wall length is whatever
# the SIL's pace makes it: 6 s at full pace, longer on a busy machine; only a stall is timed out).
RATE_WINDOW_SIM_S = {1.0: 6.0, 2.0: 12.0}
SIMULATED_WINDOW_SIM_S = 60.0   # the test on a simulated wall clock: a minute of sim time at any pacing
STALL_S = 30.0                  # wall seconds without the fake SIL's clock advancing: a failure


@pytest.mark.parametrize("pacing", [1.0, 2.0])
def test_manual_control_keeps_20_hz_of_sim_time_at_any_pacing(tmp_path, pacing):
    """The real radio thread, pty and truth socket, against a fake SIL on this machine's clock:
    20 Hz of the SIL's time (a link paced on wall time would give 10 at 2x). Kept to paces whose
    send period (50 ms / pacing of wall time) a loaded machine's thread wakes within; higher
    pacings, and late wakes, are the next test's, on a simulated clock."""
    master, slave, port = _pty_and_truth_port()
    link = RadioLink(GsConfig(port=os.ttyname(slave), tlog=tmp_path / "t.tlog", truth_port=port, key_hold_s=60.0))
    sim = {"t": 0.0}
    stop = threading.Event()
    dt = 0.02                         # the SIL's truth channel: 50 Hz of sim time

    def truth():                      # ...at this pacing; behind by more than a sample (a busy machine
        enc = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)       # starved this thread), its
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)         # clock slips rather than
        k, t0 = 0, time.monotonic()                                   # bursting to catch up, as the
        while not stop.is_set():                                      # SIL's own pacing does
            m = mavlink.MAVLink_hexsil_truth_message(k * 20000, [1, 0, 0, 0], 0, 0, -1, 0, 0, 0, 0, 0, 0, [0] * 6, 0)
            tx.sendto(m.pack(enc), ("127.0.0.1", port))
            sim["t"] = k * dt
            k += 1
            ahead = t0 + k * dt / pacing - time.monotonic()
            if ahead < -dt / pacing:                                  # (sil/runner/sim.py, MAX_LAG_S)
                t0 += -dt / pacing - ahead
                ahead = -dt / pacing
            time.sleep(max(0.0, ahead))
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
        assert wait_until(lambda: link.snapshot().truth is not None), "the link never heard the truth channel"
        first_ref = link._pace_ref
        link.press(7)                                 # held (key_hold_s) for the whole test
        # the link runs its clock at the SIL's pace once it has measured it (PACE_BASELINE_S of
        # wall time after the first sample; until then at 1 sim s a wall s): the count starts then
        assert wait_until(lambda: link._pace_ref != first_ref and manual_controls() > 0, timeout=STALL_S), \
            "the link never measured the SIL's pace"
        manual_controls()                             # what went out before the window
        s0 = sim["t"]
        n, seen, seen_at = 0, s0, time.monotonic()
        while sim["t"] < s0 + RATE_WINDOW_SIM_S[pacing]:
            n += manual_controls()
            if sim["t"] != seen:
                seen, seen_at = sim["t"], time.monotonic()
            assert time.monotonic() - seen_at < STALL_S, f"the fake SIL's clock stuck at {seen} s"
            time.sleep(0.01)
        n += manual_controls()                        # what went out up to the window's end
        rate = n / (sim["t"] - s0)                    # sends a second of the SIL's time
        assert 18.0 <= rate <= 21.0, f"{rate:.2f} Hz of sim time: {n} in {sim['t'] - s0:.2f} sim s at pacing {pacing}"
    finally:
        stop.set()
        sender.join(timeout=10)
        link.stop()
        os.close(master)
        os.close(slave)


WAKES_OVER_A_PERIOD_LATE = pytest.mark.xfail(strict=True, reason=(
    "the link's limit (issue 26): a radio thread that wakes over a send period late (5 ms at 10x) starts "
    "the period over (protocol/gcs.py, GcsPacer._next) and the sends it missed are lost: ~12 Hz of sim time "
    "at 10x with wakes up to 10 ms late, what a loaded 2-core machine gives Python threads"))


@pytest.mark.parametrize("pacing, late_share, burst_s", [
    pytest.param(1.0, 0.5, 0.01, id="1x"),
    pytest.param(10.0, 0.5, 0.002, id="10x"),
    pytest.param(10.0, 0.0, 0.01, id="10x-bursty"),
    pytest.param(50.0, 0.5, 0.002, id="50x"),
    pytest.param(50.0, 0.0, 0.01, id="50x-bursty"),
    pytest.param(10.0, 2.0, 0.01, id="10x-wakes-over-a-period-late", marks=WAKES_OVER_A_PERIOD_LATE),
])
def test_manual_control_keeps_20_hz_of_sim_time_on_a_simulated_busy_machine(tmp_path, monkeypatch, pacing,
                                                                            late_share, burst_s):
    """The radio thread's own loop (RadioLink._run, with the real pty and truth socket) on a
    simulated wall clock, so that no clock here is the machine's and its load cannot change the
    result: each select returns late by up to late_share of a send period of wall time (50 ms /
    pacing), at random (a busy machine's scheduling), and the SIL's samples reach the socket in
    bursts every burst_s of wall time (a SIL starved in between). The MANUAL_CONTROL frames on
    the pty, counted against the SIL's simulated time when they went out, come at 20 Hz.

    What the link holds: wakes up to half a period late, or samples in bursts of two periods
    (10 ms at 10x). What it does not (measured with this test): a thread that wakes over a
    period late starts the period over (protocol/gcs.py, GcsPacer._next) and loses the sends it
    missed (xfail, strict: it says so once the link holds it); late wakes AND bursts of two
    periods at 10x give 17.4-18.7 Hz (the link clock runs on from when a sample was read, so the
    reads' jitter times the pace makes it jump). A loaded 2-core machine wakes Python threads
    10-20 ms late, over a period at 10x: the real-thread test above stays at 1x and 2x."""
    import random
    import select as real_select
    from types import SimpleNamespace

    import hexsil.groundstation.link as link_mod

    rng = random.Random(26)
    clock = {"wall": 10.0}
    monkeypatch.setattr(link_mod, "time", SimpleNamespace(monotonic=lambda: clock["wall"], strftime=time.strftime))
    master, slave, port = _pty_and_truth_port()
    link = RadioLink(GsConfig(port=os.ttyname(slave), tlog=tmp_path / "t.tlog", truth_port=port, key_hold_s=1e9))
    enc = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)
    dec = mavlink.MAVLink(None)
    dec.robust_parsing = True
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    dt, late_s = 0.02, late_share * (1.0 / 20.0) / pacing
    warmup_wall = 2 * link_mod.PACE_BASELINE_S        # the link has measured the SIL's pace by then
    sil = {"k": 0, "t": 0.0, "wall0": clock["wall"], "bursts": 0, "queued": 0}
    count = {"start": None, "n": 0}

    def next_burst() -> float:
        return sil["wall0"] + (sil["bursts"] + 1) * burst_s

    def sil_runs_until(wall: float) -> None:
        """The SIL's samples due by `wall` (50 Hz of sim time at this pacing), sent in bursts."""
        while next_burst() <= wall:
            flushed = next_burst()
            sil["bursts"] += 1
            while sil["wall0"] + sil["k"] * dt / pacing <= flushed:
                m = mavlink.MAVLink_hexsil_truth_message(sil["k"] * 20000, [1, 0, 0, 0], 0, 0, -1, 0, 0, 0, 0, 0,
                                                         0, [0] * 6, 0)
                tx.sendto(m.pack(enc), ("127.0.0.1", port))          # (loopback: in the socket at once)
                sil["t"], sil["k"], sil["queued"] = sil["k"] * dt, sil["k"] + 1, sil["queued"] + 1

    def select(rlist, wlist, xlist, timeout):
        wake = clock["wall"] + max(timeout, 20e-6)      # (a real select takes some microseconds)
        if link._truth_sock in rlist and next_burst() < wake:
            wake = max(clock["wall"], next_burst())     # a datagram wakes it
        clock["wall"] = wake + rng.uniform(0.0, late_s)
        sil_runs_until(clock["wall"])
        sent = 0
        while True:                                     # what the link wrote, at the SIL's time now
            try:
                data = os.read(master, 65536)
            except BlockingIOError:
                break
            sent += sum(m.get_type() == "MANUAL_CONTROL" for m in dec.parse_buffer(data) or [])
        if count["start"] is not None:
            count["n"] += sent
            if sil["t"] - count["start"] >= SIMULATED_WINDOW_SIM_S:
                link._stop.set()
        elif clock["wall"] - sil["wall0"] >= warmup_wall:
            count["start"] = sil["t"]
        ready = [fd for fd in rlist if fd is not link._truth_sock and real_select.select([fd], [], [], 0)[0]]
        if link._truth_sock in rlist and sil["queued"]:
            ready.append(link._truth_sock)
            sil["queued"] = 0
        return ready, [], []

    monkeypatch.setattr(link_mod, "select", SimpleNamespace(select=select))
    try:
        link.press(7)                                   # held for the whole test
        link._run()                                     # the radio thread's loop, here; select ends it
        rate = count["n"] / (sil["t"] - count["start"])
        assert 18.0 <= rate <= 21.0, f"{rate:.2f} Hz of sim time: {count['n']} in {sil['t'] - count['start']:.2f} sim s"
    finally:
        link.stop()
        tx.close()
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
