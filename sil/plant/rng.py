"""The plant's random numbers: a splitmix64 stream whose state (one uint64) is part of the
plant state, so two plants never share an RNG and the same seed gives the same bits whatever
else runs. Drawn by the turbulence (wind.py) and the ADXL335's noise (adxl335.py)."""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.plant.jit import kernel_jit


@kernel_jit
def _next_u64(rng):
    rng[0] += np.uint64(0x9E3779B97F4A7C15)
    z = rng[0]
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@kernel_jit
def gauss(rng):
    """Standard normal deviate (Box-Muller) from the plant's own splitmix64 stream."""
    u1 = (float(_next_u64(rng) >> np.uint64(11)) + 1.0) * (1.0 / 9007199254740992.0)
    u2 = float(_next_u64(rng) >> np.uint64(11)) * (1.0 / 9007199254740992.0)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)
