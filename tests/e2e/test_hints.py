"""The hints hexsil prints work when pasted as they are (issue 26: `hexsil sim` said "fly it with:
hexsil gs --port ...", but a person who ran `./dev run` has no `hexsil` on their PATH)."""
from __future__ import annotations

import os
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from hexsil import defaults
from tests.support.pipes import LineReader
from tests.support.sil_process import end_process, free_udp_port

pytestmark = pytest.mark.e2e
TOP = Path(__file__).resolve().parents[2]
VENV_BIN = str(Path(sys.executable).parent)


def _path_without_venv() -> str:
    return os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep)
                           if p and Path(p).resolve() != Path(VENV_BIN).resolve())


def _command_in(cwd: Path, path: str) -> str:
    r = subprocess.run([sys.executable, "-c", "from hexsil import defaults; print(defaults.hexsil_command())"],
                       cwd=cwd, env={**os.environ, "PATH": path}, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def test_the_command_is_the_one_that_works_from_where_you_stand(tmp_path):
    bare = _path_without_venv()
    assert _command_in(TOP, bare) == "./dev hexsil"                     # a ./dev run user, at the checkout
    assert _command_in(tmp_path, bare) == f"{TOP / 'dev'} hexsil"         # ...and elsewhere
    assert _command_in(tmp_path, VENV_BIN + os.pathsep + bare) == "hexsil"   # an activated venv
    for cwd in (TOP, tmp_path):
        r = subprocess.run(shlex.split(_command_in(cwd, bare)) + ["--version"], cwd=cwd,
                           env={**os.environ, "PATH": bare}, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0 and r.stdout.startswith("hexsil "), r.stdout + r.stderr


def test_the_fly_it_with_line_pasted_connects_a_ground_station(tmp_path):
    """`hexsil sim` as a ./dev run user starts it (no hexsil on the PATH); its "fly it with:" line,
    pasted into a shell in the same place, starts a ground station on that pty."""
    env = {**os.environ, "PATH": _path_without_venv()}
    pty = tmp_path / "xbee"
    sim = subprocess.Popen([str(Path(VENV_BIN) / "hexsil"), "sim", "--backend", "inproc", "--pty", str(pty),
                            "--no-udp", "--truth-port", str(free_udp_port())], cwd=TOP, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    gs = None
    try:
        out = LineReader(sim.stdout, "hexsil sim")
        hint = out.wait_for(lambda l: l.startswith("fly it with: "), 120, "the 'fly it with:' line")
        assert hint is not None, out.text()
        pasted = hint.removeprefix("fly it with: ").split("   (Ctrl-C")[0]
        assert pasted.startswith("./dev hexsil gs --port " + str(pty)), pasted
        gs = subprocess.Popen(["bash", "-c", pasted + f" --tlog {tmp_path / 'gs.tlog'} --truth-port 0"], cwd=TOP,
                              env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        said = LineReader(gs.stdout, "the pasted ground station")
        line = said.wait_for(lambda l: "no terminal, so no user interface; logging" in l, 300,
                             "the pasted command's ground station to start")
        assert line is not None and str(pty) in line, said.text()
        assert gs.poll() is None, said.text()
    finally:
        if gs is not None:
            end_process(gs)
        end_process(sim)
