"""The SIL's control channel: what only a simulator can do, asked by the ground station, a tool,
a scenario or the Python API (Sim.reset, Sim.set_sim_param); never on the radio link, and no
part of a real craft. docs/sil.md, "The control channel", says it for a person.

    request (ControlRequest)  ->  Sim: pending  ->  applied at the firmware's next exchange
                                                    (its next 400 Hz tick, simulated time)
                              ->  ControlResult: logged (ControlLog) with that time, answered

Where requests come from:
- `ControlServer`: HEXSIL_SIM_COMMAND datagrams on UDP 127.0.0.1 at the control port (the truth
  port + 1; protocol/sim_control.py), read when the SIL looks at its ports (every 5 ms of
  simulated time, as the pty), each answered with HEXSIL_SIM_COMMAND_ACK;
- scenarios: `do = "reset"` events, at their time (sil/scenarios/scenario.py);
- Python: `Sim.reset(force=False)`, `Sim.set_sim_param(name, value)`.

Determinism. When a datagram arrives depends on the wall clock; what it does does not: it acts
at one exchange boundary of simulated time, and the log records that time exactly (t_ns). A run
flown again with the log's requests at those times (its [[event]] tables are scenario events)
is the same flight, bit for bit.
"""
from __future__ import annotations

import errno
import os
import socket
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

from hexsil.defaults import NS
from hexsil.protocol import sim_control as wire
from hexsil.protocol.mav import Decoder, Encoder, mavlink

KINDS = ("reset", "param", "keys")
MAX_REQUESTS_PER_POLL = 64          # a flood waits for the next look (5 ms of simulated time)
ACCEPTED, DENIED, UNSUPPORTED = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_DENIED, mavlink.MAV_RESULT_UNSUPPORTED


@dataclass(frozen=True)
class ControlRequest:
    kind: str                       # "reset" | "param" | "keys" (reserved: the keypad remote's key states)
    force: bool = False             # reset: even while the firmware reports it is unlocked
    name: str = ""                  # param: the SIM_* name
    value: float = 0.0              # param: its value
    keys: int = 0                   # keys: bit k-1 for key k
    source: str = "api"             # "api", "scenario", "udp 127.0.0.1:PORT #ID"
    at_ns: int = 0                  # not before this simulated time (when it arrived; a scenario's t)
    serial: int = 0                 # the Sim's own count, set when it is queued

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"control request {self.kind!r}: want one of {', '.join(KINDS)}")

    def describe(self) -> str:
        if self.kind == "reset":
            return "reset" + (" (forced)" if self.force else "")
        if self.kind == "param":
            return f"{self.name}={self.value:g}"
        return f"keys {self.keys:#05x}"


@dataclass(frozen=True)
class ControlResult:
    request: ControlRequest
    result: int                     # MAV_RESULT: ACCEPTED, DENIED (refused: why), UNSUPPORTED
    text: str                       # what was done, or why not
    t_ns: int                       # simulated time it was applied or refused

    @property
    def ok(self) -> bool:
        return self.result == ACCEPTED


class ControlServer:
    """The control socket: bound to 127.0.0.1:port, never blocking; answers go back to each
    request's sender."""

    def __init__(self, port: int) -> None:
        self.port = port
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind(("127.0.0.1", port))
        except OSError as exc:
            self.sock.close()
            why = "taken (another SIL? give it --instance N, or --control-port)" if exc.errno == errno.EADDRINUSE \
                else exc.strerror
            raise ValueError(f"control port {port}: {why}") from None
        self.sock.setblocking(False)
        self.enc = Encoder(wire.SIL_SYSID, wire.SIL_COMPID)
        self.dec = Decoder()
        self._reply_to: dict[int, tuple[int, tuple]] = {}     # serial -> (request_id, address)
        self.ignored = 0                                       # datagrams that were no request

    def poll(self) -> list[tuple[ControlRequest, int, tuple]]:
        """The requests that have arrived: (request, its request_id, the sender's address)."""
        out = []
        while len(out) < MAX_REQUESTS_PER_POLL:
            try:
                data, addr = self.sock.recvfrom(4096)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:                  # an ICMP error from an earlier answer's peer
                continue
            m = self.dec.frame(data)
            if m is None or m.get_type() != "HEXSIL_SIM_COMMAND":
                self.ignored += 1
                continue
            source = f"udp {addr[0]}:{addr[1]} #{m.request_id}"
            kind = wire.NAMES.get(m.command)
            if kind is None:                 # answered at once: nothing to apply
                self._send(m.request_id, m.command, UNSUPPORTED, 0, f"command {m.command} unknown", addr)
                continue
            req = ControlRequest(kind, force=bool(m.flags & wire.FLAG_FORCE), name=wire.text_of(m.param_id),
                                 value=float(m.value), keys=int(m.keys), source=source)
            out.append((req, m.request_id, addr))
        return out

    def expect(self, serial: int, request_id: int, addr: tuple) -> None:
        self._reply_to[serial] = (request_id, addr)

    def answer(self, res: ControlResult) -> None:
        to = self._reply_to.pop(res.request.serial, None)
        if to is not None:
            command = {v: k for k, v in wire.NAMES.items()}[res.request.kind]
            self._send(to[0], command, res.result, res.t_ns, res.text, to[1])

    def _send(self, request_id: int, command: int, result: int, t_ns: int, text: str, addr) -> None:
        try:
            self.sock.sendto(self.enc.pack(wire.ack_message(request_id, command, result, t_ns, text)), addr)
        except OSError:
            pass                             # the asker went away: the result is in the log

    def close(self) -> None:
        self.sock.close()


