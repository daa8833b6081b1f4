"""Scenarios: the SIL's autotest. A TOML file (or the same as Python) scripts keys, link and
plant faults at simulated times and asserts on the flight.

    name = "paper-5.2-pitch"
    duration_s = 12.0
    [sim]                      # optional: any SimConfig field (board, mount, frame, seed, baud, world, ...);
    board = "paper"            # gyro (the default) | paper; an option given on the command line wins
    mount = "free"             # over its field here (run.scenario_config); no mount anywhere: the
                               # board's home (the paper's: the seat); params = ["SIM_WIND_SPD=3"]
    world = "ideal"            # realistic (the default) | ideal: the paper's world
    vert_mode = "paper"        # rate (the default): keys 7/8 a climb rate | paper: its collective
    [[event]]
    t = 0.5
    do = "unlock"              # unlock | lock | hold | raw | param | silence | outage | reset
    [[event]]
    t = 2.5
    do = "hold"
    keys = [7]
    for_s = 0.05
    [[check]]
    t = 6.0
    expect = "pitch_deg < -5 and vx > 0"

`do = "param"` sets SIM_* parameters (set = ["SIM_WIND_SPD=3"]) at t. `do = "reset"` is the SIL's
reset (its control channel, docs/sil.md): at the firmware's first exchange at or after t, the
craft back home, level, at rest (the plant's initial state, its random streams drawn again from
the seed; the SIM_* parameters in force stay) and the firmware rebooted on its board (a real
reboot on every backend, as after a watchdog reset: its clock and time since boot from 0, its
EEPROM kept). Refused while the firmware reports itself unlocked, unless `force = true`. A
control log's [[event]] tables (out/runs/*.control.toml) are events of these two kinds, at the
time each acted: `load_control_log` reads them, to fly a run again with the same requests.

Check expressions see: t, x, y, z, alt, vx, vy, vz, roll_deg, pitch_deg, yaw_deg, p, q, r,
rpm1..rpm6, on_ground, touchdowns (how many contacts), first_touchdown_speed, worst_touchdown_speed,
last_touchdown_speed (m/s down; after a bounce the last is the soft one, so check the first or
the worst), worst_touchdown_decel (m/s^2, the worst speed's v^2 over twice the gear's stroke),
crashed, and from telemetry phase, failsafe, landed (the firmware's touchdown), crash (its
crash check's cause), armed, boot_ms (HEXSIL_STATE's time since boot), height_est (m), climb_est
(m/s up), roll_est_deg and pitch_est_deg (its estimates), and resets (the SIL's resets so far); with
abs, min, max. Nothing else
can be evaluated.
"""
from __future__ import annotations

import ast
import math
import operator
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from hexsil.sil.plant.simparams import SimParams

SCENARIO_DIR = Path(__file__).resolve().parent / "bundled"
EVENTS = ("unlock", "lock", "hold", "raw", "param", "silence", "outage", "reset")
CONTROL_EVENTS = ("reset", "param")          # what a control log holds


class ScenarioError(ValueError):
    pass


@dataclass(frozen=True)
class Event:
    t: float
    do: str
    keys: tuple[int, ...] = ()
    for_s: float = 0.0
    data: bytes = b""
    params: tuple[str, ...] = ()
    force: bool = False                      # reset: even while the craft is unlocked


@dataclass(frozen=True)
class Check:
    t: float
    expect: str


@dataclass(frozen=True)
class Scenario:
    name: str
    duration_s: float
    events: tuple[Event, ...] = ()
    checks: tuple[Check, ...] = ()
    sim: dict = field(default_factory=dict)
    description: str = ""


_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.USub: operator.neg, ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt,
        ast.GtE: operator.ge, ast.Eq: operator.eq, ast.NotEq: operator.ne}
_FUNCS = {"abs": abs, "min": min, "max": max, "sqrt": math.sqrt}


