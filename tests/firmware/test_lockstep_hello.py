"""HELLO's payload (hal/sim/lockstep_hello.c), parsed once for the lockstep process, the emulated
board and the in-process library: every key's value in range, a bad one refused with a reason
(never a crash, never a silently different board), unknown keys ignored; and the same over the
real lockstep process, whose refusal is an ERROR reply and exit status 2."""
import ctypes
import random
import subprocess
from pathlib import Path

import pytest

from hexsil.sil.backends import process as L

FW = Path(__file__).resolve().parents[2] / "firmware"


class Hello(ctypes.Structure):
    """lockstep_hello_t (hal/sim/lockstep_hello.h), field for field."""
    _fields_ = [("baud", ctypes.c_uint32), ("frame_mode", ctypes.c_uint8), ("vert_mode", ctypes.c_uint8),
                ("board_id", ctypes.c_uint8), ("params", ctypes.c_uint8 * 256), ("params_n", ctypes.c_uint16),
                ("prom", ctypes.c_uint16 * 8), ("prom_given", ctypes.c_uint8)]


@pytest.fixture(scope="module")
def parse():
    subprocess.run(["make", "-s", "-C", str(FW), "partslib"], check=True)
    lib = ctypes.CDLL(str(FW / "build" / "lib" / "libhexsil_parts.so"))
    fn = lib.lockstep_hello_parse
    fn.argtypes = [ctypes.POINTER(Hello), ctypes.c_char_p, ctypes.c_uint16]
    fn.restype = ctypes.c_char_p

    def run(text: bytes):
        h = Hello()
        why = fn(ctypes.byref(h), text, len(text))
        return h, (why.decode() if why else None)
    return run


def test_a_full_hello(parse):
    prom = [0x0000, 40127, 36924, 23317, 23282, 33464, 28312, 0x0D0B]
    h, why = parse(b"baud=9600 frame=plus vert=paper board=1 prom=" + "".join(f"{w:04x}" for w in prom).encode()
                   + b" params=4850ff00 newkey=ignored")
    assert why is None
    assert (h.baud, h.frame_mode, h.vert_mode, h.board_id) == (9600, 1, 1, 1)
    assert list(h.prom) == prom and h.prom_given == 1
    assert list(h.params[:h.params_n]) == [0x48, 0x50, 0xFF, 0x00]


def test_the_defaults_say_the_papers_board(parse):
    h, why = parse(b"baud=57600 frame=x vert=rate")
    assert why is None and h.board_id == 0 and h.prom_given == 0 and h.params_n == 0


@pytest.mark.parametrize("bad, said", [
    (b"board=4", "board= wants a board id 0..3"), (b"board=gyro", "board= wants a board id 0..3"),
    (b"board=", "board= wants a board id 0..3"), (b"board=-1", "board= wants a board id 0..3"),
    (b"board=3", "board= names no board"),
    (b"prom=0000", "prom= wants"), (b"prom=" + b"g" * 32, "prom= wants"), (b"prom=" + b"0" * 33, "prom= wants"),
    (b"params=abc", "params= wants"), (b"params=zz", "params= wants hex digits"),
    (b"params=" + b"00" * 257, "params= wants up to 256 bytes"), (b"baud=100", "baud out of range"),
])
def test_a_bad_value_is_refused_with_its_reason(parse, bad, said):
    _, why = parse(b"baud=57600 " + bad)
    assert why is not None and said in why


def test_a_hello_longer_than_a_frame_is_refused_not_cut(parse):
    _, why = parse(b"baud=57600 " + b"x" * 1100)
    assert why is not None and "longer than a frame" in why


def test_garbage_never_crashes_and_stays_in_range(parse):
    rng = random.Random(29)
    alphabet = b"baudframevertboardpromparams=0123456789abcdefxyz plus paper rate \x00\xff"
    for _ in range(3000):
        text = bytes(rng.choice(alphabet) for _ in range(rng.randrange(0, 1024)))
        h, why = parse(text)
        assert h.params_n <= 256 and h.board_id <= 3 and h.frame_mode <= 1 and h.vert_mode <= 1
        if why is None:
            assert 1200 <= h.baud <= 1_000_000


def test_the_lockstep_process_refuses_a_bad_board_with_status_2(host_binary):
    hello = L.encode_request(L.HELLO, 0, 0, (), b"baud=57600 frame=x board=9")
    r = subprocess.run([str(host_binary)], input=hello, capture_output=True, timeout=10)
    assert r.returncode == L.EXIT_VERSION
    assert b"board= wants a board id" in r.stderr
    assert L.REPLY.unpack_from(r.stdout)[2] == L.ERROR
