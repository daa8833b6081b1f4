"""The SIL's UDP endpoint beside its pty (`hexsil sim --udp-out`, `--instance`), with real
sockets, the real pty, pymavlink, MAVProxy and the ground station over `udpin:`.

Waits are on conditions, timed in simulated seconds (the truth channel's clock) where the
craft's behaviour is concerned; wall-clock limits are only there to fail instead of hanging."""
import os
import select
import signal
import socket
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import Decoder, install_dialect
from tests.support.pipes import LineReader
from tests.support.sil_process import BANNER_S, HEXSIL, PAPER_FREE, SilProcess, end_process, free_udp_port

install_dialect()
from pymavlink import mavutil  # noqa: E402

PACING = 2.0
FIRST_CONTACT_S = 90.0          # the SIL's first telemetry may wait for numba to compile (a fresh cache)
ARMED = 128                     # MAV_MODE_FLAG_SAFETY_ARMED


def connect(device: str, sysid: int = 255):
    return mavutil.mavlink_connection(device, baud=57600, dialect="hexsil", source_system=sysid, source_component=190)


class Ear:
    """A pymavlink connection, with what it heard counted (and the last of each kind kept)."""

    def __init__(self, conn) -> None:
        self.c = conn
        self.count: Counter = Counter()
        self.last: dict = {}
        self.heard: list = []

    def pump(self) -> None:
        while (m := self.c.recv_match(blocking=False)) is not None:
            kind = m.get_type()
            if kind == "BAD_DATA":
                continue
            self.count[kind] += 1
            self.last[kind] = m
            self.heard.append(m)


def sim_time(sil: SilProcess) -> float | None:
    t = sil.poll_truth()
    return None if t is None else t.time_usec / 1e6


def wait_until(sil: SilProcess, cond, ears=(), sim_s: float = 10.0, beat=None, first_contact: bool = False):
    """Pump the ears until cond() holds; fail after sim_s simulated seconds (or, the SIL stalled,
    60 s of wall time without simulated time advancing; FIRST_CONTACT_S before its first truth)."""
    start = seen = sim_time(sil)
    seen_at = time.monotonic()
    last_beat = 0.0
    while True:
        for e in ears:
            e.pump()
        if cond():
            return
        now = time.monotonic()
        if beat is not None and now - last_beat > 0.2:
            beat()                       # a ground station's heartbeat, so the craft never feels alone
            last_beat = now
        t = sim_time(sil)
        if start is None:
            start = t
        if t is not None and start is not None and t - start > sim_s:
            raise AssertionError(f"not within {sim_s} simulated seconds")
        if t != seen:
            seen, seen_at = t, now
        elif now - seen_at > (FIRST_CONTACT_S if t is None or first_contact else 60.0):
            raise AssertionError(f"simulated time stuck at {t}")
        time.sleep(0.02)


def heartbeat(conn):
    return lambda: conn.mav.heartbeat_send(6, 8, 0, 0, 4)      # MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID


@pytest.fixture
def udp_and_pty(tmp_path):
    port = free_udp_port()
    udp = Ear(connect(f"udpin:127.0.0.1:{port}"))
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--udp-out", f"127.0.0.1:{port}", pacing=PACING)
    pty = Ear(connect(str(sil.pty)))           # the same station id (255, SYSID_MYGCS) on both: both obeyed
    yield sil, udp, pty, port
    udp.c.close()
    pty.c.close()
    status, out = sil.stop()
    assert status == 0, out


def test_telemetry_reaches_the_pty_and_udp_and_a_command_over_udp_takes_effect(udp_and_pty):
    sil, udp, pty, _ = udp_and_pty
    assert any(f"MAVLink on UDP: to 127.0.0.1:" in line for line in sil.banner), sil.banner
    wait_until(sil, lambda: udp.count["HEARTBEAT"] and pty.count["HEARTBEAT"], (udp, pty), first_contact=True)
    t0 = sim_time(sil)
    wait_until(sil, lambda: sim_time(sil) - t0 >= 3.0, (udp, pty), beat=heartbeat(udp.c))
    for ear in (udp, pty):                    # both hear the same craft: ~1 Hz heartbeat, attitude at its rate
        assert ear.count["HEARTBEAT"] >= 3 and ear.count["ATTITUDE"] >= 20, ear.count
        assert ear.last["HEARTBEAT"].type == 13 and not ear.last["HEARTBEAT"].base_mode & ARMED
    # the same telemetry on both: the pty has nothing UDP has not (cut at frame boundaries, none lost)
    assert abs(udp.count["ATTITUDE"] - pty.count["ATTITUDE"]) <= 2
    assert udp.c.packet_loss() == 0.0 and pty.c.packet_loss() == 0.0
    # unlock over UDP: it crossed the radio model to the craft; the pty sees it armed
    udp.c.mav.send(K.arm_command(True))
    wait_until(sil, lambda: "COMMAND_ACK" in udp.last and udp.last["COMMAND_ACK"].result == 0
               and pty.last["HEARTBEAT"].base_mode & ARMED, (udp, pty), beat=heartbeat(udp.c))
    assert udp.last["COMMAND_ACK"].command == 400       # IN_PROGRESS, then ACCEPTED: the level calibration passed
    assert [m.result for m in udp.heard if m.get_type() == "COMMAND_ACK"] == [5, 0]
    assert pty.last["COMMAND_ACK"].result == 0           # the answer goes to every host of the dongle
    # and lock from the pty: UDP sees it locked
    pty.c.mav.send(K.arm_command(False))
    wait_until(sil, lambda: not udp.last["HEARTBEAT"].base_mode & ARMED, (udp, pty), beat=heartbeat(udp.c))
    assert udp.last["HEXSIL_STATE"].parse_errors == 0


