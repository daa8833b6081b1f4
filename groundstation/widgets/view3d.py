"""The 3D view: a braille wireframe of the six arms and rotors in an isometric view that follows
the craft. The camera is on the craft: it stays at the same place on the screen, the ground
grid (world metres, so it slides under a moving craft) and the trail move past it, a pole drops
to the ground (elevation), and H marks home (the takeoff point, the world origin), or, off
screen, a ground line points towards it. The scale follows the height, so the pole and the
grid fit at any distance and height; the craft itself is drawn at a fixed size on the screen.

With no truth channel (a real dongle) there is no position: the telemetry attitude only, over a
fixed grid, and the header says so."""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np
from rich.segment import Segment
from rich.style import Style
from rich.text import Text
from textual.reactive import reactive
from textual.strip import Strip

from hexsil.groundstation.widgets.rows import RowWidget, refresh_rows, text_segments
from hexsil.sil.airframe import load_airframe
from hexsil.sil.airframe.geometry import rotor_positions, spin_signs

COS30, SIN30 = math.cos(math.radians(30)), math.sin(math.radians(30))
ASPECT = 2.0                 # a terminal cell is about twice as tall as it is wide
GRID_STEPS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000)
# a rotor's ring round its arm's tip (body metres): 10 segments
RING = np.array([(0.11 * math.cos(a), 0.11 * math.sin(a), 0.0) for a in np.linspace(0, 2 * math.pi, 11)])


def rotate(q, v):
    """Body vector -> world (NED) by quaternion q = (w, x, y, z); v's components may be arrays
    (then as many vectors)."""
    w, x, y, z = q
    vx, vy, vz = v
    # v' = q v q*, expanded
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz, vz + w * tz + x * ty - y * tx)


def iso(n: float, e: float, up: float) -> tuple[float, float]:
    """World NED -> screen (x right, y down), isometric: north to the upper right."""
    return ((n + e) * COS30, (e - n) * SIN30 - up)


@dataclass(frozen=True)
class Pose:
    """What the view draws: attitude, position (NED metres; None: no truth channel), the trail
    in world coordinates (north, east, height), and where it came from."""
    q: tuple = (1.0, 0.0, 0.0, 0.0)
    pos: tuple | None = None
    trail: tuple = ()
    source: str = "telemetry attitude only"
    stale: str = ""              # not empty: the pose is old (the link is lost), and how old


@dataclass
class Scene:
    """The view in screen cells: segments by style, the hub, and the header text."""
    hub: tuple[float, float]
    segments: dict = field(default_factory=dict)
    header: str = ""
    footer: str = ""
    home_on_screen: bool = False


