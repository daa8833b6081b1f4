"""The ground station with no terminal (CI, a pipe): the same radio link, printing the status
once a second."""
from __future__ import annotations

import time

from .config import GsConfig


def run_headless(cfg: GsConfig, duration: float) -> int:
    """No terminal: the same link, printing the status once a second."""
    from hexsil.groundstation.link import RadioLink
    link = RadioLink(cfg)
    link.start()
    print(f"hexsil gs: no terminal, so no user interface; logging {cfg.port} to {link.tlog.path}", flush=True)
    t0 = time.monotonic()
    try:
        while not duration or time.monotonic() - t0 < duration:
            time.sleep(1.0)
            s = link.snapshot()
            alt = "" if s.altitude is None else f" alt {s.altitude:.2f} m"
            if not s.connected:
                state = f"link lost ({s.port_error or 'port not open'}; retrying)"
            else:
                state = "link lost (no heartbeat)" if s.link_lost else f"connected (quality {s.quality:.1f} %)"
            crash = f", CRASHED: {s.crash_name}" if s.crash_name else ""
            print(f"  {state}: {'UNLOCKED' if s.armed else 'LOCKED'} {s.phase_name}{alt}{crash}, "
                  f"{s.packets_per_s:.0f} pkt/s", flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        link.stop()
    return 0
