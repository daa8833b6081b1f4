"""The command line: every option says what it does, --version answers, and each sub-command
lives in its own module with add_options and run."""
import argparse

from hexsil import __version__
from hexsil import cli


def test_every_option_of_every_command_has_a_help_string():
    missing = []
    for mod in cli.COMMANDS:
        p = argparse.ArgumentParser()
        mod.add_options(p)
        for action in p._actions:
            if not isinstance(action, argparse._HelpAction) and not (action.help or "").strip():
                missing.append(f"hexsil {mod.NAME} {'/'.join(action.option_strings) or action.dest}")
    assert not missing, missing


def test_version(capsys):
    try:
        cli.main(["--version"])
    except SystemExit as exc:
        assert exc.code == 0
    assert capsys.readouterr().out.strip() == f"hexsil {__version__}"


def test_run_takes_every_option_of_sim():
    def options(mod):
        p = argparse.ArgumentParser()
        mod.add_options(p)
        return {s for a in p._actions for s in a.option_strings}
    # but --duration: the station runs until the pilot quits (issue 26: it was taken and ignored)
    assert options(cli.sim) - {"--duration"} <= options(cli.run) and "--duration" not in options(cli.run)
    assert "--tlog" in options(cli.run) and "--headless" in options(cli.run)
