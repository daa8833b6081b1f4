"""The "process" backend: the host build as a child process, and the plant side of the lockstep
protocol (protocol/lockstep.md).

`FirmwareProcess` starts the host-built firmware, shakes hands, and steps it. Every failure of
the firmware (it died, it hung, it broke protocol) raises `FirmwareError` with the exit status
and the last lines it wrote to stderr, so the SIL reports it and never hangs.

The one wall-clock read in the SIL is here: a liveness timeout on the pipe. It decides only
whether the firmware is hung, never what the flight does.
"""
from __future__ import annotations

import ctypes
import mmap
import os
import select
import struct
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from .build import HOST_BINARY, PLANTSIDE_LIB
from .errors import FirmwareError
from .reply_check import check_reply

MAGIC = 0x534C5848
VERSION = 1
HELLO, STEP, BYE = 1, 2, 3
HELLO_ACK, STEP_ACK, ERROR = 0x81, 0x82, 0x8F
ADC_CHANNELS = 8
MAX_BYTES = 1024
REQ = struct.Struct("<IHHIQ8HH")      # 38 bytes
REPLY = struct.Struct("<IHHIQQ6HH")   # 42 bytes
EXIT_VERSION, EXIT_SEQUENCE, EXIT_IO = 2, 3, 4

SHM_ENV = "HEXSIL_LOCKSTEP_SHM_FD"
SHM_SIZE = 4096 * 2
SHM_FW_SPIN_OFFSET = 24            # shm_mailbox_t.fw_spin
SHM_FW_SPIN = 400_000              # spins before the firmware naps, when the plant runs flat out
# what shm_step found wrong in a reply (shm_plant.c, shm_bad_field)
SHM_BAD_FIELDS = {1: "magic or version", 2: "reply type", 3: "seq (a frame lost or repeated)",
                  4: "time_us is not the request's", 5: "n_tx (more bytes than the plant has room for)",
                  6: "reply shorter than its header", 7: "an ERROR reply"}


@dataclass(frozen=True)
class StepReply:
    time_us: int
    wake_us: int
    pulse_halfus: tuple[int, ...]
    tx: bytes

    @property
    def pulse_us(self) -> tuple[float, ...]:
        return tuple(p / 2.0 for p in self.pulse_halfus)


def encode_request(kind: int, seq: int, time_us: int, adc: Sequence[int], data: bytes = b"") -> bytes:
    if len(data) > MAX_BYTES:
        raise ValueError(f"at most {MAX_BYTES} bytes per request, got {len(data)}")
    adc8 = (list(adc) + [0] * ADC_CHANNELS)[:ADC_CHANNELS]
    return REQ.pack(MAGIC, VERSION, kind, seq, time_us, *adc8, len(data)) + data


_PLANTSIDE: ctypes.CDLL | None = None


def _plantside() -> ctypes.CDLL:
    global _PLANTSIDE
    if _PLANTSIDE is None:
        if not PLANTSIDE_LIB.exists():
            raise FirmwareError(f"{PLANTSIDE_LIB} not found; build it with hexsil.sil.backends.build.build_host()")
        so = ctypes.CDLL(str(PLANTSIDE_LIB))
        so.shm_ctx_size.restype = ctypes.c_uint32
        so.shm_init.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_double]
        so.shm_exchange.restype = ctypes.c_int
        so.shm_exchange.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint32, ctypes.c_void_p, ctypes.c_uint32]
        so.shm_post.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_uint32]
        so.shm_select.argtypes = [ctypes.c_void_p]
        so.shm_error.argtypes = [ctypes.c_void_p]
        so.shm_bad_field.argtypes = [ctypes.c_void_p]
        so.shm_proto_seq.restype = ctypes.c_uint32
        so.shm_proto_seq.argtypes = [ctypes.c_void_p]
        step = so["shm_step"]
        step.restype = ctypes.c_uint64
        step.argtypes = [ctypes.c_uint64, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16,
                         ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16, ctypes.c_void_p]
        so.hexsil_step = step
        _PLANTSIDE = so
    return _PLANTSIDE


