"""The ground station's CPU in a real terminal: bench_gs.py runs the app under Textual's run_test,
which composes every frame but writes nothing; here `hexsil gs` runs in tmux (a real pty at
80x24 and 200x50), so the escape sequences of every changed line are made and written too.

The same flight as bench_gs.py: the SIL at pacing 5 (ATTITUDE at 50 Hz, the truth at 250 Hz),
unlocked with 9, then 7 (climb) and 5 (forward) sent every 0.2 s as a held key would. CPU is the
ground-station process's (utime + stime from /proc, so the UI and the link thread; not tmux's),
over wall time, in % of one core: the median of 5 windows of 3 s. The frame rate is
bench_gs.py's (the same code draws; it is not visible from outside the process)."""
from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.support.sil_process import PAPER_FREE, SilProcess  # noqa: E402

PACING = 5.0
WINDOWS, WINDOW_S = 5, 3.0
TICK = os.sysconf("SC_CLK_TCK")


def tmux(*args: str) -> str:
    return subprocess.run(["tmux", *args], capture_output=True, text=True, check=True).stdout


def cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK          # utime, stime


def wait_pane(session: str, text: str, timeout: float) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if text in tmux("capture-pane", "-p", "-t", session):
            return
        time.sleep(0.2)
    raise TimeoutError(f"{text!r} never showed:\n" + tmux("capture-pane", "-p", "-t", session))


def measure(size: tuple[int, int]) -> float:
    session = f"hexsil-bench-{os.getpid()}"
    with tempfile.TemporaryDirectory() as tmp:
        sil = SilProcess(Path(tmp), *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=PACING,
                         listen_truth=False)
        gs = [str(ROOT / ".venv/bin/hexsil"), "gs", "--port", str(sil.pty), "--truth-port", str(sil.truth_port),
              "--tlog", str(Path(tmp) / "b.tlog")]
        try:
            tmux("new-session", "-d", "-s", session, "-x", str(size[0]), "-y", str(size[1]), *gs)
            pid = int(tmux("list-panes", "-t", session, "-F", "#{pane_pid}").split()[0])
            wait_pane(session, "connected", 120)
            tmux("send-keys", "-t", session, "9")
            wait_pane(session, "UNLOCKED", 30)
            cpu = []
            for w in range(WINDOWS):
                c0, t0 = cpu_s(pid), time.monotonic()
                while time.monotonic() - t0 < WINDOW_S:
                    tmux("send-keys", "-t", session, "7" if w < 2 else "5")
                    time.sleep(0.2)
                cpu.append(100 * (cpu_s(pid) - c0) / (time.monotonic() - t0))
            return statistics.median(cpu)
        finally:
            subprocess.run(["tmux", "kill-session", "-t", session], capture_output=True)
            sil.stop()


def main() -> int:
    if shutil.which("tmux") is None:          # (not in tools/apt-packages.txt: running needs no tmux)
        print("bench_gs_terminal: skipped, tmux is not installed (apt-get install tmux)")
        return 0
    for size in ((80, 24), (200, 50)):
        load = os.getloadavg()[0]
        print(f"ground station in a real terminal (tmux) {size[0]}x{size[1]}: CPU {measure(size):.0f} % of a core; "
              f"load average {load:.1f} on {os.cpu_count()} cores (goal < 25 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
