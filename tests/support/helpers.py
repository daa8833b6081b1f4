"""Small shared helpers for the plant tests."""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.plant import Plant, PlantConfig

BASE_RPM = 9340.0  # the paper's base speed for secs. 5.2-5.4
# the bare plant the physics tests fly: the paper's board (the ADXL335 alone, no parts' sub-step,
# so any physics step: the gyro board's MPU-6000 model takes 0.25 ms or longer), in free flight
BARE = {"board": "paper", "mount": "free"}


def airborne(af, rpm, *, alt=50.0, **cfg) -> Plant:
    """A plant in free flight at `alt` with its rotors already at `rpm` (direct rpm command);
    PlantConfig's fields in cfg (world=... included: the default world unless told; the board
    BARE's unless told)."""
    rpm = tuple(rpm) if hasattr(rpm, "__len__") else (rpm,) * 6
    p = Plant(af, PlantConfig(initial_position_ned=(0.0, 0.0, -alt), initial_rpm=rpm, **{**BARE, **cfg}))
    p.set_rpm(rpm)
    return p


def exact_calm(af):
    """The airframe with nothing for the realistic world to draw (zero tolerances) and calm
    air: in that world, its drag alone."""
    import dataclasses
    none = dataclasses.replace(af.tolerances, thrust_coeff_limit=0.0, torque_coeff_limit=0.0, esc_offset_limit_us=0.0,
                               adxl335_offset_limit_g=(0.0,) * 3, adxl335_sensitivity_limit=(0.0,) * 3)
    return dataclasses.replace(af, tolerances=none, turbulence=dataclasses.replace(af.turbulence, rms_mps=0.0))


def torque_from_plant(af, rpm, **cfg) -> np.ndarray:
    """Body torque the plant applies at these rotor speeds: I * (dw/dt) at rest, on the seat;
    in the ideal world (identical motors) unless cfg says otherwise."""
    p = Plant(af, PlantConfig(initial_rpm=tuple(rpm), dt=1e-5, **{**BARE, "mount": "seat", "world": "ideal", **cfg}))
    p.set_rpm(rpm)
    p.advance_steps(1)
    rates = np.array(p.truth().rates_body)
    return np.array(af.body.inertia_kgm2) * rates / 1e-5


def angular_momentum_world(af, truth) -> np.ndarray:
    w, x, y, z = truth.quaternion
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    return R @ (np.array(af.body.inertia_kgm2) * np.array(truth.rates_body))
