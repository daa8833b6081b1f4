"""Integrator accuracy and conservation, hover, free fall, physical sense of each motor pattern."""
import math

import numpy as np
import pytest

from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.plant import Plant, PlantConfig
from tests.support.helpers import BARE, BASE_RPM, airborne, angular_momentum_world


def test_free_fall_matches_half_g_t_squared(airframe):
    p = airborne(airframe, 0.0, alt=100.0, world="ideal")
    p.advance(3.0)
    tr = p.truth()
    drop = tr.position_ned[2] + 100.0
    assert drop == pytest.approx(0.5 * 9.8 * 3.0 ** 2, rel=1e-12)
    assert tr.velocity_ned[2] == pytest.approx(9.8 * 3.0, rel=1e-12)


def test_hover_holds_within_1_mm_for_10_s(airframe):
    w = hover_rpm(airframe)
    p = airborne(airframe, w, alt=10.0, world="ideal")
    p.advance(10.0)
    tr = p.truth()
    drift = math.dist(tr.position_ned, (0.0, 0.0, -10.0))
    assert drift < 1e-3
    assert max(abs(a) for a in tr.euler_rad) < 1e-9


def _tumble(af, dt):
    rpm = (5200, 4800, 5100, 4900, 5050, 4950)
    p = Plant(af, PlantConfig(dt=dt, initial_position_ned=(0, 0, -500.0), initial_rpm=rpm,
                              initial_rates=(2.0, -1.5, 3.0), world="ideal", **BARE))   # (dt below the gyro board's)
    p.set_rpm(rpm)
    p.advance(1.0)
    return p.state_vector()


def test_rk4_converges_at_order_four(airframe):
    ref = _tumble(airframe, 1.25e-4)
    errs = [np.abs(_tumble(airframe, dt)[6:13] - ref[6:13]).max() for dt in (0.004, 0.002, 0.001)]
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    assert all(3.6 < o < 4.4 for o in orders), orders


def test_quaternion_norm_drift_below_1e12_in_60_s(airframe):
    rpm = (5200, 4800, 5100, 4900, 5050, 4950)
    p = airborne(airframe, rpm, alt=1e5, initial_rates=(2.0, -1.5, 3.0), world="ideal")
    worst = 0.0
    for _ in range(60):
        p.advance(1.0)
        worst = max(worst, abs(np.linalg.norm(p.truth().quaternion) - 1.0))
    assert worst < 1e-12


def test_torque_free_rotation_conserves_momentum_and_energy(airframe):
    I = np.array(airframe.body.inertia_kgm2)
    assert len(set(I)) == 3
    p = airborne(airframe, 0.0, alt=1e4, initial_rates=(1.0, 2.0, 0.5), world="ideal")  # near the unstable axis
    t0 = p.truth()
    L0, E0 = angular_momentum_world(airframe, t0), 0.5 * I @ np.array(t0.rates_body) ** 2
    rates_seen = []
    for _ in range(20):
        p.advance(0.5)
        rates_seen.append(p.truth().rates_body)
    t1 = p.truth()
    L1, E1 = angular_momentum_world(airframe, t1), 0.5 * I @ np.array(t1.rates_body) ** 2
    assert np.abs(L1 - L0).max() / np.linalg.norm(L0) < 1e-9
    assert abs(E1 - E0) / E0 < 1e-9
    assert np.ptp(np.array(rates_seen), axis=0).max() > 0.5   # it really tumbled


def _pattern(af, offsets, seconds=0.5):
    p = airborne(af, BASE_RPM + np.array(offsets, dtype=float), world="ideal")
    p.advance(seconds)
    return p.truth()


def test_m3_m6_faster_pitches_nose_down_and_accelerates_forward(airframe):
    tr = _pattern(airframe, (0, 0, 145, 0, 0, 145))
    roll, pitch, yaw = tr.euler_rad
    assert pitch < -0.02 and abs(roll) < 1e-6
    assert tr.velocity_ned[0] > 0.05


def test_m5_faster_m2_slower_rolls_right_and_moves_plus_y(airframe):
    tr = _pattern(airframe, (0, -256, 0, 0, 256, 0))
    roll, pitch, _ = tr.euler_rad
    assert roll > 0.02
    # a little pitch is real: the net rotor momentum (m2 slower, m5 faster) couples roll into pitch
    assert abs(pitch) < 0.01 * roll
    assert tr.velocity_ned[1] > 0.05
    assert tr.rates_body[2] > 0.0    # and the unbalanced reaction torque yaws it clockwise


def test_m1_m3_m5_faster_yaws_clockwise_seen_from_above(airframe):
    """m1, m3, m5 spin CCW; their larger drag torque reacts on the body clockwise: yaw grows."""
    tr = _pattern(airframe, (735, -735, 735, -735, 735, -735))
    assert tr.rates_body[2] > 0.5
    assert tr.euler_rad[2] > 0.1
    assert max(abs(tr.euler_rad[0]), abs(tr.euler_rad[1])) < 1e-6


def test_paper_pitch_pattern_gives_constant_pitch_acceleration_near_hover(airframe):
    """Eq. (20) near hover: theta'' = T_3 / Iyy, so theta(t) = 1/2 (T3/Iyy) t^2 for small t."""
    tr = _pattern(airframe, (-145, 0, 145, -145, 0, 145), seconds=0.2)
    expect = 0.5 * (-0.58266 / 0.292) * 0.2 ** 2
    assert tr.euler_rad[1] == pytest.approx(expect, rel=2e-3)


def test_engine_failure_rolls_toward_the_dead_motor(airframe):
    from hexsil.sil.plant.simparams import SimParams
    w = hover_rpm(airframe)
    # m2 (right) dead: the right side drops, i.e. roll right-wing-down (+)
    p = airborne(airframe, w, params=SimParams(SIM_ENGINE_FAIL=0b10, SIM_ENGINE_MUL=0.0), world="ideal")
    p.advance(0.3)
    tr = p.truth()
    assert tr.euler_rad[0] > 0.01
    assert tr.velocity_ned[2] > 0.1                  # lost a sixth of the lift: sinks
