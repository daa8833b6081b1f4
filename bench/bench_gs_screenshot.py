"""Not a benchmark: it takes the README's screenshot (docs/screenshot.png) at 80x24, after a
drift of more than 100 m, and checks the craft is in frame. The SIL flies the ideal world at
pacing 4: unlock, climb, a forward push, then the craft coasts (the ideal world has no drag).

    .venv/bin/python bench/bench_gs_screenshot.py --take [out.png]

Textual saves an SVG; rsvg-convert (Debian: librsvg2-bin) turns it into the PNG, with DejaVu
Sans Mono for the font and its fallback for the braille. Without --take (bench/run_all.py runs
every bench_*.py) it does nothing."""
from __future__ import annotations

import asyncio
import math
import re
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_gs import key, unlocked_gs  # noqa: E402

PACING, DRIFT_M, SIZE = 4.0, 100.0, (80, 24)
OUT = Path(__file__).resolve().parents[1] / "docs" / "screenshot.png"


async def hold(pilot, app, k: str, sim_s: float) -> None:
    end = time.monotonic() + sim_s / PACING
    while time.monotonic() < end:
        key(app, k)
        await pilot.pause(0.1)


def svg_for_rsvg(svg: str) -> str:
    """Textual's SVG names Fira Code (a web font); leading no-break spaces, which librsvg drops,
    become an x offset of as many cells."""
    svg = svg.replace('"Fira Code"', '"DejaVu Sans Mono"').replace("Fira Code, monospace", "DejaVu Sans Mono")
    first = re.search(r'textLength="([\d.]+)"[^>]*>([^<]+)</text>', svg)
    cell = float(first.group(1)) / len(first.group(2).replace("&#160;", " "))

    def shift(m) -> str:
        n = len(m.group(4)) // len("&#160;")
        return f'{m.group(1)}x="{float(m.group(2)) + n * cell:.1f}"{m.group(3)}>'

    return re.sub(r'(<text[^>]*?)x="([\d.]+)"([^>]*?)>((?:&#160;)+)', shift, svg)


async def take(out: Path) -> str:
    async with unlocked_gs(SIZE, PACING) as (app, pilot, tmp):
        await hold(pilot, app, "7", 12.0)
        await hold(pilot, app, "5", 3.0)
        t0 = time.monotonic()
        while math.hypot(app.link.snapshot().truth.x, app.link.snapshot().truth.y) < DRIFT_M * 1.2:
            assert time.monotonic() - t0 < 60, "no drift"
            await pilot.pause(0.2)
        key(app, "2")                                      # a key shown active
        await pilot.pause(0.3)
        s = app.link.snapshot()
        drift = math.hypot(s.truth.x, s.truth.y)
        sc = app.query_one("#view3d").last_scene
        view = app.query_one("#view3d").size
        assert drift > DRIFT_M and 0 <= sc.hub[0] < view.width and 0 <= sc.hub[1] < view.height
        svg = Path(app.save_screenshot(filename="gs.svg", path=str(tmp))).read_text()
        fixed = tmp / "fixed.svg"
        fixed.write_text(svg_for_rsvg(svg))
        subprocess.run(["rsvg-convert", "-z", "1.0", str(fixed), "-o", str(out)], check=True)
    return f"{out}: {SIZE[0]}x{SIZE[1]}, drift {drift:.0f} m, altitude {s.altitude:.1f} m, craft at {sc.hub}"


def main() -> int:
    if "--take" not in sys.argv[1:]:
        print("bench_gs_screenshot: not a benchmark; --take [out.png] takes the README's screenshot")
        return 0
    rest = [a for a in sys.argv[1:] if a != "--take"]
    print(asyncio.run(take(Path(rest[0]) if rest else OUT)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
