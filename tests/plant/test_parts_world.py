"""The gyro board's parts in the worlds (sil/plant/world.py draw_parts, sil/plant/parts.py): the
realistic world's draws within the datasheet limits over seeds, the ideal world's none, and the
paper board unchanged: its draws, streams and flight the same bits as before the parts came."""
import numpy as np
import pytest

from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.plant import Plant, PlantConfig, kernel as K, parts, world as worlds
from tests.support.helpers import airborne

T = parts.load_table()


def test_realistic_part_draws_are_seeded_and_within_the_limits(airframe):
    draws = [Plant(airframe, PlantConfig(board="gyro", seed=s)).parts_draw for s in range(1, 41)]
    assert draws[0] == Plant(airframe, PlantConfig(board="gyro", seed=1)).parts_draw
    assert len({d.gyro_offset_dps for d in draws}) == len(draws)
    for d in draws:
        assert max(map(abs, d.gyro_offset_dps)) <= T.gyro_offset_limit_dps
        assert max(map(abs, d.gyro_offset_tempco_dps_per_c)) <= T.gyro_offset_tempco_limit_dps_per_c
        assert max(map(abs, d.gyro_sensitivity_error)) <= T.gyro_sensitivity_limit
        assert max(map(abs, d.gyro_cross_axis)) <= T.gyro_cross_axis_limit
        assert all(abs(v) <= lim for v, lim in zip(d.accel_offset_g, T.accel_offset_limit_g))
        assert all(abs(v) <= lim for v, lim in zip(d.accel_offset_tempco_g_per_c, T.accel_offset_tempco_limit_g_per_c))
        assert max(map(abs, d.accel_sensitivity_error)) <= T.accel_sensitivity_limit
        assert max(map(abs, d.accel_cross_axis)) <= T.accel_cross_axis_limit
        assert abs(d.pressure_offset_mbar) <= T.pressure_offset_limit_mbar
        assert abs(d.temperature_offset_c) <= T.temperature_offset_limit_c
    # sigma = limit / 3: over 40 crafts x 3 axes the gyro offsets' rms is near 20 / 3 deg/s
    rms = np.sqrt(np.mean(np.square([d.gyro_offset_dps for d in draws])))
    assert 0.75 * 20 / 3 < rms < 1.25 * 20 / 3


def test_the_ideal_world_draws_no_part_errors(airframe):
    d = Plant(airframe, PlantConfig(board="gyro", world="ideal", seed=7)).parts_draw
    assert d.prom_c == T.prom_c and d.prom_serial == 0
    assert not any(d.gyro_offset_dps + d.accel_offset_g + d.gyro_cross_axis + d.accel_cross_axis)
    assert d.pressure_offset_mbar == d.temperature_offset_c == 0.0


def test_the_paper_board_is_unchanged(airframe):
    """On the paper board: no parts draw, the kernel's first three streams the same bits as when
    they were all (SeedSequence children (0,), (1,), (2,)), the world's draw of the airframe the
    same whichever board, the parts' P fields all zero (their sub-step never runs), and a flight
    the same state as the same craft's on the gyro board (the parts read the state, never write it)."""
    paper = Plant(airframe, PlantConfig(seed=9, board="paper", mount="free"))
    gyro = Plant(airframe, PlantConfig(seed=9, board="gyro"))
    assert paper.parts_draw is None and paper.world_draw == gyro.world_draw
    old = [c.generate_state(1, dtype=np.uint64)[0] for c in np.random.SeedSequence(9).spawn(3)]
    assert list(paper._RNG[:3]) == old
    assert not paper._P[K.P_PARTS:].any() and not paper._AUX[K.A_BOARD_T:].any()
    a, b = (airborne(airframe, hover_rpm(airframe), seed=9, board=bd) for bd in ("paper", "gyro"))
    a.advance(1.0)
    b.advance(1.0)
    assert a.state_vector().tobytes() == b.state_vector().tobytes()
    assert a._AUX[:K.A_BOARD_T].tobytes() == b._AUX[:K.A_BOARD_T].tobytes()
    assert not a._AUX[K.A_BOARD_T:].any() and b._AUX[K.A_BOARD_T:].any()


def test_an_unknown_board_names_the_boards():
    with pytest.raises(ValueError, match="gyro, paper"):
        PlantConfig(board="moon")


def test_each_board_has_a_home_mount_and_a_mount_given_wins(airframe, tmp_path):
    """A board's `home` (its TOML): the mount unless one is given. The gyro board, the default,
    flies free; the paper's sits on its lab seat, where its accelerometer sees the tilt."""
    from hexsil.sil.airframe.board import DEFAULT_BOARD, BoardError, list_boards, load_board
    from hexsil.sil.plant import MOUNTS
    assert DEFAULT_BOARD == "gyro" and PlantConfig().board == "gyro"
    assert {b: load_board(b).home for b in list_boards()} == {"gyro": "free", "paper": "seat"}
    assert all(load_board(b).home in MOUNTS for b in list_boards())
    assert PlantConfig().mount == "" and PlantConfig().effective_mount == "free"
    assert PlantConfig(board="paper").effective_mount == "seat"
    assert Plant(airframe, PlantConfig(board="paper", world="ideal")).mount == "seat"
    assert PlantConfig(board="paper", mount="free").effective_mount == "free"
    bad = tmp_path / "b.toml"
    bad.write_text('name = "b"\nid = 2\nmcu = "at90can128"\nf_cpu_hz = 16000000\nhome = 3\n'
                   '[strap]\npins = ["PA0", "PA1"]\n[[part]]\nname = "adxl335"\n')
    with pytest.raises(BoardError, match="home = 3 is not a mount's name"):
        load_board(bad)
    bad.write_text(bad.read_text().replace("home = 3", 'home = "roof"'))
    assert load_board(bad).home == "roof"
    with pytest.raises(ValueError, match="mount 'roof' unknown; choose one of free, seat"):
        PlantConfig(board=str(bad))


def test_the_parts_configure_cheaply_and_from_the_next_sample(airframe):
    """A changed FS_SEL changes the LSB from the next sample on; the same part_cfg again changes nothing."""
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro"))
    p.set_part_config(bytes((0, 3, 0, 0, 0, 4, 4, 0)))
    p.advance(0.1)
    z0 = p.part_words()[0][2]
    p.set_part_config(bytes((0, 3, 0, 3 << 3, 0, 4, 4, 0)))     # AFS_SEL 3: 2048 LSB/g
    assert p.part_words()[0][2] == z0                          # the registers hold until the next sample
    p.advance_steps(2)
    assert p.part_words()[0][2] == pytest.approx(z0 / 8, abs=8)
    sel = p._P[K.P_MPU_SEL:K.P_MPU_SEL + 8].copy()
    p.set_part_config(bytes((0, 3, 0, 3 << 3, 0, 4, 4, 0)))
    assert (p._P[K.P_MPU_SEL:K.P_MPU_SEL + 8] == sel).all()
