"""The 3D view: a braille wireframe of the six arms and rotors, in an isometric view of the
world, with the ground grid, a pole down to the ground (elevation) and the trail."""
from __future__ import annotations

import math

from textual_hires_canvas import Canvas

from hexsil.sil.airframe import load_airframe
from hexsil.sil.airframe.geometry import rotor_positions, spin_signs

COS30, SIN30 = math.cos(math.radians(30)), math.sin(math.radians(30))


def rotate(q, v):
    """Body vector -> world (NED) by quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    vx, vy, vz = v
    # v' = q v q*, expanded
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz, vz + w * tz + x * ty - y * tx)


def iso(n: float, e: float, up: float) -> tuple[float, float]:
    """World NED -> screen (x right, y down), isometric: north to the upper right."""
    return ((n + e) * COS30, (e - n) * SIN30 - up)


def quat_from_euler(roll: float, pitch: float, yaw: float):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy)


class CraftView(Canvas):
    """Draws from (quaternion, position NED or None, trail) on every refresh."""

    def __init__(self, airframe: str = "paper_table1", frame: str | None = None, **kw) -> None:
        super().__init__(60, 20, **kw)
        af = load_airframe(airframe)          # the frame that flies, not the default one
        if frame:
            af = af.with_geometry(frame)
        self.arms = [tuple(p) for p in rotor_positions(af)]
        self.spins = list(spin_signs(af))
        self.frames = 0

    def on_resize(self, event) -> None:
        self.reset(size=event.size)

    CRAFT_CELLS = 0.16       # an arm is drawn this fraction of the view's height: life size
                             # would be a dot at flight altitudes

    def draw(self, q, pos, trail, source: str) -> None:
        """q: attitude (w, x, y, z); pos: NED metres or None (telemetry only); trail: (n, e, alt)."""
        w, h = self.size.width, self.size.height
        if w < 10 or h < 6:
            return
        self.frames += 1
        n0, e0, alt = (pos[0], pos[1], -pos[2]) if pos is not None else (0.0, 0.0, 1.5)
        span = max(4.0, alt * 1.3 + 1.5)                    # fit the altitude: at least 4 m tall
        scale = (h - 2) / span                              # cells per metre, vertically
        aspect = 2.0                                        # a cell is about twice as tall as wide
        cx, ground_y = w / 2, h - 1.5

        def to_screen(n, e, up):
            x, y = iso(n - n0, e - e0, up)
            return cx + x * scale * aspect, ground_y + y * scale

        by_style: dict[str, list] = {}

        def line(a, b, style):
            by_style.setdefault(style, []).append((*a, *b))

        step = next(v for v in (0.5, 1, 2, 5, 10, 20, 50, 100) if v * 6 >= span)   # ground grid
        for k in range(-2, 3):
            line(to_screen(k * step, -2 * step, 0), to_screen(k * step, 2 * step, 0), "grey35")
            line(to_screen(-2 * step, k * step, 0), to_screen(2 * step, k * step, 0), "grey35")
        hub = to_screen(0, 0, alt)
        line(to_screen(0, 0, 0), hub, "yellow")             # the pole: elevation
        pts = [to_screen(tn, te, ta) for tn, te, ta in list(trail)[-200:]]
        for a, b in zip(pts, pts[1:]):
            line(a, b, "dark_cyan")
        k = self.CRAFT_CELLS * h / 0.27                    # craft cells per metre

        def craft(v):
            n, e, d = rotate(q, v)
            x, y = iso(n, e, -d)
            return hub[0] + x * k * aspect, hub[1] + y * k

        for i, (ax, ay, _) in enumerate(self.arms):
            # m1 and m4 (the front pair in quasi-* mode) in red; the others by spin
            style = "red" if i in (0, 3) else ("green" if self.spins[i] < 0 else "blue")
            line(hub, craft((ax, ay, 0.0)), style)
            ring = [craft((ax + 0.11 * math.cos(a), ay + 0.11 * math.sin(a), 0.0))
                    for a in (2 * math.pi * j / 10 for j in range(11))]
            for a, b in zip(ring, ring[1:]):
                line(a, b, style)
        line(hub, craft((0.0, 0.0, 0.12)), "white")         # the legs: which way is down
        with self.batch_refresh():
            self.reset(refresh=False)
            for style, segs in by_style.items():
                self.draw_hires_lines(segs, style=style)
            self.write_text(1, 0, f"[b]3D view [/b]({source})   altitude {alt:5.1f} m   grid {step:g} m")
