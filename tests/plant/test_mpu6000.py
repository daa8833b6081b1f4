"""The MPU-6000 model (sil/plant/mpu6000.py) against its datasheet (PS-MPU-6000A-00 rev. 3.4,
RM-MPU-6000A-00 rev. 4.2): LSB at each range, mounting, saturation, noise density from a long
still record, the DLPF's bandwidth and delay, the sample rate, SLEEP, the temperature register,
the alive mask and its faults."""
import math

import numpy as np
import pytest

from hexsil.sil.plant import Plant, PlantConfig, kernel as K, parts
from hexsil.sil.plant.simparams import SimParams

T = parts.load_table()
AWAKE = 0x00


def cfg(div=0, dlpf=1, fs=0, afs=0, pwr=AWAKE):
    return bytes((div, dlpf, fs << 3, afs << 3, pwr, 4, 4, 0))


def s16(u):
    return u - 65536 if u >= 32768 else u


def words(p):
    imu, baro, alive = p.part_words()
    return [s16(v) for v in imu], baro, alive


def spinning(airframe, rates_dps, **kw):
    """Ideal world, falling freely from 50 m with still rotors: a single-axis rate stays."""
    c = dict(world="ideal", board="gyro", initial_position_ned=(0, 0, -50.0),
             initial_rates=tuple(math.radians(r) for r in rates_dps))
    c.update(kw)
    return Plant(airframe, PlantConfig(**c))


@pytest.mark.parametrize("fs", range(4))
def test_gyro_lsb_and_mounting_at_each_range(airframe, fs):
    """Sensor axes = axis_signs (1, -1, -1) times body axes; count = rate x LSB (131 / 65.5 / 32.8 / 16.4)."""
    lsb = T.gyro_lsb_per_dps[fs]
    for axis in range(3):
        rate = [0.0, 0.0, 0.0]
        rate[axis] = 200.0
        p = spinning(airframe, rate)
        p.set_part_config(cfg(fs=fs, dlpf=4))
        p.advance(0.3)
        g = words(p)[0][4:]
        want = [0.0, 0.0, 0.0]
        want[axis] = (1, -1, -1)[axis] * 200.0 * lsb
        for a in range(3):                                   # noise at 20 Hz: 0.028 deg/s rms
            assert g[a] == pytest.approx(want[a], abs=0.1 * lsb + 4), (axis, a, g)


@pytest.mark.parametrize("afs", range(4))
def test_accel_lsb_at_each_range_at_rest(airframe, afs):
    """Resting level: specific force 9.8 m/s^2 up, sensor z up: 9.8 / 9.80665 g x 16384 / 8192 / 4096 / 2048."""
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro"))
    p.set_part_config(cfg(afs=afs, dlpf=4))
    p.advance(0.2)
    a = words(p)[0][:3]
    lsb = T.accel_lsb_per_g[afs]
    tol = 4 * 400e-6 * math.sqrt(math.pi / 2 * 21.0) * lsb + 2   # 4 sigma of the noise at 21 Hz (2.3 mg rms)
    assert a[2] == pytest.approx(9.8 / 9.80665 * lsb, abs=tol)
    assert abs(a[0]) <= tol and abs(a[1]) <= tol


def test_saturation_at_full_scale(airframe):
    """+-250 deg/s at FS_SEL 0: 300 deg/s saturates at the int16 range, both ways (sensor z = -body z)."""
    for r, want in ((300.0, -32768), (-300.0, 32767)):
        p = spinning(airframe, (0, 0, r))
        p.set_part_config(cfg(fs=0, dlpf=4))
        p.advance(0.3)
        assert words(p)[0][6] == want
    p = spinning(airframe, (0, 0, 300.0))
    p.set_part_config(cfg(fs=1, dlpf=4))                     # +-500 deg/s: in range
    p.advance(0.3)
    assert words(p)[0][6] == pytest.approx(-300.0 * 65.5, abs=10)


