"""Checked values: every number a person can set (an option, a scenario's [sim] field) is
checked here against its range, with one message shape: what, the value, what is allowed.

The same `Range` serves argparse (`.arg`, so a bad option exits 2 with argparse's one line)
and the configuration dataclasses (`.check`, raising ValueError), so an option and the field it
fills can never disagree about what is allowed.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

XBEE_BAUDS = (1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400)   # XBee S2C BD 0..8


@dataclass(frozen=True)
class Range:
    lo: float
    hi: float
    unit: str = ""
    integer: bool = False

    def allowed(self) -> str:
        kind = "a whole number" if self.integer else "a number"
        fmt = (lambda v: str(int(v))) if self.integer else (lambda v: f"{v:g}")
        return f"{kind} in [{fmt(self.lo)}, {fmt(self.hi)}]" + (f" {self.unit}" if self.unit else "")

    def check(self, what: str, value) -> float | int:
        """The value if it is allowed; else ValueError naming `what`, the value and the range."""
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
        if ok and self.integer:
            ok = float(value).is_integer()
        if not ok or not math.isfinite(value) or not self.lo <= value <= self.hi:
            raise ValueError(f"{what} = {value!r}: want {self.allowed()}")
        return int(value) if self.integer else float(value)

    def arg(self, text: str) -> float | int:
        """argparse type: parse and check (argparse names the option in its error)."""
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number; want {self.allowed()}") from None
        try:
            return self.check("value", value)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text}: want {self.allowed()}") from None


def check_baud(what: str, value) -> int:
    if isinstance(value, bool) or value not in XBEE_BAUDS:
        raise ValueError(f"{what} = {value!r}: want an XBee rate, one of {', '.join(map(str, XBEE_BAUDS))}")
    return int(value)


def baud_arg(text: str) -> int:
    try:
        return check_baud("baud", int(text))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text}: want an XBee rate, one of {', '.join(map(str, XBEE_BAUDS))}") from None


PACING = Range(0.0, 1000.0, "x real time (0: as fast as possible)")
DURATION = Range(0.0, 1e6, "s (0: until Ctrl-C)")
UDP_PORT = Range(0, 65535, "(0: off)", integer=True)
INSTANCE = Range(0, 255, "(ports +10 N, pty xbeeN)", integer=True)
SYSID = Range(1, 255, "(a MAVLink system id; the craft obeys SYSID_MYGCS, 255 by default)", integer=True)
SEED = Range(0, 2**32 - 1, integer=True)
DT = Range(1e-5, 0.01, "s")
PROBABILITY = Range(0.0, 1.0)
LATENCY_MS = Range(0.0, 5000.0, "ms")
