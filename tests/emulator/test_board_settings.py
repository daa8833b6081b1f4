"""The settings block at the start of the EEPROM (firmware/hal/board_config.h), read by the real
ELF at start: a valid block sets the UART's baud and the modes; a blank, corrupt,
forged-version or out-of-range block falls back to the compiled defaults (57600, X, rate), and
a version-1 block (from before the vertical mode) keeps its baud and frame mode with the
default vertical mode. Seen on the pin: the spacing of back-to-back bytes on USART0 is one
8N1 frame, 80 (UBRR + 1) cycles; and in what the firmware says, HEXSIL_STATE's frame_mode and
vert_mode."""
import pytest

from hexsil.protocol.mav import Decoder

MAGIC, VERSION = b"HX", 2


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE, as board_config_crc (an independent oracle for the test)."""
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def block(baud: int, frame: int = 0, vert: int = 0, version: int = VERSION, magic: bytes = MAGIC) -> bytes:
    """Version 2: magic, version, frame mode, baud, vert mode, CRC-16 over the 9 before it."""
    head = magic + bytes([version, frame]) + baud.to_bytes(4, "little") + bytes([vert])
    return head + crc16(head).to_bytes(2, "little")


def block_v1(baud: int, frame: int = 0) -> bytes:
    """Version 1, before the vertical mode: no vert byte, the CRC-16 over the first 8."""
    head = MAGIC + bytes([1, frame]) + baud.to_bytes(4, "little")
    return head + crc16(head).to_bytes(2, "little")


def frame_cycles(baud: int) -> int:
    ubrr = (16_000_000 // 8 + baud // 2) // baud - 1
    return 80 * (ubrr + 1)


def image(tmp_path, first: bytes):
    path = tmp_path / "eeprom.bin"
    path.write_bytes(first + b"\xff" * (4096 - len(first)))
    return path


DEFAULT = frame_cycles(57600)
X, PLUS, RATE, PAPER = 0, 1, 0, 1
# (id, the block, the byte spacing it gives, HEXSIL_STATE's (frame_mode, vert_mode))
CASES = [
    ("blank", b"", DEFAULT, (X, RATE)),
    ("9600", block(9600), frame_cycles(9600), (X, RATE)),
    ("115200", block(115200), frame_cycles(115200), (X, RATE)),
    ("plus", block(57600, frame=PLUS), DEFAULT, (PLUS, RATE)),
    ("vert-paper", block(9600, vert=PAPER), frame_cycles(9600), (X, PAPER)),
    ("plus-paper", block(115200, frame=PLUS, vert=PAPER), frame_cycles(115200), (PLUS, PAPER)),
    ("bad-crc", block(9600)[:-1] + bytes([block(9600)[-1] ^ 1]), DEFAULT, (X, RATE)),
    ("bad-version", block(9600, frame=PLUS, vert=PAPER, version=3), DEFAULT, (X, RATE)),
    ("bad-magic", block(9600, magic=b"XH"), DEFAULT, (X, RATE)),
    ("baud-too-high", block(460800), DEFAULT, (X, RATE)),
    ("frame-mode-2", block(9600, frame=2), DEFAULT, (X, RATE)),
    ("vert-mode-2", block(9600, frame=PLUS, vert=2), DEFAULT, (X, RATE)),          # refused whole, as frame's
    ("vert-mode-ff", block(9600, vert=0xFF), DEFAULT, (X, RATE)),
    ("v1", block_v1(9600), frame_cycles(9600), (X, RATE)),
    ("v1-plus", block_v1(115200, frame=PLUS), frame_cycles(115200), (PLUS, RATE)),  # the old block still counts
    ("v1-bad-crc", block_v1(9600)[:-1] + bytes([block_v1(9600)[-1] ^ 1]), DEFAULT, (X, RATE)),
    ("v1-frame-mode-2", block_v1(9600, frame=2), DEFAULT, (X, RATE)),
]


@pytest.mark.parametrize("name,first,want,modes", CASES, ids=[c[0] for c in CASES])
def test_the_settings_block_sets_the_baud_and_modes_or_falls_back(probe_firmware, tmp_path, name, first, want,
                                                                  modes):
    r = probe_firmware("--us", "1200000", "--adc", "0=1650", "--adc", "1=1650", "--adc", "2=1980",
                       "--eeprom", str(image(tmp_path, first)))
    assert r.end["fault"] == "ok", r.stderr
    done = [d for _, d in r.tx[0]]
    assert len(done) > 20
    assert min(b - a for a, b in zip(done, done[1:])) == want
    states = [m for m in Decoder().feed(bytes(b for b, _ in r.tx[0])) if m.get_type() == "HEXSIL_STATE"]
    assert states, "no HEXSIL_STATE in 1.2 s"
    assert {(m.frame_mode, m.vert_mode) for m in states} == {modes}
