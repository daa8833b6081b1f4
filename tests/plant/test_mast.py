"""The mast (PlantConfig mount="mast"): a vertical test stand. The craft slides up and down a rod
through its centre: it climbs, descends and touches down as a free craft does, but it cannot
tilt or drift, whatever its rotors and the wind do (it turns about the rod); the rod's horizontal push is a contact
force, so the accelerometer feels it (only the vertical specific force is left)."""
from __future__ import annotations

import numpy as np

from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.plant import Plant, PlantConfig, SimParams
from tests.support.helpers import airborne


def test_on_the_mast_it_climbs_and_turns_but_neither_tilts_nor_drifts(airframe):
    h = hover_rpm(airframe)
    rpm = (h * 1.15, h * 1.05, h * 1.18, h * 1.07, h * 1.12, h * 1.11)      # a torque about every axis, T/W ~1.25
    wind = SimParams().with_pairs(["SIM_WIND_SPD=5", "SIM_WIND_DIR=90", "SIM_WIND_TURB=1"])
    p = airborne(airframe, rpm, alt=10.0, mount="mast", seed=3, params=wind)
    p.advance_steps(4000)                                                  # 2 s
    tr = p.truth()
    assert tr.position_ned[0] == 0.0 and tr.position_ned[1] == 0.0
    assert tr.velocity_ned[0] == 0.0 and tr.velocity_ned[1] == 0.0
    q = tr.quaternion
    assert q[1] == 0.0 and q[2] == 0.0 and tr.rates_body[0] == 0.0 and tr.rates_body[1] == 0.0
    assert abs(tr.rates_body[2]) > 0.1                                     # the yaw torque turns it
    assert -tr.velocity_ned[2] > 0.5                                       # more thrust than weight: up
    # the rod takes the wind's and the rotors' horizontal push: level, the specific force is z's alone
    f = tr.specific_force_body
    assert f[0] == 0.0 and f[1] == 0.0 and f[2] < -9.8


def test_on_the_mast_it_touches_down_and_feels_it(airframe):
    p = airborne(airframe, 0.0, alt=1.0, mount="mast", world="ideal")
    p.advance_steps(2000)                                                 # 1 s: falls 1 m, lands at ~4.4 m/s
    tr = p.truth()
    assert tr.on_ground and tr.touchdowns == 1
    assert 4.0 < tr.touchdown_speed < 4.7 and tr.crashed      # past the 3 m/s crash speed
    assert 90.0 < tr.touchdown_decel < 110.0                   # v^2 / (2 s): ~98 m/s^2


def test_the_mast_starts_on_the_ground_like_a_free_craft(airframe):
    p = Plant(airframe, PlantConfig(mount="mast", world="ideal"))
    p.advance_steps(100)
    tr = p.truth()
    assert tr.on_ground and tr.touchdowns == 0 and tr.position_ned[2] == 0.0
