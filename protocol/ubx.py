"""UBX, the u-blox receivers' binary protocol (u-blox 6 Receiver Description including Protocol
Specification, GPS.G6-SW-10018, "UBX Protocol"): a frame is sync 0xB5 0x62, class, id, a
little-endian 16-bit length, the payload and an 8-bit Fletcher checksum over class to payload.
One definition for the generator (the driver's configuration frames, tools/generate.py) and the
tests that read what the receiver's model says (tests/firmware/test_ublox_model.py)."""
from __future__ import annotations

import struct

SYNC = b"\xb5\x62"


def checksum(body: bytes) -> bytes:
    """CK_A, CK_B over class, id, length and payload."""
    a = b = 0
    for x in body:
        a = (a + x) & 0xFF
        b = (b + a) & 0xFF
    return bytes((a, b))


def frame(cls: int, mid: int, payload: bytes) -> bytes:
    body = bytes((cls, mid)) + struct.pack("<H", len(payload)) + payload
    return SYNC + body + checksum(body)


def frames(data: bytes) -> list[tuple[int, int, bytes]]:
    """The frames in data whose checksum is right, in order, as (class, id, payload); anything
    between them (NMEA, noise, a frame cut short or corrupted) is skipped."""
    out, i = [], 0
    while (i := data.find(SYNC, i)) >= 0 and i + 8 <= len(data):
        n = struct.unpack_from("<H", data, i + 4)[0]
        f = data[i:i + 8 + n]
        if len(f) == 8 + n and checksum(f[2:6 + n]) == f[6 + n:]:
            out.append((f[2], f[3], f[6:6 + n]))
            i += 8 + n
        else:
            i += 1
    return out
