"""What every ground station sends unasked, defined once: the heartbeat (its fields) and when
it and MANUAL_CONTROL go out. The scripted station (simulated nanoseconds) and the Textual one
(wall or simulated seconds) both use this; the pacer never reads a clock, it is told the time."""
from __future__ import annotations

from hexsil.protocol.mav import mavlink

HEARTBEAT_HZ = 1.0          # as MAVProxy and QGroundControl send theirs
MANUAL_HZ = 20.0            # MANUAL_CONTROL while motion keys are active
MAVLINK_VERSION = 3         # HEARTBEAT.mavlink_version: the MAVLink 2 dialect version (hexsil.xml <version>)


def gcs_heartbeat():
    """A ground station's HEARTBEAT: type GCS, no autopilot, no mode, state active."""
    return mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID, 0, 0,
                                             mavlink.MAV_STATE_ACTIVE, MAVLINK_VERSION)


class GcsPacer:
    """When the heartbeat and MANUAL_CONTROL are due, on whatever clock the caller passes (seconds
    as floats, or integer nanoseconds with `unit` = 1e9): the first of each goes at once."""

    def __init__(self, unit: float = 1.0, heartbeat_hz: float = HEARTBEAT_HZ, manual_hz: float = MANUAL_HZ) -> None:
        self.hb_period = unit / heartbeat_hz
        self.mc_period = unit / manual_hz
        if unit != 1.0:                       # an integer clock keeps integer periods
            self.hb_period, self.mc_period = round(self.hb_period), round(self.mc_period)
        self.next_hb = None
        self.next_mc = None

    def reset(self) -> None:
        """Start over (the caller's clock changed): both go out at the next call."""
        self.next_hb = self.next_mc = None

    def manual_now(self) -> None:
        """A key was pressed: MANUAL_CONTROL goes out at the next call, not a period later."""
        self.next_mc = None

    @staticmethod
    def _next(due, now, period):
        """The next time after a send at `now` that was due at `due`: a period after it was due,
        so a caller that looks late (a clock that moves in steps, as the link clock does: the
        newest truth sample) keeps the rate; over a period late, a period from now."""
        return due + period if due is not None and now - due < period else now + period

    def next_due(self, keys_active: bool):
        """When the next send is due (None: one is due at once)."""
        if self.next_hb is None or (keys_active and self.next_mc is None):
            return None
        return min(self.next_hb, self.next_mc) if keys_active else self.next_hb

    def heartbeat_due(self, now) -> bool:
        if self.next_hb is None or now >= self.next_hb:
            self.next_hb = self._next(self.next_hb, now, self.hb_period)
            return True
        return False

    def manual_due(self, now, keys_active: bool) -> bool:
        if not keys_active:
            self.next_mc = None               # the next press goes out at once
            return False
        if self.next_mc is None or now >= self.next_mc:
            self.next_mc = self._next(self.next_mc, now, self.mc_period)
            return True
        return False
