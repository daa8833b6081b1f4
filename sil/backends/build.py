"""Building the firmware with the system compilers (make, gcc, avr-gcc), on first use.

The sources sit beside hexsil.protocol: `firmware/` in a checkout, the package hexsil.firmware in an
installed wheel (its Makefile finds the generated MAVLink headers in the protocol folder beside it either way).
A checkout builds into firmware/build, as `make -C firmware` does by hand; an installed
package, whose folder may not be writable, builds into the user's cache.
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import hexsil
import hexsil.protocol

from .errors import FirmwareError

FIRMWARE_DIR = Path(hexsil.protocol.__file__).resolve().parent.parent / "firmware"


def _build_dir() -> Path:
    if (FIRMWARE_DIR.parent / "pyproject.toml").exists():           # a checkout
        return FIRMWARE_DIR / "build"
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return cache / "hexsil" / f"firmware-{hexsil.__version__}"


BUILD_DIR = _build_dir()
HOST_BINARY = BUILD_DIR / "host" / "hexsil-fw"
ASAN_BINARY = BUILD_DIR / "host-asan" / "hexsil-fw"
PLANTSIDE_LIB = BUILD_DIR / "lib" / "libhexsil_plantside.so"
INPROC_LIB = BUILD_DIR / "lib" / "libhexsil_fw.so"
AVR_ELF = BUILD_DIR / "avr" / "hexsil.elf"
AVR_BOARD = BUILD_DIR / "emulator" / "hexsil-avr-board"
DEFAULT_BOARD = "paper"     # sil/airframe/board.py's: its firmware builds into BUILD_DIR itself


def board_build_dir(board: str = DEFAULT_BOARD) -> Path:
    """Where the firmware for a board builds (make BOARD=...): the paper's board into BUILD_DIR,
    as `make -C firmware` does, another into BUILD_DIR/<board>. The emulator and the plant's side
    of the mailbox serve every board: they live in BUILD_DIR."""
    return BUILD_DIR if board == DEFAULT_BOARD else BUILD_DIR / board


def firmware_paths(board: str = DEFAULT_BOARD) -> dict[str, Path]:
    """The firmware artefacts built for a board: host, asan, inproc, elf."""
    d = board_build_dir(board)
    return {"host": d / "host" / "hexsil-fw", "asan": d / "host-asan" / "hexsil-fw",
            "inproc": d / "lib" / "libhexsil_fw.so", "elf": d / "avr" / "hexsil.elf"}


def make(*targets: str, board: str = DEFAULT_BOARD) -> None:
    """make -C firmware TARGETS BOARD=board into its build folder; a failure is a FirmwareError
    with make's output."""
    if not (FIRMWARE_DIR / "Makefile").exists():
        raise FirmwareError(f"the firmware sources are missing: no {FIRMWARE_DIR / 'Makefile'}")
    try:
        r = subprocess.run(["make", "-s", "-C", str(FIRMWARE_DIR), f"B={board_build_dir(board)}", f"BOARD={board}",
                            *targets], capture_output=True, text=True)
    except FileNotFoundError:
        raise FirmwareError("make is not installed (tools/apt-packages.txt lists what the firmware needs)") from None
    if r.returncode != 0:
        raise FirmwareError(f"make {' '.join(targets)} failed", r.returncode, r.stdout + r.stderr)


def build_host(asan: bool = False, board: str = DEFAULT_BOARD) -> Path:
    """The host firmware for a board (and the plant side of its mailbox); returns the binary."""
    make("plantside")
    make("host-asan" if asan else "host", board=board)
    return firmware_paths(board)["asan" if asan else "host"]


def build_inproc(board: str = DEFAULT_BOARD) -> Path:
    """The firmware for a board as a shared library; returns it."""
    make("inproc", board=board)
    return firmware_paths(board)["inproc"]


def build_avr(board: str = DEFAULT_BOARD) -> tuple[Path, Path]:
    """The real AT90CAN128 ELF for a board and the emulated board that runs it; returns
    (the emulated board, the ELF)."""
    make("emulator", "plantside")
    make("avr", board=board)
    return AVR_BOARD, firmware_paths(board)["elf"]
