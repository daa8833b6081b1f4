"""The ground-side XBee dongle's host side: its pty, and UDP peers beside it, as if a MAVLink
router sat on the dongle.

Downlink: what the ground XBee's UART delivers goes to the pty as it is (a ground station
on the pty sees the dongle's bytes, API frames included in API mode), and to every UDP peer
as MAVLink (in API mode, the payloads of its 0x90 frames), cut into whole frames, one
datagram per delivery.
Uplink: every source is cut at frame boundaries (sil/link/frames.py) and only whole frames
are merged into the XBee's input, so two sources' bytes never interleave inside a frame and
all of them travel the radio model. The pty's bytes go as they came (in API mode they are
API frames already); a UDP peer's MAVLink is, in API mode, wrapped in 0x10 frames of at most
the radio's payload, as a router on an API-mode dongle would.

Time is the caller's (simulated, integer ns); nothing here reads a clock. What a peer sends
is an external input, taken when the SIL looks at its ports, as the pty's is.
"""
from __future__ import annotations

from hexsil.defaults import NS
from hexsil.protocol import xbee_api
from hexsil.sil.link.frames import ApiSplitter, MavSplitter
from hexsil.sil.link.pty_port import PtyPort
from hexsil.sil.link.udp_port import UdpPort

STALE_NS = NS // 2        # a frame begun and not finished for this long (simulated) is passed on as garbage


class _Source:
    def __init__(self, splitter) -> None:
        self.split = splitter
        self.last_ns = 0

    def take(self, data: bytes, t_ns: int) -> list[bytes]:
        if data:
            self.last_ns = t_ns
            return self.split.feed(data)
        if self.split.pending and t_ns - self.last_ns >= STALE_NS:
            return self.split.flush()
        return []


class GroundDongle:
    def __init__(self, pty_link: str | None = None, udp_out: tuple[tuple[str, int], ...] = (),
                 api_mode: int = 0) -> None:
        self.api_mode = api_mode
        self.pty: PtyPort | None = None
        self.udp: list[UdpPort] = []
        try:
            if pty_link is not None:
                self.pty = PtyPort(pty_link or None)
            for host, port in udp_out:
                self.udp.append(UdpPort(host, port))
        except Exception:
            self.close()
            raise
        self._pty_in = _Source(ApiSplitter(api_mode) if api_mode else MavSplitter())
        self._udp_in = [_Source(MavSplitter()) for _ in self.udp]
        self._down_api = xbee_api.ApiParser(api_mode) if api_mode and self.udp else None
        self._down = MavSplitter()
        self.uplink_frames = [0] * (1 + len(self.udp))       # whole chunks merged, per source (pty first)

    @property
    def active(self) -> bool:
        return self.pty is not None or bool(self.udp)

    # --- uplink ----------------------------------------------------------------------------
    def read(self, t_ns: int) -> list[bytes]:
        """Whole frames (or garbage runs) from every source, to push into the XBee in this order."""
        out: list[bytes] = []
        if self.pty is not None:
            got = self._pty_in.take(self.pty.read(), t_ns)
            self.uplink_frames[0] += len(got)
            out += got
        for k, (port, src) in enumerate(zip(self.udp, self._udp_in), start=1):
            got = src.take(port.read(), t_ns)
            self.uplink_frames[k] += len(got)
            if self.api_mode:
                got = [xbee_api.tx_request(chunk[i:i + xbee_api.MAX_RF_PAYLOAD], self.api_mode)
                       for chunk in got for i in range(0, len(chunk), xbee_api.MAX_RF_PAYLOAD)]
            out += got
        return out

    # --- downlink --------------------------------------------------------------------------
    def write(self, data: bytes) -> None:
        """What the ground XBee's UART delivered."""
        if not data:
            return
        if self.pty is not None:
            self.pty.write(data)
        if not self.udp:
            return
        if self._down_api is not None:
            data = b"".join(xbee_api.payload_of(f) or b"" for f in self._down_api.feed(data))
        blob = b"".join(self._down.feed(data))
        if blob:
            for port in self.udp:
                port.write(blob)

    def take_notes(self) -> list[str]:
        return [n for port in self.udp for n in port.take_notes()]

    def close(self) -> None:
        if self.pty is not None:
            self.pty.close()
            self.pty = None
        for port in self.udp:
            port.close()
        self.udp = []
