"""The line-noise profile measured against the first firmware (sporadic random bursts, half of
them one byte long, 12-100 ms apart: about 8.8 single-byte bursts a second), and what the
keypad-run rule (protocol/keys.toml [raw], firmware/src/input.h) makes of it, computed."""
from __future__ import annotations

import random

GAP_MS = (12, 100)          # between bursts, uniform
SINGLE = 0.5                # share of bursts one byte long
LONG = (2, 16)              # the others: this many random bytes, back to back


def bursts(rng: random.Random, seconds: float):
    """(time s, bytes) of the profile."""
    t = 0.0
    while True:
        t += rng.uniform(*GAP_MS) / 1000
        if t >= seconds:
            return
        n = 1 if rng.random() < SINGLE else rng.randint(*LONG)
        yield t, bytes(rng.randrange(256) for _ in range(n))


def computed_rates(raw: dict) -> dict[str, float]:
    """Expected false events per second. Every burst of a run must be a lone copy of the same
    digit (any other burst ends the run, but one that is a good frame), with its gap in
    [gap_min, gap_max] (the first gap may be up to first_gap_max; the profile's gaps are at
    most 100 ms, so that never binds).
      motion key: a start on one of the 8 motion digits, then motion_run - 1 more such bursts;
      unlock: a '9' start, then enough such bursts to span toggle_run_ms (gaps <= 100 ms)."""
    lo, hi = GAP_MS
    burst_rate = 1000 / ((lo + hi) / 2)                        # bursts per second
    p_digit = SINGLE / 256                                     # a burst is a lone copy of one digit
    p_gap = (min(hi, raw["gap_max_ms"]) - max(lo, raw["gap_min_ms"])) / (hi - lo)
    # a burst that is one good frame does not end a run (input.h): an STX, the length byte that
    # makes the burst exactly one frame, a CRC that checks (the message id left out: a bound).
    # Any number of them may come between two digits (their gaps left out too: a bound)
    p_good = (1 - SINGLE) * (2 / 256) * (1 / 256) * 2.0 ** -16
    p_next = p_digit * p_gap / (1 - p_good)
    motion = burst_rate * 8 * p_digit * p_next ** (raw["motion_run"] - 1)
    n_unlock = -(-raw["toggle_run_ms"] // hi)                  # gaps needed at most 100 ms apart
    unlock = burst_rate * p_digit * p_next ** n_unlock
    return {"false_motion_per_s": motion, "false_unlock_per_s": unlock, "bursts_per_s": burst_rate,
            "single_byte_bursts_per_s": burst_rate * SINGLE}
