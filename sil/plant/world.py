"""The plant's two worlds (DESIGN.md, "Worlds, boards, backends"), chosen by PlantConfig.world.

- `realistic` (the default): the airframe's drag ([aero]: frame drag and rotor drag), the
  realistic world's light turbulence ([turbulence]), and a craft drawn from the seed within the
  airframe's [tolerances]: per-motor c_T and c_Q factors, a per-ESC pulse offset before its
  curve, the ADXL335's 0 g offset and sensitivity error per axis.
- `ideal`: the paper's world: identical motors, no drag at all (frame or rotor), no sensor
  offsets or sensitivity errors drawn, calm air. The ADXL335's own white noise stays: it is
  the part, in both worlds.

The draws are made once, at set-up, from the world's own splitmix64 stream (rng.gauss), never
per step and never from the kernel's streams. Its seed is `world_seed(seed)`: the plant's
SeedSequence(seed) with its own fixed spawn key, (WORLD_SPAWN_KEY,), not a child number after
the kernel's streams (children 0 .. RNG_LEN - 1), so a kernel stream added or removed never
changes the craft a seed draws. Each
tolerance is a limit L: normal with sigma = L / 3, clipped at +-L, independent per motor and
per axis, drawn in a fixed order (c_T, c_Q, ESC offsets: m1..m6; offsets, sensitivities: x, y, z).

The gyro board's parts (sil/plant/parts.py) are drawn apart, by `draw_parts`, from a stream of
their own (SeedSequence(seed, spawn_key=(PARTS_SPAWN_KEY,))), so the paper board's craft, drawn
above, is the same bits whichever board it flies: the MPU-6000's offsets, their tempcos,
sensitivity and cross-axis errors, and the MS5611's PROM (each of C1..C6 around the datasheet's
example) and its pressure and temperature errors, limits from sil/airframe/board_parts.toml, by
the same rule. The ideal world draws none of them: the example PROM, no offsets or errors.

Wind acts only through drag, so wind asked of a world without drag (the ideal world, or an
airframe with none) is an error (`check_wind`), at set-up and at every set_params; and the
realistic world's own turbulence is not run on an airframe without drag (it could move nothing:
`turbulence` gives it no rms, its stream draws nothing, and the summary says "no drag: no
turbulence").
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hexsil.sil.airframe import Airframe
from hexsil.sil.airframe.loader import Aero
from hexsil.sil.plant.rng import gauss
from hexsil.sil.plant.simparams import SimParams

WORLDS = ("realistic", "ideal")
DEFAULT_WORLD = "realistic"
# The world's stream: SeedSequence(seed, spawn_key=(WORLD_SPAWN_KEY,)). "WORLD" in ASCII: a fixed
# key, far past any number of kernel streams (whose keys are (0,), (1,), ...: SeedSequence.spawn).
# Changing it changes every seed's craft.
WORLD_SPAWN_KEY = 0x574F524C44
PARTS_SPAWN_KEY = 0x5041525453     # "PARTS": the gyro board's parts' draw (draw_parts)
DRAG_FIELDS = tuple(f"aero.{name}" for name in Aero.__dataclass_fields__)


def check_world(world: str) -> str:
    if world not in WORLDS:
        raise ValueError(f"world {world!r} unknown; choose one of {', '.join(WORLDS)}")
    return world


@dataclass(frozen=True)
class WorldDraw:
    """The craft the world drew: what it differs in from the airframe file (all 1 and 0 in the
    ideal world)."""
    world: str
    thrust_factor: tuple[float, ...]                     # per motor, times aero's c_T
    torque_factor: tuple[float, ...]                     # per motor, times c_Q
    esc_offset_us: tuple[float, ...]                     # per ESC, added to the pulse before its curve
    accel_offset_g: tuple[float, float, float]           # ADXL335 0 g offset, added to adxl335.bias_g
    accel_sensitivity_error: tuple[float, float, float]  # added to adxl335.scale
    drag: bool = True                                    # the airframe has drag (without: no turbulence)

    def summary(self) -> str:
        """Two short lines: the craft a user got (a third on an airframe without drag)."""
        if self.world == "ideal":
            return "world ideal: identical motors, no drag, no sensor offsets, calm air"
        f = lambda v, fmt: " ".join(format(x, fmt) for x in v)  # noqa: E731
        return (f"world realistic: c_T x [{f(self.thrust_factor, '.3f')}], c_Q x [{f(self.torque_factor, '.3f')}], "
                f"ESC offsets [{f(self.esc_offset_us, '+.1f')}] us\n"
                f"  ADXL335 0 g offsets [{f(self.accel_offset_g, '+.3f')}] g, "
                f"sensitivity errors [{f((100 * v for v in self.accel_sensitivity_error), '+.1f')}] %"
                + ("" if self.drag else "\n  the airframe has no drag: no turbulence"))


IDEAL_DRAW = WorldDraw("ideal", (1.0,) * 6, (1.0,) * 6, (0.0,) * 6, (0.0,) * 3, (0.0,) * 3)


def world_seed(seed: int) -> int:
    """The 64-bit seed of the world's draw for the plant's seed (see WORLD_SPAWN_KEY)."""
    ss = np.random.SeedSequence(seed, spawn_key=(WORLD_SPAWN_KEY,))
    return int(ss.generate_state(1, dtype=np.uint64)[0])


def draw(af: Airframe, world: str, seed: int) -> WorldDraw:
    """The world's draw for this airframe from a 64-bit seed (see the module doc)."""
    if check_world(world) == "ideal":
        return IDEAL_DRAW
    rng = np.array([seed], dtype=np.uint64)

    def clipped(limits) -> tuple[float, ...]:
        return tuple(float(min(max(lim / 3.0 * gauss(rng, 0), -lim), lim)) for lim in limits)

    t = af.tolerances
    ct = clipped((t.thrust_coeff_limit,) * 6)
    cq = clipped((t.torque_coeff_limit,) * 6)
    esc = clipped((t.esc_offset_limit_us,) * 6)
    offset = clipped(t.adxl335_offset_limit_g)
    sens = clipped(t.adxl335_sensitivity_limit)
    return WorldDraw("realistic", tuple(1.0 + d for d in ct), tuple(1.0 + d for d in cq), esc, offset, sens,
                     drag=af.aero.has_drag)