def scene(arms, spins, pose: Pose, w: int, h: int) -> Scene:
    """The camera on the craft. Pure: the tests call it with any positions."""
    pos = pose.pos
    n0, e0, alt = (pos[0], pos[1], -pos[2]) if pos is not None else (0.0, 0.0, 0.0)
    hub_x, hub_y = w / 2, max(3.0, 0.40 * h)                 # where the craft always is
    below = max(1.0, h - 1.5 - hub_y)                       # cells from the hub to the bottom
    # vertical cells per metre: the pole fits below the hub, and a craft near the ground still
    # has a grid of a few metres round it
    scale = min(below / max(alt, 0.1), below / 3.0) if pos is not None else below / 3.0
    ground_y = hub_y + alt * scale
    sc = Scene(hub=(hub_x, hub_y))

    def to_screen(n, e, up):
        x, y = iso(n - n0, e - e0, up)
        return hub_x + x * scale * ASPECT, ground_y + y * scale

    def line(a, b, style):
        sc.segments.setdefault(style, []).append((*a, *b))

    # the grid: world lines (multiples of the step) round the craft's foot, covering the view
    seen_m = max(w / (2 * scale * ASPECT * COS30), h / scale)
    step = next((s for s in GRID_STEPS if s * 4 >= seen_m), GRID_STEPS[-1])
    half_m = 1.4 * seen_m                                    # the grid's diamond covers the corners
    k0n, k0e, kn = math.floor(n0 / step), math.floor(e0 / step), int(half_m / step) + 1
    lo_n, hi_n, lo_e, hi_e = (k0n - kn) * step, (k0n + kn + 1) * step, (k0e - kn) * step, (k0e + kn + 1) * step
    ks = np.arange(-kn, kn + 2)
    north, east = (k0n + ks) * step, (k0e + ks) * step         # the lines' world positions, as arrays
    sc.segments["grey30"] = np.vstack((np.column_stack((*to_screen(north, lo_e, 0), *to_screen(north, hi_e, 0))),
                                       np.column_stack((*to_screen(lo_n, east, 0), *to_screen(hi_n, east, 0)))))
    # home: an H on the ground at the world origin, or a ground line from the foot towards it
    dist = math.hypot(n0, e0)
    hx, hy = to_screen(0, 0, 0)
    sc.home_on_screen = 1 <= hx < w - 1 and 1 <= hy < h - 1
    r = 1.0 / scale                                          # one cell in metres (vertically)
    if sc.home_on_screen:
        for a, b in (((-r, -r), (r, -r)), ((-r, r), (r, r)), ((0, -r), (0, r))):
            line(to_screen(a[0], a[1], 0), to_screen(b[0], b[1], 0), "magenta")
    if pos is not None and dist > 2 * r:
        reach = min(dist, half_m)
        line(to_screen(n0, e0, 0), to_screen(n0 - n0 / dist * reach, e0 - e0 / dist * reach, 0), "magenta")
    # the trail, in world coordinates (projected as arrays: it is most of the segments)
    if len(pose.trail) > 1:
        tr = np.fromiter(itertools.chain.from_iterable(pose.trail), np.float64, 3 * len(pose.trail)).reshape(-1, 3)
        x = hub_x + ((tr[:, 0] - n0) + (tr[:, 1] - e0)) * COS30 * scale * ASPECT
        y = ground_y + (((tr[:, 1] - e0) - (tr[:, 0] - n0)) * SIN30 - tr[:, 2]) * scale
        xy = np.column_stack((x, y))
        sc.segments["dark_cyan"] = np.hstack((xy[:-1], xy[1:]))
    if pos is not None:
        line(to_screen(n0, e0, 0), (hub_x, hub_y), "yellow")   # the pole: elevation
    # the craft, at a fixed size on the screen: an arm is 16% of the view's height
    kc = 0.16 * h / 0.27

    # every point of the craft in one rotation (numpy arrays): the legs, the arms' tips, the rings
    k = len(arms)
    tips = np.array([(ax, ay, 0.0) for ax, ay, _ in arms]).reshape(k, 3)
    body = np.vstack(((0.0, 0.0, 0.12), tips, (tips[:, None, :] + RING[None, :, :]).reshape(-1, 3)))
    n, e, d = rotate(pose.q, body.T)
    x, y = iso(n, e, -d)
    pts = np.column_stack((hub_x + x * kc * ASPECT, hub_y + y * kc))
    rings = pts[1 + k:].reshape(k, len(RING), 2)
    arm_segs = np.hstack((np.broadcast_to((hub_x, hub_y), (k, 2)), pts[1:1 + k]))     # hub -> tip, (k, 4)
    ring_segs = np.concatenate((rings[:, :-1], rings[:, 1:]), axis=2)                  # (k, ring, 4)
    # m1 and m4 (the front pair in quasi-* mode) in red; the others by spin
    by_style: dict[str, list[int]] = {}
    for i in range(k):
        by_style.setdefault("red" if i in (0, 3) else ("green" if spins[i] < 0 else "blue"), []).append(i)
    for style, arms_of in by_style.items():
        sc.segments[style] = np.vstack((arm_segs[arms_of], ring_segs[arms_of].reshape(-1, 4)))
    line((hub_x, hub_y), tuple(pts[0].tolist()), "white")   # the legs: which way is down
    if pos is None:
        sc.header = f"{pose.source}: no position"
    else:
        bearing = math.degrees(math.atan2(-e0, -n0)) % 360
        sc.header = f"alt {alt:5.1f} m  home {dist:5.0f} m {bearing:03.0f}\N{DEGREE SIGN}"
        sc.footer = f"grid {step:g} m  ({pose.source})"
    if pose.stale:
        sc.header += f" [grey50]{pose.stale}[/]"
    return sc


# the scene's colours by name, drawn as true colours (named ones cost a conversion per segment)
PALETTE = {"grey30": "#4e4e4e", "magenta": "#d75fd7", "dark_cyan": "#00af87", "yellow": "#ffd75f",
           "red": "#ff5f5f", "green": "#87d75f", "blue": "#5f87ff", "white": "#ffffff"}

# braille dots: bit of the dot at (x 0..1, y 0..3) inside a cell (U+2800 + bits)
DOT_BITS = np.array([[0x01, 0x02, 0x04, 0x40], [0x08, 0x10, 0x20, 0x80]], dtype=np.uint8)


STYLE_IDS: dict[str, int] = {}      # a style's number in a raster, the same in every frame (0: none)


def style_id(style: str) -> int:
    return STYLE_IDS.setdefault(style, len(STYLE_IDS) + 1)


