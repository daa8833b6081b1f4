"""Bad input gets one clear line (the option or field, the value, what is allowed), exit status 2,
and loses nothing. One table: a new option is one more row."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from hexsil.cli import main

TOP = Path(__file__).resolve().parents[2]
SIM = ["sim", "--backend", "inproc", "--pacing", "0", "--duration", "0.05", "--truth-port", "0"]


def scenario(tmp: Path, body: str) -> str:
    path = tmp / "bad.toml"
    path.write_text('name = "bad"\nduration_s = 1.0\n' + body)
    return str(path)


# (id, argv with {tmp} for the test's folder, or a function of tmp; what the one line must say)
ROWS = [
    ("pacing-nan", ["sim", "--pacing", "nan"], "argument --pacing: nan: want a number in [0, 1000]"),
    ("pacing-inf", ["sim", "--pacing", "inf"], "argument --pacing: inf: want a number in [0, 1000]"),
    ("pacing-word", ["sim", "--pacing", "fast"], "argument --pacing: 'fast' is not a number"),
    ("duration-negative", ["sim", "--duration", "-5"], "argument --duration: -5: want a number in [0,"),
    ("truth-port-high", ["sim", "--truth-port", "70000"], "argument --truth-port: 70000: want a whole number in [0, 65535]"),
    ("truth-port-negative", ["sim", "--truth-port", "-1"], "argument --truth-port: -1: want a whole number in [0, 65535]"),
    ("truth-port-fraction", ["sim", "--truth-port", "1.5"], "argument --truth-port: 1.5: want a whole number"),
    ("baud-zero", ["sim", "--baud", "0"], "argument --baud: 0: want an XBee rate, one of 1200,"),
    ("gs-baud-zero", ["gs", "--baud", "0"], "argument --baud: 0: want an XBee rate"),
    ("gs-truth-port", ["gs", "--truth-port", "65536"], "argument --truth-port: 65536"),
    ("gs-duration", ["gs", "--duration", "nan"], "argument --duration: nan"),
    ("run-baud", ["run", "--baud", "7"], "argument --baud: 7"),
    ("link-loss", ["sim", "--link-loss", "2"], "argument --link-loss: 2: want a number in [0, 1]"),
    ("link-latency", ["sim", "--link-latency-ms", "-1"], "argument --link-latency-ms: -1: want a number in [0, 5000] ms"),
    ("link-outage-shape", ["sim", "--link-outage", "3"], "argument --link-outage: '3': want START:DURATION"),
    ("link-outage-negative", ["sim", "--link-outage", "3:-1"], "duration = -1.0: want a number in"),
    ("seed", ["sim", "--seed", "-1"], "argument --seed: -1: want a whole number in [0, 4294967295]"),
    ("dt", ["sim", "--dt", "0"], "argument --dt: 0: want a number in [1e-05, 0.01] s"),
    ("mount", ["sim", "--mount", "roof"], "argument --mount: invalid choice: 'roof'"),
    ("vert-mode", ["sim", "--vert-mode", "sideways"],
     "argument --vert-mode: invalid choice: 'sideways' (choose from 'rate', 'paper')"),
    ("run-vert-mode", ["run", "--vert-mode", "sideways"], "argument --vert-mode: invalid choice: 'sideways'"),
    ("asan-avr", ["sim", "--backend", "avr", "--asan", "--pacing", "0", "--duration", "0.05"],
     "--asan builds the host firmware; the avr backend runs the AVR ELF"),
    ("param-name", SIM + ["--param", "SIM_NOPE=1"], "unknown parameter 'SIM_NOPE=1'"),
    ("param-negative", SIM + ["--param", "SIM_WIND_SPD=-4"], "parameter SIM_WIND_SPD = -4 is out of range [0, 50] m/s"),
    ("param-nan", SIM + ["--param", "SIM_WIND_SPD=nan"], "parameter SIM_WIND_SPD = nan is out of range [0, 50] m/s"),
    ("airframe", SIM + ["--airframe", "nope"], "nope"),
    ("scenario-missing", SIM + ["--scenario", "nope"], "no such scenario (bundled: failsafe_outage"),
    ("pty-no-folder", ["sim", "--pacing", "0", "--duration", "0.05", "--truth-port", "0", "--pty", "/proc/nope/x"],
     "--pty /proc/nope/x: cannot use its folder"),
    ("scenario-divides-by-zero", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[check]]\nt = 0.5\nexpect = "alt / 0 > 1"\n')],
     "at t = 0.5 s: check 'alt / 0 > 1' cannot be evaluated: float division by zero"),
    ("scenario-raw-not-a-string", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[event]]\nt = 0.1\ndo = "raw"\ndata = 5\n')],
     "event[0].data is 5: want a non-empty string"),
    ("scenario-keys", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[event]]\nt = 0.1\ndo = "hold"\nkeys = [9]\nfor_s = 1\n')],
     "event[0].keys is [9]: want a list of motion keys 1..8"),
    ("scenario-param", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[event]]\nt = 0.1\ndo = "param"\nset = ["SIM_WIND_SPD=99"]\n')],
     "event[0].set: parameter SIM_WIND_SPD = 99 is out of range"),
    ("scenario-sim-pacing", lambda tmp: SIM + ["--scenario", scenario(tmp, '[sim]\npacing = "fast"\n')],
     "[sim]: pacing = 'fast': want a number in [0, 1000]"),
    ("scenario-sim-baud", lambda tmp: SIM + ["--scenario", scenario(tmp, '[sim]\nbaud = 1234\n')],
     "[sim] baud = 1234: want an XBee rate"),
    ("scenario-sim-vert-mode", lambda tmp: SIM + ["--scenario", scenario(tmp, '[sim]\nvert_mode = "sideways"\n')],
     "scenario bad: [sim]: vert mode 'sideways': want rate or paper (0, 1)"),
    ("scenario-sim-unknown", lambda tmp: SIM + ["--scenario", scenario(tmp, '[sim]\nwarp = 9\n')],
     "unknown [sim] settings ['warp']"),
    ("scenario-expect-syntax", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[check]]\nt = 0.5\nexpect = "alt >"\n')],
     "check[0].expect 'alt >': invalid syntax"),
    ("scenario-not-toml", lambda tmp: SIM + ["--scenario", scenario(tmp, 'this is = = not toml\n')], "not valid TOML"),
    ("scenario-a-folder", lambda tmp: SIM + ["--scenario", str(tmp)], "cannot be read"),
    ("schedule", ["fly", "--schedule", "nope", "--out", "{tmp}"], "nope"),
    # issue 26: what still ended in a traceback, or was taken in silence
    ("gs-tlog-a-folder", ["gs", "--tlog", "{tmp}"], "--tlog {tmp}: is a folder; give a file"),
    ("gs-tlog-unwritable", ["gs", "--tlog", "/proc/hexsil.tlog"], "--tlog /proc/hexsil.tlog: cannot write it"),
    ("run-headless-tlog", ["run", "--tlog", "{tmp}/x.tlog"], "a headless run has no ground station to log"),
    ("run-duration", ["run", "--duration", "5"], "unrecognized arguments: --duration 5"),
    ("dt-not-dividing-the-tick", ["sim", "--dt", "0.0007"],
     "argument --dt: 0.0007: want a physics step that divides the firmware's 2.5 ms control tick"),
    ("no-udp-and-udp-out", SIM + ["--no-udp", "--udp-out", "127.0.0.1:14999"],
     "--no-udp and --udp-out 127.0.0.1:14999: choose one"),
    ("no-pty-and-pty", SIM + ["--no-pty", "--pty", "{tmp}/xbee"], "--no-pty and --pty {tmp}/xbee: choose one"),
    ("scenario-sim-dt", lambda tmp: SIM + ["--scenario", scenario(tmp, '[sim]\ndt = 0.0031\n')],
     "[sim]: dt = 0.0031: want a physics step that divides"),
    ("scenario-expect-huge", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[check]]\nt = 0.5\nexpect = "' +
                                                                      "+".join(["alt"] * 50_000) + '"\n')],
     "199999 characters; a check takes at most 2000"),
    ("scenario-expect-deep", lambda tmp: SIM + ["--scenario", scenario(tmp, '[[check]]\nt = 0.5\nexpect = "' +
                                                                      "+".join(["t"] * 900) + ' > 0"\n')],
     "levels deep; a check takes at most 100"),
]


@pytest.mark.parametrize("argv, expect", [r[1:] for r in ROWS], ids=[r[0] for r in ROWS])
def test_bad_input_is_one_line_and_exit_2(argv, expect, tmp_path, capsys):
    argv = argv(tmp_path) if callable(argv) else [a.replace("{tmp}", str(tmp_path)) for a in argv]
    expect = expect.replace("{tmp}", str(tmp_path))
    try:
        rc = main(argv)
    except SystemExit as exc:          # argparse's own errors
        rc = exc.code
    err = capsys.readouterr().err
    assert rc == 2, err
    last = err.strip().splitlines()[-1]
    assert expect in last, err
    assert "Traceback" not in err


def test_pty_never_replaces_what_is_not_its_own_symlink(tmp_path, capsys):
    victims = {"a-file": tmp_path / "precious.txt", "a-symlink-elsewhere": tmp_path / "link"}
    victims["a-file"].write_text("keep me")
    victims["a-symlink-elsewhere"].symlink_to(victims["a-file"])
    (tmp_path / "folder").mkdir()
    victims["a-folder"] = tmp_path / "folder"
    for kind, path in victims.items():
        rc = main(SIM + ["--pty", str(path)])
        err = capsys.readouterr().err
        assert rc == 2 and f"--pty {path}: {kind.replace('-', ' ')} is there" in err, err
    assert victims["a-file"].read_text() == "keep me"
    assert os.readlink(victims["a-symlink-elsewhere"]) == str(victims["a-file"])
    assert victims["a-folder"].is_dir()


def test_a_second_sil_refuses_a_live_port_and_replaces_a_dead_one(tmp_path, capsys):
    from hexsil.sil.link.pty_port import PtyPort
    link = tmp_path / "xbee0"
    first = PtyPort(link)
    try:
        rc = main(SIM + ["--pty", str(link)])
        err = capsys.readouterr().err
        assert rc == 2 and f"--pty {link}: in use by another running SIL (pid {os.getpid()})" in err, err
        assert os.readlink(link) == first.slave_name          # the live one's symlink is untouched
    finally:
        first.close()
    assert not link.exists() and not link.is_symlink()        # it removed its own on exit
    link.symlink_to("/dev/pts/999999")                        # a SIL that died left this (lock free)
    second = PtyPort(link)
    try:
        assert os.readlink(link) == second.slave_name
    finally:
        second.close()


def test_a_reader_that_goes_away_is_not_a_traceback(tmp_path):
    """`hexsil sim --scenario ... | head`: the pipe closes early; no BrokenPipeError."""
    r = subprocess.run(f"{sys.executable} -m hexsil sim --backend inproc --scenario paper_5_1_takeoff --pacing 0 "
                       f"--no-pty --truth-port 0 | head -c 1", shell=True, cwd=TOP, capture_output=True, text=True,
                       timeout=300, executable="/bin/bash")
    assert "Traceback" not in r.stderr and "BrokenPipe" not in r.stderr, r.stderr
    assert r.stdout == "s"
