"""Airframes are data: TOML files loaded into frozen dataclasses, validated with clear errors.

Every numeric field carries its allowed range in its metadata, so the error for a bad file
names the file, the field and the range, and the same table documents the format.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from hexsil.protocol.frame_mode import FrameMode

AIRFRAME_DIR = Path(__file__).parent / "airframes"
FRAME_DIR = Path(__file__).parent / "frames"
DEFAULT_AIRFRAME = "paper_table1"


class AirframeError(ValueError):
    """A malformed or out-of-range airframe or frame file."""


def _num(lo: float, hi: float, unit: str = "", n: int = 0) -> Any:
    """A numeric field allowed in [lo, hi]; n > 0 makes it a list of n numbers."""
    return field(metadata={"range": (lo, hi), "unit": unit, "n": n})


@dataclass(frozen=True)
class Body:
    mass_kg: float = _num(0.05, 100.0, "kg")
    inertia_kgm2: tuple[float, float, float] = _num(1e-5, 100.0, "kg m^2", 3)
    gravity_mps2: float = _num(0.0, 30.0, "m/s^2")


@dataclass(frozen=True)
class Frame:
    geometry: str = field(metadata={"choices": tuple(m.value for m in FrameMode)})
    arm_length_m: float = _num(0.01, 5.0, "m")


@dataclass(frozen=True)
class Rotor:
    thrust_coeff_N_per_rpm2: float = _num(1e-12, 1e-3, "N/rpm^2")
    torque_coeff_Nm_per_rpm2: float = _num(0.0, 1e-4, "N m/rpm^2")
    inertia_kgm2: float = _num(0.0, 1e-1, "kg m^2")


@dataclass(frozen=True)
class Motor:
    time_constant_s: float = _num(1e-4, 2.0, "s")
    max_rpm: float = _num(100.0, 100000.0, "rpm")


@dataclass(frozen=True)
class Esc:
    frame_hz: float = _num(20.0, 2000.0, "Hz")
    valid_pulse_us: tuple[float, float] = _num(100.0, 5000.0, "us", 2)
    start_pulse_us: tuple[float, float] = _num(100.0, 5000.0, "us", 2)
    arm_time_s: float = _num(0.0, 30.0, "s")
    signal_timeout_s: float = _num(0.0, 10.0, "s")
    curve_us: tuple[float, ...] = _num(100.0, 5000.0, "us", -1)
    curve_rpm: tuple[float, ...] = _num(0.0, 100000.0, "rpm", -1)


@dataclass(frozen=True)
class Aero:
    """Drag on the air-relative velocity: the frame's (body axes, linear and quadratic) and the
    rotors' in-plane drag (Martin & Salaun 2010): -k_d w_i v_hub,i per rotor in body x, y, on
    its hub's air speed (the craft's plus omega x r_i: it damps yaw too; docs/plant.md).
    The ideal world zeroes all of it (sil/plant/world.py)."""
    drag_linear_N_per_mps: tuple[float, float, float] = _num(0.0, 100.0, "N/(m/s)", 3)
    drag_quadratic_N_per_mps2: tuple[float, float, float] = _num(0.0, 100.0, "N/(m/s)^2", 3)
    rotor_drag_N_per_mps_per_rpm: float = _num(0.0, 1e-3, "N/(m/s)/rpm")

    @property
    def has_drag(self) -> bool:
        return any(self.drag_linear_N_per_mps) or any(self.drag_quadratic_N_per_mps2) or \
            self.rotor_drag_N_per_mps_per_rpm > 0.0


# How the ADXL335 sits on the board, as the signs that take body FRD specific force to the
# sensor's x, y, z. "bottom": the paper's (sec. 6: under the microcontroller chip), package top
# facing down, x forward, y right, z down; at rest z reads -1 g. "top": package top up, x forward,
# y left, z up; at rest z reads +1 g.
ADXL335_MOUNTINGS = {"bottom": (1.0, 1.0, 1.0), "top": (1.0, -1.0, -1.0)}


@dataclass(frozen=True)
class Adxl335:
    supply_v: float = _num(1.8, 3.6, "V")
    adc_vref_v: float = _num(1.0, 5.5, "V")
    adc_bits: int = _num(8, 16, "bits")
    adc_channels: tuple[int, int, int] = _num(0, 7, "", 3)
    full_scale_g: float = _num(1.0, 10.0, "g")
    filter_cap_uF: float = _num(0.0001, 100.0, "uF")
    noise_density_ug_rthz: tuple[float, float, float] = _num(0.0, 10000.0, "ug/rtHz", 3)
    bias_g: tuple[float, float, float] = _num(-1.0, 1.0, "g", 3)
    scale: tuple[float, float, float] = _num(0.5, 1.5, "", 3)
    misalignment_deg: tuple[float, float, float] = _num(-10.0, 10.0, "deg", 3)
    mounting: str = field(metadata={"choices": tuple(ADXL335_MOUNTINGS)})

    @property
    def axis_signs(self) -> tuple[float, float, float]:
        """Sensor axis = sign * body FRD axis, per axis (ADXL335_MOUNTINGS)."""
        return ADXL335_MOUNTINGS[self.mounting]

    @property
    def bandwidth_hz(self) -> float:
        """-3 dB bandwidth of the output filter: the part's 32 kOhm with the external cap."""
        return 1.0 / (2.0 * math.pi * 32e3 * self.filter_cap_uF * 1e-6)


