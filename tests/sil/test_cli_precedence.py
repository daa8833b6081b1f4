"""DESIGN.md, "Precedence": the command line overrides a scenario's [sim], which overrides the
default, for every setting the command line offers (not only --world): an option counts only
when it is given (hexsil/cli/common.py explicit_settings), through the parser and
scenario_config as `hexsil sim --scenario` and `hexsil run` use them."""
import shutil

import pytest

from hexsil import defaults
from hexsil.cli import build_parser, main
from hexsil.cli.common import SETTING_OPTIONS, explicit_settings, sim_config
from hexsil.sil.airframe import AIRFRAME_DIR
from hexsil.sil.plant import PlantConfig
from hexsil.sil.scenarios import load_scenario, scenario_config

# (setting, its [sim] TOML, the command line's option, what to read, the default, the scenario's, the CLI's)
ROWS = [
    ("mount", 'mount = "seat"', ["--mount", "rig-roll"], lambda c: c.plant.effective_mount, "free", "seat", "rig-roll"),
    ("board", 'board = "paper"', ["--board", "gyro"], lambda c: c.plant.board, "gyro", "paper", "gyro"),
    ("seed", "seed = 2", ["--seed", "7"], lambda c: c.plant.seed, 0, 2, 7),
    ("world", 'world = "ideal"', ["--world", "realistic"], lambda c: c.plant.world, "realistic", "ideal", "realistic"),
    ("dt", "dt = 0.00025", ["--dt", "0.00125"], lambda c: c.plant.dt, PlantConfig().dt, 0.00025, 0.00125),
    ("frame", 'frame = "plus"', ["--frame", "x"], lambda c: c.frame and c.frame.value, None, "hexa_plus", "hexa_x"),
    ("vert_mode", 'vert_mode = "paper"', ["--vert-mode", "rate"], lambda c: c.vert_mode, "rate", "paper", "rate"),
    ("backend", 'backend = "inproc"', ["--backend", "avr"], lambda c: c.backend, "process", "inproc", "avr"),
    ("baud", "baud = 9600", ["--baud", "115200"], lambda c: c.link.baud, defaults.BAUD, 9600, 115200),
    ("latency_ms", "latency_ms = 20.0", ["--link-latency-ms", "3"], lambda c: c.link.latency_ms, 8.0, 20.0, 3.0),
    ("loss", "loss = 0.1", ["--link-loss", "0.2"], lambda c: c.link.loss, 0.0, 0.1, 0.2),
    ("corrupt", "corrupt = 0.1", ["--link-corrupt", "0.3"], lambda c: c.link.corrupt, 0.0, 0.1, 0.3),
    ("ground_api", "ground_api = 1", ["--ground-api", "2"], lambda c: c.link.ground_api, 0, 1, 2),
    ("pacing", "pacing = 0.5", ["--pacing", "0"], lambda c: c.pacing, 1.0, 0.5, 0.0),
    ("truth_port", "truth_port = 14999", ["--truth-port", "0"], lambda c: c.truth_port, defaults.TRUTH_PORT, 14999, None),
    ("outages", "outages = [[20.0, 1.0]]", ["--link-outage", "10:3"], lambda c: c.link.outages,
     (), ((20.0, 1.0),), ((10.0, 3.0),)),
    # per parameter: the command line's SIM_ACC1_RND over the scenario's, the scenario's SIM_WIND_SPD kept
    ("params", 'params = ["SIM_ACC1_RND=1", "SIM_WIND_SPD=2"]', ["--param", "SIM_ACC1_RND=3"],
     lambda c: (c.plant.params.SIM_ACC1_RND, c.plant.params.SIM_WIND_SPD), (0.0, 0.0), (1.0, 2.0), (3.0, 2.0)),
]


def flown(tmp_path, sim_toml: str, cli: list[str]):
    path = tmp_path / "sc.toml"
    path.write_text(f'name = "sc"\nduration_s = 1.0\n[sim]\n{sim_toml}\n')
    args = build_parser().parse_args(["sim", "--no-pty", *cli, "--scenario", str(path)])
    return scenario_config(load_scenario(path), sim_config(args), explicit_settings(args))


@pytest.mark.parametrize("row", ROWS, ids=[r[0] for r in ROWS])
def test_the_command_line_over_the_scenario_over_the_default(tmp_path, row):
    _, sim_toml, cli, read, default, scenarios, clis = row
    assert read(flown(tmp_path, "", [])) == default
    assert read(flown(tmp_path, sim_toml, [])) == scenarios
    assert read(flown(tmp_path, sim_toml, cli)) == clis


def test_the_vert_mode_both_ways(tmp_path):
    """--vert-mode paper over a scenario's rate, and over a bundled scenario's paper, rate."""
    assert flown(tmp_path, 'vert_mode = "rate"', ["--vert-mode", "paper"]).vert_mode == "paper"
    args = build_parser().parse_args(["sim", "--no-pty", "--vert-mode", "rate", "--scenario", "paper_5_2_pitch"])
    assert explicit_settings(args) == {"vert_mode": "rate"}
    sc = load_scenario("paper_5_2_pitch")
    assert scenario_config(sc, sim_config(args)).vert_mode == "paper"                 # the scenario's
    assert scenario_config(sc, sim_config(args), explicit_settings(args)).vert_mode == "rate"   # the CLI's