class FirmwareProcess:
    """One craft's firmware as a child process, stepped in lockstep.

    transport "shm" (the default) passes the lockstep frames through a shared mailbox with
    spin-then-futex waits (~1 us a round trip); "pipe" sends the same frames over the child's
    stdin/stdout (~50 us from Python; bench/bench_lockstep.py). Both are the protocol of protocol/lockstep.md."""

    def __init__(self, binary: Path | str = HOST_BINARY, *, baud: int = 57600, frame: str = "x",
                 timeout_s: float = 5.0, env: dict | None = None, transport: str = "shm") -> None:
        self.binary = Path(binary)
        if not self.binary.exists():
            raise FirmwareError(f"firmware binary {self.binary} not found; build it with hexsil.sil.backends.build.build_host()")
        if transport not in ("shm", "pipe"):
            raise ValueError(f"transport {transport!r}: choose shm or pipe")
        self.timeout_s = timeout_s
        self.transport = transport
        env = dict(os.environ if env is None else env)
        pass_fds: tuple[int, ...] = ()
        self._mm = None
        if transport == "shm":
            self._memfd = os.memfd_create("hexsil-lockstep")
            os.ftruncate(self._memfd, SHM_SIZE)
            self._mm = mmap.mmap(self._memfd, SHM_SIZE)
            self.set_spin(SHM_FW_SPIN)
            env[SHM_ENV] = str(self._memfd)
            pass_fds = (self._memfd,)
        self.proc = subprocess.Popen([str(self.binary)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, bufsize=0, env=env, pass_fds=pass_fds)
        if transport == "shm":
            so = _plantside()
            self._so = so
            self._ctx = ctypes.create_string_buffer(so.shm_ctx_size())
            self._box_addr = ctypes.addressof(ctypes.c_char.from_buffer(self._mm))
            so.shm_init(self._ctx, self._box_addr, self.proc.stdout.fileno(), timeout_s)
            self.c_step = so.hexsil_step
            self._adc = np.zeros(8, dtype=np.uint16)
            self._pwm = np.zeros(6, dtype=np.uint16)
            self._tx = np.zeros(MAX_BYTES, dtype=np.uint8)
            self._ntx = np.zeros(1, dtype=np.uint16)
            self._rep = ctypes.create_string_buffer(REPLY.size + MAX_BYTES)
        self._stderr = b""
        self._buf = bytearray()
        self._fd = self.proc.stdout.fileno()
        self._poll = select.poll()
        self._poll.register(self._fd, select.POLLIN)
        self.seq = 0
        self.time_us = 0
        self.wake_us = 0
        self.last = StepReply(0, 0, (0,) * 6, b"")
        hello = f"baud={baud} frame={frame}".encode()
        req = encode_request(HELLO, 0, 0, [0] * ADC_CHANNELS, hello)
        if transport == "shm":
            n = self._so.shm_exchange(self._ctx, req, len(req), self._rep, len(self._rep))
            if n < 0:
                raise self._shm_failure()
            self._buf = bytearray(self._rep.raw[:n])
        else:
            self._send(req)
        r = self._receive(HELLO_ACK)
        self.wake_us = r.wake_us

    def set_spin(self, spins: int) -> None:
        """How long the firmware spins for the next request before it naps (shm transport).
        Flat out, spinning saves a ~50 us wake-up per exchange; paced, it would only burn a core."""
        if self._mm is not None:
            self._mm[SHM_FW_SPIN_OFFSET:SHM_FW_SPIN_OFFSET + 4] = int(spins).to_bytes(4, "little")

    def select(self) -> None:
        """Make this process the one shm_step (the compiled loop's step) talks to."""
        self._so.shm_select(self._ctx)

    def failure(self) -> FirmwareError:
        """What went wrong, after shm_step returned its failure value (the compiled loop)."""
        return self._shm_failure()

    def broke_protocol(self, message: str) -> FirmwareError:
        """A reply that the compiled loop found invalid (sil/reply_check.py), as a FirmwareError."""
        return self._fail(message)

    def _shm_failure(self) -> FirmwareError:
        code = self._so.shm_error(self._ctx)
        if code == 2:
            self.proc.kill()
            return self._fail(f"firmware hung: no reply within {self.timeout_s:g} s")
        if code == 1:
            return self._fail("firmware process died")
        field = SHM_BAD_FIELDS.get(self._so.shm_bad_field(self._ctx), "its frame")
        return self._fail(f"firmware broke protocol: {field}")

    # --- low level -----------------------------------------------------------------------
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

    def _send(self, data: bytes) -> None:
        try:
            self.proc.stdin.write(data)
        except (BrokenPipeError, OSError):
            raise self._fail("firmware process died") from None

    def _read_some(self, need: int) -> None:
        """Read until the buffer holds `need` bytes; waits at most timeout_s for each read."""
        fd = self._fd
        while len(self._buf) < need:
            if not self._poll.poll(self.timeout_s * 1000):
                self.proc.kill()
                raise self._fail(f"firmware hung: no reply within {self.timeout_s:g} s")
            chunk = os.read(fd, 65536)
            if not chunk:
                raise self._fail("firmware process died")
            self._buf += chunk

    def _receive(self, expect: int) -> StepReply:
        self._read_some(REPLY.size)
        magic, version, kind, seq, t, wake, *rest = REPLY.unpack_from(self._buf)
        pulses, n = tuple(rest[:6]), rest[6]
        if magic != MAGIC or version != VERSION or n > MAX_BYTES:
            raise self._fail(f"firmware broke protocol: magic {magic:#x} version {version} length {n}")
        self._read_some(REPLY.size + n)
        data = bytes(self._buf[REPLY.size:REPLY.size + n])
        del self._buf[:REPLY.size + n]
        if kind == ERROR:
            raise self._fail(f"firmware reported a protocol error: {data.decode(errors='replace')}")
        if kind != expect or seq != self.seq:
            raise self._fail(f"firmware broke protocol: reply type {kind:#x} seq {seq}, expected {expect:#x} seq {self.seq}")
        if expect == STEP_ACK:
            if t != self.time_us:
                raise self._fail(f"firmware broke protocol: time_us = {t}; want {self.time_us}, the request's")
            bad = check_reply(t, wake, pulses, n, MAX_BYTES)
            if bad:
                raise self._fail(bad)
        return StepReply(t, wake, pulses, data)

    # --- the API ---------------------------------------------------------------------------
    def step(self, time_us: int, adc: Sequence[int], rx: bytes = b"") -> StepReply:
        """Run the firmware up to time_us with these ADC counts and received UART bytes."""
        if len(rx) > MAX_BYTES:
            raise ValueError(f"at most {MAX_BYTES} bytes per request, got {len(rx)}")
        if self.transport == "shm":
            a = self._adc
            a[0], a[1], a[2] = adc[0], adc[1], adc[2]
            rxa = np.frombuffer(rx, dtype=np.uint8) if rx else self._tx[:0]
            self._so.shm_select(self._ctx)
            wake = self.c_step(time_us, a.ctypes.data, rxa.ctypes.data, len(rx), self._pwm.ctypes.data,
                               self._tx.ctypes.data, MAX_BYTES, self._ntx.ctypes.data)
            if wake == 0xFFFFFFFFFFFFFFFF:
                raise self._shm_failure()
            self.seq = self._so.shm_proto_seq(self._ctx)
            n = int(self._ntx[0])
            bad = check_reply(time_us, wake, self._pwm, n, MAX_BYTES)
            if bad:
                raise self._fail(bad)
            r = StepReply(time_us, wake, tuple(int(v) for v in self._pwm), self._tx[:n].tobytes())
            self.time_us, self.wake_us, self.last = time_us, wake, r
            return r
        self.seq += 1
        self.time_us = time_us
        self._send(encode_request(STEP, self.seq, time_us, adc, rx))
        r = self._receive(STEP_ACK)
        self.wake_us, self.last = r.wake_us, r
        return r

    def close(self) -> int:
        """Say BYE and wait; returns the exit status."""
        if self.proc.poll() is None:
            bye = encode_request(BYE, self.seq + 1, self.time_us, [0] * ADC_CHANNELS)
            try:
                if self.transport == "shm":
                    self._so.shm_post(self._ctx, bye, len(bye))
                else:
                    self.proc.stdin.write(bye)
                self.proc.stdin.close()
            except OSError:
                pass
            try:
                self.proc.wait(timeout=self.timeout_s)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for f in (self.proc.stdout, self.proc.stderr):
            if f is not None:
                f.close()
        if self._mm is not None:
            self._mm.close()
            os.close(self._memfd)
            self._mm = None
        return self.proc.returncode

    def __enter__(self) -> "FirmwareProcess":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
