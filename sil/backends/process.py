"""The "process" backend: the host build as a child process, stepped over the lockstep
protocol (protocol/lockstep.md) through one transport (transport.py: the shared mailbox or
the pipes).

`FirmwareProcess` starts the host-built firmware, shakes hands, and steps it. Every failure of
the firmware (it died, it hung, it broke protocol) raises `FirmwareError` with the exit status
and the last lines it wrote to stderr, so the SIL reports it and never hangs.

The one wall-clock read in the SIL is in the transports: a liveness timeout. It decides only
whether the firmware is hung, never what the flight does.
"""
from __future__ import annotations

import os
import select
import subprocess
from pathlib import Path
from typing import Sequence

from hexsil import defaults
from hexsil.protocol.frame_mode import FrameMode
from hexsil.protocol.vert_mode import VertMode

from .build import HOST_BINARY
from .errors import FirmwareError
from .lockstep import (  # noqa: F401  (the protocol's names, as users of this module know them)
    ADC_CHANNELS, BYE, ERROR, EXIT_IO, EXIT_SEQUENCE, EXIT_VERSION, HELLO, HELLO_ACK, MAGIC, MAX_BYTES, REBOOT,
    REPLY, REQ, STEP, STEP_ACK, VERSION, Sense, StepReply, encode_request, hello_text,
)
from .reply_check import check_reply
from .transport import TRANSPORTS, Transport, TransportFault


class FirmwareProcess:
    """One craft's firmware as a child process, stepped in lockstep.

    transport "shm" (the default, transport.ShmTransport) passes the lockstep frames through a
    shared mailbox with spin-then-futex waits (~1 us a round trip); "pipe"
    (transport.PipeTransport) sends the same frames over the child's stdin/stdout (~50 us from
    Python; bench/bench_lockstep.py). A transport class may be given instead of its name."""

    def __init__(self, binary: Path | str = HOST_BINARY, *, baud: int = defaults.BAUD, frame: FrameMode = FrameMode.X,
                 vert_mode: VertMode = VertMode.RATE, timeout_s: float = 5.0, env: dict | None = None,
                 transport: str | type = "shm", args: Sequence[str] = (), params: bytes = b"", board_id: int = 0,
                 prom: Sequence[int] | None = None) -> None:
        self.binary = Path(binary)
        if not self.binary.exists():
            raise FirmwareError(f"firmware binary {self.binary} not found; build it with hexsil.sil.backends.build.build_host()")
        if isinstance(transport, str):
            if transport not in TRANSPORTS:
                raise ValueError(f"transport {transport!r}: choose {' or '.join(TRANSPORTS)}")
            transport = TRANSPORTS[transport]
        self.timeout_s = timeout_s
        self.transport: Transport = transport(timeout_s)
        self.c_step = self.transport.c_step          # for the compiled loop (sil/runner/fastloop.py), or None
        env = dict(os.environ if env is None else env)
        pass_fds = self.transport.child(env)
        self.proc = subprocess.Popen([str(self.binary), *map(str, args)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, bufsize=0, env=env, pass_fds=pass_fds)
        self.transport.attach(self.proc)
        self._stderr = b""
        self.time_us = 0
        self.wake_us = 0
        self.last = StepReply(0, 0, (0,) * 6, b"")
        hello = hello_text(baud=baud, frame=FrameMode.parse(frame).short, vert=VertMode.parse(vert_mode).short,
                           params=params, board_id=board_id, prom=prom)
        try:
            r = self.transport.exchange(HELLO, 0, (), hello)
        except TransportFault as f:
            err = self._error(f)
            self.close()
            raise err from None
        self.wake_us = r.wake_us

    @property
    def seq(self) -> int:
        """The last request's frame counter (HELLO 0, then one per STEP)."""
        return self.transport.seq

    # --- the Backend API (sil/backends/__init__.py) ----------------------------------------
    def step(self, time_us: int, sense: Sense, rx: bytes = b"") -> StepReply:
        """Run the firmware up to time_us with what its sensors give (a sense block, or the ADC
        counts alone: lockstep.Sense) and the received UART bytes."""
        if len(rx) > MAX_BYTES:
            raise ValueError(f"at most {MAX_BYTES} bytes per request, got {len(rx)}")
        self.time_us = time_us
        try:
            r = self.transport.exchange(STEP, time_us, sense, rx)
        except TransportFault as f:
            raise self._error(f) from None
        bad = check_reply(time_us, r.wake_us, r.pulse_halfus, len(r.tx), MAX_BYTES)
        if bad:
            raise self._fail(bad)
        self.wake_us, self.last = r.wake_us, r
        return r

    def reboot(self, time_us: int) -> StepReply:
        """The SIL's reset (lockstep REBOOT): the board reset at time_us and the firmware booted
        again there, its clock 0 (the host build: app_init again in the same process; the
        emulated AT90CAN128: a reset of the part, the ELF from its reset vector). Its EEPROM stays."""
        if time_us < self.time_us:
            raise ValueError(f"reboot at {time_us} us: the firmware is already at {self.time_us} us")
        try:
            r = self.transport.exchange(REBOOT, time_us, ())
        except TransportFault as f:
            raise self._error(f) from None
        self.time_us, self.wake_us, self.last = time_us, r.wake_us, r
        return r

    def select(self) -> None:
        """Make this process the one the compiled loop's c_step talks to (shm; else nothing)."""
        self.transport.select()

    def set_spin(self, spins: int) -> None:
        """How long the firmware spins for the next request before it naps (shm; else nothing)."""
        self.transport.set_spin(spins)

    def failure(self) -> FirmwareError:
        """What went wrong, after c_step returned its failure value (the compiled loop)."""
        return self._error(self.transport.fault())

    def broke_protocol(self, message: str) -> FirmwareError:
        """A reply that the compiled loop found invalid (sil/backends/reply_check.py), as a FirmwareError."""
        return self._fail(message)

    def close(self) -> int:
        """Say BYE and wait; returns the exit status."""
        if self.proc.poll() is None:
            try:
                self.transport.bye(self.time_us)
                self.proc.stdin.close()
            except OSError:
                pass
            try:
                self.proc.wait(timeout=self.timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self._drain_stderr()                     # keep its last words (stderr_text)
        for f in (self.proc.stdout, self.proc.stderr):
            if f is not None:
                f.close()
        self.transport.close()
        return self.proc.returncode

    @property
    def stderr_text(self) -> str:
        """What the firmware wrote to stderr so far (all of it, after close())."""
        return self._drain_stderr()

    def __enter__(self) -> "FirmwareProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- failures ----------------------------------------------------------------------------
    def _error(self, fault: TransportFault) -> FirmwareError:
        if fault.hung:
            self.proc.kill()
        return self._fail(str(fault))

    def _drain_stderr(self) -> str:
        err = self.proc.stderr
        if err is not None:
            try:
                while select.select([err], [], [], 0)[0]:
                    chunk = os.read(err.fileno(), 65536)
                    if not chunk:
                        break
                    self._stderr += chunk
            except (OSError, ValueError):
                pass
        return self._stderr.decode(errors="replace")

    def _fail(self, what: str) -> FirmwareError:
        try:
            status = self.proc.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            status = self.proc.wait()
        return FirmwareError(what, status, self._drain_stderr())