def toml_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


class ControlLog:
    """The control log: a TOML file whose [[event]] tables are the requests that acted, each at
    the simulated time it acted (t, s; t_ns exactly), in the form a scenario's events take
    (do = "reset" with force; do = "param" with set = ["NAME=VALUE"]); their outcome, source and
    what was done as keys a scenario ignores. Refused requests changed nothing: they are comment
    lines. Flushed after every entry; opened once, never overwritten (a new name each run)."""

    def __init__(self, path: Path | str, header: str = "") -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(self.path, "x")
        self._f.write("# hexsil SIL control log (docs/sil.md, the control channel): every request the SIL's\n"
                      "# control channel took, at the simulated time it acted. The [[event]] tables are scenario\n"
                      "# events (sil/scenarios/scenario.py): flown again at these times with the same run's other\n"
                      "# inputs, the flight is the same, bit for bit. Refused requests changed nothing: comments.\n")
        for line in header.splitlines():
            self._f.write(f"# {line}\n")
        self._f.flush()
        self.entries = 0

    def write(self, res: ControlResult) -> None:
        req = res.request
        t = res.t_ns / NS
        if res.ok and req.kind in ("reset", "param"):
            lines = ["", "[[event]]", f"t = {t!r}", f"t_ns = {res.t_ns}", f'do = "{req.kind}"']
            if req.kind == "reset":
                lines.append(f"force = {'true' if req.force else 'false'}")
            else:
                lines.append(f"set = [{toml_str(f'{req.name}={req.value!r}')}]")
            lines += [f"source = {toml_str(req.source)}", f"result = {toml_str(res.text)}"]
        else:
            lines = ["", f"# t = {t!r} (t_ns = {res.t_ns}): {req.describe()} from {req.source}: "
                         f"{'refused' if res.result == DENIED else 'unsupported'}: {res.text}"]
        self._f.write("\n".join(lines) + "\n")
        self._f.flush()
        self.entries += 1

    def close(self) -> None:
        self._f.close()


def run_log_path(folder: Path | str = "out/runs", instance_port: int | None = None) -> Path:
    """A new control log's name under out/runs/ (DESIGN.md: every run records itself, one file a
    run, never overwritten): the wall-clock date (a name only: nothing simulated reads it), the
    port, the process id."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    port = f"-{instance_port}" if instance_port else ""
    return Path(folder) / f"{stamp}{port}-{os.getpid()}.control.toml"


@dataclass
class FirmwareReports:
    """What the firmware last said about itself on its UART (before the radio: its own reports,
    not what the link let through): the newest HEARTBEAT's armed flag and HEXSIL_STATE's phase.
    Kept as the last bytes it sent and parsed only when asked (a reset is rare; parsing every
    byte would cost the fast loop its speed)."""
    keep: int = 6144                 # bytes: at 57600 baud about 2 s of telemetry, at 9600 more
    tail: bytearray = field(default_factory=bytearray)

    def add(self, data: bytes) -> None:
        if data:
            self.tail += data
            if len(self.tail) > 2 * self.keep:
                del self.tail[:-self.keep]

    def clear(self) -> None:
        self.tail.clear()

    def armed(self) -> tuple[bool, str]:
        """(unlocked, what said so): the newest of HEARTBEAT (armed flag) and HEXSIL_STATE (phase).
        Nothing heard: not reported unlocked."""
        newest = None
        for m in Decoder().feed(bytes(self.tail[-self.keep:])):
            if m.get_type() in ("HEARTBEAT", "HEXSIL_STATE") and m.get_srcSystem() == 1:
                newest = m
        if newest is None:
            return False, "no report"
        if newest.get_type() == "HEARTBEAT":
            armed = bool(newest.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
            return armed, "HEARTBEAT " + ("armed" if armed else "disarmed")
        phases = {0: "LOCKED", 1: "ESC START", 2: "STANDBY", 3: "TAKEOFF", 4: "FLYING"}
        return newest.phase != 0, f"HEXSIL_STATE phase {phases.get(newest.phase, newest.phase)}"


def queued(req: ControlRequest, serial: int, at_ns: int) -> ControlRequest:
    return replace(req, serial=serial, at_ns=max(req.at_ns, at_ns))
