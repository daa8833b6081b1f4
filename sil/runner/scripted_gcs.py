"""A ground station driven by simulated time: the SIL's autotest pilot.

It sends what the Textual ground station sends (HEARTBEAT at 1 Hz; MANUAL_CONTROL at 20 Hz
while motion keys are held; COMMAND_LONG to unlock and lock; or the keypad's raw bytes), all
scheduled in simulated time, and decodes the telemetry that comes back. It sends as system id
255 (`sysid`: the firmware obeys its SYSID_MYGCS only, 255 by default); `GroundStations` puts
several on the one dongle, a pilot and a second station beside it.
"""
from __future__ import annotations

import heapq
from dataclasses import dataclass, field

from hexsil.protocol import keys as K
from hexsil.protocol.gcs import HEARTBEAT_HZ, MANUAL_HZ, GcsPacer, gcs_heartbeat
from hexsil.protocol.mav import GCS_SYSID, Decoder, Encoder
from hexsil.defaults import NS
from hexsil.ranges import SYSID

NEVER = 1 << 62



@dataclass
class ScriptedGcs:
    heartbeat_hz: float = HEARTBEAT_HZ
    manual_hz: float = MANUAL_HZ
    api_mode: int = 0                 # wrap what it sends as XBee API frames (ground-side API mode)
    sysid: int = GCS_SYSID            # the system id it sends as: the craft obeys SYSID_MYGCS (255) only

    def __post_init__(self) -> None:
        SYSID.check("scripted ground station sysid", self.sysid)
        self.enc, self.dec = Encoder(self.sysid), Decoder()
        self._actions: list[tuple[int, int, str, object]] = []    # (t_ns, order, kind, arg)
        self._order = 0
        self._holds: list[tuple[int, int, frozenset[int]]] = []   # (from, to, keys)
        self._silent: list[tuple[int, int]] = []
        self.pacer = GcsPacer(NS, self.heartbeat_hz, self.manual_hz)
        self._next_hold = NEVER                                    # the next hold's start
        self._messages: list[tuple[int, object]] = []
        self._last: dict[str, object] = {}
        self._undecoded: list[tuple[int, bytes]] = []
        if self.api_mode:
            from hexsil.protocol import xbee_api
            self._api_parser = xbee_api.ApiParser(self.api_mode)

    # --- the script ------------------------------------------------------------------------
    def at(self, t_s: float, kind: str, arg: object = None) -> None:
        heapq.heappush(self._actions, (round(t_s * NS), self._order, kind, arg))
        self._order += 1

    def unlock(self, t_s: float) -> None:
        self.at(t_s, "send", K.arm_command(True))

    def lock(self, t_s: float) -> None:
        self.at(t_s, "send", K.arm_command(False))

    def raw(self, t_s: float, data: bytes) -> None:
        self.at(t_s, "raw", data)

    def hold(self, keys: set[int], t_s: float, duration_s: float) -> None:
        start = round(t_s * NS)
        self._holds.append((start, round((t_s + duration_s) * NS), frozenset(keys)))
        self._next_hold = min(self._next_hold, start)

    def silence(self, t_s: float, duration_s: float) -> None:
        """The ground station sends nothing for a while (it hangs, or its link is down)."""
        self._silent.append((round(t_s * NS), round((t_s + duration_s) * NS)))

    # --- running ---------------------------------------------------------------------------
    def _held(self, t: int) -> frozenset[int]:
        keys: set[int] = set()
        for a, b, k in self._holds:
            if a <= t < b:
                keys |= k
        return frozenset(keys)

    def _quiet(self, t: int) -> bool:
        return any(a <= t < b for a, b in self._silent)

    def next_event_ns(self) -> int:
        p = self.pacer
        t = min(0 if p.next_hb is None else p.next_hb, self._next_hold if p.next_mc is None else p.next_mc)
        return min(t, self._actions[0][0]) if self._actions else t

    def _wrap(self, data: bytes) -> bytes:
        if not self.api_mode:
            return data
        from hexsil.protocol import xbee_api
        return xbee_api.tx_request(data, self.api_mode)

    def poll(self, t: int) -> bytes:
        """What it sends at (or by) simulated time t."""
        out = bytearray()
        quiet = self._quiet(t)
        while self._actions and self._actions[0][0] <= t:
            _, _, kind, arg = heapq.heappop(self._actions)
            if quiet:
                continue
            if kind == "send":
                out += self._wrap(self.enc.pack(arg))
            elif kind == "raw":
                out += arg
        if self.pacer.heartbeat_due(t) and not quiet:
            out += self._wrap(self.enc.pack(gcs_heartbeat()))
        held = self._held(t)
        if self.pacer.manual_due(t, bool(held)) and not quiet:
            out += self._wrap(self.enc.pack(K.manual_control(set(held))))
        if not held:
            self._next_hold = min((a for a, _, _ in self._holds if a > t), default=NEVER)
        return bytes(out)

    def feed(self, data: bytes, t: int) -> None:
        """Telemetry that reached the ground station by t (decoded when first looked at)."""
        if data:
            self._undecoded.append((t, data))

    def _decode(self) -> None:
        pending, self._undecoded = self._undecoded, []
        for t, data in pending:
            if self.api_mode:
                from hexsil.protocol import xbee_api
                data = b"".join(xbee_api.payload_of(f) or b"" for f in self._api_parser.feed(data))
            for m in self.dec.feed(data):
                kind = m.get_type()
                self._messages.append((t, m))
                self._last[kind] = m

    @property
    def messages(self) -> list[tuple[int, object]]:
        self._decode()
        return self._messages

    @property
    def last(self) -> dict[str, object]:
        self._decode()
        return self._last



class GroundStations:
    """Several scripted stations on the one ground-side dongle (the pilot's and a watcher's, say),
    as `Sim`'s gcs: each one's frames whole, one station after the other at a time; the telemetry
    to each (it is broadcast)."""

    def __init__(self, *stations: ScriptedGcs) -> None:
        if not stations:
            raise ValueError("GroundStations: at least one station")
        self.stations = stations

    def next_event_ns(self) -> int:
        return min(s.next_event_ns() for s in self.stations)

    def poll(self, t: int) -> bytes:
        return b"".join(s.poll(t) for s in self.stations)

    def feed(self, data: bytes, t: int) -> None:
        for s in self.stations:
            s.feed(data, t)
