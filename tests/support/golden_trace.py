"""Golden traces: every bundled scenario on every backend, recorded exchange by exchange, so a
change that must not change behaviour (a refactoring) is proven not to, bit for bit.

    .venv/bin/python -m tests.support.golden_trace [NAME...] # (re)write tests/golden/*.npz (the named ones)

A trace holds, for each firmware exchange: its time, the six pulses and the bytes the firmware
sent (all telemetry); the plant's full state vector every 20th exchange, and a SHA-256 over the
state after every exchange. tests/sil/test_golden.py replays and compares.

What the board measures of itself is masked in the telemetry bytes kept (`mask_measured`): the
loop statistics (HEXSIL_PM's payload) and SYS_STATUS.load, with those frames' CRCs. They are
the AVR's cycle counts, or the host's model of them, and differ between the boards by design
(docs/firmware.md, Scheduler); every other byte must be the same on every backend.
"""
from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numpy as np

from hexsil.sil.backends import BACKENDS
from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.scenario import SCENARIO_DIR, load_scenario
from hexsil.sil.scenarios.run import run_scenario

GOLDEN_DIR = Path(__file__).resolve().parents[1] / "golden"
STATE_EVERY = 20


def scenarios() -> list[str]:
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.toml"))


PM_ID, SYS_STATUS_ID = 42905, 1
SYS_STATUS_LOAD = slice(12, 14)   # its payload's bytes: three uint32 bitmaps, then load


def mask_measured(tx: bytes) -> bytes:
    """The telemetry stream with the board's own measurements zeroed (MAVLink 2 frames, as the
    firmware sends them: STX, len, flags, seq, ids, the 3-byte msgid, payload, CRC)."""
    out = bytearray(tx)
    i = 0
    while i + 12 <= len(out):
        if out[i] != 0xFD:
            i += 1
            continue
        n = out[i + 1]
        msgid = out[i + 7] | out[i + 8] << 8 | out[i + 9] << 16
        body, end = i + 10, i + 10 + n
        if msgid == PM_ID or msgid == SYS_STATUS_ID:
            # a stream cut inside a frame (a prefix compared with a longer run) is masked as far
            # as it goes, never lengthened
            lo, hi = (body, end) if msgid == PM_ID else (body + SYS_STATUS_LOAD.start, body + SYS_STATUS_LOAD.stop)
            for j in (*range(lo, hi), end, end + 1):
                if j < len(out):
                    out[j] = 0
        i = end + 2 + (13 if out[i + 2] & 1 else 0)
    return bytes(out)


def record(name: str, backend: str, overrides: dict | None = None) -> dict[str, np.ndarray]:
    """One scenario's trace on one backend; overrides: flat settings over its [sim] (board="gyro")."""
    t, pwm, ntx, tx, states = [], [], [], [], []
    digest = hashlib.sha256()

    def observe(sim) -> None:
        r = sim.last_reply
        t.append(sim.t_ns)
        pwm.append(r.pulse_halfus)
        ntx.append(len(r.tx))
        tx.append(r.tx)
        x = sim.plant.state_vector()
        digest.update(x.tobytes())
        if len(t) % STATE_EVERY == 1:
            states.append(x.copy())

    result = run_scenario(load_scenario(name), base=SimConfig.of(backend=backend, pacing=0.0), observers=[observe],
                          overrides=overrides)
    return {"t_ns": np.array(t, dtype=np.int64), "pwm_halfus": np.array(pwm, dtype=np.uint16),
            "n_tx": np.array(ntx, dtype=np.uint16), "tx": np.frombuffer(mask_measured(b"".join(tx)), dtype=np.uint8),
            "state_every_20": np.array(states), "state_sha256": np.frombuffer(digest.digest(), dtype=np.uint8),
            "checks_passed": np.array([c.passed for c in result.checks])}


def path_for(name: str, backend: str) -> Path:
    return GOLDEN_DIR / f"{name}.{backend}.npz"


def main(names: list[str]) -> int:
    """(Re)write the traces of the named scenarios (none: every bundled one)."""
    GOLDEN_DIR.mkdir(exist_ok=True)
    for name in names or scenarios():
        for backend in BACKENDS:
            trace = record(name, backend)
            np.savez_compressed(path_for(name, backend), **trace)
            print(f"{path_for(name, backend).name}: {len(trace['t_ns'])} exchanges, {len(trace['tx'])} telemetry bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
