"""MAVProxy (from PyPI), headless against the SIL's pty: it sees a hexarotor, arms it, says ARMED."""
import shutil
import subprocess
import sys
import time
from pathlib import Path

from tests.support.sil_process import SilProcess


def test_mavproxy_arms_the_craft(tmp_path):
    mavproxy = Path(sys.executable).parent / "mavproxy.py"
    assert mavproxy.exists(), "MAVProxy is a test dependency (pyproject [test])"
    sil = SilProcess(tmp_path, "--backend", "process", pacing=1.0)
    mp = subprocess.Popen([sys.executable, str(mavproxy), f"--master={sil.pty}", "--baudrate", "57600", "--nodtr",
                           "--mav20", "--non-interactive", "--cmd=arm throttle"], cwd=tmp_path,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seen = []
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            line = mp.stdout.readline()
            if not line:
                break
            seen.append(line.strip())
            if line.strip() == "ARMED":
                break
    finally:
        mp.terminate()
        try:
            mp.wait(timeout=10)
        except subprocess.TimeoutExpired:
            mp.kill()
        status, out = sil.stop()
    assert "Detected vehicle 1:1 on link 0" in seen, seen
    assert "ARMED" in seen, seen
    assert status == 0, out
