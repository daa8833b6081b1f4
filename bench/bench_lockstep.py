"""Lockstep round trips between Python and the firmware process, and the firmware's CPU when
the SIL is paced to real time.

- `cat`: a bare pipe round trip to another process (the floor for any pipe transport);
- pipe / shm: FirmwareProcess.step over each transport (a full STEP, called from Python);
- paced CPU: `hexsil sim --pacing 1` for 8 s; the firmware process's CPU time over wall time.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hexsil.sil.backends import FirmwareProcess, build_host  # noqa: E402

N = 20000


def cat_round_trip_us() -> float:
    p = subprocess.Popen(["cat"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, bufsize=0)
    fi, fo = p.stdin.fileno(), p.stdout.fileno()
    t0 = time.perf_counter()
    for _ in range(N):
        os.write(fi, b"x" * 40)
        os.read(fo, 100)
    dt = (time.perf_counter() - t0) / N * 1e6
    p.kill()
    return dt


def step_us(transport: str) -> float:
    runs = []
    for _ in range(3):
        fw = FirmwareProcess(build_host(), transport=transport)
        t, t0 = 0, time.perf_counter()
        for _ in range(N):
            t += 2500
            fw.step(t, [512, 512, 409])
        runs.append((time.perf_counter() - t0) / N * 1e6)
        fw.close()
    return statistics.median(runs)


def paced_firmware_cpu() -> float:
    sim = subprocess.Popen([sys.executable, "-m", "hexsil", "sim", "--no-pty", "--truth-port", "0", "--pacing", "1",
                            "--duration", "8", "--board", "paper", "--mount", "free"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           cwd=Path(__file__).resolve().parents[1])
    time.sleep(4.0)
    kids = subprocess.run(["pgrep", "-P", str(sim.pid)], capture_output=True, text=True).stdout.split()
    def cpu(pid: str) -> float:
        f = open(f"/proc/{pid}/stat").read().split()
        return (int(f[13]) + int(f[14])) / os.sysconf("SC_CLK_TCK")
    c0, w0 = cpu(kids[0]), time.monotonic()
    time.sleep(3.0)
    share = (cpu(kids[0]) - c0) / (time.monotonic() - w0)
    sim.wait(timeout=30)
    return share * 100


def main() -> int:
    print(f"lockstep: pipe round trip via cat {cat_round_trip_us():.1f} us; FirmwareProcess.step "
          f"over pipes {step_us('pipe'):.1f} us, over shared memory {step_us('shm'):.1f} us (medians)")
    print(f"firmware process CPU at pacing 1.0: {paced_firmware_cpu():.1f} % of one core")
    return 0


if __name__ == "__main__":
    sys.exit(main())
