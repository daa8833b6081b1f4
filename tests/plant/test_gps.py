"""The gyro board's GPS in the plant (sil/plant/gps.py, board_parts.toml [neo6m]): the solution's
epochs and latency, the time to first fix, the position error's Gauss-Markov law (its pole and
kick measured over 10,000 epochs, its stationary spread over 300 crafts), the velocity's noise,
ArduPilot's faults, the geodesy against the textbook's lengths of a degree, and the home."""
import math

import numpy as np
import pytest

from hexsil.sil.plant import PlantConfig, SimParams, gps, kernel as K, parts
from hexsil.sil.plant.plant import Plant

T = parts.load_table()
PERIOD_S = 1.0 / T.gps_nav_rate_hz


def plant(airframe, **kw) -> Plant:
    return Plant(airframe, PlantConfig(board="gyro", **kw))


def words(p: Plant) -> list[int]:
    out = np.zeros(13, dtype=np.int64)
    gps.sense(p._AUX, p._P, out)
    return out.tolist()


def epochs(p: Plant, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n epochs' (published solution's position error against the truth at its epoch, its velocity
    error): stepping to each epoch, the truth then, and the solution once its latency is over."""
    err, verr = [], []
    lat_steps = round(T.gps_latency_s / p.config.dt)
    per_steps = round(PERIOD_S / p.config.dt)
    p.advance_steps(per_steps - p.step_count % per_steps)
    for _ in range(n):
        truth_pos = p._X[K.X_POS:K.X_POS + 3].copy()
        truth_vel = p._X[K.X_VEL:K.X_VEL + 3].copy()
        p.advance_steps(lat_steps)
        sol = p._AUX[K.A_GPS_SOL:K.A_GPS_SOL + 8]
        assert round(sol[gps.SOL_MS]) == round(1e3 * p.time - 1e3 * T.gps_latency_s)
        err.append(sol[gps.SOL_POS:gps.SOL_POS + 3] - truth_pos)
        verr.append(sol[gps.SOL_VEL:gps.SOL_VEL + 3] - truth_vel)
        p.advance_steps(per_steps - lat_steps)
    return np.array(err), np.array(verr)


def test_a_solution_comes_out_its_latency_after_its_epoch_from_the_first_fix_on(airframe):
    """Realistic world: no fix until the cold start's 27 s (position and velocity 0, accuracies at
    their maximum); the first epoch from then comes out 0.12 s after it, with a 3D fix."""
    p = plant(airframe, seed=2)
    p.advance(T.gps_cold_start_s - 0.5)
    w = words(p)
    assert w[10] == gps.FIX_NONE and w[:6] == [0] * 6 and w[7:10] == [gps.WORD_MAX] * 3 and w[11] == 0
    assert w[6] == round(1e3 * (T.gps_cold_start_s - 0.8))          # 26.4 s's is out at 26.52: 26.2 s's, fixless
    p.advance(0.5 + T.gps_latency_s - 0.0005)                        # a step before the first fix's release
    assert words(p)[10] == gps.FIX_NONE
    p.advance_steps(1)
    w = words(p)
    assert w[10] == gps.FIX_3D and w[6] == round(1e3 * T.gps_cold_start_s) and w[11] == 10 and w[12] == 12
    sn, se, sd = T.gps_position_sigma_m                              # hAcc, vAcc (mm), sAcc (mm/s): the model's sigmas
    assert w[7:10] == [round(1000 * math.hypot(sn, se)), round(1000 * sd),
                       round(1000 * math.sqrt(sum(v * v for v in T.gps_velocity_sigma_mps)))]


def test_the_ideal_world_has_a_hot_start_and_no_error(airframe):
    p = plant(airframe, world="ideal", initial_position_ned=(30.0, -40.0, -5.0), initial_velocity_ned=(1.0, 2.0, 0.0),
              mount="mast")
    p.advance(T.gps_hot_start_s + PERIOD_S)
    assert words(p)[10] == gps.FIX_3D
    err, verr = epochs(p, 10)
    assert np.abs(err).max() == 0.0 and np.abs(verr).max() == 0.0


def test_the_position_error_is_the_gauss_markov_process_of_the_table(airframe):
    """Over 10,000 epochs (2,000 s) on the ground: the regression of each epoch's error on the last
    is exp(-0.2 s / tau); what is left, sigma sqrt(1 - a^2) per axis (within 3 %)."""
    p = plant(airframe, seed=5)
    p.advance(T.gps_cold_start_s + 1.0)
    err, _ = epochs(p, 10_000)
    a = math.exp(-PERIOD_S / T.gps_position_tau_s)
    for axis, sigma in enumerate(T.gps_position_sigma_m):
        e0, e1 = err[:-1, axis], err[1:, axis]
        a_hat = float(e0 @ e1 / (e0 @ e0))
        assert a_hat == pytest.approx(a, abs=0.0015), axis
        kick = np.std(e1 - a * e0)
        assert kick == pytest.approx(sigma * math.sqrt(1 - a * a), rel=0.03), axis


def test_each_craft_starts_with_its_own_error_drawn_from_the_stationary_law(airframe):
    """300 seeds: the power-on errors' spread is the table's sigma per axis (within 15 %), their
    mean near 0; the same seed, the same error."""
    e = np.array([plant(airframe, seed=s)._AUX[K.A_GPS_ERR:K.A_GPS_ERR + 3] for s in range(300)])
    for axis, sigma in enumerate(T.gps_position_sigma_m):
        assert np.std(e[:, axis]) == pytest.approx(sigma, rel=0.15)
        assert abs(np.mean(e[:, axis])) < 0.25 * sigma
    assert (plant(airframe, seed=7)._AUX[K.A_GPS_ERR:K.A_GPS_ERR + 3] == e[7]).all()


def test_the_velocity_noise_is_white_with_the_tables_sigma(airframe):
    p = plant(airframe, seed=3)
    p.advance(T.gps_cold_start_s + 1.0)
    _, verr = epochs(p, 4000)
    for axis, sigma in enumerate(T.gps_velocity_sigma_mps):
        v = verr[:, axis]
        assert np.std(v) == pytest.approx(sigma, rel=0.05) and abs(v.mean()) < 0.1 * sigma
        assert abs(np.corrcoef(v[:-1], v[1:])[0, 1]) < 0.05               # white


def test_the_faults_with_ardupilots_names(airframe):
    """SIM_GPS_GLITCH_X/_Y move latitude and longitude by degrees, _Z the altitude by metres;
    SIM_GPS_NUMSATS under 4: no fix; SIM_GPS_DISABLE: the GPS's alive bit goes."""
    p = plant(airframe, world="ideal")
    p.advance(2.0)
    before = words(p)
    p.set_params(SimParams(SIM_GPS_GLITCH_X=1e-4, SIM_GPS_GLITCH_Y=-2e-4, SIM_GPS_GLITCH_Z=12.5))
    p.advance(PERIOD_S + T.gps_latency_s)
    after = words(p)
    assert abs(after[0] - before[0] - 1000) <= 1 and abs(after[1] - before[1] + 2000) <= 1
    assert after[2] - before[2] == 12500
    p.set_params(SimParams(SIM_GPS_NUMSATS=3))
    p.advance(PERIOD_S + T.gps_latency_s)
    assert words(p)[10] == gps.FIX_NONE
    p.set_params(SimParams(SIM_GPS_NUMSATS=6))
    p.advance(PERIOD_S + T.gps_latency_s)
    assert words(p)[10] == gps.FIX_3D and words(p)[11] == 6 and words(p)[12] == 20
    assert p.part_words()[2] & parts.GPS
    p.set_params(SimParams(SIM_GPS_DISABLE=1))
    assert not p.part_words()[2] & parts.GPS