@dataclass(frozen=True)
class Tolerances:
    """What the realistic world draws from the seed, once, at set-up (the ideal world draws
    none). Each is a limit L: the draw is normal with sigma = L / 3, clipped at +-L,
    independent per motor or axis (sil/plant/world.py)."""
    thrust_coeff_limit: float = _num(0.0, 0.2, "fraction")          # per-motor c_T factor 1 + d
    torque_coeff_limit: float = _num(0.0, 0.2, "fraction")          # per-motor c_Q factor 1 + d
    esc_offset_limit_us: float = _num(0.0, 50.0, "us")              # per-ESC pulse offset before its curve
    adxl335_offset_limit_g: tuple[float, float, float] = _num(0.0, 2.0, "g", 3)        # 0 g offset
    adxl335_sensitivity_limit: tuple[float, float, float] = _num(0.0, 0.5, "fraction", 3)


@dataclass(frozen=True)
class Turbulence:
    """The realistic world's light turbulence (first-order Gauss-Markov per axis); SIM_WIND_TURB
    > 0 replaces it, the ideal world has none, nor an airframe without drag (sil/plant/world.py)."""
    rms_mps: float = _num(0.0, 5.0, "m/s")
    correlation_time_s: float = _num(0.01, 100.0, "s")


@dataclass(frozen=True)
class Landing:
    """What the ground does to the craft (sil/plant/ground.py): a touchdown faster than
    crash_speed_mps, or more tilted than tip_angle_deg, is a crash: the craft stays lying where
    and as it fell. Gentler, the skids set it level. Either way the ADXL335 feels the stop as a
    constant deceleration v^2 / (2 gear_stroke_m) over the stroke, for 2 gear_stroke_m / v (the
    legs' flex and the ground's give; the motion itself still stops in one step)."""
    crash_speed_mps: float = _num(0.1, 50.0, "m/s")
    tip_angle_deg: float = _num(1.0, 90.0, "deg")
    gear_stroke_m: float = _num(0.001, 1.0, "m")


@dataclass(frozen=True)
class RotorPlacement:
    motor: int
    azimuth_deg: float
    spin: str  # "cw" or "ccw", seen from above


@dataclass(frozen=True)
class MotionPatterns:
    """Per-motor factors of a differential, in halves (2 = +1 x delta), for u_roll (+ right wing
    down), u_pitch (+ nose up) and u_yaw (+ clockwise from above): the paper's patterns
    (secs. 3.3, 5.2-5.4) for X. The firmware's mixer and gains are generated from them."""
    roll: tuple[int, ...]
    pitch: tuple[int, ...]
    yaw: tuple[int, ...]

    def axis(self, name: str) -> tuple[int, ...]:
        return getattr(self, name)


AXES = ("roll", "pitch", "yaw")


@dataclass(frozen=True)
class FrameGeometry:
    rotors: tuple[RotorPlacement, ...]
    patterns: MotionPatterns


@dataclass(frozen=True)
class Airframe:
    name: str
    body: Body
    frame: Frame
    rotor: Rotor
    motor: Motor
    esc: Esc
    aero: Aero
    adxl335: Adxl335
    tolerances: Tolerances
    turbulence: Turbulence
    landing: Landing
    rotors: tuple[RotorPlacement, ...]
    patterns: MotionPatterns
    source: str = ""

    @property
    def frame_mode(self) -> FrameMode:
        return FrameMode(self.frame.geometry)

    def with_geometry(self, mode: "FrameMode | str") -> "Airframe":
        """The same airframe flown in another frame mode (any spelling: x, plus, hexa_x, ...)."""
        try:
            mode = FrameMode.parse(mode)
        except ValueError as exc:
            raise AirframeError(f"{self.source}: {exc}") from None
        geo = load_frame(mode.value)
        return replace(self, frame=replace(self.frame, geometry=mode.value), rotors=geo.rotors, patterns=geo.patterns)

    def with_mass(self, mass_kg: float) -> "Airframe":
        return replace(self, body=replace(self.body, mass_kg=mass_kg))


SECTIONS = {"body": Body, "frame": Frame, "rotor": Rotor, "motor": Motor, "esc": Esc,
            "aero": Aero, "adxl335": Adxl335, "tolerances": Tolerances, "turbulence": Turbulence,
            "landing": Landing}


def _check_choice(src: str, name: str, value: Any, choices: tuple) -> None:
    if value not in choices:
        raise AirframeError(f"{src}: field '{name}' is {value!r}; allowed: {', '.join(choices)}")


def _check_number(src: str, name: str, value: Any, lo: float, hi: float, unit: str) -> float:
    rng = f"allowed range [{lo:g}, {hi:g}]{(' ' + unit) if unit else ''}"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise AirframeError(f"{src}: field '{name}' must be a number, got {value!r}; {rng}")
    if not math.isfinite(value) or not lo <= value <= hi:
        raise AirframeError(f"{src}: field '{name}' = {value!r} is out of range; {rng}")
    return value


