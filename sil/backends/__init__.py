"""Firmware backends: the same lockstep step, several ways to host the firmware.

- "process": the host build as a child process (process.FirmwareProcess), over a shared-memory
  mailbox or pipes;
- "inproc":  the same C code as a shared library, called through ctypes (inproc.InProcessBackend);
- (to come) "avr": the real AT90CAN128 ELF in simavr, speaking the same protocol.
`open_backend` builds what is needed (build.py) and opens one.
"""
from __future__ import annotations

from typing import Protocol, Sequence

from .build import build_host, build_inproc
from .errors import FirmwareError
from .inproc import InProcessBackend
from .process import FirmwareProcess, StepReply

BACKENDS = ("process", "inproc")


class Backend(Protocol):
    wake_us: int

    def step(self, time_us: int, adc: Sequence[int], rx: bytes = b"") -> StepReply: ...
    def close(self) -> int: ...


def open_backend(kind: str, *, baud: int, frame: str, asan: bool = False) -> Backend:
    if kind == "process":
        return FirmwareProcess(build_host(asan=asan), baud=baud, frame=frame)
    if kind == "inproc":
        return InProcessBackend(baud=baud, frame=frame, lib=build_inproc())
    raise ValueError(f"backend {kind!r} unknown; choose one of {', '.join(BACKENDS)}")
