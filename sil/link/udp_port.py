"""A UDP endpoint on the ground-side dongle, as ArduPilot SITL's `--out` (a UDP client):
it sends the craft's MAVLink to HOST:PORT, where QGroundControl or MAVProxy listens
(`udpin:`), and takes what they send back to it.

The socket is connected to its peer, so it hears only that peer, and an ICMP "port
unreachable" (nobody listening there: a peer that vanished, or not yet started) comes back
as ECONNREFUSED on the next send or receive. That is counted and reported once per change
(`notes`), and sending goes on: a peer may start, stop and start again while the SIL runs.
Nothing blocks; nothing reads a clock.
"""
from __future__ import annotations

import errno
import socket

from hexsil.ranges import UDP_PORT

MAX_DATAGRAM = 65535
_GONE = (errno.ECONNREFUSED, errno.EHOSTUNREACH, errno.ENETUNREACH, errno.EHOSTDOWN)


def parse_host_port(text: str) -> tuple[str, int]:
    """'HOST:PORT' (or ':PORT' for 127.0.0.1); ValueError naming the text otherwise."""
    host, sep, port = str(text).rpartition(":")
    if not sep:
        raise ValueError(f"udp out {text!r}: want HOST:PORT, e.g. 127.0.0.1:14550")
    try:
        p = int(port)
    except ValueError:
        raise ValueError(f"udp out {text!r}: port {port!r} is not a number") from None
    if p == 0:
        raise ValueError(f"udp out {text!r}: want a port in [1, 65535]")
    UDP_PORT.check(f"udp out {text!r}: port", p)
    return host or "127.0.0.1", p


class UdpPort:
    """One peer. `read()` returns what it sent since the last call; `write()` sends one datagram."""

    def __init__(self, host: str, port: int) -> None:
        self.addr = (host, port)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.setblocking(False)
            self.sock.connect(self.addr)          # resolves a host name once, here
        except OSError as exc:
            self.sock.close()
            raise ValueError(f"udp out {host}:{port}: {exc.strerror or exc}") from None
        self.local = self.sock.getsockname()
        self.sent = self.received = 0             # datagrams
        self.refused = 0                          # ICMP port unreachable (and the like) heard
        self.dropped = 0                          # datagrams not sent (refused, or a full buffer)
        self.answering = None                     # None: not yet known; False: refused; True: heard from
        self.notes: list[str] = []                # state changes, for the SIL's log

    @property
    def name(self) -> str:
        return f"udp {self.addr[0]}:{self.addr[1]}"

    def _gone(self, exc: OSError) -> None:
        self.refused += 1
        if self.answering is not False:
            self.answering = False
            self.notes.append(f"{self.name}: nobody listening ({exc.strerror or exc}); "
                              "sending on, for when a peer listens there")

    def read(self) -> bytes:
        chunks = []
        while True:
            try:
                data = self.sock.recv(MAX_DATAGRAM)
            except BlockingIOError:
                break
            except OSError as exc:
                if exc.errno in _GONE:
                    self._gone(exc)
                    continue                      # the error is consumed; more may be queued
                raise
            self.received += 1
            if self.answering is not True:
                self.answering = True
                self.notes.append(f"{self.name}: the peer answers")
            chunks.append(data)
        return b"".join(chunks)

    def write(self, data: bytes) -> None:
        if not data:
            return
        try:
            self.sock.send(data)
            self.sent += 1
        except BlockingIOError:
            self.dropped += 1
        except OSError as exc:
            if exc.errno not in _GONE:
                raise
            self._gone(exc)
            self.dropped += 1

    def take_notes(self) -> list[str]:
        out, self.notes = self.notes, []
        return out

    def close(self) -> None:
        self.sock.close()
