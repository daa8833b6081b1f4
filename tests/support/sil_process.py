"""Start `hexsil sim` as a real process with a pty and a truth port, for end-to-end tests."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from hexsil.protocol.mav import Decoder
from tests.support.pipes import LineReader

HEXSIL = [sys.executable, "-m", "hexsil"]
# the paper's board in free flight (not its home, the seat): what a test measured on that board
# before the gyro board became the default names (a test of the default names none)
PAPER_FREE = ("--board", "paper", "--mount", "free")
PAPER = PAPER_FREE[:2]           # the paper's board, the test naming its own mount
BANNER_S = 60.0           # `hexsil sim` prints its banner before any simulating (and any numba compile)


def free_udp_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class SilProcess:
    def __init__(self, tmp: Path, *args: str, pacing: float = 1.0, listen_truth: bool = True) -> None:
        self.pty = tmp / "xbee0"
        self.truth_port = free_udp_port()
        self.truth_sock = None
        if listen_truth:           # else the ground station under test listens itself
            self.truth_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self.truth_sock.bind(("127.0.0.1", self.truth_port))
            self.truth_sock.setblocking(False)
        self._dec = Decoder()
        self.truth = None
        # no UDP unless a test asks: the default 127.0.0.1:14550 would reach (and hear) whatever
        # QGroundControl or MAVProxy a developer has listening there
        udp = [] if any(a in ("--udp-out", "--no-udp") for a in args) else ["--no-udp"]
        cmd = HEXSIL + ["sim", "--pty", str(self.pty), "--pacing", str(pacing),
                        "--truth-port", str(self.truth_port), *udp, *args]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     cwd=Path(__file__).resolve().parents[2])
        self.out = LineReader(self.proc.stdout, "hexsil sim")
        self.banner = self.out.seen          # the lines up to the pty's (the banner)
        try:
            line = self.out.wait_for(lambda x: x.startswith("ground-side XBee port:"), BANNER_S,
                                     "its banner's 'ground-side XBee port:' line")
        except AssertionError:
            self.stop()
            raise
        if line is None:
            raise RuntimeError("hexsil sim exited: " + self.out.text())
        assert self.pty.is_symlink(), self.banner

    def children(self) -> list[int]:
        out = subprocess.run(["pgrep", "-P", str(self.proc.pid)], capture_output=True, text=True).stdout
        return [int(p) for p in out.split()]

    def poll_truth(self):
        while True:
            try:
                data = self.truth_sock.recv(4096)
            except BlockingIOError:
                return self.truth
            for m in self._dec.feed(data):
                if m.get_type() == "HEXSIL_TRUTH":
                    self.truth = m

    def stop(self) -> tuple[int, str]:
        """SIGINT, then SIGKILL; its status and all it printed. Every wait is bounded: a child
        that keeps the output pipe open after the SIL has gone is reported, not waited for."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
        try:
            out, _ = self.proc.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            try:
                out, _ = self.proc.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.wait(timeout=10)
                out = "\n[test: its output pipe stayed open 10 s after SIGKILL (a child holds it)]\n"
        if self.truth_sock is not None:
            self.truth_sock.close()
        return self.proc.returncode, self.out.text() + (out or "")


def end_process(proc: subprocess.Popen, timeout_s: float = 10.0) -> None:
    """SIGTERM, then SIGKILL if it has not gone within timeout_s (a tool under test: MAVProxy)."""
    proc.terminate()
    try:
        proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=timeout_s)
