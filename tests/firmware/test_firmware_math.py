"""The fixed-point estimator against a float reference, and the mixer round trip (ctypes)."""
import ctypes
import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from hexsil.sil.airframe.geometry import mixing_matrix

FW = Path(__file__).resolve().parents[2] / "firmware"
Q24 = 1 << 24
BOUND_RAD = 4e-5     # stated bound of the table atan2 (fixmath.h) on accelerometer-sized inputs


@pytest.fixture(scope="module")
def core():
    subprocess.run(["make", "-s", "-C", str(FW), "lib"], check=True)
    lib = ctypes.CDLL(str(FW / "build" / "lib" / "libhexsil_core.so"))
    lib.fix_atan2.restype = ctypes.c_int32
    lib.fix_atan2.argtypes = [ctypes.c_int32, ctypes.c_int32]
    lib.fix_atan2_s16.restype = ctypes.c_int32
    lib.fix_atan2_s16.argtypes = [ctypes.c_int16, ctypes.c_int16]
    lib.mixer_pulses.argtypes = [ctypes.POINTER(ctypes.c_uint16 * 6), ctypes.POINTER(ctypes.c_uint16 * 6)]
    lib.fix_isqrt.restype = ctypes.c_uint32
    lib.fix_isqrt.argtypes = [ctypes.c_uint32]
    lib.attitude_from_accel.argtypes = [ctypes.POINTER(ctypes.c_int32 * 3), ctypes.POINTER(ctypes.c_int32),
                                        ctypes.POINTER(ctypes.c_int32)]
    lib.mixer_mix.argtypes = [ctypes.c_uint8, ctypes.c_uint16, ctypes.POINTER(ctypes.c_int16 * 3),
                              ctypes.POINTER(ctypes.c_uint16 * 6)]
    lib.mixer_pulse_for_rpm.restype = ctypes.c_uint16
    lib.mixer_pulse_for_rpm.argtypes = [ctypes.c_uint16]
    lib.mixer_rpm_for_pulse.restype = ctypes.c_uint16
    lib.mixer_rpm_for_pulse.argtypes = [ctypes.c_uint16]
    lib.mixer_pattern.restype = ctypes.c_int8
    lib.mixer_pattern.argtypes = [ctypes.c_uint8, ctypes.c_uint8, ctypes.c_uint8]
    return lib


def test_atan2_matches_float_everywhere(core):
    rng = np.random.default_rng(5)
    worst = 0.0
    pts = [(0, 1), (1, 0), (0, -1), (-1, 0), (-1, -1), (1, -1), (-1, 1), (-5, -1638), (3, -1638)]
    pts += [tuple(int(v) for v in rng.integers(-8000, 8000, 2)) for _ in range(20000)]
    for y, x in pts:
        if x == 0 and y == 0:
            continue
        got = core.fix_atan2(y, x) / Q24
        err = abs((got - math.atan2(y, x) + math.pi) % (2 * math.pi) - math.pi)
        worst = max(worst, err)
    assert worst < BOUND_RAD


def test_atan2_s16_is_atan2(core):
    # the 16-bit variant attitude_from_accel calls: fix_atan2's result for every 16-bit input
    rng = np.random.default_rng(11)
    edges = [-32768, -32767, -16384, -1, 0, 1, 255, 256, 4095, 4096, 16383, 32767]
    pts = [(y, x) for y in edges for x in edges]
    pts += [tuple(int(v) for v in rng.integers(-32768, 32768, 2)) for _ in range(20000)]
    pts += [tuple(int(v) for v in rng.integers(-300, 300, 2)) for _ in range(5000)]
    for y, x in pts:
        assert core.fix_atan2_s16(y, x) == core.fix_atan2(y, x), (y, x)


def test_mixer_pulses_is_pulse_for_rpm(core):
    rng = np.random.default_rng(13)
    for _ in range(2000):
        rpm = (ctypes.c_uint16 * 6)(*(int(v) for v in rng.integers(0, 65536, 6)))
        out = (ctypes.c_uint16 * 6)()
        core.mixer_pulses(ctypes.byref(rpm), ctypes.byref(out))
        assert list(out) == [core.mixer_pulse_for_rpm(r) for r in rpm]


