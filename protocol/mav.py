"""The hexsil MAVLink dialect for Python: the generated module, and pymavlink's mavutil on it."""
from __future__ import annotations

import os
import struct
import sys

os.environ.setdefault("MAVLINK20", "1")

from hexsil.protocol.generated import hexsil_mavlink as mavlink  # noqa: E402

DIALECT = "hexsil"
GCS_SYSID, GCS_COMPID = 255, 190          # MAVProxy's usual ids
FC_SYSID, FC_COMPID = 1, mavlink.MAV_COMP_ID_AUTOPILOT1


def install_dialect() -> None:
    """Make `mavutil.mavlink_connection(..., dialect="hexsil")` use the generated module."""
    import pymavlink.dialects.v20 as v20
    sys.modules[f"pymavlink.dialects.v20.{DIALECT}"] = mavlink
    setattr(v20, DIALECT, mavlink)
    from pymavlink import mavutil
    mavutil.set_dialect(DIALECT)


class Encoder:
    """Packs messages as a ground station (sysid 255) would."""

    def __init__(self, sysid: int = GCS_SYSID, compid: int = GCS_COMPID) -> None:
        self.mav = mavlink.MAVLink(None, srcSystem=sysid, srcComponent=compid)
        self.mav.robust_parsing = True

    def pack(self, msg) -> bytes:
        return msg.pack(self.mav)


class Decoder:
    """Parses a byte stream into messages, never raising on garbage."""

    def __init__(self) -> None:
        self.mav = mavlink.MAVLink(None)
        self.mav.robust_parsing = True

    def frame(self, data: bytes):
        """One whole frame (a datagram that carries exactly one), decoded without the stream
        parser's byte-by-byte bookkeeping; None if it is not one good frame."""
        try:
            m = self.mav.decode(bytearray(data))
        except (mavlink.MAVError, IndexError, struct.error, TypeError, ValueError):
            return None
        return None if m is None or m.get_type() == "BAD_DATA" else m

    def feed(self, data: bytes) -> list:
        out = []
        for m in self.mav.parse_buffer(data) or []:
            if m is not None and m.get_type() != "BAD_DATA":
                out.append(m)
        return out