def psd_band(x, fs, lo, hi, n=1024):
    """Averaged periodogram (Hann, half overlap), one-sided, mean over [lo, hi] Hz."""
    w = np.hanning(n)
    segs = [x[i:i + n] - np.mean(x[i:i + n]) for i in range(0, len(x) - n + 1, n // 2)]
    p = np.mean([np.abs(np.fft.rfft(s * w)) ** 2 for s in segs], axis=0) * 2.0 / (fs * np.sum(w ** 2))
    f = np.fft.rfftfreq(n, 1.0 / fs)
    return float(np.mean(p[(f >= lo) & (f <= hi)]))


def test_noise_density_from_a_long_still_record(airframe):
    """20 s at rest, 1 kHz samples, DLPF 188 / 184 Hz: the PSD over 5-40 Hz (flat there: the
    first-order section is 2 % down at 40 Hz) is the datasheet's density squared, within 15 %:
    gyro 0.005 deg/s/rtHz (sec. 6.1), accelerometer 400 ug/rtHz (sec. 6.2)."""
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro", seed=3))
    p.set_part_config(cfg(dlpf=1, fs=0, afs=0))
    p.advance(0.1)
    rec = []
    for _ in range(20000):
        p.advance_steps(2)
        rec.append(words(p)[0])
    r = np.array(rec, dtype=float)
    for a in range(3):
        gyro = psd_band(r[:, 4 + a] / 131.0, 1000.0, 5, 40)
        accel = psd_band(r[:, a] / 16384.0, 1000.0, 5, 40)
        assert math.sqrt(gyro) == pytest.approx(0.005, rel=0.075), a     # rel 15 % on the PSD
        assert math.sqrt(accel) == pytest.approx(400e-6, rel=0.075), a


def step_delay_ms(airframe, dlpf):
    """The gyro's centroid delay (DC group delay) of its registers' response to a rate step, ms."""
    p = spinning(airframe, (0, 0, 0))
    p._P[K.P_MPU_GND] = 0.0                                  # noise off: the response alone
    p.set_part_config(cfg(dlpf=dlpf, fs=0))
    p.advance(0.1)
    p._X[K.X_RATE + 2] = math.radians(-100.0)                # a step at t0 (sensor z = -body z: +100)
    t0 = p.time_ns
    lag, prev_t = 0.0, t0
    ys = []
    for _ in range(1000):
        p.advance_steps(1)
        ys.append((p.time_ns, words(p)[0][6] / (100.0 * 131.0)))
    for t, y in ys:                                          # the registers hold between samples
        lag += (1.0 - y) * (t - prev_t) * 1e-6
        prev_t = t
    return lag


@pytest.mark.parametrize("dlpf", range(7))
def test_dlpf_delay_as_the_table(airframe, dlpf):
    """RM sec. 4.3: delays 0.98 / 1.9 / 2.8 / 4.8 / 8.3 ms (DLPF_CFG 0-4) within a sample (plus
    the registers' hold); at 10 and 5 Hz the first-order model is slower than the table (module doc)."""
    got = step_delay_ms(airframe, dlpf)
    want = T.dlpf_gyro_delay_ms[dlpf]
    if dlpf <= 4:
        assert got == pytest.approx(want, abs=1.0), got
    else:
        assert want < got < 1.0e3 / (2 * math.pi * T.dlpf_gyro_hz[dlpf]) + 1.0, got


@pytest.mark.parametrize("dlpf", (1, 2, 3, 4))
def test_dlpf_bandwidth_as_the_table(airframe, dlpf):
    """A sine of rate at the table's bandwidth comes out 3 dB down (0.707), within 10 %."""
    f = T.dlpf_gyro_hz[dlpf]
    p = spinning(airframe, (0, 0, 0))
    p._P[K.P_MPU_GND] = 0.0
    p.set_part_config(cfg(dlpf=dlpf, fs=0))
    out = []
    for k in range(6000):
        t = p.time
        p._X[K.X_RATE + 2] = math.radians(100.0) * math.sin(2 * math.pi * f * t)
        p.advance_steps(1)
        if k >= 2000:
            out.append(words(p)[0][6] / (100.0 * 131.0))
    amp = (max(out) - min(out)) / 2
    assert amp == pytest.approx(2 ** -0.5, rel=0.1)


def test_sample_rate_divider_and_the_8khz_mode(airframe):
    """Registers update at 1 kHz / (1 + SMPLRT_DIV) (DLPF on), and every plant step (8 kHz,
    DLPF_CFG 0) with the accelerometer's repeating over a millisecond (RM sec. 4.2)."""
    p = spinning(airframe, (0, 0, 100.0))
    p.set_part_config(cfg(div=9, dlpf=3))
    p.advance(0.1)
    seq = []
    for _ in range(200):                                     # 100 ms
        p.advance_steps(1)
        seq.append((p.time_ns, tuple(words(p)[0])))
    changes = [t for (t, w), (_, w0) in zip(seq[1:], seq) if w != w0]
    assert len(changes) == 10 and all(t % 10_000_000 == 0 for t in changes)
    p.set_part_config(cfg(div=0, dlpf=0))
    p.advance(0.01)
    seq = []
    for _ in range(40):
        p.advance_steps(1)
        seq.append((p.time_ns, words(p)[0]))
    g_changes = sum(a[1][4:] != b[1][4:] for a, b in zip(seq[1:], seq))
    a_changes = [a[0] for a, b in zip(seq[1:], seq) if a[1][:3] != b[1][:3]]
    assert g_changes == 39
    assert all(t % 1_000_000 == 0 for t in a_changes) and len(a_changes) >= 15


def test_sleep_holds_the_registers_zero_after_power_on(airframe):
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro"))
    p.advance(0.05)
    assert words(p)[0] == [0] * 7                            # PWR_MGMT_1 0x40 at power-on
    p.set_part_config(cfg(pwr=AWAKE))
    p.advance(0.05)
    awake = words(p)[0]
    assert awake[2] > 16000
    p.set_part_config(cfg(pwr=0x40))
    p.advance(0.05)
    held = words(p)[0]
    p.advance(0.05)
    assert words(p)[0] == held


def test_the_temperature_register(airframe):
    """degC = TEMP_OUT / 340 + 36.53 (RM sec. 4.18): the board's temperature, ambient + self-heating."""
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro", ambient_c=15.0))
    p.set_part_config(cfg())
    p.advance(1.0)
    tb = p._AUX[K.A_BOARD_T]
    assert 15.0 < tb < 15.1                                  # 1 s of a 300 s heating: 0.027 K
    assert words(p)[0][3] / 340 + 36.53 == pytest.approx(tb, abs=1.5 / 340)


def test_alive_mask_board_and_faults(airframe):
    paper = Plant(airframe, PlantConfig(board="paper", mount="free"))
    assert paper.part_words() == ((0,) * 7, (0, 0), 0)
    p = Plant(airframe, PlantConfig(board="gyro"))
    assert p.part_words()[2] == 7                            # the MPU-6000, the MS5611, the GPS
    p.set_params(SimParams(SIM_GYR_FAIL_MSK=1))
    assert p.part_words()[2] == 6
    p.set_params(SimParams(SIM_BARO_DISABLE=1))
    assert p.part_words()[2] == 5
    p.set_params(SimParams(SIM_GPS_DISABLE=1))
    assert p.part_words()[2] == 3
    p.advance_steps(1)
    assert p._AUX[K.A_ALIVE] == 3


def test_realistic_offsets_tempco_and_cross_axis_reach_the_registers(airframe):
    """The registers (1 kHz, 20 Hz DLPF, averaged over 1 s) are the drawn matrix times the rate,
    plus the offset at the board's temperature."""
    p = spinning(airframe, (0, 0, 100.0), world="realistic", seed=4)
    p.set_part_config(cfg(dlpf=4))
    p.advance(0.2)
    acc = np.zeros(3)
    for _ in range(1000):
        p.advance_steps(2)
        acc += np.array(words(p)[0][4:]) / 131.0
    acc /= 1000
    P = p._P
    m = P[K.P_MPU_GM:K.P_MPU_GM + 9].reshape(3, 3)
    tb = p._AUX[K.A_BOARD_T] - 25.0
    want = m @ np.degrees(p._X[K.X_RATE:K.X_RATE + 3]) + P[K.P_MPU_GOFF:K.P_MPU_GOFF + 3] \
        + P[K.P_MPU_GTC:K.P_MPU_GTC + 3] * tb
    assert acc == pytest.approx(want, abs=0.02)
    assert np.count_nonzero(m - np.diag(np.diag(m))) == 6      # cross-axis drawn