def test_isqrt_is_floor_sqrt(core):
    rng = np.random.default_rng(7)
    edges = [k * k + d for k in (1 << 14, 1 << 15, 46340, 65535) for d in (-1, 0, 1)]
    sample = [int(v) for v in rng.integers(0, 2**32, 20000, dtype=np.uint64)]
    for v in list(range(0, 70000)) + [2**30 - 1, 2**30, 2**31 - 1, 2**32 - 1, 67108864, 67108863] + edges + sample:
        assert core.fix_isqrt(v) == math.isqrt(v), v


def test_isqrt_is_exact_for_every_value_the_accelerometer_gives(core):
    """attitude_from_accel's argument, ay^2 + az^2, for every pair of 10-bit counts (x16, around
    the zero-g count): the table seed and its correction give floor(sqrt) at each of them."""
    cfg = (FW / "common" / "generated" / "fw_config.h").read_text()
    zero = int(re.search(r"#define FW_ACC_ZERO_COUNT_X16 (\d+)", cfg).group(1))
    c = np.arange(1024, dtype=np.int64) * 16 + 8 - zero
    sq = c * c
    for v in np.unique(sq[:, None] + sq[None, :]).tolist():
        assert core.fix_isqrt(v) == math.isqrt(v), v


def test_tilt_estimate_matches_float_reference(core):
    """Roll and pitch from the counts, over the ADXL335's whole range of static tilts."""
    worst = 0.0
    for roll_deg in range(-80, 81, 5):
        for pitch_deg in range(-80, 81, 5):
            r, p = math.radians(roll_deg), math.radians(pitch_deg)
            f = (math.sin(p), -math.cos(p) * math.sin(r), -math.cos(p) * math.cos(r))   # g
            counts = [math.floor((1.65 + 0.33 * a) * 1024 / 3.3) for a in f]
            x16 = [c * 16 - 8192 for c in counts]
            acc = (ctypes.c_int32 * 3)(*x16)
            ro, po = ctypes.c_int32(), ctypes.c_int32()
            core.attitude_from_accel(ctypes.byref(acc), ctypes.byref(ro), ctypes.byref(po))
            ay, az, ax = x16[1], x16[2], x16[0]
            ref_r = math.atan2(-ay, -az)
            ref_p = math.atan2(ax, math.floor(math.sqrt(ay * ay + az * az)))
            worst = max(worst, abs(ro.value / Q24 - ref_r), abs(po.value / Q24 - ref_p))
            # and against the true angle, within what 10-bit counts allow (~1 count in 102)
            if abs(roll_deg) <= 60 and abs(pitch_deg) <= 60:
                assert abs(po.value / Q24 - p) < 0.0098 / math.cos(p) + 0.003
    assert worst < BOUND_RAD


def _mix(core, mode, collective, u):
    uu = (ctypes.c_int16 * 3)(*u)
    out = (ctypes.c_uint16 * 6)()
    core.mixer_mix(mode, collective, ctypes.byref(uu), ctypes.byref(out))
    return np.array(out[:], dtype=float)