def test_two_sources_never_interleave_inside_a_frame(udp_and_pty):
    """Half a frame on the pty, a whole one from UDP, then the pty's other half: the dongle
    holds the half until its frame is whole, so the craft parses both, with no error."""
    sil, udp, pty, _ = udp_and_pty
    wait_until(sil, lambda: "HEXSIL_STATE" in udp.last, (udp, pty), first_contact=True)
    errors0 = udp.last["HEXSIL_STATE"].parse_errors
    arm = K.arm_command(True).pack(pty.c.mav)
    pty.c.write(arm[:20])
    t0 = sim_time(sil)
    wait_until(sil, lambda: sim_time(sil) - t0 >= 0.05, (udp, pty))    # the SIL has read the half
    udp.c.mav.heartbeat_send(6, 8, 0, 0, 4)
    t1 = sim_time(sil)
    wait_until(sil, lambda: sim_time(sil) - t1 >= 0.05, (udp, pty))
    pty.c.write(arm[20:])
    wait_until(sil, lambda: "COMMAND_ACK" in pty.last, (udp, pty), sim_s=2.0, beat=heartbeat(udp.c))
    assert pty.last["COMMAND_ACK"].result == 5          # IN_PROGRESS: taken, the level calibration to come
    t2 = sim_time(sil)
    wait_until(sil, lambda: sim_time(sil) - t2 >= 1.0, (udp, pty), beat=heartbeat(udp.c))
    assert udp.last["HEXSIL_STATE"].parse_errors == errors0 == 0


