"""MAVProxy (from PyPI), headless against the SIL's pty: it sees a hexarotor, arms it, says ARMED."""
import shutil
import subprocess
import sys
import time
from pathlib import Path

from hexsil.protocol import params as P
from tests.support.pipes import LineReader
from tests.support.sil_process import PAPER_FREE, SilProcess, end_process

TOP = Path(__file__).resolve().parents[2]


def test_mavproxy_arms_the_craft(tmp_path):
    mavproxy = Path(sys.executable).parent / "mavproxy.py"
    assert mavproxy.exists(), "MAVProxy is a test dependency (pyproject [test])"
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", pacing=1.0)
    mp = subprocess.Popen([sys.executable, "-u", str(mavproxy), f"--master={sil.pty}", "--baudrate", "57600", "--nodtr",
                           "--mav20", "--non-interactive", "--cmd=arm throttle"], cwd=tmp_path,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out_mp = LineReader(mp.stdout, "MAVProxy")
    try:
        out_mp.wait_for(lambda line: line.strip() == "ARMED", 60, "'ARMED' (it detects the craft, then arms it)")
    finally:
        end_process(mp)
        status, out = sil.stop()
    seen = [line.strip() for line in out_mp.seen]
    assert "Detected vehicle 1:1 on link 0" in seen, seen
    assert "ARMED" in seen, seen
    assert status == 0, out


class MavProxy:
    """MAVProxy at its prompt (stdin a pipe), its output read line by line on a thread."""

    def __init__(self, tmp_path, master: str) -> None:
        import queue
        import threading
        mavproxy = Path(sys.executable).parent / "mavproxy.py"
        self.proc = subprocess.Popen([sys.executable, "-u", str(mavproxy), f"--master={master}", "--baudrate", "57600",
                                      "--nodtr", "--mav20"], cwd=tmp_path, stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines: "queue.Queue[str]" = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            self.lines.put(line.rstrip())

    def send(self, command: str) -> None:
        self.proc.stdin.write(command + "\n")
        self.proc.stdin.flush()

    def expect(self, pattern: str, timeout_s: float = 60.0) -> "re.Match":
        """Wait for a line matching pattern (a condition, with a generous limit for a busy machine)."""
        import queue
        import re
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                line = self.lines.get(timeout=0.2)
            except queue.Empty:
                continue
            self.seen.append(line)
            m = re.search(pattern, line)
            if m:
                return m
        raise AssertionError(f"no line matching {pattern!r} in {timeout_s} s; MAVProxy said: {self.seen[-40:]}")

    def until(self, command: str, pattern: str, timeout_s: float = 60.0) -> "re.Match":
        """Send command every second until a line matches pattern (MAVProxy's cache updates when
        the craft's PARAM_VALUE comes)."""
        deadline = time.monotonic() + timeout_s
        while True:
            self.send(command)
            try:
                return self.expect(pattern, 1.0)
            except AssertionError:
                if time.monotonic() > deadline:
                    raise

    def heard(self, pattern: str, timeout_s: float = 60.0) -> int:
        """The index in `seen` of the first line matching pattern, said already or waited for."""
        import re
        for i, line in enumerate(self.seen):
            if re.search(pattern, line):
                return i
        self.expect(pattern, timeout_s)
        return len(self.seen) - 1

    def close(self) -> None:
        self.proc.kill()
        self.proc.wait(timeout=10)


def test_mavproxy_fetches_sets_and_shows_parameters_and_flies_with_rc(tmp_path):
    """param fetch / show / set (and a refused set), the mode by its ArduCopter name, STATUSTEXT
    as "AP:" lines, and `rc 3 1900` (RC_CHANNELS_OVERRIDE) taking off and climbing (ideal world)."""
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", pacing=1.0)
    mp = MavProxy(tmp_path, str(sil.pty))
    try:
        mp.expect(r"Detected vehicle 1:1 on link 0")
        mp.expect(r"Mode ALT_HOLD")                                    # vert_mode rate: ArduCopter's 2
        mp.send("param fetch")
        mp.expect(rf"Received {len(P.PARAMS)} parameters")
        mp.send("param show FS_GCS_TIMEOUT")
        mp.expect(r"FS_GCS_TIMEOUT\s+5\.0\b")
        mp.send("param set FS_GCS_TIMEOUT 7")
        mp.until("param show FS_GCS_TIMEOUT", r"FS_GCS_TIMEOUT\s+7\.0\b")
        mp.send("param set ANGLE_MAX 9000")                            # out of its range: refused
        mp.expect(r"AP: Out of range: ANGLE_MAX")
        mp.until("param show ANGLE_MAX", r"ANGLE_MAX\s+1000\.0\b")
        # the metadata (tools/generate.py: ArduPilot's apm.pdef.xml layout), and the reset to defaults
        mp.send(f"param set_xml_filepath {TOP / 'protocol' / 'generated' / 'hexsil.pdef.xml'}")
        mp.send("param help FS_GCS_ENABLE")
        mp.expect(r"5 : Enabled: always land")
        mp.send("param show HX_RAT_RLL_BW")
        mp.expect(r"HX_RAT_RLL_BW\s+7\.(2\b|19999)")                     # float32 7.2, as MAVProxy prints it
        mp.send("long PREFLIGHT_STORAGE 2")
        mp.expect(r"Got COMMAND_ACK: PREFLIGHT_STORAGE: ACCEPTED")
        mp.until("param show FS_GCS_TIMEOUT", r"FS_GCS_TIMEOUT\s+5\.0\b")
        assert not any("fence breach" in line for line in mp.seen)    # SYS_STATUS: no fence, none breached
        mp.send("arm throttle")
        mp.expect(r"^ARMED")
        mp.expect(r"AP: Calibrated: standby")
        # the unlock's two answers (docs/firmware.md, the answer to an unlock): taken at once, then
        # the level calibration's outcome; MAVProxy prints both, and ARMED from the heartbeat
        waiting = mp.heard(r"Got COMMAND_ACK: COMPONENT_ARM_DISARM: IN_PROGRESS")
        done = mp.heard(r"Got COMMAND_ACK: COMPONENT_ARM_DISARM: ACCEPTED")
        assert waiting < done, mp.seen[-40:]
        mp.send("rc 3 1900")                                           # throttle up: key 7 held
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            t = sil.poll_truth()
            if t is not None and -t.z > 2.0:                           # NED: 2 m up
                break
            time.sleep(0.1)
        assert t is not None and -t.z > 2.0, t
        mp.send("rc 3 1500")                                           # centred: the height holds
    finally:
        mp.close()
        status, out = sil.stop()
    assert status == 0, out


def test_mavproxy_sees_the_gps_fix_the_home_and_the_position_of_the_gyro_board(tmp_path):
    """The gyro board's u-blox, brought up by its driver (ideal world: a hot start), in MAVProxy's
    own decoding: GPS_RAW_INT with a 3D fix, ten satellites, at home (ArduPilot's CMAC, the default);
    HOME_POSITION there, and GLOBAL_POSITION_INT."""
    sil = SilProcess(tmp_path, "--backend", "process", "--board", "gyro", "--world", "ideal", pacing=1.0,
                     listen_truth=False)
    mp = MavProxy(tmp_path, str(sil.pty))
    try:
        m = mp.until("status GPS_RAW_INT", r"GPS_RAW_INT \{.*fix_type : 3, lat : (-?\d+), lon : (-?\d+),.*"
                     r"satellites_visible : (\d+)", 60.0)
        lat, lon, sats = (int(v) for v in m.groups())
        assert abs(lat + 353632610) <= 2 and abs(lon - 1491652300) <= 2 and sats == 10
        # the home and the position the map draws from
        m = mp.until("status HOME_POSITION", r"HOME_POSITION \{latitude : (-?\d+), longitude : (-?\d+)", 30.0)
        assert abs(int(m.group(1)) + 353632610) <= 2 and abs(int(m.group(2)) - 1491652300) <= 2
        mp.until("status GLOBAL_POSITION_INT", r"GLOBAL_POSITION_INT \{.*lat : -35363261\d, lon : 149165230\d", 30.0)
    finally:
        mp.close()
        status, out = sil.stop()
    assert status == 0, out
