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

HEXSIL = [sys.executable, "-m", "hexsil"]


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
        self.banner = []
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("hexsil sim exited: " + "".join(self.banner))
            self.banner.append(line)
            if line.startswith("ground-side XBee port:"):
                break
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
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
        try:
            out, _ = self.proc.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            out, _ = self.proc.communicate()
        if self.truth_sock is not None:
            self.truth_sock.close()
        return self.proc.returncode, "".join(self.banner) + (out or "")


def end_process(proc: subprocess.Popen, timeout_s: float = 10.0) -> None:
    """SIGTERM, then SIGKILL if it has not gone within timeout_s (a tool under test: MAVProxy)."""
    proc.terminate()
    try:
        proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
