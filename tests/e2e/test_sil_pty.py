"""End to end through the real pty: `hexsil sim` as a process, pymavlink as the ground station,
the truth channel for what the craft really did."""
import math
import os
import subprocess
import sys
import time

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import install_dialect
from tests.support.sil_process import HEXSIL, PAPER_FREE, SilProcess

PACING = 2.0   # simulated seconds per wall second


class Pilot:
    """A wall-clock ground station, as a person would run one (heartbeats at 5 Hz wall), that
    holds its keys for spans of simulated time (the truth channel's clock): a loaded machine
    slows the SIL, and a wall-clock hold would then be a shorter one for the craft."""

    STALL_S = 10.0     # wall seconds without simulated time advancing: the SIL has stopped

    def __init__(self, sil: SilProcess) -> None:
        install_dialect()
        from pymavlink import mavutil
        self.sil = sil
        self.m = mavutil.mavlink_connection(str(sil.pty), baud=57600, dialect="hexsil",
                                            source_system=255, source_component=190)
        self._last_hb = 0.0
        self.samples: list[dict] = []

    def sim_time(self) -> float | None:
        t = self.sil.poll_truth()
        return None if t is None else t.time_usec / 1e6

    def pump(self, seconds: float, keys: set[int] | None = None) -> None:
        """Heartbeats (and `keys`, every 50 ms wall) until `seconds` of simulated time have passed;
        0: one round."""
        start = self.sim_time()
        seen, seen_at = start, time.monotonic()
        while True:
            now = time.monotonic()
            if now - self._last_hb > 0.2:
                self.m.mav.heartbeat_send(6, 8, 0, 0, 4)
                self._last_hb = now
            if keys:
                self.m.mav.send(K.manual_control(keys))
            while self.m.recv_match(blocking=False) is not None:
                pass
            t = self.sim_time()
            if t is not None:
                self.samples.append(self.truth())
                if start is None:
                    start = t
            if seconds <= 0 or (start is not None and t - start >= seconds):
                return
            if t != seen:
                seen, seen_at = t, now
            elif now - seen_at > self.STALL_S:
                raise AssertionError(f"simulated time stuck at {t} s for {self.STALL_S} s of wall time")
            time.sleep(0.05)

    def wait(self, kind: str, cond=lambda m: True, timeout: float = 10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.pump(0.0)
            m = self.m.recv_match(type=kind, blocking=True, timeout=0.1)
            if m is not None and cond(m):
                return m
        raise AssertionError(f"no {kind} within {timeout} s")

    def truth(self):
        self.sil.poll_truth()
        t = self.sil.truth
        w, x, y, z = t.q
        yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
        pitch = math.degrees(math.asin(max(-1, min(1, 2 * (w * y - z * x)))))
        roll = math.degrees(math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)))
        return dict(x=t.x, y=t.y, alt=-t.z, vz=t.vz, roll=roll, pitch=pitch, yaw=yaw, rpm=t.rpm)


@pytest.fixture
def sil(tmp_path):
    # the paper's manoeuvres in free flight, as its sec. 5 scenarios fly them: the ideal world (in
    # the realistic one the accelerometer-only board tips within a second, docs/firmware.md) and
    # the paper's open-loop collective (vert_mode paper: 8 slows a climb, a tilt loses height)
    s = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", "--vert-mode", "paper",
                   pacing=PACING)
    yield s
    status, out = s.stop()
    assert status == 0, out


def test_a_flight_through_the_pty(sil):
    p = Pilot(sil)
    hb = p.wait("HEARTBEAT", lambda m: m.type == 13)           # MAV_TYPE_HEXAROTOR
    assert hb.base_mode & 128 == 0
    p.m.mav.send(K.arm_command(True))
    assert p.wait("COMMAND_ACK").result == 5                   # IN_PROGRESS: the level calibration decides
    assert p.wait("COMMAND_ACK").result == 0                   # ...ACCEPTED
    p.wait("HEARTBEAT", lambda m: m.base_mode & 128)
    # durations in simulated seconds
    p.pump(2.0)                                                # ESC start, then standby
    p.pump(0.1, {7})                                           # first ascend: takeoff
    p.pump(1.0, {8})                                           # slow the takeoff climb (keep height in hand)
    p.pump(2.0)
    t0 = p.truth()
    assert t0["alt"] > 1.0 and -2.5 < t0["vz"] < 0.0, t0           # still climbing, gently
    # forward: nose down, +x, losing height
    p.pump(1.5, {5})
    mid = p.truth()
    assert mid["pitch"] < -5
    p.pump(4.0)
    t1 = p.truth()
    # the hold is 1.5 s simulated, give or take a poll (50 ms wall) and the 0.3 s key timeout
    assert t1["x"] - t0["x"] > 1.0 and abs(t1["y"] - t0["y"]) < 0.5 * (t1["x"] - t0["x"])
    assert t1["vz"] - t0["vz"] > 0.05                          # sinking faster than before
    assert abs(t1["pitch"]) < 2.0                              # level again
    # tilt right: +y
    p.pump(1.5, {4})
    assert p.truth()["roll"] > 5
    p.pump(4.0)
    t2 = p.truth()
    assert t2["y"] - t1["y"] > 1.0 and abs(t2["roll"]) < 2.0
    # rotate right: clockwise, holding height
    vz_before = t2["vz"]
    p.samples.clear()
    p.pump(2.0, {2})
    p.pump(2.0)
    t3 = p.truth()
    yaws = [x["yaw"] for x in p.samples]
    turned = sum((b - a + 180) % 360 - 180 for a, b in zip(yaws, yaws[1:]))   # unwrapped
    assert turned > 30, yaws
    assert abs(t3["vz"] - vz_before) < 0.2
    # lock: refused in flight, then forced (the force code): back to the start pulse
    p.m.mav.send(K.arm_command(False))
    assert p.wait("COMMAND_ACK").result == 2                   # DENIED: the craft is flying
    p.m.mav.send(K.arm_command(False, force=True))
    assert p.wait("COMMAND_ACK").result == 0
    p.wait("HEARTBEAT", lambda m: not m.base_mode & 128)
    servo = p.wait("SERVO_OUTPUT_RAW", lambda m: m.servo1_raw == 940)
    assert (servo.servo1_raw, servo.servo6_raw) == (940, 940)
    p.m.close()


def test_ctrl_c_leaves_nothing_behind(tmp_path):
    s = SilProcess(tmp_path, "--backend", "process")
    kids = s.children()
    assert kids, "the firmware runs as a child process"
    status, out = s.stop()
    assert status == 0, out
    assert "stopped at t=" in out
    assert not s.pty.exists() and not s.pty.is_symlink()
    for pid in kids:
        assert not os.path.exists(f"/proc/{pid}") or open(f"/proc/{pid}/stat").read().split()[2] == "Z"


@pytest.mark.parametrize("backend", ["process", "inproc"])
def test_hexsil_sim_runs_headless_for_a_duration(backend):
    """The compiled loop's very first exchange (no ground station, no Python step before it)."""
    r = subprocess.run(HEXSIL + ["sim", "--no-pty", "--truth-port", "0", "--control-port", "0", "--pacing", "0", "--duration", "2",
                                 "--backend", backend], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "stopped at t=2.00 s" in r.stdout
    assert "800 firmware exchanges" in r.stdout or "801 firmware exchanges" in r.stdout
