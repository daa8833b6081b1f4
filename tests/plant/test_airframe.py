"""Airframe files: the default is Table 1, geometry gives Eq. (16), bad files get clear errors."""
import math

import numpy as np
import pytest

from hexsil.sil.airframe import AirframeError, load_airframe
from hexsil.sil.airframe.geometry import PAPER_TO_FRD, mixing_matrix, rotor_positions, spin_signs

DEFAULT_TEXT = (load_airframe().source and open(load_airframe().source).read())


def test_default_is_table_1(airframe):
    assert airframe.body.mass_kg == 3.5
    assert airframe.frame.arm_length_m == 0.270
    assert airframe.body.inertia_kgm2 == (0.297, 0.292, 0.582)
    assert airframe.rotor.inertia_kgm2 == 7.8e-5
    assert airframe.rotor.thrust_coeff_N_per_rpm2 == 2.3e-7
    assert airframe.rotor.torque_coeff_Nm_per_rpm2 == 1.4e-8
    assert airframe.body.gravity_mps2 == 9.8
    assert airframe.frame.geometry == "hexa_x"
    assert (airframe.landing.crash_speed_mps, airframe.landing.tip_angle_deg, airframe.landing.gear_stroke_m) == \
        (3.0, 35.0, 0.10)


def test_x_frame_mixing_is_eq16_exactly(airframe):
    """Eq. (16) rows for tau, with [T] on top (Eq. 5); ours differs only by the documented tau_x sign."""
    l, ct, cq = 0.270, 2.3e-7, 1.4e-8
    h, r3 = 0.5 * l * ct, math.sqrt(3) / 2 * l * ct
    eq16 = np.array([
        [ct] * 6,
        [h, l * ct, h, -h, -l * ct, -h],
        [r3, 0, -r3, r3, 0, -r3],
        [cq, -cq, cq, -cq, cq, -cq],
    ])
    ours = mixing_matrix(airframe)
    np.testing.assert_allclose(PAPER_TO_FRD @ eq16, ours, rtol=1e-15, atol=1e-22)


def test_plus_frame_is_the_x_frame_turned(airframe):
    plus = airframe.with_geometry("hexa_plus")
    pos = rotor_positions(plus)
    assert pos[0, 0] == pytest.approx(0.270) and abs(pos[0, 1]) < 1e-15      # m1 straight ahead
    assert pos[5, 0] == pytest.approx(-0.270)                                  # m6 straight back
    np.testing.assert_array_equal(spin_signs(plus), spin_signs(airframe))     # same motors, same spins
    A = mixing_matrix(plus)
    assert abs(A[1:, :].sum(axis=1)).max() < 1e-20                             # balanced at equal speeds


def test_spins_alternate_around_the_frame(airframe):
    order = sorted(range(6), key=lambda i: airframe.rotors[i].azimuth_deg % 360)
    spins = [airframe.rotors[i].spin for i in order]
    assert all(a != b for a, b in zip(spins, spins[1:] + spins[:1]))


def _write(tmp_path, text):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize("old,new,needle", [
    ("mass_kg = 3.5", "mass_kg = -1.0", "body.mass_kg"),
    ("mass_kg = 3.5", "mass_kg = \"heavy\"", "must be a number"),
    ("arm_length_m = 0.270", "arm_length_m = 50.0", "allowed range [0.01, 5] m"),
    ("inertia_kgm2 = [0.297, 0.292, 0.582]", "inertia_kgm2 = [0.297, 0.292]", "list of 3 numbers"),
    ("geometry = \"hexa_x\"", "geometry = \"octo\"", "allowed: hexa_x, hexa_plus"),
    ("supply_v = 3.3", "supply_v = 5.0", "adxl335.supply_v"),
    ("max_rpm = 12500.0", "max_rpm = nan", "out of range"),
    ("time_constant_s = 0.05", "time_constant_s = 0.05\nspeed = 3", "unknown field 'motor.speed'"),
    ("curve_rpm = [0.0,   0.0,    1500.0, 10537.5, 12500.0]", "curve_rpm = [0.0, 1.0]", "same length"),
    ("mass_kg = 3.5", "mass_kg = = 3", "not valid TOML"),
    ("rotor_drag_N_per_mps_per_rpm = 1.05e-5", "rotor_drag_N_per_mps_per_rpm = 0.1",
     "field 'aero.rotor_drag_N_per_mps_per_rpm' = 0.1 is out of range; allowed range [0, 0.001] N/(m/s)/rpm"),
    ("thrust_coeff_limit = 0.02", "thrust_coeff_limit = 0.5", "'tolerances.thrust_coeff_limit' = 0.5 is out of range"),
    ("adxl335_offset_limit_g = [0.5, 0.5, 1.0]", "adxl335_offset_limit_g = [0.5, 1.0]",
     "'tolerances.adxl335_offset_limit_g' must be a list of 3 numbers"),
    ("rms_mps = 0.3", "rms_mps = -0.3", "'turbulence.rms_mps' = -0.3 is out of range; allowed range [0, 5] m/s"),
    ("esc_offset_limit_us = 6.0", "esc_offset_limit_us = 6.0\nesc_offset_sigma_us = 2.0",
     "unknown field 'tolerances.esc_offset_sigma_us'"),
    ("gear_stroke_m = 0.10", "gear_stroke_m = 0.0",
     "field 'landing.gear_stroke_m' = 0.0 is out of range; allowed range [0.001, 1] m"),
    ("gear_stroke_m = 0.10", "gear_stroke_m = -0.1", "field 'landing.gear_stroke_m' = -0.1 is out of range"),
    ("gear_stroke_m = 0.10", "gear_stroke_m = \"stiff\"", "field 'landing.gear_stroke_m' must be a number"),
    ("gear_stroke_m = 0.10", "", "field 'landing.gear_stroke_m' is missing"),
])
def test_bad_file_errors_name_file_field_and_range(tmp_path, old, new, needle):
    assert old in DEFAULT_TEXT
    path = _write(tmp_path, DEFAULT_TEXT.replace(old, new, 1))
    with pytest.raises(AirframeError) as exc:
        load_airframe(path)
    msg = str(exc.value)
    assert str(path) in msg
    assert needle in msg


def test_missing_section_and_file(tmp_path):
    text = DEFAULT_TEXT.split("[aero]")[0]
    with pytest.raises(AirframeError, match=r"section \[aero\] is missing"):
        load_airframe(_write(tmp_path, text))
    with pytest.raises(AirframeError, match="no such file"):
        load_airframe(tmp_path / "absent.toml")


def test_cli_reports_bad_airframe_cleanly(tmp_path, capsys):
    from hexsil.cli import main
    path = _write(tmp_path, DEFAULT_TEXT.replace("mass_kg = 3.5", "mass_kg = 0.0"))
    assert main(["fly", "--airframe", str(path), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "body.mass_kg" in err and "allowed range [0.05, 100] kg" in err


def test_the_parameter_table_in_the_docs_is_current():
    """docs/plant.md quotes hexsil.sil.plant.simparams.markdown_table(); regenerate it if this fails."""
    from pathlib import Path
    from hexsil.sil.plant.simparams import markdown_table
    doc = (Path(__file__).resolve().parents[2] / "docs" / "plant.md").read_text()
    assert markdown_table() in doc