@pytest.mark.parametrize("lat", (-35.363261, 0.0, 51.4778, 78.2))
def test_the_geodesy_gives_the_textbooks_length_of_a_degree(airframe, lat):
    """A degree of latitude and of longitude at home, against the series for WGS-84 (the
    meridian's 111,132.954 - 559.822 cos 2phi + 1.175 cos 4phi m; the parallel's 111,412.84 cos phi
    - 93.5 cos 3phi + 0.118 cos 5phi m): within 1 m in 110 km."""
    p = Plant(airframe, PlantConfig(board="paper", mount="free", home=(lat, 10.0, 0.0, 0.0)))
    phi = math.radians(lat)
    m_lat = 111132.954 - 559.822 * math.cos(2 * phi) + 1.175 * math.cos(4 * phi)
    m_lon = 111412.84 * math.cos(phi) - 93.5 * math.cos(3 * phi) + 0.118 * math.cos(5 * phi)
    lat1, lon1, alt1 = gps.geodetic(p._P, m_lat, m_lon, -7.0)
    assert lat1 - lat == pytest.approx(1.0, abs=1.0 / 110_000) and lon1 - 10.0 == pytest.approx(1.0, abs=1.0 / 110_000)
    assert alt1 == 7.0


def test_the_home_sets_the_truths_latitude_longitude_and_the_start_heading(airframe):
    p = Plant(airframe, PlantConfig(board="gyro", home="-33.5,151.25,120,90", initial_position_ned=(0.0, 0.0, -3.0),
                                    mount="mast"))
    tr = p.truth()
    assert tr.geodetic == (-33.5, 151.25, 123.0)
    assert math.degrees(tr.euler_rad[2]) == pytest.approx(90.0)
    assert p.config.home == (-33.5, 151.25, 120.0, 90.0) and p.config.home_alt_m == 120.0


@pytest.mark.parametrize("home, why", [("1,2,3", "four numbers"), ("a,2,3,4", "must be numbers"),
                                       ("89,0,0,0", "latitude 89.0 is out of range"),
                                       ("0,0,0,400", "heading 400.0 is out of range")])
def test_a_bad_home_is_refused_clearly(home, why):
    with pytest.raises(ValueError, match=why):
        PlantConfig(home=home)
