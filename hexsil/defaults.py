"""Defaults every part shares (the design's endpoints and link): defined here once."""
from __future__ import annotations

PTY_PATH = "/tmp/hexsil/xbee0"        # the ground-side XBee dongle's stand-in (instance 0)
TRUTH_PORT = 14660                    # HEXSIL_TRUTH on UDP 127.0.0.1, simulation only (instance 0)
CONTROL_PORT = TRUTH_PORT + 1         # the SIL's control channel (HEXSIL_SIM_COMMAND), beside the truth
UDP_OUT = ("127.0.0.1", 14550)        # MAVLink to where QGroundControl and MAVProxy listen, as ArduPilot SITL
INSTANCE_STRIDE = 10                  # --instance N adds 10 N to every port, as ArduPilot's -I
BAUD = 57600                          # XBee BD = 6
PERSON_PACING = 1.0                   # the command line's pacing: real time for a person (SimConfig's is 0, a batch's)
NS = 1_000_000_000                    # nanoseconds per second: the plant's clock unit


def pty_path(instance: int = 0) -> str:
    """The ground-side pty of SIL instance N: /tmp/hexsil/xbeeN."""
    return PTY_PATH[:-1] + str(instance)


def udp_out(instance: int = 0) -> tuple[str, int]:
    return UDP_OUT[0], UDP_OUT[1] + INSTANCE_STRIDE * instance


def truth_port(instance: int = 0) -> int:
    return TRUTH_PORT + INSTANCE_STRIDE * instance


def control_port(instance: int = 0, truth: int | None = None) -> int:
    """The SIL's control channel, beside its truth channel: a truth port given explicitly + 1
    (so two SILs told apart by their truth ports never share one), else instance N's
    (14661 + 10 N)."""
    if truth:
        return truth + 1 if truth < 65535 else truth - 1
    return CONTROL_PORT + INSTANCE_STRIDE * instance


def hexsil_command() -> str:
    """How the person who ran this runs hexsil from where they stand, for a hint to paste:
    `hexsil` when this one is on their PATH (an activated venv, a pip install); else the
    checkout's `./dev hexsil` (what `./dev run` users have); else this Python's `-m hexsil`."""
    import os
    import shlex
    import sys
    from pathlib import Path
    if venv_tool("hexsil") == "hexsil":
        return "hexsil"
    dev = Path(__file__).resolve().parents[1] / "dev"
    if dev.is_file() and os.access(dev, os.X_OK):
        rel = os.path.relpath(dev)
        return shlex.quote(str(dev) if rel.startswith("..") else os.path.join(".", rel)) + " hexsil"
    return f"{shlex.quote(sys.executable)} -m hexsil"


def venv_tool(name: str) -> str | None:
    """A command installed beside this Python (MAVProxy's mavproxy.py), as a person can type it:
    its name when the PATH finds this one, else its path; None when it is not installed."""
    import os
    import shutil
    import sys
    from pathlib import Path
    here = Path(sys.executable).parent / name
    found = shutil.which(name)
    if found and Path(found).parent.resolve() == here.parent.resolve():
        return name
    if here.is_file() and os.access(here, os.X_OK):
        rel = os.path.relpath(here)
        return str(here) if rel.startswith("..") else rel
    return found and name
