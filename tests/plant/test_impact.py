"""Touchdown pulses (sil/plant/ground.py, the airframe's [landing] gear_stroke_m): the craft still
stops in one step, but the ADXL335 feels the stop as a constant deceleration a = v^2 / (2 s) over
the gear's stroke s = 0.10 m, for t = 2 s / v, on top of gravity along world up; the part clips
it at full scale (3.6 g) and its 50 Hz RC filter smooths it. Read as the firmware reads it: the
ADC counts every 2.5 ms, less the offset its level calibration finds (firmware/src/accel.c).
Powered touchdowns (hover thrust: the reading is 1 g before) at exact speeds, and drops."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.plant import Plant, PlantConfig, adxl335
from hexsil.sil.plant.rigid_body import rotation
from tests.support.helpers import airborne

G = 9.8                       # the airframe's gravity
G0 = adxl335.STANDARD_G       # the sensor's g
DT = 0.0005                   # PlantConfig's step
READ_STEPS = 5                # the firmware reads the ADC every 2.5 ms
READ_S = READ_STEPS * DT
TOL_G = 0.025                 # two counts (quantisation, the part's noise)
AT_CLIP_G = 0.05              # "at the clip": within 5 counts of full scale
SPEEDS = (0.4, 1.0, 2.0, 3.0, 10.0)
# the ideal world at each of the five places a touchdown can fall among the 2.5 ms reads, and a
# few crafts of the realistic world (offsets up to 1 g, sensitivity +-10 %)
WORLDS = [("ideal", 0, phase) for phase in range(5)] + [("realistic", seed, seed % 5) for seed in (1, 2, 3)]


def counts_to_g(af, counts) -> np.ndarray:
    """The firmware's reading of the counts, in sensor g: a count's middle, 0 g at Vs/2."""
    s = af.adxl335
    full = float(1 << s.adc_bits)
    zero, per_g = 0.5 * s.supply_v * full / s.adc_vref_v, 0.1 * s.supply_v * full / s.adc_vref_v
    return (np.asarray(counts, dtype=float) + 0.5 - zero) / per_g


def level_offset(af, world, seed) -> np.ndarray:
    """What the firmware's level calibration finds for this craft's part: its mean reading at
    rest, level, in body axes, less (0, 0, -1 g)."""
    p = Plant(af, PlantConfig(world=world, seed=seed))
    reads = []
    for _ in range(128):
        p.advance_steps(READ_STEPS)
        reads.append(p.adc_counts())
    return counts_to_g(af, reads).mean(axis=0) * af.adxl335.axis_signs - np.array([0.0, 0.0, -1.0])


def expected_calibrated(af, p, offset, decel) -> np.ndarray:
    """What the calibrated reading settles at while the body is held at its present attitude and
    feels `decel` (m/s^2) upward on top of gravity: world up in body axes, through this craft's
    part (scale, 0 g offset), clipped at full scale; noise-free, unfiltered."""
    R = np.empty((3, 3))
    rotation(np.array(p.truth().quaternion), R)
    sf = -R[2, :] * (G + decel) / G0
    wd, s = p.world_draw, af.adxl335
    raw = np.array(s.bias_g) + np.array(wd.accel_offset_g) + \
        adxl335.misalignment_matrix(s, wd.accel_sensitivity_error, (0.0, 0.0, 0.0)) @ sf
    return np.clip(raw, -s.full_scale_g, s.full_scale_g) * s.axis_signs - offset


@dataclasses.dataclass
class Touchdown:
    v: float                  # the touchdown's speed (Truth)
    decel: float              # Truth.touchdown_decel
    first: int                # the read whose steps hold the touchdown
    raw: np.ndarray           # every read, sensor g
    cal: np.ndarray           # every read, calibrated, body g
    offset: np.ndarray        # what the level calibration found
    plant: Plant

    @property
    def up(self) -> np.ndarray:
        return -self.cal[:, 2]


def reads(af, p, n, offset):
    raw = []
    for _ in range(n):
        p.advance_steps(READ_STEPS)
        raw.append(counts_to_g(af, p.adc_counts()))
    raw = np.array(raw)
    return raw, raw * af.adxl335.axis_signs - offset


def touch_down(af, v, world="ideal", seed=0, phase=0, powered=True, roll_deg=0.0, after_s=0.1, rpm=None, cut=True):
    """Descend at v (hover thrust, or motors off: a drop) onto the ground, in step 20 + phase;
    read every 2.5 ms until after_s past the pulse's end. cut: the motors off at the first read
    after the touchdown (else a craft of the realistic world a hair over its weight lifts off
    again, and lands again: another pulse)."""
    offset = level_offset(af, world, seed)
    h0 = v * DT * (19.5 + phase)
    if rpm is None:
        rpm = hover_rpm(af) if powered else 0.0
    p = airborne(af, rpm, alt=h0, world=world, seed=seed, initial_velocity_ned=(0.0, 0.0, v),
                 initial_euler_deg=(roll_deg, 0.0, 0.0))
    stroke = af.landing.gear_stroke_m
    raw, cal, first = [], [], None
    for i in range(math.ceil((h0 / v + 2 * stroke / v + after_s) / READ_S)):
        r, c = reads(af, p, 1, offset)
        raw.append(r[0]); cal.append(c[0])
        if first is None and p.truth().touchdowns:
            first, tr = i, p.truth()
            if cut:
                p.set_rpm([0.0] * 6)
    if powered and rpm == hover_rpm(af):                       # at v throughout: in its step
        assert first == math.ceil((20 + phase) / READ_STEPS) - 1
    assert tr.touchdowns == 1
    # (a hop, at hover thrust, lands again within the pulse: part of it, its deceleration kept)
    assert p.truth().touchdown_decel == tr.touchdown_decel
    return Touchdown(tr.touchdown_speed, tr.touchdown_decel, first, np.array(raw), np.array(cal), offset, p)


def longest_run(mask) -> int:
    best = run = 0
    for m in mask:
        run = run + 1 if m else 0
        best = max(best, run)
    return best


@pytest.mark.parametrize("v", SPEEDS)
@pytest.mark.parametrize("world, seed, phase", WORLDS)
def test_a_touchdown_is_felt_as_the_gears_stroke(airframe, v, world, seed, phase):
    td = touch_down(airframe, v, world, seed, phase)
    stroke, fs = airframe.landing.gear_stroke_m, airframe.adxl335.full_scale_g
    assert td.v == pytest.approx(v, rel=1e-2)
    assert td.decel == pytest.approx(td.v ** 2 / (2 * stroke), rel=1e-12)
    offset = td.offset
    want = -expected_calibrated(airframe, td.plant, offset, td.decel)[2]     # up, calibrated
    if world == "ideal":                   # the nominal part: v^2 / (2 s g) + 1, clipped (the level calibration
        assert want == pytest.approx(min(1 + td.decel / G0, fs + 1 - G / G0), abs=0.003)   # took 1 g to read 1)
    # the peak: the clipped deceleration, less what the filter (3.2 ms) has not caught up by the
    # pulse's last read
    t = 2 * stroke / td.v
    tau = 1.0 / (2 * math.pi * airframe.adxl335.bandwidth_hz)
    before = td.up[td.first - 1]
    lag = (want - before) * math.exp(-max(t - READ_S, 0.0) / tau)
    peak = td.up.max()
    assert want - lag - TOL_G <= peak <= want + TOL_G, (peak, want, lag)
    # the pulse lasts 2 s / v: the reads above half its height
    half = 0.5 * (1.0 + want)
    assert np.sum(td.up > half) * READ_S == pytest.approx(t, abs=2 * READ_S)
    if v <= 0.4:
        assert peak < 1.2
    elif v <= 2.0:
        assert peak < 3.3
    if v >= 3.0:                           # at the clip, two reads running at least
        assert longest_run(np.abs(td.raw[:, 2]) >= fs - AT_CLIP_G) >= 2
    if v == 3.0:                           # long enough to read the full-scale count itself
        clip_count = counts_to_g(airframe, math.floor((0.5 - 0.1 * fs) * (1 << airframe.adxl335.adc_bits)))
        assert longest_run(td.raw[:, 2] <= clip_count + 1e-9) >= 15
    # then gravity: 1 g on its skids, or in the crash pose's axes (at 10 m/s: level, as it fell)
    _, cal = reads(airframe, td.plant, 120, offset)
    assert td.plant.truth().crashed == (v > airframe.landing.crash_speed_mps)
    np.testing.assert_allclose(cal[40:].mean(axis=0), expected_calibrated(airframe, td.plant, offset, 0.0), atol=0.01)
    np.testing.assert_allclose(cal[40:].mean(axis=0), [0.0, 0.0, -1.0], atol=0.02)


@pytest.mark.parametrize("v, roll_deg", [(10.0, 20.0), (1.0, 40.0)])
def test_a_crash_feels_the_pulse_along_world_up_then_gravity_as_it_lies(airframe, v, roll_deg):
    """Motors off, tilted: a crash by speed (10 m/s) and by the tip angle (1 m/s at 40 degrees).
    The pulse is felt along world up in the crash pose's axes, on y as on z; after it, gravity
    there: the roll reads the lying angle."""
    td = touch_down(airframe, v, powered=False, roll_deg=roll_deg)
    p = td.plant
    assert p.truth().crashed
    offset = td.offset
    want = expected_calibrated(airframe, p, offset, td.decel)
    peak = td.cal[td.first:td.first + 8].copy()
    for a in (1, 2):                               # the larger reading of each axis
        got = peak[np.argmax(np.abs(peak[:, a])), a]
        assert got == pytest.approx(want[a], abs=TOL_G + (0.02 if v > 5 else 0.0)), (a, got, want)
    assert abs(want[2]) > 1.1 and abs(want[1]) > 0.9                   # not gravity alone
    _, cal = reads(airframe, p, 60, offset)
    rest = cal[20:].mean(axis=0)
    np.testing.assert_allclose(rest, expected_calibrated(airframe, p, offset, 0.0), atol=0.01)
    assert math.degrees(math.atan2(-rest[1], -rest[2])) == pytest.approx(roll_deg, abs=0.5)


def test_each_touchdown_after_a_lift_off_is_its_own_pulse(airframe):
    """Resting, it takes off, falls and lands, twice: two pulses, each its own touchdown's."""
    offset = level_offset(airframe, "ideal", 0)
    p = Plant(airframe, PlantConfig(world="ideal"))
    w = hover_rpm(airframe)
    stroke = airframe.landing.gear_stroke_m
    for n, climb_s in enumerate((0.45, 0.6), start=1):
        p.set_rpm([1.1 * w] * 6)
        p.advance(climb_s)
        assert not p.truth().on_ground
        p.set_rpm([0.0] * 6)
        seen = []
        while p.truth().touchdowns < n:
            _, cal = reads(airframe, p, 1, offset)
            seen.append(-cal[0, 2])
        assert seen[-2] < 0.05                                        # falling: 0 g until the touchdown
        tr = p.truth()
        assert tr.touchdown_decel == pytest.approx(tr.touchdown_speed ** 2 / (2 * stroke))
        assert 1.0 < tr.touchdown_speed < airframe.landing.crash_speed_mps and not tr.crashed
        _, cal = reads(airframe, p, 80, offset)
        up = np.concatenate([seen[-1:], -cal[:, 2]])
        want = (G + tr.touchdown_decel) / G0
        assert up.max() == pytest.approx(want, abs=TOL_G)
        assert np.sum(up > 0.5 * (1 + want)) * READ_S == pytest.approx(2 * stroke / tr.touchdown_speed, abs=2 * READ_S)
        assert up[-10:] == pytest.approx(1.0, abs=0.02)


