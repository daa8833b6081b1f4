"""Ground-station settings."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hexsil import defaults
from hexsil.protocol.gcs import HEARTBEAT_HZ, MANUAL_HZ
from hexsil.protocol.mav import GCS_SYSID
from hexsil.ranges import SYSID
from hexsil.sil.airframe import DEFAULT_AIRFRAME


@dataclass(frozen=True)
class GsConfig:
    port: str = defaults.PTY_PATH       # a real dongle: /dev/ttyUSB0; or mavutil's udpin:/udpout:/tcp:
    baud: int = defaults.BAUD
    truth_port: int | None = defaults.TRUTH_PORT   # the SIL's truth channel (None: telemetry only)
    control_port: int | None = defaults.CONTROL_PORT   # the SIL's control channel (reset); None: none
    sil: bool = False                   # told it flies a SIL (hexsil run); else it knows by hearing the truth
    tlog: Path | None = None            # default: out/gs/<time>.tlog
    api_mode: int = 0                   # XBee API mode of the dongle (0 transparent)
    airframe: str = DEFAULT_AIRFRAME    # what the 3D view draws: the airframe that flies
    frame: str | None = None            # "x" or "plus"; default: the airframe's
    key_hold_s: float = 0.6             # a motion key stays active this long after a press (or repeat)
    heartbeat_hz: float = HEARTBEAT_HZ
    manual_hz: float = MANUAL_HZ
    link_lost_s: float = 3.0            # no vehicle heartbeat for this long: "link lost"
    sysid: int = GCS_SYSID              # the MAVLink system id it sends as: the craft obeys only its
                                        # SYSID_MYGCS (255, as MAVProxy and QGroundControl send)

    def __post_init__(self) -> None:
        SYSID.check("ground station sysid", self.sysid)
