"""`hexsil fly --board gyro`: with no firmware, the parts configured as the drivers do
(gyro_board.PART_CFG) and recorded in units; the paper's board keeps today's columns."""
import csv

import numpy as np
import pytest

from hexsil.cli import main
from hexsil.sil.openloop.trajectory import COLUMNS, PART_COLUMNS
from hexsil.sil.plant.parts import load_table

SCHEDULE = """name = "rest-then-climb"
[[segment]]
duration_s = 1.0
rpm = 0
[[segment]]
duration_s = 3.0
rpm = 10500
"""


def _fly(tmp_path, *args):
    (tmp_path / "s.toml").write_text(SCHEDULE)
    assert main(["fly", "--schedule", str(tmp_path / "s.toml"), "--no-paper-compat", "--out", str(tmp_path),
                 *args]) == 0
    with open(tmp_path / "trajectory.csv") as fh:
        header = next(csv.reader(fh))
    return header, np.genfromtxt(tmp_path / "trajectory.csv", delimiter=",", names=True)


@pytest.mark.parametrize("world", ["ideal", "realistic"])
def test_the_gyro_board_records_its_parts_at_rest_and_in_a_climb(tmp_path, world):
    header, r = _fly(tmp_path, "--board", "gyro", "--world", world)
    assert header == COLUMNS + list(PART_COLUMNS)
    tab = load_table()
    rest = (r["t"] >= 0.1) & (r["t"] <= 1.0)
    real = world == "realistic"
    # the board near ambient (20 degC) plus its self-heating's first seconds
    assert np.all((r["mpu_temp_c"][rest] > 15) & (r["mpu_temp_c"][rest] < 30))
    dt_25 = np.max(np.abs(r["mpu_temp_c"][rest] - 25))
    # gyro: the part's offset (its limit, and its tempco's) or, ideal, noise only (~0.05 deg/s RMS)
    g_lim = tab.gyro_offset_limit_dps + tab.gyro_offset_tempco_limit_dps_per_c * dt_25 + 0.5 if real else 0.3
    for ax in "xyz":
        assert np.max(np.abs(r[f"gyro_{ax}_dps"][rest])) < g_lim
    # accel: the board mounts the part z down (axis_signs 1, -1, -1): +1 g standing still
    a_lim = 0.08 + 0.00133 * dt_25 + 0.03 + 0.02 + 0.02 if real else 0.02   # 6 x the noise, 3.3 mg RMS
    assert np.max(np.abs(r["acc_z_g"][rest] - 1.0)) < a_lim
    assert np.max(np.abs(r["acc_x_g"][rest])) < a_lim and np.max(np.abs(r["acc_y_g"][rest])) < a_lim
    # pressure: ISA's 101325 Pa at sea level, within the part's +-1.5 mbar where drawn
    p_lim = 100 * tab.pressure_offset_limit_mbar + 5 if real else 5
    assert np.max(np.abs(r["baro_pa"][rest] - 101325)) < p_lim
    assert np.max(np.abs(r["baro_temp_c"][rest] - r["mpu_temp_c"][rest])) < (1.0 if real else 0.1)
    # the climb: rho0 g = 1.225 x 9.807 = 12.0 Pa a metre near sea level
    climb = (r["alt"] > 2) & (r["alt"] < 60)
    assert np.ptp(r["alt"][climb]) > 40
    slope = np.polyfit(r["alt"][climb], r["baro_pa"][climb], 1)[0]
    assert slope == pytest.approx(-12.0, abs=0.3)


def test_the_paper_board_keeps_the_columns(tmp_path):
    header, _ = _fly(tmp_path, "--board", "paper", "--world", "ideal")
    assert header == COLUMNS


def test_fly_records_the_default_boards_parts_and_flies_free_whatever_the_board(tmp_path):
    """The default board is the gyro board, so `hexsil fly` records its parts; the open loop
    flies its schedule free on either board (no board's home: the paper's seat is where its
    firmware flies, and no firmware flies here)."""
    header, r = _fly(tmp_path, "--world", "ideal")
    assert header == COLUMNS + list(PART_COLUMNS)
    header, paper = _fly(tmp_path, "--board", "paper", "--world", "ideal")
    assert header == COLUMNS
    assert paper["alt"][-1] > 40 and paper["alt"][-1] == pytest.approx(r["alt"][-1], abs=1e-9)
