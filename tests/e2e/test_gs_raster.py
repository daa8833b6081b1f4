"""The 3D view's braille raster and its row strips, dot by dot."""
import numpy as np
from rich.segment import Segment
from rich.style import Style

from hexsil.groundstation.widgets.view3d import Braille, RowStyles, style_id


def glyph(bits: int) -> str:
    return chr(0x2800 + bits)


def test_dots_land_in_their_cells_with_the_braille_bits():
    r = Braille(4, 2)
    # a horizontal line on the top dot row across two cells, a vertical one down the right
    # dot column of cell (row 1, col 3)
    r.draw({"red": [(0.0, 0.0, 1.99, 0.0)], "blue": [(3.75, 1.0, 3.75, 1.99)]})
    assert r.bits[0].tolist() == [0x01 | 0x08, 0x01 | 0x08, 0, 0]
    assert r.bits[1].tolist() == [0, 0, 0, 0x08 | 0x10 | 0x20 | 0x80]
    chars, styles = r.rows()
    assert "".join(map(chr, chars[0])) == glyph(0x09) * 2 + "  "
    assert styles[1, 3] == style_id("blue") and styles[0, 0] == style_id("red")
    assert styles[0, 3] == style_id("red")          # a blank keeps the colour of the dots before it


def test_a_later_style_wins_a_shared_cell_and_far_lines_are_clipped():
    r = Braille(10, 5)
    r.draw({"grey30": [(-5.0, 2.3, 15.0, 2.3)], "yellow": [(5.2, 2.3, 5.2, 2.3)]})
    assert (r.bits[2] == 0x02 | 0x10).all()                 # dot row 1 of every cell of row 2: the grey line
    assert r.style[2, 5] == style_id("yellow") and r.style[2, 4] == style_id("grey30")
    assert int(r.bits.astype(int).sum()) == (0x02 | 0x10) * 10     # nothing else: the ends fell outside


def test_strips_keep_the_runs_and_put_a_label_first():
    r = Braille(12, 3)
    r.draw({"red": [(0.0, 1.0, 11.99, 1.0)], "green": [(6.0, 1.0, 11.99, 1.0)]})
    chars, styles = r.rows()
    st = RowStyles(Style())
    label = ([Segment("alt", Style(bold=True))], 3)
    top, mid = Braille.strips(chars, styles, [0, 1], st, {1: label})
    assert top.text == " " * 12 and top.cell_length == 12
    assert mid.text == "alt" + glyph(0x09) * 9 and mid.cell_length == 12
    runs = [(s.text, s.style) for s in mid]
    assert runs[0] == ("alt", Style(bold=True))
    assert [t for t, _ in runs[1:]] == [glyph(0x09) * 3, glyph(0x09) * 6]      # red from the label, then green
    assert runs[1][1] == st[style_id("red")] and runs[2][1] == st[style_id("green")]
    assert Braille.strips(chars, styles, [], st) == []


def test_the_raster_matches_a_plain_reference_over_random_scenes():
    rng = np.random.default_rng(7)
    for _ in range(50):
        w, h = int(rng.integers(5, 60)), int(rng.integers(3, 30))
        segs = [tuple(rng.uniform(-10, 70, 4)) for _ in range(int(rng.integers(1, 20)))]
        r = Braille(w, h)
        r.draw({"red": segs})
        ref = np.zeros((h, w), dtype=np.uint8)
        bit = [[0x01, 0x02, 0x04, 0x40], [0x08, 0x10, 0x20, 0x80]]
        for x0, y0, x1, y1 in segs:                     # the same samples, one at a time
            a = np.array((x0, y0, x1, y1)) * (2, 4, 2, 4)
            n = min(int(max(abs(a[2] - a[0]), abs(a[3] - a[1]))) + 1, 4 * (w + h))
            for k in range(n):
                t = k / max(n - 1, 1)
                x, y = int(np.floor(a[0] + (a[2] - a[0]) * t)), int(np.floor(a[1] + (a[3] - a[1]) * t))
                if 0 <= x < 2 * w and 0 <= y < 4 * h:
                    ref[y // 4, x // 2] |= bit[x % 2][y % 4]
        assert (r.bits == ref).all()


async def test_the_views_own_content_rows_are_the_lines_textuals_styles_cache_makes():
    """RowWidget.render_lines draws the content rows itself (between the border's and padding's
    cells): cell for cell the same text and style as Textual's styles cache, at two sizes, after
    a resize and for a crop; for the 3D view and for a text panel with padding."""
    from textual.app import App
    from textual.geometry import Region
    from textual.widget import Widget

    from hexsil.groundstation.state import Snapshot
    from hexsil.groundstation.widgets.panels import StatusPanel
    from hexsil.groundstation.widgets.view3d import CraftView, Pose

    class ViewApp(App):
        CSS = """CraftView { border: round $accent; border-title-align: left; width: 1fr; height: 1fr; }
                 StatusPanel { border: round $primary; padding: 0 1; width: 1fr; height: 1fr; }"""

        def compose(self):
            yield CraftView(id="v")
            yield StatusPanel(id="s")

    def cells(strips):
        return [[(ch, seg.style) for seg in strip for ch in seg.text] for strip in strips]

    app = ViewApp()
    async with app.run_test(size=(80, 24)) as pilot:
        view, panel = app.query_one(CraftView), app.query_one(StatusPanel)
        view.border_title = "3D view"
        for size in ((80, 24), (123, 41)):
            await pilot.resize_terminal(*size)
            await pilot.pause()
            trail = tuple((0.5 * i, 0.2 * i, 3.0 + 0.05 * i) for i in range(60))
            view.pose = Pose((0.99, 0.05, 0.1, 0.0), (30.0, 12.0, -6.0), trail, "truth channel")
            panel.snap = Snapshot()
            await pilot.pause()
            for w in (view, panel):
                whole = Region(0, 0, *w.outer_size)
                ours = w.render_lines(whole)
                w._styles_cache.clear()
                theirs = Widget.render_lines(w, whole)
                assert w._edges is not None and len(ours) == w.outer_size.height
                assert len(w.rows) == w.size.height                                # (its own path)
                assert cells(ours) == cells(theirs)
                part = Region(3, 2, 20, 5)
                assert cells(w.render_lines(part)) == cells(Widget.render_lines(w, part))
            assert panel.content_offset.x == 2 and "no data" in "".join(ch for ch, _ in cells(ours)[1])
