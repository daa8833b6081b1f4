"""Defaults every part shares (the design's endpoints and link): defined here once."""
from __future__ import annotations

PTY_PATH = "/tmp/hexsil/xbee0"        # the ground-side XBee dongle's stand-in
TRUTH_PORT = 14660                    # HEXSIL_TRUTH on UDP 127.0.0.1, simulation only
BAUD = 57600                          # XBee BD = 6
NS = 1_000_000_000                    # nanoseconds per second: the plant's clock unit