class Braille:
    """A braille raster: 2x4 dots a cell, vectorised with numpy. Segments are in cells (floats);
    a cell's dots from every style add up, and its colour is the last style drawn into it."""

    def __init__(self, w: int, h: int) -> None:
        self.w, self.h = w, h
        self.bits = np.zeros((h, w), dtype=np.uint8)
        self.style = np.zeros((h, w), dtype=np.int16)        # 0: none; else style_id

    def draw(self, segments: dict) -> None:
        """All of a scene's segments {style: [(x0, y0, x1, y1), ...]} in one pass, in the dict's
        order (a later style wins a cell). A segment is sampled at n points a dot apart (n at
        most 4 (w + h): a long clipped line is dotted); only the samples that can fall inside
        the raster are made."""
        parts = [(np.asarray(segs, dtype=np.float64).reshape(-1, 4), style) for style, segs in segments.items()
                 if len(segs)]
        if not parts:
            return
        a = np.concatenate([p for p, _ in parts]) * (2.0, 4.0, 2.0, 4.0)     # in dots
        n = np.maximum(np.abs(a[:, 2] - a[:, 0]), np.abs(a[:, 3] - a[:, 1])).astype(np.int64) + 1
        n = np.minimum(n, 4 * (self.w + self.h))                          # clipped lines: bounded
        # the part of each segment inside the raster, as t in [lo, hi] (Liang-Barsky)
        lo, hi = np.zeros(len(a)), np.ones(len(a))
        for p, d, size in ((a[:, 0], a[:, 2] - a[:, 0], 2 * self.w), (a[:, 1], a[:, 3] - a[:, 1], 4 * self.h)):
            moving = d != 0
            with np.errstate(divide="ignore", invalid="ignore"):
                t0, t1 = -p / d, (size - p) / d
            lo = np.where(moving, np.maximum(lo, np.minimum(t0, t1)), lo)
            hi = np.where(moving, np.minimum(hi, np.maximum(t0, t1)), np.where((p >= 0) & (p < size), hi, -1.0))
        m1 = n - 1               # the samples k = 0 .. n - 1 at t = k / (n - 1); one more each side
        k0 = np.clip(np.ceil(lo * m1) - 1, 0, m1).astype(np.int64)
        k1 = np.clip(np.floor(hi * m1) + 1, 0, m1).astype(np.int64)
        cnt = np.where(hi + 1e-9 >= lo, k1 - k0 + 1, 0)
        seg = np.repeat(np.arange(len(a)), cnt)
        k = np.repeat(k0, cnt) + (np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt))
        t = k / np.maximum(n[seg] - 1, 1)
        x = np.floor(a[seg, 0] + (a[seg, 2] - a[seg, 0]) * t).astype(np.int64)
        y = np.floor(a[seg, 1] + (a[seg, 3] - a[seg, 1]) * t).astype(np.int64)
        ok = (x >= 0) & (y >= 0) & (x < 2 * self.w) & (y < 4 * self.h)
        x, y, seg = x[ok], y[ok], seg[ok]
        dots = np.zeros((4 * self.h, 2 * self.w), dtype=bool)
        dots[y, x] = True
        on = np.flatnonzero(dots)                  # each dot once: its bit, summed into its cell, is an or
        dy, dx = np.divmod(on, 2 * self.w)
        self.bits = np.bincount((dy >> 2) * self.w + (dx >> 1), weights=DOT_BITS[dx & 1, dy & 3],
                                minlength=self.h * self.w).astype(np.uint8).reshape(self.h, self.w)
        # each cell's style: the styles in drawing order, so the last drawn stays
        cell = (y >> 2) * self.w + (x >> 1)
        ends = np.searchsorted(seg, np.cumsum([len(p) for p, _ in parts]))
        for (_, style), b0, b1 in zip(parts, [0, *ends[:-1].tolist()], ends.tolist()):
            self.style.flat[cell[b0:b1]] = style_id(style)

    def rows(self) -> tuple[np.ndarray, np.ndarray]:
        """(characters, style ids), a row a cell line. A blank cell takes the style of the dots
        before it (a space shows no colour): fewer segments for the compositor, which handles
        each one."""
        chars = np.where(self.bits > 0, self.bits.astype(np.int32) + 0x2800, 0x20)
        last = np.maximum.accumulate(np.where(self.bits > 0, np.arange(self.w)[None, :], 0), axis=1)
        return chars, np.take_along_axis(self.style, last, axis=1)

    @staticmethod
    def strips(chars: np.ndarray, style: np.ndarray, rows, styles: dict[int, Style],
               labels: dict | None = None) -> list[Strip]:
        """These rows as strips: a segment for each run of one style (the runs of all the rows
        found in one numpy pass). labels {row: (segments, cells)}: that row starts with them, and
        the raster shows after them."""
        if not rows:
            return []
        w = chars.shape[1]
        rows = np.asarray(rows)
        text = chars[rows].astype("<u4").tobytes().decode("utf-32-le")     # the rows, one after another
        sub = style[rows]
        starts = np.ones(sub.shape, dtype=bool)
        starts[:, 1:] = sub[:, 1:] != sub[:, :-1]
        heads = [()] * len(rows)
        for i, r in enumerate(rows.tolist()):
            if labels and r in labels:
                heads[i], c0 = labels[r]
                starts[i, :c0] = False
                if c0 < w:
                    starts[i, c0] = True
        ri, ci = np.nonzero(starts)
        sids = sub[ri, ci].tolist()
        begin = (ri * w + ci).tolist()
        end = [*begin[1:], len(rows) * w]
        segs: list[list[Segment]] = [list(h) for h in heads]
        for i, sid, b0, b1 in zip(ri.tolist(), sids, begin, end):
            segs[i].append(Segment(text[b0:min(b1, (i + 1) * w)], styles[sid]))
        return [Strip(line, w) for line in segs]


