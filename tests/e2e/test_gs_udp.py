"""The ground station through pymavlink over the SIL's UDP endpoint (`hexsil gs --port
udpin:...`), and its .tlog read by pymavlink's own mavlogdump with the project's dialect."""
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from tests.support.pipes import LineReader
from tests.support.sil_process import HEXSIL, PAPER_FREE, SilProcess, end_process, free_udp_port

FIRST_CONTACT_S = 90.0           # the SIL's first telemetry may wait for numba to compile (a fresh cache)
MAVLOGDUMP = Path(sys.executable).parent / "mavlogdump.py"


def wait_for(cond, timeout: float, step: float = 0.05) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(step)
    return cond()


@pytest.fixture
def sil_udp(tmp_path):
    port = free_udp_port()
    # the ideal world: a short climb on the paper's board stays upright (docs/firmware.md)
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--world", "ideal", "--udp-out", f"127.0.0.1:{port}",
                     pacing=2.0, listen_truth=False)
    yield sil, port
    status, out = sil.stop()
    assert status == 0, out


def test_the_ground_station_flies_over_udpin_and_its_tlog_reads_with_the_dialect(sil_udp, tmp_path):
    sil, port = sil_udp
    tlog = tmp_path / "udp.tlog"
    link = RadioLink(GsConfig(port=f"udpin:127.0.0.1:{port}", truth_port=sil.truth_port, tlog=tlog))
    link.start()
    try:
        assert wait_for(lambda: not link.snapshot().link_lost and link.snapshot().phase is not None,
                        FIRST_CONTACT_S), link.snapshot()
        s = link.snapshot()
        assert s.connected and s.phase == 0 and not s.armed
        link.arm(True)                                                     # 9: unlock, over UDP
        assert wait_for(lambda: link.snapshot().phase == 2, 30), link.snapshot()      # ESC start, standby
        assert link.snapshot().last_ack == "COMMAND_ACK 400: ACCEPTED"

        def climbing() -> bool:                                            # 7 held: ascend
            if not link.active_keys():
                link.press(7)
            return (link.snapshot().altitude or 0.0) > 1.0

        assert wait_for(climbing, 30), link.snapshot()
        s = link.snapshot()
        assert s.phase in (3, 4) and min(s.rpm) > 4000
        assert s.quality == pytest.approx(100.0)                          # mavutil's count: nothing lost
        conn = link.connection
        assert conn.mav_count > 50 and conn.mav_loss == 0
        assert s.packets_per_s > 10
    finally:
        link.stop()
    records = link.tlog.records
    assert records > conn.mav_count           # what came, and what went
    # pymavlink's mavlogdump, as a user runs it: the project's messages by name, with their fields
    dump = subprocess.run([sys.executable, str(MAVLOGDUMP), "--dialect", "hexsil", "--types",
                           "HEXSIL_STATE,HEXSIL_ROTORS,COMMAND_LONG,COMMAND_ACK", str(tlog)],
                          capture_output=True, text=True, timeout=120)
    assert dump.returncode == 0, dump.stderr
    lines = dump.stdout.splitlines()
    states = [x for x in lines if "HEXSIL_STATE {" in x]
    rotors = [x for x in lines if "HEXSIL_ROTORS {" in x]
    assert len(states) > 5 and len(rotors) > 5, dump.stdout[-2000:]
    phases = {int(m) for x in states for m in re.findall(r"\bphase : (\d+)", x)}
    assert {0, 2} <= phases and phases & {3, 4}                        # locked, standby, and took off
    assert max(int(v) for x in rotors for v in re.findall(r"rpm_cmd : \[([0-9]+)", x)) > 4000
    assert sum("COMMAND_LONG {" in x and "command : 400" in x for x in lines) == 1     # what the station sent
    assert sum("COMMAND_ACK {" in x and "command : 400" in x and "result : 0" in x for x in lines) == 1
    assert not [x for x in lines if "UNKNOWN" in x]
    # without the dialect the same log has none of them: the dialect is what decodes them
    plain = subprocess.run([sys.executable, str(MAVLOGDUMP), "--types", "HEXSIL_STATE", str(tlog)],
                           capture_output=True, text=True, timeout=120)
    assert "HEXSIL_STATE {" not in plain.stdout