def test_a_hop_within_the_stroke_is_still_felt_a_lift_off_is_not(airframe):
    """Stopped in one step at thrust a hair over weight, the craft rises off the ground at once:
    the gear would still be pushing, so the pulse lasts its 2 s / v. With thrust beyond g + a
    the gear lets go: the ADXL335 reads the thrust."""
    w = hover_rpm(airframe)
    td = touch_down(airframe, 1.0, rpm=w * (1 + 1e-9), after_s=0.02, cut=False)
    assert not td.plant.truth().on_ground                            # it hopped
    want = (G + td.decel) / G0
    assert np.sum(td.up > 0.5 * (1 + want)) * READ_S == pytest.approx(0.2, abs=2 * READ_S)
    td = touch_down(airframe, 0.4, rpm=1.2 * w, after_s=0.05, cut=False)      # 1.44 g of thrust against 1.08 g
    assert not td.plant.truth().on_ground
    assert td.up[td.first + 4:] == pytest.approx(1 + (1.2 ** 2 - 1) * G / G0, abs=0.02)


@pytest.mark.parametrize("mount", ["seat", "rig-roll", "rig-pitch", "rig-yaw"])
def test_a_mounted_body_never_touches_down(airframe, mount):
    p = Plant(airframe, PlantConfig(mount=mount, world="ideal", initial_rpm=(hover_rpm(airframe),) * 6))
    p.set_rpm([hover_rpm(airframe) * 1.2] * 6)
    _, cal = reads(airframe, p, 400, level_offset(airframe, "ideal", 0))
    tr = p.truth()
    assert tr.touchdowns == 0 and tr.touchdown_decel == 0.0 and not tr.on_ground
    assert np.abs(-cal[:, 2] - 1.0).max() < 0.02                     # gravity only


def test_the_stroke_is_the_airframes(airframe):
    """Half the stroke: twice the deceleration for half the time."""
    short = dataclasses.replace(airframe, landing=dataclasses.replace(airframe.landing, gear_stroke_m=0.05))
    td = touch_down(short, 1.0)
    assert td.decel == pytest.approx(10.0)
    want = (G + 10.0) / G0
    assert td.up.max() == pytest.approx(want, abs=TOL_G)
    assert np.sum(td.up > 0.5 * (1 + want)) * READ_S == pytest.approx(0.1, abs=2 * READ_S)


def test_the_same_touchdown_bit_for_bit(airframe):
    a, b = (touch_down(airframe, 3.0, "realistic", 2) for _ in range(2))
    assert a.raw.tobytes() == b.raw.tobytes()
    assert a.plant.state_vector().tobytes() == b.plant.state_vector().tobytes()
