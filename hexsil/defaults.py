"""Defaults every part shares (the design's endpoints and link): defined here once."""
from __future__ import annotations

PTY_PATH = "/tmp/hexsil/xbee0"        # the ground-side XBee dongle's stand-in (instance 0)
TRUTH_PORT = 14660                    # HEXSIL_TRUTH on UDP 127.0.0.1, simulation only (instance 0)
UDP_OUT = ("127.0.0.1", 14550)        # MAVLink to where QGroundControl and MAVProxy listen, as ArduPilot SITL
INSTANCE_STRIDE = 10                  # --instance N adds 10 N to every port, as ArduPilot's -I
BAUD = 57600                          # XBee BD = 6
NS = 1_000_000_000                    # nanoseconds per second: the plant's clock unit


def pty_path(instance: int = 0) -> str:
    """The ground-side pty of SIL instance N: /tmp/hexsil/xbeeN."""
    return PTY_PATH[:-1] + str(instance)


def udp_out(instance: int = 0) -> tuple[str, int]:
    return UDP_OUT[0], UDP_OUT[1] + INSTANCE_STRIDE * instance


def truth_port(instance: int = 0) -> int:
    return TRUTH_PORT + INSTANCE_STRIDE * instance
