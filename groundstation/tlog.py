"""Telemetry logs in MAVProxy's .tlog format: each message as an 8-byte big-endian timestamp
(us since the epoch) and its raw bytes, both directions, flushed as written.

The station's own, not mavutil's `setup_logfile`: that one records only what mavutil's serial
and TCP ports receive (its UDP port's `recv_msg` skips it) and nothing that is sent."""
from __future__ import annotations

import struct
import time
from pathlib import Path


class TlogWriter:
    def __init__(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self._fh = open(path, "ab", buffering=0)      # unbuffered: every write reaches the file
        self.records = 0

    def write_many(self, raws: list[bytes], t: float | None = None) -> None:
        """Several messages heard together, in one write."""
        if self._fh is None or not raws:
            return
        stamp = struct.pack(">Q", int((time.time() if t is None else t) * 1e6))
        self._fh.write(b"".join(stamp + raw for raw in raws))
        self.records += len(raws)

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None
