"""Firmware backends: the same lockstep step, several ways to host the firmware.

- "process": the host build as a child process (process.FirmwareProcess), over a shared-memory
  mailbox or pipes;
- "inproc":  the same C code as a shared library, called through ctypes (inproc.InProcessBackend);
- "avr":     the real AT90CAN128 ELF (firmware/build/avr/hexsil.elf) in simavr, on the
  emulated board firmware/emulator/board.c: another process speaking the same protocol, so
  the same FirmwareProcess drives it.
`open_backend` builds what is needed (build.py) and opens one. Beside them: lockstep.py (the
frames, from the generated layout of protocol/lockstep.toml), transport.py (the process
backend's shared mailbox and pipes), bindings.py (the ctypes bindings of the two C libraries,
and the lockstep step's C signature, declared once), reply_check.py (what a reply may say).
"""
from __future__ import annotations

from typing import Protocol, Sequence

from hexsil.protocol.frame_mode import FrameMode
from hexsil.protocol.vert_mode import VertMode

from .avr_options import AvrOptions
from .build import build_avr, build_host, build_inproc
from .errors import FirmwareError
from .inproc import InProcessBackend
from .process import FirmwareProcess, StepReply

BACKENDS = ("process", "inproc", "avr")


class Backend(Protocol):
    """What the runner (sil/runner/sim.py) calls on a firmware, whatever hosts it. Where a call
    means nothing for a backend, it is a no-op (the in-process library has nothing to select
    and nothing spinning; the pipe transport has no C step)."""

    wake_us: int           # the simulated time (us) the firmware next needs to run
    c_step: object | None  # the C step of the lockstep signature (bindings.STEP_ARGTYPES) the
                           # compiled loop calls, or None: then the runner steps through step()

    def step(self, time_us: int, adc: Sequence[int], rx: bytes = b"") -> StepReply:
        """Run the firmware up to time_us; its reply, checked (a bad one raises FirmwareError)."""
    def reboot(self, time_us: int) -> StepReply:
        """The SIL's reset: the board reset and the firmware booted again at time_us (a control
        tick), its clock 0 there, its EEPROM kept; the reply's wake_us is time_us, no pulse."""
    def select(self) -> None:
        """Make this firmware the one c_step talks to, before the compiled loop runs."""
    def set_spin(self, spins: int) -> None:
        """How long the firmware busy-waits for the next request (0 when paced)."""
    def failure(self) -> FirmwareError:
        """What went wrong, after c_step returned its failure value."""
    def broke_protocol(self, message: str) -> FirmwareError:
        """A reply the compiled loop found invalid, as this backend reports it."""
    def close(self) -> int:
        """End the firmware; its exit status."""


def open_backend(kind: str, *, baud: int, frame: FrameMode, vert_mode: VertMode = VertMode.RATE,
                 asan: bool = False, avr: AvrOptions = AvrOptions(), params: bytes = b"",
                 firmware_board: str = "paper", board_id: int = 0, prom: Sequence[int] | None = None) -> Backend:
    """params: a parameter block (protocol/params.py) for the board's EEPROM; none: the defaults.
    firmware_board: the board the firmware is built for (sil/airframe/boards); board_id and prom:
    the board it runs on (its id, the MS5611's PROM), told in the HELLO. The two may differ: a
    build for one board must find out that it sits on the other."""
    if avr.active and kind != "avr":
        raise ValueError("the emulated board's options (its clock, --gdb, --vcd, --profile) need --backend avr")
    on_board = dict(params=params, board_id=board_id, prom=prom)
    if kind == "process":
        return FirmwareProcess(build_host(asan=asan, board=firmware_board), baud=baud, frame=frame, vert_mode=vert_mode,
                               **on_board)
    if kind == "avr":
        emulated, elf = build_avr(firmware_board)
        return FirmwareProcess(emulated, baud=baud, frame=frame, vert_mode=vert_mode, args=[*avr.args(), elf],
                               timeout_s=avr.timeout_s, **on_board)
    if kind == "inproc":
        return InProcessBackend(baud=baud, frame=frame, vert_mode=vert_mode, lib=build_inproc(firmware_board), **on_board)
    raise ValueError(f"backend {kind!r} unknown; choose one of {', '.join(BACKENDS)}")