MAX_EXPECT_CHARS = 2000      # a check is a line a person writes: longer is a mistake or an attack
MAX_EXPECT_DEPTH = 100       # nesting of the expression tree (the evaluator recurses once a level)


def parse_expect(expr: str) -> ast.Expression:
    """The check's tree, or ScenarioError: bad syntax, too long, too deeply nested."""
    if len(expr) > MAX_EXPECT_CHARS:
        raise ScenarioError(f"{expr[:30]!r}...: {len(expr)} characters; a check takes at most {MAX_EXPECT_CHARS}")
    try:
        tree = ast.parse(expr, mode="eval")
    except SyntaxError as exc:
        raise ScenarioError(f"{expr!r}: {exc.msg}") from None
    except (RecursionError, MemoryError):
        raise ScenarioError(f"{expr[:30]!r}...: nested too deeply to parse") from None
    level, depth = [(tree, 1)], 0
    while level:                       # iterative: the walk itself must not recurse
        node, d = level.pop()
        depth = max(depth, d)
        level.extend((child, d + 1) for child in ast.iter_child_nodes(node))
    if depth > MAX_EXPECT_DEPTH:
        raise ScenarioError(f"{expr[:30]!r}...: nested {depth} levels deep; a check takes at most {MAX_EXPECT_DEPTH}")
    return tree