def test_mavproxy_watches_over_udp_while_the_pty_flies(udp_and_pty, tmp_path):
    """The person on the pty (here pymavlink) unlocks; MAVProxy on the UDP endpoint sees the
    vehicle and says ARMED."""
    sil, udp, pty, port = udp_and_pty
    udp.c.close()                                 # MAVProxy takes the port
    mavproxy = Path(sys.executable).parent / "mavproxy.py"
    mp = subprocess.Popen([sys.executable, "-u", str(mavproxy), f"--master=udpin:127.0.0.1:{port}", "--non-interactive"],
                          cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    seen, buf, sent = [], b"", False
    try:
        deadline = time.monotonic() + FIRST_CONTACT_S
        while time.monotonic() < deadline and "ARMED" not in seen:
            pty.pump()
            if "Detected vehicle 1:1 on link 0" in seen and not sent:
                pty.c.mav.send(K.arm_command(True))
                sent = True
            if pty.count["HEARTBEAT"]:
                pty.c.mav.heartbeat_send(6, 8, 0, 0, 4)
            if not select.select([mp.stdout], [], [], 0.2)[0]:
                continue
            chunk = os.read(mp.stdout.fileno(), 4096)
            if not chunk:
                break
            buf += chunk
            *lines, buf = buf.split(b"\n")
            seen += [x.decode(errors="replace").strip() for x in lines]
    finally:
        end_process(mp)
    assert "Detected vehicle 1:1 on link 0" in seen, "\n".join(seen)
    assert "ARMED" in seen, "\n".join(seen)
    wait_until(sil, lambda: [m.result for m in pty.heard if m.get_type() == "COMMAND_ACK" and m.command == 400]
               == [5, 0], (pty,), sim_s=3.0)                 # IN_PROGRESS, then ACCEPTED
    wait_until(sil, lambda: pty.last["HEARTBEAT"].base_mode & ARMED, (pty,), sim_s=3.0)


def test_a_vanished_udp_peer_does_not_stop_the_sim(tmp_path):
    port = free_udp_port()
    first = Ear(connect(f"udpin:127.0.0.1:{port}"))
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--udp-out", f"127.0.0.1:{port}", pacing=PACING)
    pty = Ear(connect(str(sil.pty)))
    try:
        wait_until(sil, lambda: first.count["HEARTBEAT"] >= 1, (first, pty), first_contact=True)
        first.c.close()                           # gone: the SIL's sends come back ICMP port unreachable
        t0 = sim_time(sil)
        n0 = pty.count["HEARTBEAT"]
        wait_until(sil, lambda: sim_time(sil) - t0 >= 3.0, (pty,))
        assert pty.count["HEARTBEAT"] - n0 >= 2   # the sim went on, the pty still served
        second = Ear(connect(f"udpin:127.0.0.1:{port}"))    # a peer on the same port again
        wait_until(sil, lambda: second.count["HEARTBEAT"] >= 2, (second, pty))
        second.c.mav.heartbeat_send(6, 8, 0, 0, 4)           # and it is heard
        t1 = sim_time(sil)
        wait_until(sil, lambda: sim_time(sil) - t1 >= 0.5, (second, pty))
        second.c.close()
    finally:
        pty.c.close()
        status, out = sil.stop()
    assert status == 0, out
    assert f"udp 127.0.0.1:{port}: nobody listening (Connection refused)" in out, out
    assert f"udp 127.0.0.1:{port}: the peer answers" in out, out


def _bind_udp(port: int) -> socket.socket:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", port))
    s.setblocking(False)
    return s


def test_two_instances_side_by_side(tmp_path):
    """--instance N: the pty /tmp/hexsil/xbeeN, UDP out 14550 + 10 N, truth 14660 + 10 N.
    (Instances 201 and 202: far from what anyone runs by hand.)"""
    inst = (201, 202)
    ears, truths, procs, said = {}, {}, {}, {}
    try:
        for n in inst:
            ears[n] = Ear(connect(f"udpin:127.0.0.1:{14550 + 10 * n}"))
            truths[n] = _bind_udp(14660 + 10 * n)
        for n in inst:
            # the paper's board, as measured: it unlocks at once (the gyro board refuses an unlock
            # until its sensors are up, "Unlock refused: sensors", later than the first heartbeat)
            procs[n] = subprocess.Popen(HEXSIL + ["sim", "--instance", str(n), "--backend", "process", *PAPER_FREE,
                                                  "--pacing", str(PACING)],
                                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                        cwd=Path(__file__).resolve().parents[2])
        banners = {}
        for n, p in procs.items():
            said[n] = LineReader(p.stdout, f"hexsil sim --instance {n}")
            last = said[n].wait_for(lambda line: line.startswith("fly it with"), BANNER_S,
                                    "its banner's last line, 'fly it with ...'")
            assert last is not None, f"instance {n} exited before its banner ended:\n{said[n].text()}"
            banners[n] = "".join(said[n].seen)
            assert f"ground-side XBee port: /tmp/hexsil/xbee{n}\n" in banners[n]
            assert f"MAVLink on UDP: to 127.0.0.1:{14550 + 10 * n} and back" in banners[n]
            assert f"truth channel: udp 127.0.0.1:{14660 + 10 * n}" in banners[n]
        ptys = {n: Ear(connect(f"/tmp/hexsil/xbee{n}")) for n in inst}
        clock = {n: Decoder() for n in inst}
        times = {n: [] for n in inst}

        def pump():
            for n in inst:
                ears[n].pump()
                ptys[n].pump()
                while True:
                    try:
                        data = truths[n].recv(4096)
                    except BlockingIOError:
                        break
                    times[n] += [m.time_usec / 1e6 for m in clock[n].feed(data) if m.get_type() == "HEXSIL_TRUTH"]

        def wait(cond, what, wall_s=FIRST_CONTACT_S):
            end = time.monotonic() + wall_s
            while time.monotonic() < end:
                pump()
                if cond():
                    return
                for n in inst:
                    ears[n].c.mav.heartbeat_send(6, 8, 0, 0, 4)
                time.sleep(0.05)
            raise AssertionError(f"{what}: UDP {[e.count for e in ears.values()]}, truth {[len(t) for t in times.values()]}")

        wait(lambda: all(ears[n].count["HEARTBEAT"] and ptys[n].count["HEARTBEAT"] and times[n] for n in inst),
             "both instances heard on their own pty, UDP port and truth port")
        a, b = inst
        ears[a].c.mav.send(K.arm_command(True))                      # unlock the first one only
        wait(lambda: ptys[a].last["HEARTBEAT"].base_mode & ARMED, "the first instance unlocked", 30)
        tb = times[b][-1]
        wait(lambda: times[b][-1] - tb >= 1.0, "the second instance's clock going on", 30)
        assert not ears[b].last["HEARTBEAT"].base_mode & ARMED       # its own craft, untouched
        assert not ptys[b].last["HEARTBEAT"].base_mode & ARMED
        assert "COMMAND_ACK" not in ears[b].last and "COMMAND_ACK" not in ptys[b].last
        # the unlock's answer: IN_PROGRESS at once, ACCEPTED when the level calibration passes (1.28 s)
        wait(lambda: "COMMAND_ACK" in ears[a].last and ears[a].last["COMMAND_ACK"].result == 0,
             "the first instance's unlock accepted", 30)
        for e in (*ears.values(), *ptys.values()):
            e.c.close()
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        outs = {}
        for n, p in procs.items():
            try:
                out = p.communicate(timeout=30)[0]
            except subprocess.TimeoutExpired:            # reported below (its status), never waited for
                end_process(p)
                out = "\n[test: still running 30 s after SIGINT: killed]\n"
            outs[n] = (said[n].text() if n in said else "") + (out or "")
        for s in truths.values():
            s.close()
    for n, p in procs.items():
        assert p.returncode == 0, outs[n]
        assert not os.path.exists(f"/tmp/hexsil/xbee{n}")
