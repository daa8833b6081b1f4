"""Boards are data: the TOML files in boards/ (beside the airframes), loaded into frozen
dataclasses and checked with clear errors. A board names its MCU, its board id (the strap the
firmware reads at boot), its parts with their bus, pins, chip selects and mounting, and its home:
the mount its craft takes unless one is given (the paper's board: the lab seat; the gyro board,
the default: free flight).

    board = load_board("gyro")
    board.has("mpu6000")          # True
    board.part("ms5611").cs       # "PG1"

The SIL attaches the board's parts to the emulated bus (firmware/hal/sim/), the plant models them
(sil/plant/mpu6000.py, ms5611.py), and tools/generate.py writes each board's header for its
firmware build (firmware/common/generated/fw_board_paper.h, fw_board_gyro.h: one a board).
"""
from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

BOARD_DIR = Path(__file__).parent / "boards"
DEFAULT_BOARD = "gyro"      # what `hexsil run`, `sim`, `fly` and SimConfig fly unless told: the board that flies free
PART_KINDS = {"adxl335": ("accelerometer", "adc"), "mpu6000": ("imu", "spi"), "ms5611": ("barometer", "spi"),
              "neo6m": ("gps", "usart1")}
USART1_PINS = ("PD2", "PD3")    # the AT90CAN128's RXD1, TXD1: a usart1 part's pins, in that order
PIN = re.compile(r"P[A-G][0-7]")
BOARD_NAME = re.compile(r"[a-z][a-z0-9_]{0,7}")    # also AUTOPILOT_VERSION's os_custom_version (8 chars)


class BoardError(ValueError):
    """A malformed board file, or a board that does not exist."""


@dataclass(frozen=True)
class Part:
    name: str                                  # one of PART_KINDS
    kind: str
    bus: str                                   # adc | spi | usart1
    pins: tuple[str, ...] = ()                 # the ADC channels (adc), RXD1 and TXD1 (usart1)
    cs: str = ""                               # the chip select pin (spi)
    axis_signs: tuple[int, int, int] = (1, 1, 1)   # sensor axis a = axis_signs[a] * body axis a
    max_sck_hz: int = 0                        # spi: the fastest SCK the part takes (its data registers)
    max_sck_config_hz: int = 0                 # spi: ...and for its configuration registers (0: the same)


@dataclass(frozen=True)
class Board:
    name: str
    id: int                                    # 0-3: what the strap reads
    mcu: str
    f_cpu_hz: int
    description: str
    strap_pins: tuple[str, ...]
    parts: tuple[Part, ...]
    spi_pins: tuple[str, ...] = ()
    spi_ss: str = ""
    home: str = "free"                         # the mount the craft takes unless one is given (PlantConfig.mount
                                               # ""): where this board's firmware can fly (the paper's: the seat)

    def has(self, name: str) -> bool:
        return any(p.name == name for p in self.parts)

    def part(self, name: str) -> Part:
        for p in self.parts:
            if p.name == name:
                return p
        raise BoardError(f"board {self.name!r} has no {name}")

    @property
    def spi_parts(self) -> tuple[Part, ...]:
        return tuple(p for p in self.parts if p.bus == "spi")


def list_boards() -> list[str]:
    return sorted(p.stem for p in BOARD_DIR.glob("*.toml"))


