"""The ground station's radio link reads the port a pass at a time (all that has arrived, parsed at
once): over a real pty, a frame split across passes, garbage, a bad checksum and a sequence gap
give what mavutil's own message-by-message reading gives."""
import os
import time

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.link import RadioLink
from hexsil.protocol.generated import hexsil_mavlink as mavlink


def wait_until(cond, timeout: float = 10.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.005)
    return cond()


def test_split_frames_garbage_and_gaps_are_read_as_mavutil_would(tmp_path):
    master, slave = os.openpty()
    craft = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)

    def attitude(roll: float) -> bytes:
        frame = mavlink.MAVLink_attitude_message(0, roll, 0.0, 0.0, 0.0, 0.0, 0.0).pack(craft)
        craft.seq = (craft.seq + 1) % 256          # (as MAVLink.send counts; pack alone does not)
        return frame

    link = RadioLink(GsConfig(port=os.ttyname(slave), tlog=tmp_path / "t.tlog", truth_port=None))
    link.start()
    try:
        assert wait_until(lambda: link.snapshot().connected)
        # a burst of 40 in one write, then a frame whose second half comes in a later pass
        os.write(master, b"".join(attitude(0.01 * i) for i in range(40)))
        first, split = attitude(0.41), attitude(0.5)
        os.write(master, first + split[:7])
        assert wait_until(lambda: abs(link.snapshot().roll - 0.41) < 1e-6)   # that pass took the half too
        os.write(master, split[7:])
        assert wait_until(lambda: abs(link.snapshot().roll - 0.5) < 1e-6)
        # garbage, a frame with a broken checksum, then a gap of 3 in the sequence
        bad = bytearray(attitude(0.6))
        bad[-1] ^= 0xFF
        os.write(master, b"\x00\x13garbage!" + bytes(bad))
        for _ in range(3):
            attitude(0.0)                     # packed, never sent: the sequence skips them
        os.write(master, attitude(0.7))
        assert wait_until(lambda: abs(link.snapshot().roll - 0.7) < 1e-6)
        conn = link.connection
        assert conn.mav_count == 43                                  # 40 + 0.41 + 0.5 + 0.7
        assert conn.mav_loss == 1 + 3                                # the broken frame and the 3 skipped
        assert link.snapshot().rx_errors >= 1
        assert link.snapshot().roll == 0.699999988079071             # float32 on the wire
        assert conn.sysid_state[1].messages["ATTITUDE"].roll == link.snapshot().roll   # mavutil's own
    finally:
        link.stop()
        os.close(master)
        os.close(slave)
    # every message heard is in the log, after what the link itself sent
    from pymavlink import mavutil
    log = mavutil.mavlink_connection(str(tmp_path / "t.tlog"), dialect="hexsil")
    heard = []
    while (m := log.recv_match(type="ATTITUDE")) is not None:
        heard.append(round(m.roll, 4))
    assert heard == [round(0.01 * i, 4) for i in range(40)] + [0.41, 0.5, 0.7]
