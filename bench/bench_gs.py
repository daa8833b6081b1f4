"""Ground-station frame rate under load: the SIL at pacing 5, so telemetry arrives five times as
fast as in real time (~190 messages/s, ATTITUDE alone at 50 Hz), while the app runs under
Textual's run_test (it renders every frame as in a terminal). Frames are refresh_panels
calls that redrew the 3D view and every panel; the app asks for 25 per second."""
from __future__ import annotations

import asyncio
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hexsil.groundstation.app import GroundStation  # noqa: E402
from hexsil.groundstation.config import GsConfig  # noqa: E402
from tests.support.sil_process import SilProcess  # noqa: E402


async def measure(seconds: float = 10.0) -> tuple[float, float]:
    with tempfile.TemporaryDirectory() as tmp:
        sil = SilProcess(Path(tmp), "--backend", "process", pacing=5.0, listen_truth=False)
        try:
            app = GroundStation(GsConfig(port=str(sil.pty), truth_port=sil.truth_port, tlog=Path(tmp) / "b.tlog"))
            async with app.run_test(size=(160, 48)) as pilot:
                await pilot.pause(1.0)
                await pilot.press("9")
                await pilot.pause(1.0)
                await pilot.press("7")
                f0, t0 = app.frames, time.perf_counter()
                pkts = []
                while time.perf_counter() - t0 < seconds:
                    await pilot.pause(0.5)
                    pkts.append(app.link.snapshot().packets_per_s)
                fps = (app.frames - f0) / (time.perf_counter() - t0)
            return fps, sorted(pkts)[len(pkts) // 2]
        finally:
            sil.stop()


def main() -> int:
    fps, pkts = asyncio.run(measure())
    print(f"ground station: {fps:.1f} frames/s with {pkts:.0f} telemetry messages/s arriving (target >= 20)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
