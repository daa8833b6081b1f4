"""The "inproc" backend: the firmware's C code as a shared library in this process, called
through ctypes (and by the compiled loop through the same function pointer); the fastest way
to fly. It shares hal/host/host_board.c with the process backend, so both fly bit for bit the
same."""
from __future__ import annotations

import ctypes
import struct
from pathlib import Path
from typing import Sequence

from hexsil import defaults
from hexsil.protocol.frame_mode import FrameMode
from hexsil.protocol.vert_mode import VertMode

from .bindings import FirmwareLibrary
from .build import INPROC_LIB
from .errors import FirmwareError
from .lockstep import MAX_BYTES, OUT_BYTES, OUT_OFFSET, PWM_CHANNELS, SENSE_BYTES, Sense, StepReply, as_sense, hello_text
from .reply_check import check_reply


class InProcessBackend:
    """The firmware as a library in this process. Its state is global C state, so only one
    can be open at a time; start() resets it completely."""

    _open = False
    # each library loaded once, by its path: a board's build is another library (its own C state)
    _libs: dict[Path, FirmwareLibrary] = {}

    def __init__(self, *, baud: int = defaults.BAUD, frame: FrameMode = FrameMode.X, vert_mode: VertMode = VertMode.RATE,
                 lib: Path = INPROC_LIB, params: bytes = b"", board_id: int = 0, prom: Sequence[int] | None = None) -> None:
        if InProcessBackend._open:
            raise FirmwareError("only one in-process firmware can run at a time; use the process backend")
        key = Path(lib).resolve()
        if key not in InProcessBackend._libs:
            InProcessBackend._libs[key] = FirmwareLibrary(lib)
        InProcessBackend._open = True
        self._so = InProcessBackend._libs[key]
        self._sense = (ctypes.c_uint8 * SENSE_BYTES)()
        self._out = (ctypes.c_uint8 * OUT_BYTES)()
        self._tx = (ctypes.c_uint8 * MAX_BYTES)()
        self._ntx = ctypes.c_uint16()
        self._ptrs = tuple(ctypes.addressof(b) for b in (self._sense, self._out, self._tx, self._ntx))
        hello = hello_text(baud=baud, frame=FrameMode.parse(frame).short, vert=VertMode.parse(vert_mode).short,
                           params=params, board_id=board_id, prom=prom)
        why = self._so.fw_start(hello, len(hello))
        if why is not None:
            InProcessBackend._open = False
            raise FirmwareError(f"the firmware refused its start: {why.decode(errors='replace')}")
        self.c_step = self._so.fw_step          # for the compiled loop (sil/runner/fastloop.py) too
        self.wake_us = 0
        self.time_us = 0

    # --- the Backend API (sil/backends/__init__.py) ----------------------------------------
    def step(self, time_us: int, sense: Sense, rx: bytes = b"") -> StepReply:
        if time_us < self.time_us:
            raise FirmwareError("time went back")
        ctypes.memmove(self._sense, as_sense(sense), SENSE_BYTES)
        sense_p, out_p, tx_p, ntx_p = self._ptrs
        wake = self.c_step(time_us, sense_p, rx, len(rx), out_p, tx_p, MAX_BYTES, ntx_p)
        n = self._ntx.value
        out = bytes(self._out)
        pulses = struct.unpack_from(f"<{PWM_CHANNELS}H", out, OUT_OFFSET["pulse"])
        bad = check_reply(time_us, wake, pulses, n, MAX_BYTES)
        if bad:
            raise FirmwareError(bad)
        self.time_us, self.wake_us = time_us, wake
        cfg = out[OUT_OFFSET["part_cfg"]:]
        return StepReply(time_us, wake, pulses, bytes(self._tx[:n]) if n else b"", cfg)

    def reboot(self, time_us: int) -> StepReply:
        """The SIL's reset: the library's board reset at time_us and the firmware's init again
        (fw_reboot: app_init, its first pass), its clock 0 there; the EEPROM stays."""
        if time_us < self.time_us:
            raise FirmwareError("time went back")
        if self._so.fw_reboot is None:
            raise FirmwareError(f"{self._so.path} has no fw_reboot: it cannot be reset (rebuild it: make -C firmware inproc)")
        self.wake_us = self._so.fw_reboot(time_us)
        self.time_us = time_us
        return StepReply(time_us, self.wake_us, (0,) * PWM_CHANNELS, b"")

    def select(self) -> None:
        pass                                     # one library, one firmware: nothing to choose

    def set_spin(self, spins: int) -> None:
        pass                                     # nobody waits: a call, not an exchange

    def failure(self) -> FirmwareError:
        return FirmwareError("the in-process firmware failed")

    def broke_protocol(self, message: str) -> FirmwareError:
        return FirmwareError(message)

    def close(self) -> int:
        InProcessBackend._open = False
        return 0
