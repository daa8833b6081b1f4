"""Scenarios, the SIL's autotest: TOML files (bundled/) that script keys, link and plant faults
at simulated times and assert on the flight; loading (scenario.py) and flying them (run.py)."""
from .run import ScenarioResult, run_scenario, scenario_config
from .scenario import SCENARIO_DIR, Scenario, ScenarioError, evaluate, load_control_log, load_scenario

__all__ = ["SCENARIO_DIR", "Scenario", "ScenarioError", "ScenarioResult", "evaluate", "load_control_log", "load_scenario",
           "run_scenario", "scenario_config"]
