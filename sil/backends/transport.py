"""How lockstep frames reach a firmware process: one class per transport, one API.

    t = ShmTransport(timeout_s)           # or PipeTransport
    fds = t.child(env)                    # what the child inherits: env vars set, fds to pass
    proc = subprocess.Popen(..., env=env, pass_fds=fds)
    t.attach(proc)
    reply = t.exchange(HELLO, 0, sense, b"baud=57600 frame=x")   # -> StepReply, framing checked
    reply = t.exchange(STEP, time_us, sense, rx)    # sense: a sense block, or ADC counts (lockstep.Sense)
    reply = t.exchange(REBOOT, time_us, sense)      # the SIL's reset: the firmware boots at time_us
    t.bye(time_us); t.close()

`exchange` owns the frame counter (seq): HELLO is 0, every STEP the next. A transport raises
`TransportFault` for a dead, hung or protocol-breaking firmware; the backend turns it into a
FirmwareError with the exit status and stderr. The content checks every backend makes
(reply_check.py) are the backend's, not the transport's.

- PipeTransport: requests on the child's stdin, replies on its stdout (~50 us a round trip
  from Python). No compiled step: c_step is None.
- ShmTransport: the shared mailbox of protocol/lockstep.toml, spin-then-futex (~1 us). Its
  STEPs go through the plant-side library's shm_step, which is also `c_step`, the function the
  compiled loop calls after `select()`; so the frame counter lives in that library and both
  paths share it.
"""
from __future__ import annotations

import ctypes
import mmap
import os
import select as _select
import subprocess
from typing import Protocol

import numpy as np

from .bindings import STEP_FAILED, plantside_library
from .lockstep import (ACK, BYE, HELLO, MAILBOX_ENV, MAILBOX_FW_SPIN_FLAT_OUT, MAILBOX_MAP_BYTES,
                       MAILBOX_OFFSET, MAX_BYTES, OUT_BYTES, OUT_OFFSET, PART_CFG_BYTES, PLANTSIDE_BAD_FIELDS,
                       PLANTSIDE_DIED, PLANTSIDE_HUNG, PWM_CHANNELS, REBOOT, REPLY_FRAME, REPLY_HEADER, SENSE_BYTES,
                       STEP, STEP_ACK, BrokeProtocol, Sense, StepReply, as_sense, check_framing, encode_request,
                       reply_header)


def out_reply(time_us: int, wake: int, out: np.ndarray, tx: bytes) -> StepReply:
    """A StepReply from a step function's out block (the reply's layout: pulses, part_cfg)."""
    pulses = out[OUT_OFFSET["pulse"]:OUT_OFFSET["pulse"] + 2 * PWM_CHANNELS].view("<u2")
    cfg = out[OUT_OFFSET["part_cfg"]:OUT_OFFSET["part_cfg"] + PART_CFG_BYTES]
    return StepReply(time_us, wake, tuple(int(v) for v in pulses), tx, cfg.tobytes())


class TransportFault(Exception):
    """What a transport found wrong with the firmware; hung: it must be killed before waiting."""

    def __init__(self, what: str, hung: bool = False) -> None:
        super().__init__(what)
        self.hung = hung


class Transport(Protocol):
    name: str
    c_step: object | None          # the C step function for the compiled loop, or None

    @property
    def seq(self) -> int: ...
    def child(self, env: dict) -> tuple[int, ...]: ...
    def attach(self, proc: subprocess.Popen) -> None: ...
    def exchange(self, kind: int, time_us: int, sense: Sense, data: bytes = b"") -> StepReply: ...
    def bye(self, time_us: int) -> None: ...
    def select(self) -> None: ...
    def set_spin(self, spins: int) -> None: ...
    def fault(self) -> TransportFault: ...
    def close(self) -> None: ...


class PipeTransport:
    """The frames over the child's stdin and stdout."""

    name = "pipe"
    c_step = None

    def __init__(self, timeout_s: float) -> None:
        self.timeout_s = timeout_s
        self._seq = 0
        self._buf = bytearray()
        self._proc: subprocess.Popen | None = None

    @property
    def seq(self) -> int:
        return self._seq

    def child(self, env: dict) -> tuple[int, ...]:
        return ()

    def attach(self, proc: subprocess.Popen) -> None:
        self._proc = proc
        self._fd = proc.stdout.fileno()
        self._poll = _select.poll()
        self._poll.register(self._fd, _select.POLLIN)

    def exchange(self, kind: int, time_us: int, sense: Sense, data: bytes = b"") -> StepReply:
        self._seq = 0 if kind == HELLO else self._seq + 1
        self._write(encode_request(kind, self._seq, time_us, sense, data))
        self._read_some(REPLY_HEADER)
        try:
            rkind, seq, t, wake, pulses, cfg, n = reply_header(self._buf)
            self._read_some(REPLY_HEADER + n)
            body = bytes(self._buf[REPLY_HEADER:REPLY_HEADER + n])
            del self._buf[:REPLY_HEADER + n]
            check_framing(rkind, seq, t, body, ACK[kind], self._seq, None if kind == HELLO else time_us)
        except BrokeProtocol as e:
            raise TransportFault(str(e)) from None
        return StepReply(t, wake, pulses, body, cfg)

    def bye(self, time_us: int) -> None:
        self._proc.stdin.write(encode_request(BYE, self._seq + 1, time_us, ()))

    def select(self) -> None:
        pass

    def set_spin(self, spins: int) -> None:
        pass                                         # nothing spins on a pipe

    def fault(self) -> TransportFault:
        return TransportFault("firmware process failed")   # no compiled step reports to it

    def close(self) -> None:
        pass

    def _write(self, data: bytes) -> None:
        try:
            self._proc.stdin.write(data)
        except (BrokenPipeError, OSError):
            raise TransportFault("firmware process died") from None

    def _read_some(self, need: int) -> None:
        """Read until the buffer holds `need` bytes; waits at most timeout_s for each read."""
        while len(self._buf) < need:
            if not self._poll.poll(self.timeout_s * 1000):
                raise TransportFault(f"firmware hung: no reply within {self.timeout_s:g} s", hung=True)
            chunk = os.read(self._fd, 65536)
            if not chunk:
                raise TransportFault("firmware process died")
            self._buf += chunk


