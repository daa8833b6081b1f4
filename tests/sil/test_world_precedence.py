"""Which world a flight gets: the command line's --world over a scenario's [sim] world over the
default (realistic); the paper's sec. 5 scenarios pin the ideal world; the report shows the draw."""
import pytest

from hexsil.cli import build_parser
from hexsil.cli.common import explicit_settings, sim_config
from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios import SCENARIO_DIR, load_scenario, scenario_config

PAPER = sorted(p.stem for p in SCENARIO_DIR.glob("paper_5_*.toml"))


def test_the_papers_sec_5_scenarios_pin_the_ideal_world_and_the_seat_the_realistic_one():
    assert PAPER == ["paper_5_1_takeoff", "paper_5_2_pitch", "paper_5_3_roll", "paper_5_4_yaw"]
    # the failsafe's free flight too: the accelerometer-only board cannot fly free in the
    # realistic world (docs/firmware.md); the seat, the paper's own experiment, flies in it
    for name in PAPER + ["failsafe_outage"]:
        assert scenario_config(load_scenario(name)).plant.world == "ideal", name
    assert load_scenario("seat_balance").sim["world"] == "realistic"        # said, not left to the default
    assert scenario_config(load_scenario("seat_balance")).plant.world == "realistic"


@pytest.mark.parametrize("cmd", ["sim", "run", "fly"])
def test_every_command_that_builds_a_plant_takes_world(cmd):
    args = build_parser().parse_args([cmd, "--world", "ideal"])
    assert explicit_settings(args) == {"world": "ideal"}
    assert explicit_settings(build_parser().parse_args([cmd])) == {}
    with pytest.raises(SystemExit):
        build_parser().parse_args([cmd, "--world", "moon"])


def test_the_command_line_overrides_the_scenario_which_overrides_the_default():
    sc = load_scenario("paper_5_1_takeoff")                         # [sim] world = "ideal"
    plain = build_parser().parse_args(["sim", "--no-pty", "--scenario", "paper_5_1_takeoff"])
    base = sim_config(plain)
    assert base.plant.world == "realistic"                           # the default...
    assert scenario_config(sc, base, explicit_settings(plain)).plant.world == "ideal"      # ...the scenario's
    told = build_parser().parse_args(["sim", "--no-pty", "--world", "realistic", "--scenario", "paper_5_1_takeoff"])
    assert scenario_config(sc, sim_config(told), explicit_settings(told)).plant.world == "realistic"   # the CLI's
    seat = load_scenario("seat_balance")
    ideal = build_parser().parse_args(["sim", "--no-pty", "--world", "ideal"])
    cfg = scenario_config(seat, sim_config(ideal), explicit_settings(ideal))
    assert cfg.plant.world == "ideal" and cfg.plant.mount == "seat"   # the rest of [sim] still applies


def test_a_scenarios_world_must_be_one(tmp_path):
    from hexsil.sil.scenarios import ScenarioError
    bad = tmp_path / "bad.toml"
    bad.write_text('duration_s = 1\n[sim]\nworld = "moon"\n')
    with pytest.raises(ScenarioError, match="world 'moon' unknown; choose one of realistic, ideal"):
        scenario_config(load_scenario(bad), SimConfig.of(backend="inproc"))


def test_the_report_shows_the_craft_the_world_drew(tmp_path):
    from hexsil.sil.scenarios import run_scenario
    sc = tmp_path / "short.toml"
    sc.write_text('name = "short"\nduration_s = 0.2\n[sim]\nseed = 2\n[[check]]\nt = 0.2\nexpect = "on_ground == 1"\n')
    report = run_scenario(load_scenario(sc), base=SimConfig.of(backend="inproc")).report()
    lines = report.splitlines()
    assert lines[0] == "scenario short: PASS (backend inproc)"
    assert lines[1].startswith("  world realistic: c_T x [1.005 1.014 1.002 1.000 1.005 1.006]")      # seed 2's
    assert lines[2].startswith("    ADXL335 0 g offsets [-0.001 +0.060 +0.073] g")
    ideal = run_scenario(load_scenario(sc), base=SimConfig.of(backend="inproc"), overrides={"world": "ideal"})
    assert ideal.report().splitlines()[1] == "  world ideal: identical motors, no drag, no sensor offsets, calm air"
