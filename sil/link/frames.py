"""Cutting a byte stream at frame boundaries, without changing a byte: MAVLink (v1 and v2)
and XBee API frames.

The ground-side dongle has several hosts (the pty, UDP peers): their uplinks merge into the
one XBee, so each source is cut into whole frames first and only whole frames are merged;
bytes of two sources never interleave inside a frame. The same cut makes the downlink's UDP
datagrams whole frames.

A splitter returns chunks whose concatenation is exactly its input, in order: each chunk is
one frame, or a run of bytes that are not one (garbage: passed on as it came, for the far
side to count). A MAVLink frame of a message the dialect knows must carry its CRC (with the
message's CRC_EXTRA), or its first byte is garbage and the search resumes at the next one,
as a MAVLink parser resynchronises; a message the dialect does not know (MAVProxy's FTP,
say) is cut by its length alone. A frame still incomplete is held until its bytes come, or
until `flush()` (the source went quiet: the caller decides when, on simulated time).
"""
from __future__ import annotations

from hexsil.protocol.mav import mavlink

MAV_V1, MAV_V2 = mavlink.PROTOCOL_MARKER_V1, mavlink.PROTOCOL_MARKER_V2
_MAGIC = (MAV_V1, MAV_V2)
_CRC_EXTRA = {msgid: cls.crc_extra for msgid, cls in mavlink.mavlink_map.items()}


def _frame_length(buf: bytearray, i: int) -> int | None:
    """The length of the MAVLink frame starting at buf[i] (a magic byte), None until its header is in."""
    if buf[i] == MAV_V2:
        if len(buf) - i < 3:
            return None
        signed = buf[i + 2] & mavlink.MAVLINK_IFLAG_SIGNED
        return 12 + buf[i + 1] + (mavlink.MAVLINK_SIGNATURE_BLOCK_LEN if signed else 0)
    if len(buf) - i < 2:
        return None
    return 8 + buf[i + 1]


def _crc_ok(frame: bytes) -> bool:
    """True if the dialect knows the message and the CRC matches, or if it does not know it."""
    v2 = frame[0] == MAV_V2
    msgid = int.from_bytes(frame[7:10], "little") if v2 else frame[5]
    extra = _CRC_EXTRA.get(msgid)
    if extra is None:
        return True
    n = frame[1] + (10 if v2 else 6)            # header (without the magic) + payload
    crc = mavlink.x25crc(frame[1:n])
    crc.accumulate(bytes([extra]))
    return crc.crc == int.from_bytes(frame[n:n + 2], "little")


class _Splitter:
    def __init__(self) -> None:
        self._buf = bytearray()
        self.frames = 0
        self.garbage = 0                         # bytes passed on that were not part of a frame

    @property
    def pending(self) -> int:
        """Bytes held: a frame begun, not yet complete."""
        return len(self._buf)

    def flush(self) -> list[bytes]:
        """What is held (a frame that never completed), as garbage."""
        if not self._buf:
            return []
        rest = bytes(self._buf)
        self._buf.clear()
        self.garbage += len(rest)
        return [rest]


class MavSplitter(_Splitter):
    """A MAVLink byte stream, cut into whole frames and garbage runs."""

    def feed(self, data: bytes) -> list[bytes]:
        buf = self._buf
        buf += data
        out: list[bytes] = []
        junk_start = None                        # a garbage run being collected
        i = 0
        while i < len(buf):
            if buf[i] not in _MAGIC:
                junk_start = i if junk_start is None else junk_start
                i += 1
                continue
            n = _frame_length(buf, i)
            if n is None or len(buf) - i < n:
                break                            # hold: the rest of this frame has not come
            frame = bytes(buf[i:i + n])
            if not _crc_ok(frame):
                junk_start = i if junk_start is None else junk_start
                i += 1
                continue
            if junk_start is not None:
                out.append(bytes(buf[junk_start:i]))
                self.garbage += i - junk_start
                junk_start = None
            out.append(frame)
            self.frames += 1
            i += n
        if junk_start is not None:
            out.append(bytes(buf[junk_start:i]))
            self.garbage += i - junk_start
        del buf[:i]
        return out


class ApiSplitter(_Splitter):
    """An XBee API byte stream (mode 1, or 2 with escapes), cut into whole frames (raw, as they
    came: still escaped) and garbage runs. Checksums are the radio's to check."""

    def __init__(self, mode: int) -> None:
        if mode not in (1, 2):
            raise ValueError(f"XBee API mode {mode!r}: want 1 or 2")
        super().__init__()
        self.mode = mode

    def _end(self, i: int) -> int | None:
        """The index after the frame starting at _buf[i] (0x7E), None until it is all in;
        -1 if a new 0x7E starts inside it (mode 2: the frame was cut short)."""
        buf, j, got, need, esc = self._buf, i + 1, 0, None, False
        while j < len(buf):
            b = buf[j]
            j += 1
            if self.mode == 2:
                if b == 0x7E:
                    return -(j - 1)              # a new frame starts at j - 1
                if b == 0x7D:
                    esc = True
                    continue
                if esc:
                    b ^= 0x20
                    esc = False
            got += 1
            if got == 1:
                need = b << 8
            elif got == 2:
                need = (need | b) + 3            # length bytes, data, checksum
            if need is not None and got >= 3 and got == need:
                return j
        return None

    def feed(self, data: bytes) -> list[bytes]:
        buf = self._buf
        buf += data
        out: list[bytes] = []
        i = 0
        while i < len(buf):
            if buf[i] != 0x7E:
                j = buf.find(b"\x7e", i)
                j = len(buf) if j < 0 else j
                out.append(bytes(buf[i:j]))
                self.garbage += j - i
                i = j
                continue
            end = self._end(i)
            if end is None:
                break
            if end < 0:                          # cut short by the next start: garbage
                out.append(bytes(buf[i:-end]))
                self.garbage += -end - i
                i = -end
                continue
            out.append(bytes(buf[i:end]))
            self.frames += 1
            i = end
        del buf[:i]
        return out
