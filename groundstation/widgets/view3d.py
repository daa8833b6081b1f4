"""The 3D view: a braille wireframe of the six arms and rotors in an isometric view that follows
the craft. The camera is on the craft: it stays at the same place on the screen, the ground
grid (world metres, so it slides under a moving craft) and the trail move past it, a pole drops
to the ground (elevation), and H marks home (the takeoff point, the world origin), or, off
screen, a ground line points towards it. The scale follows the height, so the pole and the
grid fit at any distance and height; the craft itself is drawn at a fixed size on the screen.

With no truth channel (a real dongle) there is no position: the telemetry attitude only, over a
fixed grid, and the header says so."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from textual.reactive import reactive
from textual_hires_canvas import Canvas

from hexsil.sil.airframe import load_airframe
from hexsil.sil.airframe.geometry import rotor_positions, spin_signs

COS30, SIN30 = math.cos(math.radians(30)), math.sin(math.radians(30))
ASPECT = 2.0                 # a terminal cell is about twice as tall as it is wide
GRID_STEPS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000)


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
    half_m = max(w / (2 * scale * ASPECT * COS30), h / scale) * 1.2
    step = next((s for s in GRID_STEPS if s * 6 >= half_m), GRID_STEPS[-1])
    k0n, k0e, kn = math.floor(n0 / step), math.floor(e0 / step), int(half_m / step) + 2
    lo_n, hi_n, lo_e, hi_e = (k0n - kn) * step, (k0n + kn + 1) * step, (k0e - kn) * step, (k0e + kn + 1) * step
    for k in range(-kn, kn + 2):
        line(to_screen((k0n + k) * step, lo_e, 0), to_screen((k0n + k) * step, hi_e, 0), "grey30")
        line(to_screen(lo_n, (k0e + k) * step, 0), to_screen(hi_n, (k0e + k) * step, 0), "grey30")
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
    # the trail, in world coordinates
    pts = [to_screen(tn, te, ta) for tn, te, ta in pose.trail]
    for a, b in zip(pts, pts[1:]):
        line(a, b, "dark_cyan")
    if pos is not None:
        line(to_screen(n0, e0, 0), (hub_x, hub_y), "yellow")   # the pole: elevation
    # the craft, at a fixed size on the screen: an arm is 16% of the view's height
    kc = 0.16 * h / 0.27

    def craft(v):
        n, e, d = rotate(pose.q, v)
        x, y = iso(n, e, -d)
        return hub_x + x * kc * ASPECT, hub_y + y * kc

    for i, (ax, ay, _) in enumerate(arms):
        # m1 and m4 (the front pair in quasi-* mode) in red; the others by spin
        style = "red" if i in (0, 3) else ("green" if spins[i] < 0 else "blue")
        line((hub_x, hub_y), craft((ax, ay, 0.0)), style)
        ring = [craft((ax + 0.11 * math.cos(a), ay + 0.11 * math.sin(a), 0.0))
                for a in (2 * math.pi * j / 10 for j in range(11))]
        for a, b in zip(ring, ring[1:]):
            line(a, b, style)
    line((hub_x, hub_y), craft((0.0, 0.0, 0.12)), "white")   # the legs: which way is down
    if pos is None:
        sc.header = f"{pose.source}: no position"
    else:
        bearing = math.degrees(math.atan2(-e0, -n0)) % 360
        sc.header = f"alt {alt:5.1f} m  home {dist:5.0f} m {bearing:03.0f}\N{DEGREE SIGN}"
        sc.footer = f"grid {step:g} m  ({pose.source})"
    if pose.stale:
        sc.header += f" [grey50]{pose.stale}[/]"
    return sc


class CraftView(Canvas):
    """Redraws whenever its pose changes (a reactive attribute the app sets)."""

    pose: reactive[Pose | None] = reactive(None, always_update=True, layout=False, repaint=False)

    def __init__(self, airframe: str = "paper_table1", frame: str | None = None, **kw) -> None:
        super().__init__(60, 20, **kw)
        af = load_airframe(airframe)          # the frame that flies, not the default one
        if frame:
            af = af.with_geometry(frame)
        self.arms = [tuple(p) for p in rotor_positions(af)]
        self.spins = list(spin_signs(af))
        self.frames = 0
        self.last_scene: Scene | None = None

    def on_resize(self, event) -> None:
        self.reset(size=event.size)
        if self.pose is not None:
            self.watch_pose(self.pose)

    def draw(self, q, pos, trail, source: str) -> None:
        """q: attitude (w, x, y, z); pos: NED metres or None (telemetry only); trail: (n, e, alt)."""
        self.pose = Pose(tuple(q), None if pos is None else tuple(pos), tuple(trail), source)

    def watch_pose(self, pose: Pose | None) -> None:
        w, h = self.size.width, self.size.height
        if pose is None or w < 10 or h < 6:
            return
        sc = scene(self.arms, self.spins, pose, w, h)
        self.last_scene = sc
        self.frames += 1
        with self.batch_refresh():
            self.reset(refresh=False)
            for style, segs in sc.segments.items():
                self.draw_hires_lines(segs, style=style)
            self.write_text(0, 0, sc.header)
            if sc.footer:
                self.write_text(0, h - 1, f"[grey50]{sc.footer}[/]")