@dataclass(frozen=True)
class PartsDraw:
    """The gyro board's parts as the world drew them (all 0 and the example PROM in the ideal world)."""
    gyro_offset_dps: tuple[float, float, float]              # zero-rate offset at 25 degC, sensor axes
    gyro_offset_tempco_dps_per_c: tuple[float, float, float]
    gyro_sensitivity_error: tuple[float, float, float]
    gyro_cross_axis: tuple[float, ...]                       # xy, xz, yx, yz, zx, zy
    accel_offset_g: tuple[float, float, float]               # zero-g offset at 25 degC
    accel_offset_tempco_g_per_c: tuple[float, float, float]
    accel_sensitivity_error: tuple[float, float, float]
    accel_cross_axis: tuple[float, ...]
    prom_c: tuple[int, ...]                                  # the MS5611's C1..C6
    prom_serial: int                                         # the byte beside its CRC in word 7
    pressure_offset_mbar: float
    temperature_offset_c: float

    def summary(self) -> str:
        f = lambda v, fmt: " ".join(format(x, fmt) for x in v)  # noqa: E731
        return (f"  MPU-6000 gyro offsets [{f(self.gyro_offset_dps, '+.2f')}] deg/s, accel offsets "
                f"[{f((1e3 * v for v in self.accel_offset_g), '+.1f')}] mg; MS5611 C1..C6 [{f(self.prom_c, 'd')}], "
                f"errors {self.pressure_offset_mbar:+.2f} mbar {self.temperature_offset_c:+.2f} degC")


