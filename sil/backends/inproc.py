"""The "inproc" backend: the firmware's C code as a shared library in this process, called
through ctypes (and by the compiled loop through a function pointer); the fastest way to fly.
It shares hal/host/host_board.c with the process backend, so both fly bit for bit the same."""
from __future__ import annotations

import ctypes
from pathlib import Path
from typing import Sequence

from .build import INPROC_LIB
from .errors import FirmwareError
from .process import StepReply
from .reply_check import check_reply


class InProcessBackend:
    """The firmware as a library in this process. Its state is global C state, so only one
    can be open at a time; start() resets it completely."""

    _open = False
    _lib: ctypes.CDLL | None = None

    def __init__(self, *, baud: int = 57600, frame: str = "x", lib: Path = INPROC_LIB) -> None:
        if InProcessBackend._open:
            raise FirmwareError("only one in-process firmware can run at a time; use the process backend")
        if InProcessBackend._lib is None:
            if not lib.exists():
                raise FirmwareError(f"{lib} not found; build it with hexsil.sil.backends.build.build_inproc()")
            so = ctypes.CDLL(str(lib))
            so.fw_start.argtypes = [ctypes.c_uint32, ctypes.c_uint8]
            so.fw_step.restype = ctypes.c_uint64
            so.fw_step.argtypes = [ctypes.c_uint64, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint16,
                                   ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16, ctypes.c_void_p]
            InProcessBackend._lib = so
        InProcessBackend._open = True
        self._so = InProcessBackend._lib
        self._adc = (ctypes.c_uint16 * 8)()
        self._pwm = (ctypes.c_uint16 * 6)()
        self._tx = (ctypes.c_uint8 * 1024)()
        self._ntx = ctypes.c_uint16()
        self._so.fw_start(baud, 0 if frame == "x" else 1)
        self.c_step = _raw_step(self._so)        # for the compiled loop (sil/fastloop.py)
        self.wake_us = 0
        self.time_us = 0

    def step(self, time_us: int, adc: Sequence[int], rx: bytes = b"") -> StepReply:
        if time_us < self.time_us:
            raise FirmwareError("time went back")
        a = self._adc
        a[0], a[1], a[2] = adc[0], adc[1], adc[2]
        wake = self._so.fw_step(time_us, self._adc, rx, len(rx), self._pwm, self._tx, 1024, ctypes.byref(self._ntx))
        n = self._ntx.value
        bad = check_reply(time_us, wake, self._pwm, n, 1024)
        if bad:
            raise FirmwareError(bad)
        self.time_us, self.wake_us = time_us, wake
        return StepReply(time_us, wake, tuple(self._pwm), bytes(self._tx[:n]) if n else b"")

    def failure(self) -> FirmwareError:
        return FirmwareError("the in-process firmware failed")

    def broke_protocol(self, message: str) -> FirmwareError:
        return FirmwareError(message)

    def close(self) -> int:
        InProcessBackend._open = False
        return 0


def _raw_step(so: ctypes.CDLL):
    """fw_step with every pointer as void* (what numba can pass), cached per library."""
    if not hasattr(so, "_hexsil_raw_step"):
        fn = so["fw_step"]                       # a new function object, not the cached one
        fn.restype = ctypes.c_uint64
        fn.argtypes = [ctypes.c_uint64, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16,
                       ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16, ctypes.c_void_p]
        so._hexsil_raw_step = fn
    return so._hexsil_raw_step
