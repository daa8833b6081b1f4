"""A firmware that dies, hangs or breaks protocol is reported with its exit status and last
output; the SIL never hangs."""
import os
import signal
import subprocess
import sys
import time

import pytest

from hexsil.sil.backends import process as L
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.runner import Sim, SimConfig


def test_a_killed_firmware_is_reported_with_its_status():
    g = ScriptedGcs()
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="process"), g) as sim:
        sim.run(1.0)
        os.kill(sim.fw.proc.pid, signal.SIGKILL)
        with pytest.raises(L.FirmwareError, match=r"firmware process died \(exit status -9\)"):
            sim.run(1.0)


def test_a_hung_firmware_is_reported_not_waited_for(host_binary):
    fw = L.FirmwareProcess(host_binary, timeout_s=1.0)
    fw.step(1000, [512, 512, 409])
    os.kill(fw.proc.pid, signal.SIGSTOP)
    t0 = time.monotonic()
    with pytest.raises(L.FirmwareError, match="firmware hung: no reply within 1 s"):
        fw.step(2000, [512, 512, 409])
    assert time.monotonic() - t0 < 5
    fw.close()


def test_a_firmware_that_talks_garbage_is_reported(tmp_path):
    fake = tmp_path / "fake-fw"
    fake.write_text(f"#!{sys.executable}\nimport sys\nsys.stdin.buffer.read(38)\n"
                    "sys.stderr.write('fake firmware: about to misbehave\\n')\n"
                    "sys.stdout.buffer.write(b'NOT A LOCKSTEP FRAME AT ALL, SORRY!!!!!!!!!' * 2)\nsys.stdout.flush()\n")
    fake.chmod(0o755)
    with pytest.raises(L.FirmwareError) as exc:
        L.FirmwareProcess(fake, transport="pipe")
    assert "broke protocol" in str(exc.value)
    assert "about to misbehave" in str(exc.value)


def _raw(host_binary, frames: bytes) -> subprocess.CompletedProcess:
    return subprocess.run([str(host_binary)], input=frames, capture_output=True, timeout=10)


def test_version_mismatch_and_lost_frames_exit_with_documented_status(host_binary):
    bad_version = bytearray(L.encode_request(L.HELLO, 0, 0, [0] * 8))
    bad_version[4:6] = (L.VERSION - 1).to_bytes(2, "little")          # the version before this one
    r = _raw(host_binary, bad_version)
    assert r.returncode == L.EXIT_VERSION
    assert b"version mismatch" in r.stderr
    hello = L.encode_request(L.HELLO, 0, 0, [0] * 8, b"baud=57600 frame=x")
    r = _raw(host_binary, hello + L.encode_request(L.STEP, 2, 1000, [512, 512, 409]))   # seq 1 went missing
    assert r.returncode == L.EXIT_SEQUENCE
    assert b"frame lost or repeated" in r.stderr
    reply = r.stdout[L.REPLY.size:]              # after the HELLO_ACK comes an ERROR reply
    assert L.REPLY.unpack_from(reply)[2] == L.ERROR
    r = _raw(host_binary, hello + L.encode_request(L.STEP, 1, 5000, [0] * 8) + L.encode_request(L.STEP, 2, 4000, [0] * 8))
    assert r.returncode == L.EXIT_SEQUENCE and b"time went back" in r.stderr
    r = _raw(host_binary, hello + L.encode_request(L.BYE, 1, 0, [0] * 8))
    assert r.returncode == 0
