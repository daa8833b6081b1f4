"""The bundled scenarios (the paper's secs. 5.1-5.4, the failsafe, the lab seat) fly the real
firmware through the link model and pass their checks."""
from pathlib import Path

import pytest

from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.scenario import SCENARIO_DIR, ScenarioError, evaluate, load_scenario
from hexsil.sil.scenarios.run import run_scenario

SCENARIOS = sorted(p.stem for p in SCENARIO_DIR.glob("*.toml"))


def test_the_papers_sequences_are_all_there():
    assert {"paper_5_1_takeoff", "paper_5_2_pitch", "paper_5_3_roll", "paper_5_4_yaw",
            "failsafe_outage", "seat_balance"} <= set(SCENARIOS)


PAPERS = ("paper_5_1_takeoff", "paper_5_2_pitch", "paper_5_3_roll", "paper_5_4_yaw", "failsafe_outage", "seat_balance")


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_bundled_scenario_names_its_board_mount_and_world(name):
    """A bundled scenario flies what it was written for whatever the defaults (the default board
    became the gyro board, issue 30): its [sim] says the board, the mount and the world. The
    paper's (its secs. 5.1-5.4, the failsafe, the lab seat) say the paper's board."""
    sim = load_scenario(name).sim
    assert {"board", "mount", "world"} <= set(sim), (name, sim)
    if name in PAPERS:
        assert sim["board"] == "paper"
        assert sim["mount"] == ("seat" if name == "seat_balance" else "free")


@pytest.mark.parametrize("name", SCENARIOS)
def test_scenario_passes_on_the_process_backend(name):
    result = run_scenario(load_scenario(name), base=SimConfig.of(backend="process", pacing=0.0))
    assert result.checks, "a scenario without checks asserts nothing"
    assert result.passed, result.report()


def test_pitch_moves_along_x_losing_height_with_magnitudes():
    r = run_scenario(load_scenario("paper_5_2_pitch"), base=SimConfig.of(backend="inproc"), sample_dt=0.5)
    s = {round(x["t"], 1): x for x in r.samples}
    before, after = s[9.0], s[14.0]
    assert after["x"] - before["x"] == pytest.approx(10.9, abs=1.0)      # ~10 deg for 1.5 s, then coasting
    assert abs(after["y"] - before["y"]) < 0.3
    assert after["alt"] < before["alt"] - 0.5                            # lost height while tilted
    assert min(x["pitch_deg"] for x in r.samples if 9.5 <= x["t"] <= 10.5) < -9.5


def test_bad_scenarios_get_clear_errors(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('duration_s = 5\n[[event]]\nt = 1\ndo = "fly-away"\n')
    with pytest.raises(ScenarioError, match=r"event\[0\]\.do is 'fly-away'; allowed: unlock"):
        load_scenario(bad)
    bad.write_text('duration_s = 5\n[[event]]\nt = 9\ndo = "unlock"\n')
    with pytest.raises(ScenarioError, match=r"t must be a time in \[0, 5"):
        load_scenario(bad)
    with pytest.raises(ScenarioError, match="no such scenario"):
        load_scenario(tmp_path / "absent.toml")
    with pytest.raises(ScenarioError, match="unknown name 'altitude'"):
        evaluate("altitude > 3", {"alt": 1.0})
    with pytest.raises(ScenarioError, match="not allowed"):
        evaluate("__import__('os')", {"alt": 1.0})
    assert evaluate("abs(a) < 2 and b >= 1", {"a": -1.5, "b": 1}) is True
