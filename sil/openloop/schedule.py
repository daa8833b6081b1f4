"""Open-loop schedules: segments of held pulse widths or rotor speeds.

A schedule file is TOML:
    name = "my-climb"
    [[segment]]
    duration_s = 5.0
    rpm = 10500.0            # one value for all six, or a list of six
    # or: pulse_us = [1608, 1608, 1608, 1608, 1608, 1608]
"""
from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Segment:
    duration_s: float
    kind: str                      # "rpm" or "pulse_us"
    values: tuple[float, ...]      # six values


@dataclass(frozen=True)
class Schedule:
    name: str
    segments: tuple[Segment, ...]

    @property
    def duration_s(self) -> float:
        return sum(s.duration_s for s in self.segments)


def _seg(duration: float, kind: str, v: float | list[float]) -> Segment:
    vals = tuple(float(x) for x in v) if isinstance(v, (list, tuple)) else (float(v),) * 6
    return Segment(float(duration), kind, vals)


BUILTIN: dict[str, Schedule] = {
    # Paper sec. 5.1, as the paper ran it: rotor speeds set directly (ESCs bypassed).
    "paper-5.1": Schedule("paper-5.1", (
        _seg(5.0, "rpm", 10500.0), _seg(2.0, "rpm", 5400.0), _seg(3.0, "rpm", 9340.0))),
    # Paper sec. 5.1 through the ESCs: start pulses until they arm, standby, then takeoff.
    "paper-5.1-esc": Schedule("paper-5.1-esc", (
        _seg(1.5, "pulse_us", 940.0), _seg(1.0, "pulse_us", 1144.0), _seg(0.5, "pulse_us", 1608.0),
        _seg(3.0, "pulse_us", 1144.0))),
}


class ScheduleError(ValueError):
    pass


def load_schedule(name_or_path: str) -> Schedule:
    if name_or_path in BUILTIN:
        return BUILTIN[name_or_path]
    path = Path(name_or_path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ScheduleError(f"{path}: no such schedule file (built-in: {', '.join(BUILTIN)})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ScheduleError(f"{path}: not valid TOML: {exc}") from None
    segs = []
    for i, s in enumerate(data.get("segment", [])):
        where = f"{path}: segment[{i}]"
        d = s.get("duration_s")
        if not isinstance(d, (int, float)) or not 0 < d <= 3600:
            raise ScheduleError(f"{where}.duration_s must be a number in (0, 3600] s, got {d!r}")
        kinds = [k for k in ("rpm", "pulse_us") if k in s]
        if len(kinds) != 1:
            raise ScheduleError(f"{where} needs exactly one of rpm or pulse_us")
        v = s[kinds[0]]
        vs = v if isinstance(v, list) else [v]
        if len(vs) not in (1, 6) or not all(isinstance(x, (int, float)) for x in vs):
            raise ScheduleError(f"{where}.{kinds[0]} must be a number or a list of six numbers")
        segs.append(_seg(d, kinds[0], v))
    if not segs:
        raise ScheduleError(f"{path}: no [[segment]] tables")
    return Schedule(str(data.get("name", path.stem)), tuple(segs))
