"""The firmware's parameters (MAVLink's parameter protocol; firmware/src/params.h): the table
generated from firmware/config.toml [params], a parameter file, and the EEPROM block the boards
keep them in.

A parameter file is what MAVProxy's `param save` writes: one `NAME VALUE` a line (a comma or tabs
between them also do), `#` comments, blank lines. Every name must be the firmware's and every
value within its range: a file that says anything else is refused with the line that says it."""
from __future__ import annotations

import math
import struct
from pathlib import Path

from .crc16 import crc16
from .generated.params import ADDR, BLOCK_BYTES, CONTROL_TICK_NS, MAGIC, PARAMS, TABLE_ID, ParamSpec

__all__ = ["ADDR", "BLOCK_BYTES", "CONTROL_TICK_NS", "PARAMS", "BY_NAME", "ParamSpec", "WRITE_S_PER_BYTE", "crc16",
           "defaults", "checked", "load_file", "block", "unpack_block"]

BY_NAME = {p.name: p for p in PARAMS}
# The write-back's pace (params.h): a byte a control tick while the EEPROM is ready, and the part
# takes 8.5 ms to program one (AT90CAN128 datasheet, EEPROM write time): a byte every 4th tick
EEPROM_WRITE_S = 0.0085
WRITE_S_PER_BYTE = math.ceil(EEPROM_WRITE_S / (CONTROL_TICK_NS * 1e-9)) * CONTROL_TICK_NS * 1e-9


def _f32(v: float) -> float:
    """As the firmware holds it: float32."""
    return struct.unpack("<f", struct.pack("<f", v))[0]


def defaults(board: str = "paper") -> dict[str, float]:
    """The firmware's defaults as the board's build has them (a parameter's board_defaults)."""
    return {p.name: _f32(p.default_on(board)) for p in PARAMS}


def checked(name: str, value: float) -> float:
    """The value as the firmware would take it (float32), or ValueError saying why it would refuse."""
    spec = BY_NAME.get(name)
    if spec is None:
        raise ValueError(f"{name}: no such parameter; the firmware has {', '.join(BY_NAME)}")
    v = _f32(float(value))
    if math.isnan(v) or not _f32(spec.min) <= v <= _f32(spec.max):
        raise ValueError(f"{name} = {value:g}: out of its range {spec.min:g}..{spec.max:g} {spec.units}")
    if spec.integer and not v.is_integer():
        raise ValueError(f"{name} = {value:g}: a whole number of {spec.units}")
    if spec.values and v not in {code for code, _ in spec.values}:
        raise ValueError(f"{name} = {value:g}: not one of its values "
                         f"({', '.join(f'{code} {meaning}' for code, meaning in spec.values)})")
    return v


def load_file(path: str | Path) -> dict[str, float]:
    """NAME VALUE lines (MAVProxy's `param save`), checked; only the names the file gives."""
    path = Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"parameter file {path}: {exc}") from None
    out: dict[str, float] = {}
    for n, line in enumerate(text.splitlines(), 1):
        words = line.split("#", 1)[0].replace(",", " ").split()
        if not words:
            continue
        if len(words) != 2:
            raise ValueError(f"{path}:{n}: want NAME VALUE, got {line.strip()!r}")
        try:
            value = float(words[1])
        except ValueError:
            raise ValueError(f"{path}:{n}: {words[1]!r} is not a number") from None
        try:
            out[words[0]] = checked(words[0], value)
        except ValueError as exc:
            raise ValueError(f"{path}:{n}: {exc}") from None
    return out


def block(values: dict[str, float] | None = None, board: str = "paper") -> bytes:
    """The EEPROM block (at ADDR) holding these values, the board's defaults for the rest."""
    v = defaults(board)
    for name, value in (values or {}).items():
        v[name] = checked(name, value)
    head = MAGIC + struct.pack("<H", TABLE_ID) + b"".join(struct.pack("<f", v[p.name]) for p in PARAMS)
    out = head + struct.pack("<H", crc16(head))
    assert len(out) == BLOCK_BYTES
    return out


def block_of(pairs, board: str = "paper") -> bytes:
    """A run's block: (NAME, VALUE) pairs (or a dict) over the board's defaults; none given, no block
    (b""): the board's EEPROM stays erased and the firmware starts from its defaults."""
    return block(dict(pairs), board) if pairs else b""


def unpack_block(data: bytes, board: str = "paper") -> dict[str, float] | None:
    """The values of a block as the firmware reads it at start; None where it takes the defaults
    (a bad magic, table id or CRC). A value out of its range reads as its default (the board's)."""
    data = bytes(data[:BLOCK_BYTES])
    if len(data) < BLOCK_BYTES or data[:2] != MAGIC or struct.unpack_from("<H", data, 2)[0] != TABLE_ID or \
            struct.unpack_from("<H", data, BLOCK_BYTES - 2)[0] != crc16(data[:-2]):
        return None
    out = {}
    for i, p in enumerate(PARAMS):
        v = struct.unpack_from("<f", data, 4 + 4 * i)[0]
        try:
            out[p.name] = checked(p.name, v)
        except ValueError:
            out[p.name] = _f32(p.default_on(board))
    return out