class RowStyles(dict):
    """style id -> the rich Style drawn (the base and the palette colour), made once."""

    def __init__(self, base: Style) -> None:
        super().__init__()
        self[0] = self.base = base

    def __missing__(self, sid: int) -> Style:
        name = next(n for n, i in STYLE_IDS.items() if i == sid)
        st = self[sid] = self.base + Style.parse(PALETTE.get(name, name))
        return st


class CraftView(RowWidget):
    """Redraws whenever its pose changes (a reactive attribute the app sets): the scene is
    rasterised, and only the cell rows that differ from the last frame's are made into strips
    (render_line hands them out) and repainted; the others, and the border, stay as they are."""

    pose: reactive[Pose | None] = reactive(None, always_update=True, layout=False, repaint=False)

    def __init__(self, airframe: str = "paper_table1", frame: str | None = None, **kw) -> None:
        super().__init__(**kw)
        af = load_airframe(airframe)          # the frame that flies, not the default one
        if frame:
            af = af.with_geometry(frame)
        self.arms = [tuple(p) for p in rotor_positions(af)]
        self.spins = list(spin_signs(af))
        self.frames = 0
        self.last_scene: Scene | None = None
        self._chars = self._style = None      # the raster the rows were made from (Braille.rows)
        self._labels_shown: dict = {}         # and its header and footer: {row: markup}
        self._drawn_for = None                # (width, height, base style) of the rows
        self._labels: dict = {}               # header/footer markup -> (segments, cells), this size
        self._styles = RowStyles(Style())
        self._base: Style | None = None       # this widget's rich style, until its styles change

    def notify_style_update(self) -> None:
        super().notify_style_update()
        self._base = None

    def on_resize(self, event) -> None:
        if self.pose is not None:
            self.watch_pose(self.pose)

    def _label(self, markup: str, w: int, base: Style) -> tuple[list[Segment], int]:
        got = self._labels.get(markup)
        if got is None:
            text = Text.from_markup(markup) if "[" in markup else Text(markup)
            text.truncate(w)
            got = (text_segments(text, base, self.app.console), text.cell_len)
            if len(self._labels) > 64:
                self._labels.clear()
            self._labels[markup] = got
        return got

    def watch_pose(self, pose: Pose | None) -> None:
        w, h = self.size.width, self.size.height
        if pose is None or w < 10 or h < 6:
            return
        sc = scene(self.arms, self.spins, pose, w, h)
        self.last_scene = sc
        self.frames += 1
        raster = Braille(w, h)
        raster.draw(sc.segments)
        if self._base is None:                # (walking the ancestors' styles each frame is costly)
            self._base = self.rich_style
        base = self._base
        drawn_for = (w, h, base)
        if drawn_for != self._drawn_for:
            self._drawn_for, self.rows, self._labels = drawn_for, [], {}
            self._styles = RowStyles(base)
        labels = {0: sc.header, h - 1: f"[grey50]{sc.footer}[/]" if sc.footer else ""}
        chars, style = raster.rows()
        full = not self.rows
        if full:
            changed = list(range(h))
        else:
            differ = (chars != self._chars).any(axis=1) | (style != self._style).any(axis=1)
            for row, markup in labels.items():
                differ[row] |= markup != self._labels_shown.get(row)
            changed = np.flatnonzero(differ).tolist()
        strips = self.rows if not full else [None] * h
        heads = {row: self._label(markup, w, base) for row, markup in labels.items() if markup}
        for row, strip in zip(changed, Braille.strips(chars, style, changed, self._styles, heads)):
            strips[row] = strip
        self.rows, self._chars, self._style, self._labels_shown = strips, chars, style, labels
        if full:
            self.refresh()
        else:
            refresh_rows(self, changed, w)

