"""Ground-station settings."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class GsConfig:
    port: str = "/tmp/hexsil/xbee0"     # a real dongle: /dev/ttyUSB0
    baud: int = 57600
    truth_port: int | None = 14660      # the SIL's truth channel (None: telemetry only)
    tlog: Path | None = None            # default: out/gs/<time>.tlog
    api_mode: int = 0                   # XBee API mode of the dongle (0 transparent)
    key_hold_s: float = 0.6             # a motion key stays active this long after a press (or repeat)
    heartbeat_hz: float = 1.0
    manual_hz: float = 20.0
    link_lost_s: float = 3.0            # no vehicle heartbeat for this long: "link lost"
