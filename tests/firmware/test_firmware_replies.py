"""Every reply from the firmware is validated (time, wake time, sizes, pulse range) on every
path: the pipe and shared-memory transports, the in-process library and the compiled loop. A bad
reply stops the run as "broke protocol", naming the field; it is never trusted."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from hexsil.protocol.generated import lockstep_layout as LAYOUT
from hexsil.sil.backends import process as L
from hexsil.sil.backends.reply_check import MAX_PULSE_HALFUS, MAX_WAKE_AHEAD_US, check_reply
from hexsil.sil.runner import Sim, SimConfig

FAKE = textwrap.dedent("""\
    #!{python}
    # A firmware that answers HELLO properly, then breaks one field of its STEP replies.
    import struct, sys
    REQ, REPLY = struct.Struct("{req}"), struct.Struct("{rep}")
    bad = sys.argv[1]
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    while True:
        head = inp.read(REQ.size)
        if len(head) < REQ.size:
            sys.exit(0)
        magic, ver, kind, seq, t, *rest = REQ.unpack(head)
        inp.read(rest[-1])
        if kind == 3:
            sys.exit(0)
        wake, pulses, t_echo = t + 2500, [1880] * 6, t
        if kind == 2 and bad == "wake50": wake = 2 ** 50
        if kind == 2 and bad == "wake62": wake = 2 ** 62
        if kind == 2 and bad == "wake-past": wake = t
        if kind == 2 and bad == "pulse": pulses[3] = 9000
        if kind == 2 and bad == "time": t_echo = t + 1
        out.write(REPLY.pack(magic, ver, 0x81 if kind == 1 else 0x82, seq, t_echo, wake, *pulses, *[0] * {cfg}, 0))
        out.flush()
    """)

CASES = {
    "wake50": f"wake_us = {2 ** 50} at time_us = 1000; want (1000, {1000 + MAX_WAKE_AHEAD_US}]",
    "wake62": f"wake_us = {2 ** 62} at time_us = 1000",
    "wake-past": "wake_us = 1000 at time_us = 1000",
    "pulse": f"pulse_halfus[3] = 9000; want 0..{MAX_PULSE_HALFUS}",
    "time": "time_us = 1001; want 1000, the request's",
}


@pytest.mark.parametrize("bad", CASES)
def test_a_bad_reply_over_the_pipe_is_broke_protocol_naming_the_field(bad, tmp_path):
    fake = tmp_path / "fake-fw"
    fake.write_text("#!/bin/sh\nexec " + sys.executable + " " + str(tmp_path / "fake.py") + " " + bad + "\n")
    (tmp_path / "fake.py").write_text(FAKE.format(python=sys.executable, req=LAYOUT.REQ_FORMAT, rep=LAYOUT.REPLY_FORMAT,
                                                  cfg=LAYOUT.PART_CFG_BYTES))
    fake.chmod(0o755)
    fw = L.FirmwareProcess(fake, transport="pipe")
    with pytest.raises(L.FirmwareError) as exc:
        fw.step(1000, [512, 512, 409])
    fw.close()
    assert "firmware broke protocol: " + CASES[bad] in str(exc.value)


def test_the_checker_accepts_what_the_firmware_really_sends():
    assert check_reply(1000, 3500, [1880] * 6, 0, 1024) is None
    assert check_reply(1000, 1000 + MAX_WAKE_AHEAD_US, [0] * 6, 1024, 1024) is None
    assert "n_tx = 1025; want 0..1024" in check_reply(1000, 3500, [1880] * 6, 1025, 1024)
    assert "wake_us" in check_reply(2 ** 63, 2 ** 64 - 2, [0] * 6, 0, 1024)   # 64-bit times are fine


FAKE_LIB = r"""
#include <stdint.h>
/* An in-process "firmware" with fw_step's signature whose 200th reply wakes at 2^50. */
static uint64_t calls;
const char *fw_start(const uint8_t *hello, uint16_t n) { (void)hello; (void)n; calls = 0; return 0; }
uint64_t fw_step(uint64_t t, const uint8_t *sense, const uint8_t *rx, uint16_t n_rx, uint8_t *out,
                 uint8_t *tx, uint16_t tx_max, uint16_t *n_tx)
{
    (void)sense; (void)rx; (void)n_rx; (void)tx; (void)tx_max;
    for (int i = 0; i < 6; i++) { out[2 * i] = 1880 & 0xFF; out[2 * i + 1] = 1880 >> 8; } /* the out block's pulses */
    *n_tx = 0;
    return ++calls == 200 ? (1ULL << 50) : t + 2500;
}
"""


def test_the_compiled_loop_stops_on_a_bad_reply(tmp_path, monkeypatch):
    src, lib = tmp_path / "fake.c", tmp_path / "libfake.so"
    src.write_text(FAKE_LIB)
    subprocess.run(["gcc", "-shared", "-fPIC", "-O1", "-o", str(lib), str(src)], check=True)
    import hexsil.sil.backends as B
    monkeypatch.setattr(B, "build_inproc", lambda board="paper": lib)   # open_backend opens this library (by its path)
    with Sim(SimConfig.of(backend="inproc")) as sim:
        assert sim._fast is not None                      # the compiled loop is the one under test
        with pytest.raises(L.FirmwareError, match=rf"firmware broke protocol: wake_us = {2 ** 50} at time_us = "):
            sim.run(5.0)
        assert sim.exchanges == 199 and sim.t_ns < 1e9    # stopped at the bad reply, not after it