def test_the_airframe_too(tmp_path):
    copy = tmp_path / "copy.toml"
    shutil.copy(AIRFRAME_DIR / "paper_table1.toml", copy)
    assert flown(tmp_path, f'airframe = "{copy}"', []).airframe == str(copy)
    assert flown(tmp_path, f'airframe = "{copy}"', ["--airframe", "paper_table1"]).airframe == "paper_table1"


def test_the_emulated_boards_options_and_asan_count_only_when_given(tmp_path):
    args = build_parser().parse_args(["sim", "--backend", "avr", "--avr-f-cpu", "8000000"])
    told = explicit_settings(args)
    assert told["backend"] == "avr" and told["avr"].f_cpu == 8_000_000 and "asan" not in told
    assert explicit_settings(build_parser().parse_args(["sim", "--asan"])) == {"asan": True}
    assert flown(tmp_path, 'backend = "inproc"\nasan = true', []).asan is True


@pytest.mark.parametrize("cmd", ["sim", "run"])
def test_nothing_counts_unless_given_and_each_option_is_its_setting(cmd):
    assert explicit_settings(build_parser().parse_args([cmd])) == {}
    args = build_parser().parse_args([cmd, "--mount", "seat", "--seed", "3", "--dt", "0.0005", "--baud", "9600",
                                      "--param", "SIM_WIND_SPD=1", "--param", "SIM_WIND_DIR=90"])
    assert explicit_settings(args) == {"mount": "seat", "seed": 3, "dt": 0.0005, "baud": 9600,
                                       "params": ("SIM_WIND_SPD=1", "SIM_WIND_DIR=90")}
    cfg = sim_config(args)                                           # and the rest resolved to the defaults
    assert (cfg.plant.mount, cfg.plant.seed, cfg.plant.world, cfg.backend, cfg.pacing) == ("seat", 3, "realistic",
                                                                                         "process", 1.0)
    assert cfg.plant.params.SIM_WIND_DIR == 90.0 and cfg.link.latency_ms == 8.0


@pytest.mark.parametrize("cmd", ["sim", "run", "fly"])
def test_every_setting_option_shows_its_default_in_its_help(cmd):
    sub = build_parser()._subparsers._group_actions[0].choices[cmd]
    told = [a for a in sub._actions if a.dest in SETTING_OPTIONS]
    assert len(told) >= (7 if cmd == "fly" else 16)
    for action in told:
        assert action.default is None, action.dest                    # given or not: argparse knows
        assert "default" in action.help, action.dest                  # and the user still reads it
    mount = next(a.help for a in told if a.dest == "mount")
    assert ("default: free" if cmd == "fly" else "default: the board's home (gyro: free") in mount, mount
    assert "default: gyro" in sub.format_help()


def test_a_board_brings_its_home_unless_a_mount_is_given_at_any_level(tmp_path):
    """The mount not given anywhere is the flown board's home (the paper's: the seat), whichever
    level gave the board; a mount given at any level wins over the home, by the mount's own
    precedence (the command line's over the scenario's)."""
    def mount(sim_toml, cli):
        return flown(tmp_path, sim_toml, cli).plant.effective_mount
    assert mount("", []) == "free"                                             # the gyro board's home
    assert mount('board = "paper"', []) == "seat"                              # the scenario's board: its home
    assert mount("", ["--board", "paper"]) == "seat"                           # the command line's board: the same
    assert mount('board = "paper"\nmount = "free"', []) == "free"              # the scenario's mount
    assert mount('mount = "free"', ["--board", "paper"]) == "free"             # ...over the CLI's board's home
    assert mount('board = "paper"', ["--mount", "mast"]) == "mast"             # the CLI's mount over the home
    assert mount('board = "paper"\nmount = "free"', ["--mount", "seat"]) == "seat"
    assert mount('board = "paper"', ["--board", "gyro"]) == "free"             # the CLI's board: its home


def test_hexsil_sim_flies_the_mount_it_is_told_over_the_scenarios(tmp_path, capsys):
    """The reviewer's case: --mount over [sim] mount (here free over seat: on the ground at 0.2 s)."""
    path = tmp_path / "seat.toml"
    path.write_text('name = "seat"\nduration_s = 0.2\n[sim]\nmount = "seat"\n[[check]]\nt = 0.2\n'
                    'expect = "on_ground == 1"\n')
    argv = ["sim", "--backend", "inproc", "--pacing", "0", "--truth-port", "0", "--no-pty", "--scenario", str(path)]
    assert main(argv) == 1                                           # the scenario's seat: not on the ground
    assert main(argv + ["--mount", "free"]) == 0, capsys.readouterr().out
