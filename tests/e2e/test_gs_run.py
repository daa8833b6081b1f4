"""`hexsil run` in a real terminal (a pty of 80x24): when the SIL fails under it, the ground
station shows the exit status and the last lines of out/run/sim.log, and `hexsil run` exits
with that status (issue 17)."""
import fcntl
import os
import re
import signal
import struct
import subprocess
import sys
import termios
import threading
import time

import pytest

from tests.support.sil_process import free_udp_port

FIRST_CONTACT_S = 120.0      # the SIL's compiled loop may be compiling (an empty numba cache)


class Terminal:
    """`hexsil run ...` on the slave side of a pty, its output gathered from the master."""

    def __init__(self, cwd, *args: str) -> None:
        self.master, slave = os.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
        env = dict(os.environ, TERM="xterm-256color", COLUMNS="80", LINES="24")
        self.proc = subprocess.Popen([sys.executable, "-m", "hexsil", "run", *args], cwd=cwd, stdin=slave,
                                     stdout=slave, stderr=slave, env=env, start_new_session=True)
        os.close(slave)
        self.out = bytearray()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        while True:
            try:
                data = os.read(self.master, 65536)
            except OSError:
                return
            if not data:
                return
            self.out += data

    def text(self) -> str:
        return re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", bytes(self.out).decode(errors="replace"))

    def wait_for(self, needle: str, timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if needle in self.text():
                return True
            if self.proc.poll() is not None:
                time.sleep(0.2)
                return needle in self.text()
            time.sleep(0.1)
        return needle in self.text()

    def descendants(self) -> dict[int, str]:
        found, todo = {}, [self.proc.pid]
        while todo:
            pid = todo.pop()
            out = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
            for c in map(int, out):
                try:
                    found[c] = open(f"/proc/{c}/cmdline", "rb").read().replace(b"\0", b" ").decode()
                except OSError:
                    continue
                todo.append(c)
        return found

    def close(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(10)
        os.close(self.master)


@pytest.mark.parametrize("victim", ["firmware", "sim"])
def test_a_sil_that_dies_under_hexsil_run_is_shown_and_exits_non_zero(tmp_path, victim):
    """kill -9 of the firmware process (the SIL reports it in its log and stops with status 3) or
    of the SIL itself (status 128 + 9): the UI says so with the status and the log's last lines, and q ends
    `hexsil run` with that status, the log's tail printed after the UI is gone."""
    term = Terminal(tmp_path, "--backend", "process", "--world", "ideal", "--pty", str(tmp_path / "xbee0"),
                    "--truth-port", str(free_udp_port()))
    try:
        assert term.wait_for("Flight status", FIRST_CONTACT_S), term.text()[-2000:]
        assert term.wait_for("connected", 30), term.text()[-2000:]
        procs = term.descendants()
        fw = [p for p, cmd in procs.items() if "hexsil-fw" in cmd]
        sim = [p for p, cmd in procs.items() if "--multiprocessing-fork" in cmd]        # the SIL's process
        assert len(fw) == 1 and len(sim) == 1, procs
        os.kill(fw[0] if victim == "firmware" else sim[0], signal.SIGKILL)
        assert term.wait_for("THE SIL STOPPED: exit status ", 20), term.text()[-3000:]
        status = int(re.search(r"THE SIL STOPPED: exit status (\d+)", term.text()).group(1))
        if victim == "firmware":      # the SIL saw it, said so in its log and stopped with an error
            assert status == 3 and term.wait_for("firmware process died (exit status -9)", 5)   # serve.py: 3, a SIL error
        else:
            assert status == 128 + signal.SIGKILL
        assert term.proc.poll() is None                                              # it waits for the pilot
        os.write(term.master, b"q")
        assert term.proc.wait(20) == status
        assert term.wait_for(f"hexsil run: the SIL stopped (exit status {status}); the last lines of "
                             "out/run/sim.log:", 5)
        assert "ground-side XBee port:" in (tmp_path / "out/run/sim.log").read_text()
    finally:
        term.close()
