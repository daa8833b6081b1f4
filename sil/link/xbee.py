"""The virtual XBee S2C link, both directions, in simulated time.

Each direction (a `Hop`) models what the bytes go through:
  sender's UART (baud/10 bytes per second) -> its radio packetises (transparent mode: after
  RO character times of silence or a full 84-byte RF payload; API mode: one 0x10 frame per
  packet) -> RF (latency and air time; seeded per-byte loss and bit corruption; outages drop
  whole packets) -> receiving radio -> receiver's UART at baud/10 (API mode: as 0x90 frames).
All arithmetic is on whole chunks in integer nanoseconds, never per byte in Python, so the
link costs little even at 115200 baud. Nothing here reads a clock: time is passed in.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from hexsil.protocol import xbee_api
from hexsil import defaults
from hexsil.ranges import LATENCY_MS, PROBABILITY, SEED, Range, check_baud

AIR_BITRATE = 250_000     # 2.4 GHz 802.15.4
OUTAGE_START = Range(0.0, 1e6, "s")
OUTAGE_DURATION = Range(1e-6, 1e6, "s")
RO_CHARS = Range(0, 255, "character times", integer=True)


@dataclass(frozen=True)
class LinkConfig:
    baud: int = defaults.BAUD         # both UARTs (XBee BD); 9600 is the module's default
    latency_ms: float = 8.0           # radio processing and MAC, per packet, each way
    loss: float = 0.0                 # probability that a byte is lost on the air
    corrupt: float = 0.0              # probability that a byte arrives with one bit flipped
    outages: tuple[tuple[float, float], ...] = ()   # (start s, duration s): nothing gets through
    ground_api: int = 0               # 0 transparent; 1 or 2: API mode on the ground station's side
    air_api: int = 0                  # the firmware speaks transparent mode only
    ro_chars: int = 3                 # transparent-mode packetisation timeout (XBee RO)
    seed: int = 0

    def __post_init__(self) -> None:
        check_baud("link baud", self.baud)
        PROBABILITY.check("link loss", self.loss)
        PROBABILITY.check("link corrupt", self.corrupt)
        LATENCY_MS.check("link latency_ms", self.latency_ms)
        if self.ground_api not in (0, 1, 2):
            raise ValueError(f"link ground_api = {self.ground_api!r}: want 0 (transparent), 1 or 2")
        if self.air_api != 0:
            raise ValueError("the firmware speaks transparent mode: air-side API mode is not supported")
        for start, dur in self.outages:
            OUTAGE_START.check("link outage start", start)
            OUTAGE_DURATION.check("link outage duration", dur)
        RO_CHARS.check("link ro_chars", self.ro_chars)
        SEED.check("link seed", self.seed)

    @property
    def byte_ns(self) -> int:
        return round(1e10 / self.baud)          # 10 bits: start, 8 data, stop


@dataclass
class HopStats:
    bytes_in: int = 0
    bytes_out: int = 0
    packets: int = 0
    lost: int = 0
    corrupted: int = 0
    outage_dropped: int = 0
    oversize_dropped: int = 0
    api_bad_frames: int = 0


class Hop:
    """One direction of the link."""

    def __init__(self, cfg: LinkConfig, rng: np.random.Generator, src_api: int, dst_api: int) -> None:
        self.cfg, self.rng = cfg, rng
        self.src_api, self.dst_api = src_api, dst_api
        self.bt = cfg.byte_ns
        self.stats = HopStats()
        self._in_free = 0                 # sender UART free at (ns)
        self._pending = bytearray()       # transparent mode: bytes waiting for a packet
        self._pending_last = 0            # when its last byte finished on the UART
        self._api_parser = xbee_api.ApiParser(src_api) if src_api else None
        self._air: deque[tuple[int, bytes]] = deque()     # (arrival at the far radio, payload)
        self._out: deque[tuple[int, bytes]] = deque()     # (first byte starts, bytes) on the far UART
        self._out_free = 0
        self._outages = [(round(s * 1e9), round((s + d) * 1e9)) for s, d in cfg.outages]

    # --- sending side -----------------------------------------------------------------------
    def push(self, data: bytes, t_ns: int) -> None:
        """The sender wrote these bytes to its UART at t."""
        if not data:
            return
        self._flush_pending(t_ns)
        start = max(t_ns, self._in_free)
        end = start + len(data) * self.bt
        self._in_free = end
        self.stats.bytes_in += len(data)
        if self._api_parser is not None:
            for frame in self._api_parser.feed(data):       # frames complete at the chunk's end
                payload = xbee_api.payload_of(frame)
                if payload is None:
                    continue
                if len(payload) > xbee_api.MAX_RF_PAYLOAD:
                    self.stats.oversize_dropped += 1
                    continue
                self._send_packet(bytes(payload), end)
            self.stats.api_bad_frames = self._api_parser.bad_frames
            return
        # transparent: bytes of this chunk fill 84-byte packets back to back
        room = xbee_api.MAX_RF_PAYLOAD - len(self._pending)
        i = 0
        while len(data) - i >= room:
            self._pending += data[i:i + room]
            i += room
            self._send_packet(bytes(self._pending), start + i * self.bt)
            self._pending.clear()
            room = xbee_api.MAX_RF_PAYLOAD
        if i < len(data):
            self._pending += data[i:]
            self._pending_last = end

    def _flush_pending(self, t_ns: int) -> None:
        """A transparent packet goes when RO character times of silence have passed."""
        if self._pending:
            due = self._pending_last + self.cfg.ro_chars * self.bt
            if t_ns >= due:
                self._send_packet(bytes(self._pending), due)
                self._pending.clear()

    def _send_packet(self, payload: bytes, t_ns: int) -> None:
        self.stats.packets += 1
        if any(a <= t_ns < b for a, b in self._outages):
            self.stats.outage_dropped += len(payload)
            return
        arr = np.frombuffer(payload, dtype=np.uint8)
        if self.cfg.corrupt > 0:
            hit = self.rng.random(len(arr)) < self.cfg.corrupt
            if hit.any():
                arr = arr.copy()
                bits = self.rng.integers(0, 8, int(hit.sum()))
                arr[hit] ^= (1 << bits).astype(np.uint8)
                self.stats.corrupted += int(hit.sum())
        if self.cfg.loss > 0:
            keep = self.rng.random(len(arr)) >= self.cfg.loss
            self.stats.lost += int((~keep).sum())
            arr = arr[keep]
        if len(arr) == 0:
            return
        air = len(payload) * 8 * 1_000_000_000 // AIR_BITRATE
        self._air.append((t_ns + round(self.cfg.latency_ms * 1e6) + air, arr.tobytes()))

    # --- receiving side ---------------------------------------------------------------------
    def _land(self, t_ns: int) -> None:
        self._flush_pending(t_ns)
        while self._air and self._air[0][0] <= t_ns:
            arrive, payload = self._air.popleft()
            out = xbee_api.rx_packet(payload, self.dst_api) if self.dst_api else payload
            start = max(arrive, self._out_free)
            self._out_free = start + len(out) * self.bt
            self._out.append((start, out))

    def _take_due(self, t_ns: int):
        """Chunks (first byte's completion time, bytes) the receiver's UART has finished by t."""
        self._land(t_ns)
        while self._out:
            start, data = self._out[0]
            n = min(len(data), max(0, (t_ns - start) // self.bt))
            if n == 0:
                break
            if n == len(data):
                self._out.popleft()
            else:
                self._out[0] = (start + n * self.bt, data[n:])
            self.stats.bytes_out += n
            yield start + self.bt, data[:n]
            if n < len(data):
                break

    def pop_due(self, t_ns: int) -> bytes:
        """Bytes the receiver's UART has delivered by t."""
        return b"".join(chunk for _, chunk in self._take_due(t_ns))

    def pop_due_timed(self, t_ns: int) -> tuple[np.ndarray, bytes]:
        """The same bytes, with the time each one finished arriving (for the compiled loop)."""
        times, data = [], []
        for first, chunk in self._take_due(t_ns):
            times.append(first + self.bt * np.arange(len(chunk), dtype=np.int64))
            data.append(chunk)
        if not data:
            return np.zeros(0, dtype=np.int64), b""
        return np.concatenate(times), b"".join(data)


@dataclass
class XBeeLink:
    """The two radios: uplink (ground station -> craft) and downlink (craft -> ground)."""
    cfg: LinkConfig = field(default_factory=LinkConfig)

    def __post_init__(self) -> None:
        up_rng, down_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(self.cfg.seed).spawn(2))
        self.up = Hop(self.cfg, up_rng, src_api=self.cfg.ground_api, dst_api=self.cfg.air_api)
        self.down = Hop(self.cfg, down_rng, src_api=self.cfg.air_api, dst_api=self.cfg.ground_api)
