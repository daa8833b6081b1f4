"""Ground-station frame rate and CPU under load: the SIL at pacing 5, so its telemetry arrives
five times as fast as in real time (ATTITUDE alone at 50 Hz, ~150 messages/s in all, the truth
channel at 250 Hz), while the app runs under Textual's run_test (it composes every frame as in
a terminal), flying: unlocked, climbing, then a forward key.

A frame is one redraw of the 3D view and the panels from the newest snapshot (GroundStation.frame,
on the app's frame clock, FRAME_HZ, when a Telemetry message came since the last frame). CPU is this process's (the
UI, the link thread, Textual's compositor; the SIL is another process) over wall time, in % of
one core (the link thread's share also alone). Medians of 5 windows of 3 s, at 80x24 and 200x50. Goal: >= 30 frames/s, < 25 %.
run_test writes no escape sequences: bench_gs_terminal.py measures the CPU in a real terminal."""
from __future__ import annotations

import asyncio
import os
import statistics
import sys
import tempfile
from contextlib import asynccontextmanager
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from textual import events  # noqa: E402

from hexsil.groundstation.app import GroundStation  # noqa: E402
from hexsil.groundstation.config import GsConfig  # noqa: E402
from tests.support.sil_process import PAPER_FREE, SilProcess  # noqa: E402

PACING = 5.0
WINDOWS, WINDOW_S = 5, 3.0


def thread_cpu(thread) -> float:
    """A thread's CPU time so far, in s (0 if it is not running)."""
    try:
        return time.clock_gettime(time.pthread_getcpuclockid(thread.ident))
    except (AttributeError, TypeError, OSError):
        return 0.0


def key(app, k: str) -> None:
    app.post_message(events.Key(k, k))


@asynccontextmanager
async def unlocked_gs(size: tuple[int, int], pacing: float):
    """The SIL (ideal world) and the app under run_test, unlocked and in standby: (app, pilot, tmp)."""
    with tempfile.TemporaryDirectory() as tmp:
        sil = SilProcess(Path(tmp), *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=pacing,
                         listen_truth=False)
        try:
            app = GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, tlog=Path(tmp) / "b.tlog"))
            async with app.run_test(size=size) as pilot:
                while app.link.snapshot().phase is None:
                    await pilot.pause(0.2)
                key(app, "9")
                while app.link.snapshot().phase != 2:
                    await pilot.pause(0.1)
                yield app, pilot, Path(tmp)
        finally:
            sil.stop()


async def measure(size: tuple[int, int]) -> dict:
    async with unlocked_gs(size, PACING) as (app, pilot, _):
        fps, cpu, msgs, link_cpu = [], [], [], []
        radio = app.link._thread
        for w in range(WINDOWS):
            f0, c0, t0, l0 = app.frames, time.process_time(), time.perf_counter(), thread_cpu(radio)
            while time.perf_counter() - t0 < WINDOW_S:
                key(app, "7" if w < 2 else "5")          # climbing, then forward
                await pilot.pause(0.2)
            dt = time.perf_counter() - t0
            fps.append((app.frames - f0) / dt)
            cpu.append(100 * (time.process_time() - c0) / dt)
            link_cpu.append(100 * (thread_cpu(radio) - l0) / dt)
            msgs.append(app.link.snapshot().packets_per_s)
    return {"fps": statistics.median(fps), "cpu": statistics.median(cpu), "msgs": statistics.median(msgs),
            "att_hz": 10 * PACING, "link": statistics.median(link_cpu), "ms": statistics.median(10 * c / f for c, f in zip(cpu, fps))}


def main() -> int:
    for size in ((80, 24), (200, 50)):
        load = os.getloadavg()[0]
        r = asyncio.run(measure(size))
        print(f"ground station {size[0]}x{size[1]}: {r['fps']:.1f} frames/s, CPU {r['cpu']:.0f} % of a core "
              f"({r['ms']:.1f} ms a frame; of it the link thread {r['link']:.0f} %), {r['msgs']:.0f} telemetry messages/s "
              f"(ATTITUDE {r['att_hz']:.0f} Hz); load average {load:.1f} on {os.cpu_count()} cores "
              f"(goal >= 30 frames/s, < 25 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