def evaluate(expr: str, names: dict[str, float]) -> bool | float:
    """A tiny, safe evaluator for check expressions."""
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id not in names:
                raise ScenarioError(f"check {expr!r}: unknown name {node.id!r}; known: {', '.join(sorted(names))}")
            return names[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            return not ev(node.operand)
        if isinstance(node, ast.BoolOp):
            vals = [ev(v) for v in node.values]
            return all(vals) if isinstance(node.op, ast.And) else any(vals)
        if isinstance(node, ast.Compare):
            left = ev(node.left)
            for op, right in zip(node.ops, node.comparators):
                r = ev(right)
                if type(op) not in _OPS or not _OPS[type(op)](left, r):
                    return False
                left = r
            return True
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _FUNCS:
            return _FUNCS[node.func.id](*[ev(a) for a in node.args])
        raise ScenarioError(f"check {expr!r}: {ast.dump(node)[:40]} is not allowed")
    try:
        tree = parse_expect(expr)
    except ScenarioError as exc:
        raise ScenarioError(f"check {exc}") from None
    try:
        return ev(tree)
    except (ArithmeticError, ValueError, TypeError) as exc:
        if isinstance(exc, ScenarioError):
            raise
        raise ScenarioError(f"check {expr!r} cannot be evaluated: {exc}") from None


def parse_event(where: str, e, dur: float, kinds: tuple[str, ...] = EVENTS) -> Event:
    """One [[event]] table, checked; ScenarioError naming `where` and what is wrong."""
    if not isinstance(e, dict):
        raise ScenarioError(f"{where} is {e!r}: want a table ([[event]])")
    t, do = e.get("t"), e.get("do")
    if not isinstance(t, (int, float)) or isinstance(t, bool) or not 0 <= t <= dur:
        raise ScenarioError(f"{where}.t must be a time in [0, {dur}] s, got {t!r}")
    if do not in kinds:
        raise ScenarioError(f"{where}.do is {do!r}; allowed: {', '.join(kinds)}")
    keys = e.get("keys", [])
    if not isinstance(keys, list) or (do == "hold" and (
            not keys or not all(isinstance(k, int) and not isinstance(k, bool) and 1 <= k <= 8 for k in keys))):
        raise ScenarioError(f"{where}.keys is {keys!r}: want a list of motion keys 1..8")
    for_s = e.get("for_s", 0.0)
    if not isinstance(for_s, (int, float)) or isinstance(for_s, bool) or not math.isfinite(for_s) or (
            do in ("hold", "silence", "outage") and not for_s > 0) or for_s < 0:
        raise ScenarioError(f"{where}.for_s is {for_s!r}: want a positive duration in s")
    data_ = e.get("data", "")
    if not isinstance(data_, str) or (do == "raw" and not data_):
        raise ScenarioError(f"{where}.data is {data_!r}: want a non-empty string (the bytes to send)")
    params = e.get("set", [])
    if not isinstance(params, list) or not all(isinstance(x, str) for x in params) or (do == "param" and not params):
        raise ScenarioError(f"{where}.set is {params!r}: want a list of \"NAME=VALUE\" strings")
    if params:
        try:
            SimParams().with_pairs(params)
        except ValueError as exc:
            raise ScenarioError(f"{where}.set: {exc}") from None
    force = e.get("force", False)
    if not isinstance(force, bool):
        raise ScenarioError(f"{where}.force is {force!r}: want true or false")
    return Event(float(t), do, tuple(keys), float(for_s), data_.encode(), tuple(params), force)


def load_control_log(path: str | Path) -> tuple[Event, ...]:
    """The requests a SIL's control log (sil/runner/control.py ControlLog) says acted, as scenario
    events at their simulated times (t_ns where the log has it: exact), in order."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such control log") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: cannot be read ({getattr(exc, 'strerror', None) or exc})") from None
    if not isinstance(data.get("event", []), list):
        raise ScenarioError(f"{path}: event must be an array of tables ([[event]])")
    out = []
    for i, e in enumerate(data.get("event", [])):
        ev = parse_event(f"{path}: event[{i}]", e, math.inf, CONTROL_EVENTS)
        t_ns = e.get("t_ns")
        if t_ns is not None:
            if not isinstance(t_ns, int) or isinstance(t_ns, bool) or abs(t_ns - ev.t * 1e9) > 1e3:
                raise ScenarioError(f"{path}: event[{i}].t_ns = {t_ns!r} is not its t = {ev.t!r} s in ns")
            ev = replace(ev, t=t_ns / 1e9)
        out.append(ev)
    return tuple(out)


def load_scenario(name_or_path: str | Path) -> Scenario:
    path = Path(name_or_path)
    if not path.exists() and (SCENARIO_DIR / f"{name_or_path}.toml").exists():
        path = SCENARIO_DIR / f"{name_or_path}.toml"
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        have = ", ".join(sorted(p.stem for p in SCENARIO_DIR.glob("*.toml")))
        raise ScenarioError(f"{path}: no such scenario (bundled: {have})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: cannot be read ({getattr(exc, 'strerror', None) or exc})") from None
    src = str(path)
    dur = data.get("duration_s")
    if not isinstance(dur, (int, float)) or not 0 < dur <= 3600:
        raise ScenarioError(f"{src}: duration_s must be a number in (0, 3600], got {dur!r}")
    if not isinstance(data.get("event", []), list) or not isinstance(data.get("check", []), list):
        raise ScenarioError(f"{src}: event and check must be arrays of tables ([[event]], [[check]])")
    if not isinstance(data.get("sim", {}), dict):
        raise ScenarioError(f"{src}: sim must be a table ([sim])")
    events = [parse_event(f"{src}: event[{i}]", e, dur) for i, e in enumerate(data.get("event", []))]
    checks = []
    for i, c in enumerate(data.get("check", [])):
        if not isinstance(c, dict):
            raise ScenarioError(f"{src}: check[{i}] is {c!r}: want a table ([[check]])")
        t, expect = c.get("t"), c.get("expect")
        if not isinstance(t, (int, float)) or not 0 <= t <= dur or not isinstance(expect, str):
            raise ScenarioError(f"{src}: check[{i}] needs t in [0, {dur}] and an expect string")
        try:
            parse_expect(expect)
        except ScenarioError as exc:
            raise ScenarioError(f"{src}: check[{i}].expect {exc}") from None
        checks.append(Check(float(t), expect))
    return Scenario(str(data.get("name", path.stem)), float(dur), tuple(events), tuple(checks),
                    dict(data.get("sim", {})), str(data.get("description", "")))