class ShmTransport:
    """The frames through a shared mailbox (an inherited memfd), through the plant-side library."""

    name = "shm"

    def __init__(self, timeout_s: float) -> None:
        self.timeout_s = timeout_s
        self._lib = plantside_library()
        self._memfd = os.memfd_create("hexsil-lockstep")
        os.ftruncate(self._memfd, MAILBOX_MAP_BYTES)
        self._mm: mmap.mmap | None = mmap.mmap(self._memfd, MAILBOX_MAP_BYTES)
        self.set_spin(MAILBOX_FW_SPIN_FLAT_OUT)
        self._ctx = ctypes.create_string_buffer(self._lib.shm_ctx_size())
        self._box_addr = ctypes.addressof(ctypes.c_char.from_buffer(self._mm))
        self._rep = ctypes.create_string_buffer(REPLY_FRAME)
        self._sense = np.zeros(SENSE_BYTES, dtype=np.uint8)
        self._out = np.zeros(OUT_BYTES, dtype=np.uint8)
        self._tx = np.zeros(MAX_BYTES, dtype=np.uint8)
        self._ntx = np.zeros(1, dtype=np.uint16)
        self._ptrs = (self._sense.ctypes.data, self._out.ctypes.data, self._tx.ctypes.data, self._ntx.ctypes.data)
        self.c_step = self._lib.shm_step

    @property
    def seq(self) -> int:
        return self._lib.shm_proto_seq(self._ctx)

    def child(self, env: dict) -> tuple[int, ...]:
        env[MAILBOX_ENV] = str(self._memfd)
        return (self._memfd,)

    def attach(self, proc: subprocess.Popen) -> None:
        self._lib.shm_init(self._ctx, self._box_addr, proc.stdout.fileno(), self.timeout_s)

    def exchange(self, kind: int, time_us: int, sense: Sense, data: bytes = b"") -> StepReply:
        if kind == STEP:                              # the compiled loop's own step, from Python
            return self._step(time_us, sense, data)
        seq = self._lib.shm_take_seq(self._ctx) if kind == REBOOT else self.seq    # HELLO: seq 0
        req = encode_request(kind, seq, time_us, sense, data)
        n = self._lib.shm_exchange(self._ctx, req, len(req), self._rep, len(self._rep))
        if n < 0:
            raise self.fault()
        buf = self._rep.raw[:n]
        try:
            if n < REPLY_HEADER:
                raise BrokeProtocol(f"firmware broke protocol: a reply of {n} bytes")
            rkind, rseq, t, wake, pulses, cfg, m = reply_header(buf)
            body = buf[REPLY_HEADER:REPLY_HEADER + m]
            check_framing(rkind, rseq, t, body, ACK[kind], seq, time_us if kind == REBOOT else None)
        except BrokeProtocol as e:
            raise TransportFault(str(e)) from None
        return StepReply(t, wake, pulses, body, cfg)

    def _step(self, time_us: int, sense: Sense, rx: bytes) -> StepReply:
        self._sense[:] = np.frombuffer(as_sense(sense), dtype=np.uint8)
        sense_p, out_p, tx_p, ntx_p = self._ptrs
        self._lib.shm_select(self._ctx)
        wake = self.c_step(time_us, sense_p, rx, len(rx), out_p, tx_p, MAX_BYTES, ntx_p)
        if wake == STEP_FAILED:
            raise self.fault()
        n = int(self._ntx[0])
        return out_reply(time_us, wake, self._out, self._tx[:n].tobytes())

    def bye(self, time_us: int) -> None:
        bye = encode_request(BYE, self.seq + 1, time_us, ())
        self._lib.shm_post(self._ctx, bye, len(bye))

    def select(self) -> None:
        """Make this mailbox the one shm_step (c_step) talks to."""
        self._lib.shm_select(self._ctx)

    def set_spin(self, spins: int) -> None:
        """How long the firmware spins for the next request before it naps. Flat out, spinning
        saves a ~50 us wake-up per exchange; paced, it would only burn a core."""
        if self._mm is not None:
            at = MAILBOX_OFFSET["fw_spin"]
            self._mm[at:at + 4] = int(spins).to_bytes(4, "little")

    def fault(self) -> TransportFault:
        """What the library found wrong in the last exchange that failed."""
        code = self._lib.shm_error(self._ctx)
        if code == PLANTSIDE_HUNG:
            return TransportFault(f"firmware hung: no reply within {self.timeout_s:g} s", hung=True)
        if code == PLANTSIDE_DIED:
            return TransportFault("firmware process died")
        field = PLANTSIDE_BAD_FIELDS.get(self._lib.shm_bad_field(self._ctx), "its frame")
        return TransportFault(f"firmware broke protocol: {field}")

    def close(self) -> None:
        if self._mm is not None:
            self._box_addr = 0
            self._mm.close()
            os.close(self._memfd)
            self._mm = None


TRANSPORTS: dict[str, type] = {"shm": ShmTransport, "pipe": PipeTransport}
