"""Repainting by cell row: a widget that hands out its own strips (render_line) repaints only
the rows whose strip changed, so Textual's compositor renders those lines alone and keeps the
rest (and the border) from its cache.

`RowWidget` also draws those rows past Textual's styles cache: a content row is its strip
between the border and padding cells the cache itself makes for that row (taken once per size
and style). The cache's generic pass over each line (border, padding, tint, opacity, hatch,
filters) cost more than making the line: with the 3D view's rows, 200x50 took 31-33 % of a core
in tmux and 23-26 % without (bench/bench_gs_terminal.py). Only for a plain style: a widget with
a tint, an opacity or a hatch goes through the cache as before."""
from __future__ import annotations

from rich.segment import Segment
from rich.style import Style
from rich.text import Text
from textual.geometry import Region
from textual.strip import Strip
from textual.widget import Widget


class RowWidget(Widget):
    """A widget whose content is `self.rows`, a strip a content row (set by the subclass, which
    refreshes the rows it changed: refresh_rows)."""

    def __init__(self, **kw) -> None:
        super().__init__(**kw)
        self.rows: list[Strip] = []
        self._edges: tuple[list, list] | None = None     # the cells left and right of a content row
        self._lines_made: dict[int, tuple[Strip, Strip]] = {}   # row -> (its content strip, the line made of it)

    def notify_style_update(self) -> None:
        super().notify_style_update()
        self._edges = None
        self._lines_made = {}

    def _on_resize(self, event) -> None:
        self._edges = None
        self._lines_made = {}

    def render_line(self, y: int) -> Strip:
        if y < len(self.rows):
            return self.rows[y]
        return Strip.blank(self.size.width, self.rich_style)

    def _plain(self) -> bool:
        st = self.styles
        return (not st.tint.a and self.opacity == 1.0 and st.text_opacity == 1.0
                and not (st.has_rule("hatch") and st.hatch != "none"))

    def render_lines(self, crop: Region) -> list[Strip]:
        off, h, outer_w = self.content_offset, self.size.height, self.outer_size.width
        if len(self.rows) != h or not self.rows:
            return super().render_lines(crop)
        if self._edges is None:
            if not self._plain():
                return super().render_lines(crop)
            row = super().render_lines(Region(0, off.y, outer_w, 1))[0]
            self._edges = (list(row.crop(0, off.x)), list(row.crop(off.x + self.size.width, outer_w)))
        left, right = self._edges
        filters, background = self.get_line_filters(), self.background_colors[1]
        out = []
        for y in crop.line_range:
            if not 0 <= y - off.y < h:          # border and padding rows: the cache's own
                out.append(super().render_lines(Region(crop.x, y, crop.width, 1))[0])
                continue
            content = self.rows[y - off.y]
            made = self._lines_made.get(y)
            if made is not None and made[0] is content:   # (the compositor asks for every row each time)
                strip = made[1]
            else:
                strip = content
                for f in filters:
                    strip = strip.apply_filter(f, background)
                strip = Strip([*left, *strip, *right], outer_w)
                self._lines_made[y] = (content, strip)
            out.append(strip if crop.column_span == (0, outer_w) else strip.crop(crop.x, crop.right))
        return out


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
