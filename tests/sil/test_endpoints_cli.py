"""The endpoints from the command line (hexsil/cli/common.py `endpoints`, `sim_config`; gs.py):
the defaults, --instance N as ArduPilot's -I (+10 N on every default port, the pty xbeeN),
explicit values taken as given, and bad ones refused with one line."""
import pytest

from hexsil import defaults
from hexsil.cli import build_parser, main
from hexsil.cli.common import sim_config
from hexsil.sil.runner import SimConfig


def cfg(*argv: str) -> SimConfig:
    return sim_config(build_parser().parse_args(["sim", *argv]))


def test_the_defaults_are_arduPilots_places():
    c = cfg()
    assert c.pty_link == "/tmp/hexsil/xbee0"
    assert c.udp_out == (("127.0.0.1", 14550),)
    assert c.truth_port == 14660 == defaults.TRUTH_PORT
    assert c.control_port == 14661 == defaults.CONTROL_PORT         # the truth port + 1


@pytest.mark.parametrize("n", [1, 2, 7])
def test_instance_n_offsets_every_default(n):
    c = cfg("--instance", str(n))
    assert c.pty_link == f"/tmp/hexsil/xbee{n}"
    assert c.udp_out == (("127.0.0.1", 14550 + 10 * n),)
    assert c.truth_port == 14660 + 10 * n
    assert c.control_port == 14661 + 10 * n
    assert cfg("-I", str(n)) == c


def test_what_is_given_is_taken_as_given_even_with_an_instance():
    c = cfg("-I", "3", "--pty", "/tmp/x/p", "--udp-out", "10.0.0.5:15000", "--udp-out", ":15001",
            "--udp-out", "10.0.0.5:15000", "--truth-port", "15999", "--control-port", "15998")
    assert c.pty_link == "/tmp/x/p"
    assert c.udp_out == (("10.0.0.5", 15000), ("127.0.0.1", 15001))          # each peer once, in order
    assert c.truth_port == 15999 and c.control_port == 15998
    assert cfg("--no-udp", "--no-pty").udp_out == () and cfg("--no-pty").pty_link is None
    assert cfg("--control-port", "0").control_port is None                    # 0: off
    # a truth port given moves the control channel beside it: SILs (and test runs) told apart by
    # their truth ports never share one (a CI run beside another SIL found 14661 taken)
    assert cfg("--truth-port", "15010").control_port == 15011
    assert cfg("-I", "3", "--truth-port", "15010").control_port == 15011
    assert cfg("--truth-port", "0").control_port == 14661                     # no truth: the instance's
    from hexsil.cli import build_parser
    from hexsil.cli.gs import gs_config
    assert gs_config(build_parser().parse_args(["gs", "--truth-port", "15010"])).control_port == 15011


@pytest.mark.parametrize("argv, needle", [
    (["--udp-out", "14550"], "want HOST:PORT"),
    (["--udp-out", "127.0.0.1:x"], "is not a number"),
    (["--udp-out", "127.0.0.1:70000"], "want a whole number in [0, 65535]"),
    (["--udp-out", "127.0.0.1:0"], "want a port in [1, 65535]"),
    (["--instance", "-1"], "--instance"),
    (["--instance", "256"], "--instance"),
])
def test_bad_endpoints_exit_2_with_one_line(argv, needle, capsys):
    with pytest.raises(SystemExit) as e:
        main(["sim", *argv])
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert needle in err, err


def test_simconfig_checks_its_udp_peers():
    assert SimConfig(udp_out=("localhost:14551", ("127.0.0.1", 14552))).udp_out == \
        (("localhost", 14551), ("127.0.0.1", 14552))
    with pytest.raises(ValueError, match="want HOST:PORT"):
        SimConfig(udp_out=("nowhere",))
    with pytest.raises(ValueError, match="want a list"):
        SimConfig(udp_out="127.0.0.1:14550")


def test_the_ground_station_finds_its_instance(monkeypatch):
    import hexsil.groundstation.headless as headless
    seen = {}
    monkeypatch.setattr(headless, "run_headless", lambda cfg, duration: seen.setdefault("cfg", cfg) and 0)
    assert main(["gs", "-I", "2", "--duration", "0.1"]) == 0           # (no terminal here: headless)
    assert (seen["cfg"].port, seen["cfg"].truth_port, seen["cfg"].control_port) == ("/tmp/hexsil/xbee2", 14680, 14681)
    seen.clear()
    assert main(["gs", "--port", "udpin:0.0.0.0:14550", "--truth-port", "0", "--control-port", "0"]) == 0
    assert (seen["cfg"].port, seen["cfg"].truth_port, seen["cfg"].control_port) == ("udpin:0.0.0.0:14550", None, None)


def test_api_mode_is_a_serial_dongles(capsys):
    assert main(["gs", "--port", "udpin:0.0.0.0:14550", "--api-mode", "2"]) == 2
    assert "XBee API frames are a serial dongle's" in capsys.readouterr().err


def test_hexsil_sim_opens_its_control_channel_and_logs_to_out_runs(tmp_path, monkeypatch):
    """The banner names the channel and its log; a request over it acts and is logged with its
    simulated time, under out/runs/ (a new file each run)."""
    import subprocess
    import sys
    import threading

    from hexsil.protocol.sim_control import SimControlClient
    from hexsil.sil.scenarios import load_control_log
    from tests.support.sil_process import free_udp_port
    port = free_udp_port()
    proc = subprocess.Popen([sys.executable, "-m", "hexsil", "sim", "--no-pty", "--no-udp", "--truth-port", "0",
                             "--control-port", str(port), "--backend", "inproc", "--pacing", "2", "--duration", "4"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=tmp_path)
    acks = []

    def ask():                                    # (it resends until the SIL's socket is there)
        with SimControlClient(port, timeout_s=60) as c:
            acks.append(c.set_param("SIM_WIND_SPD", 2.5))
    th = threading.Thread(target=ask)
    th.start()
    out = proc.stdout.read()
    proc.wait(timeout=120)
    th.join()
    assert proc.returncode == 0, out
    assert f"control channel: udp 127.0.0.1:{port} (HEXSIL_SIM_COMMAND: reset, SIM_* parameters); its log: out/runs/" in out
    assert acks and acks[0] is not None and acks[0].result == 0, (acks, out)
    [log] = list((tmp_path / "out" / "runs").glob("*.control.toml"))
    [ev] = load_control_log(log)
    assert ev.params == ("SIM_WIND_SPD=2.5",) and round(ev.t * 1e9) == acks[0].time_usec * 1000
    assert f"control SIM_WIND_SPD=2.5 from udp 127.0.0.1:" in out
