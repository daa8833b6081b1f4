"""XBee S2C API frames (Digi): 0x7E, 16-bit length, frame data, checksum; mode 2 escapes.

Frame types used: 0x10 Transmit Request (the host asks its radio to send) and 0x90 Receive
Packet (the radio hands over what it received). Length and checksum cover unescaped data.
"""
from __future__ import annotations

from dataclasses import dataclass

START, ESC = 0x7E, 0x7D
ESCAPED = {0x7E, 0x7D, 0x11, 0x13}
TX_REQUEST, RX_PACKET = 0x10, 0x90
MAX_RF_PAYLOAD = 84          # Zigbee unicast, unfragmented, no encryption
BROADCAST64 = 0x000000000000FFFF
UNKNOWN16 = 0xFFFE


def _escape(data: bytes) -> bytes:
    out = bytearray()
    for b in data:
        if b in ESCAPED:
            out += bytes([ESC, b ^ 0x20])
        else:
            out.append(b)
    return bytes(out)


def frame(data: bytes, mode: int) -> bytes:
    """Wrap frame data (type byte first) as an API frame; mode 1 plain, mode 2 escaped."""
    if len(data) > 0xFFFF:
        raise ValueError("API frame data longer than 65535 bytes")
    checksum = 0xFF - (sum(data) & 0xFF)
    body = len(data).to_bytes(2, "big") + data + bytes([checksum])
    return bytes([START]) + (_escape(body) if mode == 2 else body)


def tx_request(payload: bytes, mode: int, frame_id: int = 0, dest64: int = BROADCAST64) -> bytes:
    return frame(bytes([TX_REQUEST, frame_id]) + dest64.to_bytes(8, "big") + UNKNOWN16.to_bytes(2, "big")
                 + bytes([0, 0]) + payload, mode)


def rx_packet(payload: bytes, mode: int, src64: int = 0x0013A20012345678, src16: int = 0x0001) -> bytes:
    return frame(bytes([RX_PACKET]) + src64.to_bytes(8, "big") + src16.to_bytes(2, "big") + bytes([0x01])
                 + payload, mode)


@dataclass
class ApiParser:
    """Incremental parser: feed bytes, get frame data back. Bad frames are counted, skipped."""
    mode: int
    bad_frames: int = 0

    def __post_init__(self) -> None:
        self._buf = bytearray()
        self._escape_next = False
        self._in_frame = False

    def feed(self, data: bytes) -> list[bytes]:
        out = []
        for b in data:
            # mode 2 escapes 0x7E, so one always starts a frame (and resynchronises); mode 1
            # does not, so inside a frame the length decides and 0x7E is just data
            if b == START and (self.mode == 2 or not self._in_frame):
                if self._in_frame and self._buf:
                    self.bad_frames += 1          # a new frame began inside the last one
                self._buf.clear()
                self._in_frame = True
                self._escape_next = False
                continue
            if not self._in_frame:
                continue
            if self.mode == 2 and b == ESC:
                self._escape_next = True
                continue
            if self._escape_next:
                b ^= 0x20
                self._escape_next = False
            self._buf.append(b)
            if len(self._buf) >= 3:
                n = int.from_bytes(self._buf[:2], "big")
                if len(self._buf) == n + 3:
                    data_, chk = bytes(self._buf[2:-1]), self._buf[-1]
                    self._in_frame = False
                    self._buf.clear()
                    if (sum(data_) + chk) & 0xFF == 0xFF:
                        out.append(data_)
                    else:
                        self.bad_frames += 1
        return out


def payload_of(frame_data: bytes) -> bytes | None:
    """RF data of a 0x10 or 0x90 frame; None for other frame types."""
    if not frame_data:
        return None
    if frame_data[0] == TX_REQUEST and len(frame_data) >= 14:
        return frame_data[14:]
    if frame_data[0] == RX_PACKET and len(frame_data) >= 12:
        return frame_data[12:]
    return None