def parts_seed(seed: int) -> int:
    """The 64-bit seed of the parts' draw for the plant's seed (see PARTS_SPAWN_KEY)."""
    ss = np.random.SeedSequence(seed, spawn_key=(PARTS_SPAWN_KEY,))
    return int(ss.generate_state(1, dtype=np.uint64)[0])


def draw_parts(table, world: str, seed: int) -> PartsDraw:
    """The parts' draw (table: parts.PartsTable) from a 64-bit seed, in a fixed order: the gyro's
    offsets, tempcos, sensitivities, cross-axis (x, y, z / xy .. zy), the same for the
    accelerometer, then C1..C6, the serial, the pressure and temperature errors."""
    t = table
    if check_world(world) == "ideal":
        return PartsDraw((0.0,) * 3, (0.0,) * 3, (0.0,) * 3, (0.0,) * 6, (0.0,) * 3, (0.0,) * 3, (0.0,) * 3,
                         (0.0,) * 6, tuple(t.prom_c), 0, 0.0, 0.0)
    rng = np.array([seed], dtype=np.uint64)

    def clipped(limits) -> tuple[float, ...]:
        return tuple(float(min(max(lim / 3.0 * gauss(rng, 0), -lim), lim)) for lim in limits)

    g = (clipped((t.gyro_offset_limit_dps,) * 3), clipped((t.gyro_offset_tempco_limit_dps_per_c,) * 3),
         clipped((t.gyro_sensitivity_limit,) * 3), clipped((t.gyro_cross_axis_limit,) * 6))
    a = (clipped(t.accel_offset_limit_g), clipped(t.accel_offset_tempco_limit_g_per_c),
         clipped((t.accel_sensitivity_limit,) * 3), clipped((t.accel_cross_axis_limit,) * 6))
    prom = tuple(min(max(int(round(c * (1.0 + d))), 0), 0xFFFF)
                 for c, d in zip(t.prom_c, clipped((t.prom_coefficient_limit,) * 6)))
    serial = int(abs(gauss(rng, 0)) * 1e6) & 0xFF
    errors = clipped((t.pressure_offset_limit_mbar, t.temperature_offset_limit_c))
    return PartsDraw(*g, *a, prom, serial, *errors)


def in_world(af: Airframe, world: str) -> Airframe:
    """The airframe as this world flies it: the ideal world zeroes its drag and its turbulence."""
    if check_world(world) == "realistic":
        return af
    calm = {name: (0.0,) * len(v) if isinstance(v, tuple) else 0.0 for name, v in vars(af.aero).items()}
    return replace(af, aero=Aero(**calm), turbulence=replace(af.turbulence, rms_mps=0.0))


def turbulence(af: Airframe, sp: SimParams) -> tuple[float, float]:
    """(rms m/s, correlation time s) of the turbulence: SIM_WIND_TURB > 0 (with SIM_WIND_TURB_TC)
    replaces the world's own (af: as in_world gives it). Without drag none (the world's own
    could move nothing; SIM_WIND_TURB is refused there, check_wind)."""
    if not af.aero.has_drag:
        return 0.0, af.turbulence.correlation_time_s
    if sp.SIM_WIND_TURB > 0.0:
        return sp.SIM_WIND_TURB, sp.SIM_WIND_TURB_TC
    return af.turbulence.rms_mps, af.turbulence.correlation_time_s


def check_wind(af: Airframe, world: str, sp: SimParams) -> None:
    """ValueError when the parameters ask for wind that no drag could carry (af: as in_world
    gives it)."""
    asked = [f"{name} = {getattr(sp, name):g}" for name in ("SIM_WIND_SPD", "SIM_WIND_TURB") if getattr(sp, name) > 0]
    if not asked or af.aero.has_drag:
        return
    why = ("the ideal world has no drag (it zeroes them)" if world == "ideal"
           else f"airframe {af.source or af.name} has no drag (they are all zero)")
    raise ValueError(f"{' and '.join(asked)}: wind acts only through drag ({', '.join(DRAG_FIELDS)}), and {why}; "
                     f"fly wind in the realistic world (--world realistic, or world = \"realistic\" in [sim])")
