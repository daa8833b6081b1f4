"""The truth channel: the plant's true state as MAVLink HEXSIL_TRUTH on UDP localhost.

Apart from the radio link, and only in simulation. The ground station's 3D view and the
analysis listen to it. Sending is fire-and-forget: nobody listening costs nothing.
"""
from __future__ import annotations

import socket

from hexsil import defaults

from hexsil.protocol.mav import mavlink

from hexsil.sil.plant import Truth



class TruthPublisher:
    def __init__(self, port: int = defaults.TRUTH_PORT, host: str = "127.0.0.1") -> None:
        self.addr = (host, port)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setblocking(False)
        self.mav = mavlink.MAVLink(None, srcSystem=1, srcComponent=250)
        self.sent = 0

    def publish(self, tr: Truth) -> None:
        m = mavlink.MAVLink_hexsil_truth_message(
            round(tr.t * 1e6), list(tr.quaternion), *tr.position_ned, *tr.velocity_ned, *tr.rates_body,
            [max(0, min(65535, round(w))) for w in tr.rpm], int(tr.on_ground),
            round(tr.geodetic[0] * 1e7), round(tr.geodetic[1] * 1e7), round(tr.geodetic[2] * 1000.0))
        try:
            self.sock.sendto(m.pack(self.mav), self.addr)
            self.sent += 1
        except OSError:
            pass   # no listener, or a full buffer: truth is best-effort

    def close(self) -> None:
        self.sock.close()
