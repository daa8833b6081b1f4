"""Defaults written once: every option of every sub-command takes its default from the
configuration dataclass field it sets (SimConfig, PlantConfig, LinkConfig, GsConfig), never from
a copy in the CLI; the few that are a person's on purpose (PERSON_DEFAULTS) are listed with why.
And a physics step that does not divide the firmware's control tick is refused everywhere."""
from dataclasses import fields

import pytest

from hexsil import defaults
from hexsil.cli import build_parser, main
from hexsil.cli.common import OPEN_LOOP_MOUNT, PERSON_DEFAULTS, SETTING_OPTIONS, _shown, plant_setup, sim_config
from hexsil.cli.gs import gs_config
from hexsil.groundstation.config import GsConfig
from hexsil.protocol.params import CONTROL_TICK_NS
from hexsil.sil.link.xbee import LinkConfig
from hexsil.sil.plant import PlantConfig, SimParams
from hexsil.sil.runner import SimConfig
from hexsil.sil.runner.sim import check_physics_step, setting_default

# what a sub-command's own endpoints decide, not a default of the dataclass: the pty, UDP peers
ENDPOINTS = {"pty_link": defaults.pty_path(0), "udp_out": (defaults.udp_out(0),)}


def _parser(cmd: str):
    return build_parser()._subparsers._group_actions[0].choices[cmd]


def _options(cmd: str) -> list:
    return [a for a in _parser(cmd)._actions if a.dest in SETTING_OPTIONS]


@pytest.mark.parametrize("cmd", ["sim", "run", "fly"])
def test_every_setting_option_defaults_to_its_field_and_says_so(cmd):
    told = _options(cmd)
    assert len(told) >= (7 if cmd == "fly" else 17)
    for action in told:
        setting, default = SETTING_OPTIONS[action.dest]
        if setting in PERSON_DEFAULTS:
            assert default == PERSON_DEFAULTS[setting][0]
        elif setting in ("params", "outages"):
            empty = SimParams() if setting == "params" else ()
            assert default == [] and setting_default(setting) == empty    # none given: the field's own
        else:
            assert default == setting_default(setting), action.dest
        assert f"default: {_shown(default)}" in action.help, (action.dest, action.help)


def test_the_command_lines_configuration_is_the_dataclasses():
    """`hexsil sim` with no options flies SimConfig()'s flight, field by field, but for the
    documented person's defaults and the endpoints."""
    got, want = sim_config(build_parser().parse_args(["sim"])), SimConfig()
    assert got.plant == want.plant and got.link == want.link
    assert got.plant.dt == 0.0005                     # 2 kHz (the CLI flew 1 kHz before issue 26)
    for f in fields(SimConfig):
        if f.name in ("plant", "link"):
            continue
        if f.name in PERSON_DEFAULTS:
            assert getattr(got, f.name) == PERSON_DEFAULTS[f.name][0], f.name
        elif f.name in ENDPOINTS:
            assert getattr(got, f.name) == ENDPOINTS[f.name], f.name
        else:
            assert getattr(got, f.name) == getattr(want, f.name), f.name
    _, pcfg = plant_setup(build_parser().parse_args(["fly"]))
    assert pcfg == PlantConfig(mount=OPEN_LOOP_MOUNT)       # the open loop: free, not a board's home (below)
    assert pcfg.effective_mount == PlantConfig().effective_mount == "free"      # (the default board's home too)


def test_the_ground_stations_options_default_to_gsconfig():
    got = gs_config(build_parser().parse_args(["gs"]))
    want = GsConfig()
    for f in fields(GsConfig):
        assert getattr(got, f.name) == getattr(want, f.name), f.name
    helps = {a.dest: a.help for a in _parser("gs")._actions}
    for dest in ("baud", "truth_port", "api_mode", "airframe", "sysid"):
        assert f"default: {getattr(GsConfig, dest)}" in helps[dest], dest


def test_a_person_default_is_not_a_batch_default():
    """The one pacing a person and a batch disagree on, on purpose: each where it belongs."""
    assert SimConfig().pacing == 0.0 and PERSON_DEFAULTS["pacing"][0] == 1.0
    assert set(PERSON_DEFAULTS) <= {f.name for f in fields(SimConfig)}


@pytest.mark.parametrize("dt", [0.0005, 0.00025, 0.00125, 0.0025, 0.0001])
def test_a_step_that_divides_the_tick_is_taken(dt):
    assert CONTROL_TICK_NS == 2_500_000
    assert check_physics_step("dt", dt) == dt
    assert SimConfig.of(dt=dt).plant.dt == dt


