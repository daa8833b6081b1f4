"""The emulator's --stats lines (firmware/emulator/board.c), parsed one way for every test.

The board prints two lines at its end: `hexsil-avr-board stats: k=v ...` (the run, the ticks,
the stack) and `hexsil-avr-board parts: k=v ...` (the fast loop, the bookkeeping, each task).
Each is read on its own line, so one never takes the other's words for its own."""
from __future__ import annotations

import re


def board_line(stderr_text: str, which: str = "stats") -> dict[str, str]:
    """The `which` line ("stats" or "parts") as a dict of its k=v words (the values as text)."""
    m = re.search(rf"hexsil-avr-board {which}: (.*)", stderr_text)
    assert m, f"no '{which}:' line in the board's stderr: {stderr_text[-400:]!r}"
    return dict(kv.split("=", 1) for kv in m.group(1).split())


def board_figures(stderr_text: str, *which: str) -> dict[str, float]:
    """The lines' values as numbers, merged (default: both lines)."""
    out: dict[str, float] = {}
    for w in which or ("parts", "stats"):
        out.update({k: float(v) for k, v in board_line(stderr_text, w).items()})
    return out