def test_hexsil_gs_headless_on_udpin_connects_and_a_dead_port_is_retried(sil_udp, tmp_path):
    sil, port = sil_udp
    gs = subprocess.Popen(HEXSIL + ["gs", "--port", f"udpin:0.0.0.0:{port}", "--truth-port", "0",
                                    "--tlog", str(tmp_path / "h.tlog")],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          cwd=Path(__file__).resolve().parents[2])
    said = LineReader(gs.stdout, "hexsil gs")       # a status line a second, from the station itself
    try:
        said.wait_for(lambda line: "connected (quality" in line, FIRST_CONTACT_S, "a 'connected (quality' line")
    finally:
        gs.send_signal(signal.SIGINT)
        try:
            out = gs.communicate(timeout=20)[0]
        except subprocess.TimeoutExpired:
            end_process(gs)
            out = "\n[test: hexsil gs still running 20 s after SIGINT]\n"
    lines = said.seen
    assert any("connected (quality 100.0 %)" in x for x in lines), said.text() + out
    assert gs.returncode == 0
    # a port nobody serves: a clear reason, retried, never fatal
    r = subprocess.run(HEXSIL + ["gs", "--port", str(tmp_path / "gone"), "--truth-port", "0", "--duration", "1.5",
                                 "--tlog", str(tmp_path / "g.tlog")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0
    assert f"logging {tmp_path / 'gone'} to" in r.stdout
    assert r.stdout.count("link lost (No such file or directory; retrying)") >= 1, r.stdout


def test_bootstrap_put_the_dialect_where_pymavlink_looks():
    """tools/bootstrap runs tools/install_dialect.py: pymavlink.dialects.v20.hexsil is the
    generated module itself (nothing copied, so it never goes stale)."""
    r = subprocess.run([sys.executable, "tools/install_dialect.py", "--check"], capture_output=True, text=True,
                       cwd=Path(__file__).resolve().parents[2])
    assert r.returncode == 0, r.stdout + " (run tools/bootstrap)"
    code = ("import pymavlink.dialects.v20.hexsil as d; from hexsil.protocol.generated import hexsil_mavlink as g; "
            "print(d is g, d.MAVLINK_MSG_ID_HEXSIL_STATE)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env={**os.environ,
                         "MAVLINK20": "1"})
    assert out.stdout.split()[0] == "True", out.stderr


def test_an_api_mode_dongle_with_udp_beside_it(tmp_path):
    """--ground-api 2: the station on the pty speaks API frames through ApiModeSerial, while a
    UDP peer gets plain MAVLink (the 0x90 payloads) and its uplink goes in 0x10 frames."""
    from hexsil.protocol import keys as K
    from pymavlink import mavutil
    port = free_udp_port()
    udp = mavutil.mavlink_connection(f"udpin:127.0.0.1:{port}", dialect="hexsil", source_system=255,
                                     source_component=190)
    sil = SilProcess(tmp_path, *PAPER_FREE, "--backend", "process", "--ground-api", "2", "--udp-out", f"127.0.0.1:{port}",
                     pacing=2.0, listen_truth=False)
    link = RadioLink(GsConfig(port=str(sil.pty), api_mode=2, truth_port=sil.truth_port, tlog=tmp_path / "api.tlog"))
    link.start()
    heard = []

    def udp_heard(kind, cond=lambda m: True) -> bool:
        while (m := udp.recv_match(blocking=False)) is not None:
            heard.append(m)
        return any(m.get_type() == kind and cond(m) for m in heard)

    try:
        assert wait_for(lambda: not link.snapshot().link_lost and link.snapshot().phase is not None,
                        FIRST_CONTACT_S), link.snapshot()
        assert wait_for(lambda: udp_heard("HEARTBEAT", lambda m: m.type == 13), 30)
        udp.mav.send(K.arm_command(True))                 # from UDP, wrapped in 0x10 frames by the dongle
        assert wait_for(lambda: link.snapshot().armed, 30), link.snapshot()
        assert wait_for(lambda: link.snapshot().last_ack == "COMMAND_ACK 400: ACCEPTED", 30), link.snapshot()
        assert link.snapshot().commands[-1] == "COMMAND_ACK 400: ACCEPTED"  # the answer reaches the pty too
        link.arm(False)                                   # from the API-mode station
        assert wait_for(lambda: udp_heard("COMMAND_ACK", lambda m: m.command == 400)
                        and not link.snapshot().armed, 30)
        assert udp_heard("HEARTBEAT", lambda m: not m.base_mode & 128)
        s = link.snapshot()
        assert s.quality == pytest.approx(100.0) and s.rx_errors == 0
        assert not [m for m in heard if m.get_type() == "BAD_DATA"]
    finally:
        link.stop()
        udp.close()
        status, out = sil.stop()
    assert status == 0, out