@pytest.mark.parametrize("mode,geometry", [(0, "hexa_x"), (1, "hexa_plus")])
def test_mixer_round_trip_through_the_geometry(core, airframe, mode, geometry):
    """mix(u) -> rpm -> torques from the geometry -> u again; each axis only moves its own."""
    A = mixing_matrix(airframe.with_geometry(geometry))
    pattern = np.array([[core.mixer_pattern(mode, a, i) / 2 for i in range(6)] for a in range(3)])
    rng = np.random.default_rng(mode)
    for _ in range(200):
        c = int(rng.integers(3000, 9000))
        u = [int(v) for v in rng.integers(-250, 250, 3)]
        rpm = _mix(core, mode, c, u)
        # unmix: rpm = c' + pattern^T u with c' = c - sum(d^2) / 12c, so u and c' come back by
        # least squares, to integer rounding; and the thrust (sum of squares) is the collective's
        M = np.hstack([pattern.T, np.ones((6, 1))])
        sol, *_ = np.linalg.lstsq(M, rpm, rcond=None)
        u_back, c_back = sol[:3], sol[3]
        assert np.abs(u_back - u).max() <= 1.0
        d = pattern.T @ np.array(u, dtype=float)
        assert c_back == pytest.approx(c - (d @ d) / (12 * c), abs=1.0)
        assert (rpm ** 2).sum() == pytest.approx(6 * c ** 2, rel=2e-3)
        # and the torques the geometry gives point where u asked, to first order in u / c
        J = A[1:] @ np.diag(2.0 * c_back * np.ones(6)) @ pattern.T
        tau = A[1:] @ (rpm ** 2 - c_back ** 2)
        np.testing.assert_allclose(tau, J @ u_back, atol=0.05 * np.abs(J @ u_back).max() + 1e-9)
    # single-axis commands give torque on that axis only
    for a in range(3):
        u = [0, 0, 0]
        u[a] = 200
        tau = A[1:] @ _mix(core, mode, 6000, u) ** 2
        others = [b for b in range(3) if b != a]
        if not (mode == 0 and a == 0):   # X roll (m2 vs m5) also yaws: the paper's pattern (docs/plant.md)
            assert np.all(np.abs(tau[others]) < 1e-3 * abs(tau[a]))
        assert tau[a] > 0


def test_pulse_for_rpm_inverts_the_esc_curve(core, airframe):
    us, rpm = airframe.esc.curve_us, airframe.esc.curve_rpm
    for w in range(1500, 12500, 7):
        half = core.mixer_pulse_for_rpm(w)
        assert abs(np.interp(half / 2, us, rpm) - w) <= 0.5 * 19.5 + 1     # within half a 0.5 us step
    assert core.mixer_pulse_for_rpm(10538) == 3216                       # 1608 us
    assert core.mixer_pulse_for_rpm(1500) == 2288                        # 1144 us


def _interp_q16(x: int, xs: list[int], ys: list[int]) -> int:
    """The firmware's curve interpolation as specified: the first segment whose upper end is
    >= x, its slope in Q16 rounded to nearest, the product rounded to nearest; clamped."""
    if x <= xs[0]:
        return ys[0]
    for k in range(len(xs) - 1):
        if x <= xs[k + 1]:
            slope = round((ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k]) * 65536)
            return (ys[k] + (((x - xs[k]) * slope + 32768) >> 16)) & 0xFFFF
    return ys[-1]


def test_both_curve_directions_match_the_interpolation_at_every_input(core, airframe):
    """mixer_rpm_for_pulse reads a generated table, mixer_pulse_for_rpm one 16x16 product: both
    are the Q16 interpolation exactly, for all 65,536 inputs."""
    us, rpm = list(airframe.esc.curve_us), list(airframe.esc.curve_rpm)
    first = max(i for i in range(len(rpm)) if rpm[i] == 0.0)
    hs, rs = [round(2 * u) for u in us[first:]], [round(r) for r in rpm[first:]]
    for x in range(65536):
        assert core.mixer_rpm_for_pulse(x) == _interp_q16(x, hs, rs), x
        assert core.mixer_pulse_for_rpm(x) == _interp_q16(x, rs, hs), x


def test_the_bounds_that_keep_motor_d_in_16_bits(core):
    """attitude.c keeps motor_d_q4 in 16 bits by a bound (its _Static_assert) that takes two
    facts from here: the rpm -> pulse -> rpm round trip moves an rpm by at most
    CURVE_ROUND_TRIP_RPM (16) anywhere in [idle, max], and no pattern factor exceeds 2 halves."""
    cfg = (FW / "common" / "generated" / "fw_config.h").read_text()
    idle, top = (int(re.search(rf"#define {n} (\d+)", cfg).group(1)) for n in ("FW_IDLE_RPM", "FW_MAX_RPM"))
    worst = max(abs(core.mixer_rpm_for_pulse(core.mixer_pulse_for_rpm(w)) - w) for w in range(idle, top + 1))
    assert worst <= 16
    assert all(abs(core.mixer_pattern(m, a, i)) <= 2 for m in (0, 1) for a in range(3) for i in range(6))