def _parse_section(src: str, section: str, cls: type, table: Any) -> Any:
    if not isinstance(table, dict):
        raise AirframeError(f"{src}: section [{section}] is missing or not a table")
    known = {f.name for f in fields(cls)}
    for key in table:
        if key not in known:
            raise AirframeError(f"{src}: unknown field '{section}.{key}'; known: {', '.join(sorted(known))}")
    values: dict[str, Any] = {}
    for f in fields(cls):
        name = f"{section}.{f.name}"
        if f.name not in table:
            raise AirframeError(f"{src}: field '{name}' is missing")
        v = table[f.name]
        if "choices" in f.metadata:
            _check_choice(src, name, v, f.metadata["choices"])
            values[f.name] = v
            continue
        lo, hi = f.metadata["range"]
        unit, n = f.metadata["unit"], f.metadata["n"]
        if n == 0:
            values[f.name] = _check_number(src, name, v, lo, hi, unit)
            continue
        if not isinstance(v, list) or (n > 0 and len(v) != n) or len(v) < 2:
            want = f"a list of {n} numbers" if n > 0 else "a list of at least 2 numbers"
            raise AirframeError(f"{src}: field '{name}' must be {want}, got {v!r}")
        values[f.name] = tuple(_check_number(src, f"{name}[{i}]", x, lo, hi, unit) for i, x in enumerate(v))
    return cls(**values)


def _read_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise AirframeError(f"{path}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise AirframeError(f"{path}: not valid TOML: {exc}") from None


def load_frame(name: str) -> FrameGeometry:
    """Rotor geometry and motion patterns of a frame mode, from sil/airframe/frames/<name>.toml."""
    path = FRAME_DIR / f"{name}.toml"
    data = _read_toml(path)
    rotors = data.get("rotors")
    if not isinstance(rotors, list) or len(rotors) != 6:
        raise AirframeError(f"{path}: field 'rotors' must list 6 rotors")
    out = []
    for i, r in enumerate(rotors):
        where = f"rotors[{i}]"
        if r.get("motor") != i + 1:
            raise AirframeError(f"{path}: field '{where}.motor' must be {i + 1} (rotors are listed m1..m6)")
        az = _check_number(str(path), f"{where}.azimuth_deg", r.get("azimuth_deg"), -180.0, 360.0, "deg")
        _check_choice(str(path), f"{where}.spin", r.get("spin"), ("cw", "ccw"))
        out.append(RotorPlacement(i + 1, float(az), r["spin"]))
    pat = data.get("patterns")
    if not isinstance(pat, dict) or set(pat) != set(AXES):
        raise AirframeError(f"{path}: table 'patterns' must give {', '.join(AXES)}")
    for axis in AXES:
        v = pat[axis]
        if not (isinstance(v, list) and len(v) == 6 and all(isinstance(x, int) and -2 <= x <= 2 for x in v)):
            raise AirframeError(f"{path}: field 'patterns.{axis}' must list 6 whole numbers in [-2, 2], got {v!r}")
    return FrameGeometry(tuple(out), MotionPatterns(*(tuple(pat[a]) for a in AXES)))


def resolve_airframe_path(name_or_path: str | Path) -> Path:
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists():
        return p
    return AIRFRAME_DIR / f"{name_or_path}.toml"


def load_airframe(name_or_path: str | Path = DEFAULT_AIRFRAME) -> Airframe:
    """Load and validate an airframe by bundled name (e.g. "paper_table1") or file path."""
    path = resolve_airframe_path(name_or_path)
    data = _read_toml(path)
    src = str(path)
    for key in data:
        if key not in SECTIONS and key != "name":
            raise AirframeError(f"{src}: unknown section '{key}'; known: name, {', '.join(SECTIONS)}")
    parts = {sec: _parse_section(src, sec, cls, data.get(sec)) for sec, cls in SECTIONS.items()}
    esc: Esc = parts["esc"]
    if len(esc.curve_us) != len(esc.curve_rpm):
        raise AirframeError(f"{src}: fields 'esc.curve_us' and 'esc.curve_rpm' must have the same length")
    if any(b <= a for a, b in zip(esc.curve_us, esc.curve_us[1:])):
        raise AirframeError(f"{src}: field 'esc.curve_us' must be strictly increasing")
    for name in ("valid_pulse_us", "start_pulse_us"):
        lo, hi = getattr(esc, name)
        if hi <= lo:
            raise AirframeError(f"{src}: field 'esc.{name}' must be [low, high] with low < high")
    name = data.get("name", path.stem)
    if not isinstance(name, str):
        raise AirframeError(f"{src}: field 'name' must be a string")
    geo = load_frame(parts["frame"].geometry)
    return Airframe(name=name, rotors=geo.rotors, patterns=geo.patterns, source=src, **parts)


def list_airframes() -> list[str]:
    return sorted(p.stem for p in AIRFRAME_DIR.glob("*.toml"))