@pytest.mark.parametrize("dt", [0.001, 0.0007, 0.0031, 0.0003, 0.005])
def test_a_step_that_does_not_divide_the_tick_is_refused(dt, tmp_path, capsys):
    with pytest.raises(ValueError, match="divides the firmware's 2.5 ms control tick"):
        SimConfig.of(dt=dt)
    for cmd in ("sim", "run", "fly"):
        with pytest.raises(SystemExit) as exc:
            main([cmd, "--dt", str(dt)])
        assert exc.value.code == 2
        assert f"argument --dt: {dt}: want a physics step that divides" in capsys.readouterr().err
    sc = tmp_path / "sc.toml"
    sc.write_text(f'name = "sc"\nduration_s = 0.1\n[sim]\ndt = {dt}\n')
    assert main(["sim", "--no-pty", "--no-udp", "--truth-port", "0", "--scenario", str(sc)]) == 2
    assert f"[sim]: dt = {dt}: want a physics step that divides" in capsys.readouterr().err


def test_linkconfig_and_plantconfig_defaults_are_what_the_help_shows():
    """The link's and the plant's defaults, as the help prints them (the copy that went stale was
    the plant's dt: 0.001 printed, 0.0005 flown by the tests)."""
    helps = {a.dest: a.help for a in _parser("sim")._actions}
    assert f"default: {PlantConfig.dt:g}" in helps["dt"]
    assert f"default: {LinkConfig.latency_ms:g}" in helps["link_latency_ms"]
    assert f"default: {LinkConfig.baud}" in helps["baud"]


@pytest.mark.parametrize("cmd", ["run", "sim"])
def test_the_default_flies_the_gyro_board_free_in_the_realistic_world(cmd):
    """Issue 30, the default: `./dev run` (and `hexsil sim`, and SimConfig(), one default) fly the
    gyro board, which sees its tilt, in free flight in the realistic world."""
    for cfg in (sim_config(build_parser().parse_args([cmd])), SimConfig()):
        assert (cfg.plant.board, cfg.plant.effective_mount, cfg.plant.world) == ("gyro", "free", "realistic")
        assert cfg.firmware_board == ""                     # the firmware built for the craft's board
    helps = {a.dest: a.help for a in _parser(cmd)._actions}
    assert "(default: gyro)" in helps["board"]
    assert "default: the board's home (gyro: free; paper: seat)" in helps["mount"]


@pytest.mark.parametrize("cmd", ["run", "sim"])
def test_the_papers_board_goes_to_its_home_the_seat_unless_a_mount_is_given(cmd):
    """`--board paper` alone: the lab seat (paper Fig. 16), where its accelerometer sees the tilt
    (in free flight it cannot: docs/firmware.md, the limits); a mount given wins, the ideal world
    too keeps the seat unless --mount free says otherwise."""
    def flown(*argv):
        p = sim_config(build_parser().parse_args([cmd, *argv])).plant
        return p.board, p.effective_mount, p.world
    assert flown("--board", "paper") == ("paper", "seat", "realistic")
    assert flown("--board", "paper", "--world", "ideal") == ("paper", "seat", "ideal")
    assert flown("--board", "paper", "--mount", "free") == ("paper", "free", "realistic")
    assert flown("--board", "paper", "--mount", "mast") == ("paper", "mast", "realistic")
    assert flown("--board", "gyro", "--mount", "seat") == ("gyro", "seat", "realistic")
    assert flown("--mount", "seat") == ("gyro", "seat", "realistic")
    assert SimConfig.of(board="paper").plant.effective_mount == "seat"          # the same rule below the CLI


def test_fly_flies_free_whatever_the_board():
    """`hexsil fly` is the plant alone: no firmware flies, so no board's home; its schedules are
    free flights on either board unless --mount says."""
    for argv, want in ((["fly"], ("gyro", "free")), (["fly", "--board", "paper"], ("paper", "free")),
                       (["fly", "--board", "paper", "--mount", "seat"], ("paper", "seat"))):
        _, pcfg = plant_setup(build_parser().parse_args(argv))
        assert (pcfg.board, pcfg.effective_mount) == want, argv
    assert "default: free, whatever the board" in {a.dest: a.help for a in _parser("fly")._actions}["mount"]
