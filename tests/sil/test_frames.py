"""The frame splitters the ground-side dongle merges its hosts with (sil/link/frames.py): every
byte passed on unchanged and in order, cut only at frame boundaries."""
import random

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol import xbee_api
from hexsil.protocol.gcs import gcs_heartbeat
from hexsil.protocol.mav import Encoder
from hexsil.sil.link.frames import ApiSplitter, MavSplitter


def frames(n: int, seed: int = 1) -> list[bytes]:
    rng = random.Random(seed)
    enc = Encoder()
    pool = [gcs_heartbeat(), K.arm_command(True), K.manual_control({5}), K.manual_control({7, 2})]
    return [enc.pack(rng.choice(pool)) for _ in range(n)]


def feed_in_pieces(splitter, data: bytes, seed: int) -> list[bytes]:
    rng = random.Random(seed)
    out, i = [], 0
    while i < len(data):
        k = rng.randint(1, 40)
        out += splitter.feed(data[i:i + k])
        i += k
    return out + splitter.flush()


@pytest.mark.parametrize("seed", range(5))
def test_mavlink_frames_come_out_whole_and_every_byte_in_order(seed):
    fs = frames(60, seed)
    data = b"".join(fs)
    s = MavSplitter()
    out = feed_in_pieces(s, data, seed)
    assert b"".join(out) == data
    assert out == fs                             # one chunk per frame, none cut
    assert s.frames == 60 and s.garbage == 0


def test_garbage_passes_through_and_a_false_start_resynchronises():
    fs = frames(4)
    # a stray 0xFD whose "length" would swallow the next frames: its CRC fails, so it is garbage
    junk = bytes([0x00, 0xFD, 0x20, 0x00, 0x00, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x55])
    data = fs[0] + junk + fs[1] + fs[2] + b"\xfe\x05" + fs[3]
    s = MavSplitter()
    out = feed_in_pieces(s, data, 3)
    assert b"".join(out) == data
    for f in fs:
        assert f in out                          # every real frame still whole
    assert s.frames == 4 and s.garbage == len(junk) + 2


def test_a_message_the_dialect_does_not_know_is_cut_by_its_length():
    # MAVLink 2 FILE_TRANSFER_PROTOCOL (110), as MAVProxy sends it: not in the hexsil dialect
    payload = bytes(range(20))
    unknown = bytes([0xFD, len(payload), 0, 0, 9, 255, 190]) + (110).to_bytes(3, "little") + payload + b"\x12\x34"
    fs = frames(2)
    s = MavSplitter()
    out = s.feed(fs[0] + unknown + fs[1])
    assert out == [fs[0], unknown, fs[1]]


def test_an_unfinished_frame_is_held_until_flushed():
    f = frames(1)[0]
    s = MavSplitter()
    assert s.feed(f[:10]) == [] and s.pending == 10
    assert s.flush() == [f[:10]] and s.pending == 0 and s.garbage == 10


@pytest.mark.parametrize("mode", [1, 2])
def test_api_frames_come_out_whole_escaped_as_they_came(mode):
    fs = [xbee_api.tx_request(f, mode) for f in frames(30, mode)]
    fs.append(xbee_api.tx_request(bytes([0x7E, 0x7D, 0x11, 0x13]) * 5, mode))   # every escaped byte
    data = b"\x55\x66" + b"".join(fs)
    s = ApiSplitter(mode)
    out = feed_in_pieces(s, data, mode)
    assert b"".join(out) == data
    assert out[0] == b"\x55\x66" and out[1:] == fs
    assert s.frames == len(fs)
    parser = xbee_api.ApiParser(mode)                # the radio still reads every one
    assert len(parser.feed(b"".join(out))) == len(fs) and parser.bad_frames == 0


def test_api_mode_2_frame_cut_short_by_a_new_start_is_garbage():
    a, b = (xbee_api.tx_request(f, 2) for f in frames(2))
    s = ApiSplitter(2)
    out = s.feed(a[:9] + b)
    assert out == [a[:9], b] and s.garbage == 9
