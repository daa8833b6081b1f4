"""Repainting by cell row: a widget that hands out its own strips (render_line) repaints only
the rows whose strip changed, so Textual's compositor renders those lines alone and keeps the
rest (and the border) from its cache."""
from __future__ import annotations

from rich.segment import Segment
from rich.style import Style
from rich.text import Text
from textual.geometry import Region
from textual.strip import Strip
from textual.widget import Widget


def runs(rows: list[int]) -> list[tuple[int, int]]:
    """Sorted rows as runs of consecutive ones, (first, past the last)."""
    out: list[list[int]] = []
    for r in rows:
        if out and out[-1][1] == r:
            out[-1][1] = r + 1
        else:
            out.append([r, r + 1])
    return [(a, b) for a, b in out]


def refresh_rows(widget: Widget, rows: list[int], width: int) -> None:
    """Repaint these content rows of the widget (sorted), a region for each run."""
    for y0, y1 in runs(rows):
        widget.refresh(Region(0, y0, width, y1 - y0))


def text_segments(text: Text, base: Style, console) -> list[Segment]:
    """A one-line Text as segments over the widget's own style."""
    return [Segment(t, base + st if st else base) for t, st, _ in text.render(console)]