def load_board(name_or_path: str | Path = DEFAULT_BOARD) -> Board:
    """A board by name (boards/NAME.toml) or from a file path."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = BOARD_DIR / f"{name_or_path}.toml"
        if not path.exists():
            raise BoardError(f"board {name_or_path!r} unknown; choose one of {', '.join(list_boards())}")
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise BoardError(f"{path}: {e}") from None
    return _board(data, path)


def _need(d: dict, key: str, typ, where: str):
    if key not in d:
        raise BoardError(f"{where}: {key!r} missing")
    v = d[key]
    if not isinstance(v, typ) or isinstance(v, bool) and typ is not bool:
        raise BoardError(f"{where}: {key!r} = {v!r} is not a {typ.__name__}")
    return v


def _pin(v, where: str) -> str:
    if not isinstance(v, str) or not PIN.fullmatch(v):
        raise BoardError(f"{where}: pin {v!r} is not a port pin like PB0")
    return v


def _board(d: dict, path: Path) -> Board:
    where = str(path)
    known = {"name", "id", "mcu", "f_cpu_hz", "description", "home", "strap", "spi", "part"}
    if extra := set(d) - known:
        raise BoardError(f"{where}: unknown keys {', '.join(sorted(extra))}")
    name = _need(d, "name", str, where)
    if not BOARD_NAME.fullmatch(name):
        raise BoardError(f"{where}: name {name!r} must be 1-8 lower-case letters and digits")
    bid = _need(d, "id", int, where)
    if not 0 <= bid <= 3:
        raise BoardError(f"{where}: id {bid} out of range [0, 3] (two strap pins)")
    mcu = _need(d, "mcu", str, where)
    if mcu != "at90can128":
        raise BoardError(f"{where}: mcu {mcu!r}: only the at90can128 is supported")
    f_cpu = _need(d, "f_cpu_hz", int, where)
    home = d.get("home", "free")
    if not isinstance(home, str) or not home:
        raise BoardError(f"{where}: home = {home!r} is not a mount's name")     # (which mounts: the plant's)
    strap = tuple(_pin(p, where + " [strap]") for p in _need(_need(d, "strap", dict, where), "pins", list, where))
    if len(strap) != 2:
        raise BoardError(f"{where}: [strap] pins must be two pins")
    spi = d.get("spi", {})
    spi_pins = tuple(_pin(p, where + " [spi]") for p in spi.get("pins", []))
    parts = []
    used: dict[str, str] = {p: "the strap" for p in strap}
    for i, p in enumerate(_need(d, "part", list, where)):
        pw = f"{where} part {i + 1}"
        pname = _need(p, "name", str, pw)
        if pname not in PART_KINDS:
            raise BoardError(f"{pw}: part {pname!r} unknown; known: {', '.join(PART_KINDS)}")
        kind, bus = PART_KINDS[pname]
        if p.get("kind", kind) != kind or p.get("bus", bus) != bus:
            raise BoardError(f"{pw}: a {pname} is a {kind} on {bus}")
        signs = tuple(p.get("axis_signs", (1, 1, 1)))
        if len(signs) != 3 or any(s not in (1, -1) for s in signs):
            raise BoardError(f"{pw}: axis_signs must be three of 1 or -1")
        cs = ""
        if bus == "spi":
            if not spi_pins:
                raise BoardError(f"{pw}: an SPI part on a board with no [spi]")
            cs = _pin(_need(p, "cs", str, pw), pw)
            if cs in used:
                raise BoardError(f"{pw}: chip select {cs} already used by {used[cs]}")
            used[cs] = pname
        if bus == "usart1":
            pins = tuple(_pin(x, pw) for x in p.get("pins", ()))
            if pins != USART1_PINS:
                raise BoardError(f"{pw}: a part on usart1 takes pins {list(USART1_PINS)} (RXD1, TXD1), got {list(pins)}")
            for x in pins:
                if x in used:
                    raise BoardError(f"{pw}: pin {x} already used by {used[x]}")
                used[x] = pname
        sck = p.get("max_sck_hz", p.get("max_sck_data_hz", 0))
        parts.append(Part(name=pname, kind=kind, bus=bus, pins=tuple(p.get("pins", ())), cs=cs,
                          axis_signs=signs, max_sck_hz=int(sck), max_sck_config_hz=int(p.get("max_sck_config_hz", 0))))
    names = [p.name for p in parts]
    if len(set(names)) != len(names):
        raise BoardError(f"{where}: a part is listed twice")
    if "adxl335" not in names:
        raise BoardError(f"{where}: every board carries the paper's ADXL335")
    return Board(name=name, id=bid, mcu=mcu, f_cpu_hz=f_cpu, description=str(d.get("description", "")),
                 strap_pins=strap, parts=tuple(parts), spi_pins=spi_pins, spi_ss=str(spi.get("ss", "")),
                 home=home)
