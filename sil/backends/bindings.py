"""The ctypes bindings of the two C libraries the backends load, apart from the process logic:

- libhexsil_fw.so (firmware/hal/lib/hal_lib.c): the whole firmware in this process, `fw_start`
  and `fw_step`;
- libhexsil_plantside.so (firmware/hal/sim/shm_plant.c): the plant's side of the
  shared-memory mailbox, `shm_*` and `shm_step`.

`fw_step` and `shm_step` share the lockstep step's signature, declared once here (STEP_RESTYPE,
STEP_ARGTYPES); the compiled loop (sil/runner/fastloop.py) calls either through the same
ctypes function object the Python path calls. Every pointer is void*, which numba can pass
(an integer address) and ctypes accepts (arrays, bytes, addresses).
"""
from __future__ import annotations

import ctypes
from pathlib import Path

from .build import PLANTSIDE_LIB
from .errors import FirmwareError

# uint64 step(uint64 t_us, const uint8 sense[SENSE_BYTES], const uint8 *rx, uint16 n_rx,
#             uint8 out[OUT_BYTES], uint8 *tx, uint16 tx_max, uint16 *n_tx)   -> wake_us
# sense: the request's sense block (ADC counts, the parts' words), out: the reply's out block
# (pulses, the parts' configuration), each as bytes in the frame's layout (protocol/lockstep.toml)
STEP_RESTYPE = ctypes.c_uint64
STEP_ARGTYPES = (ctypes.c_uint64, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16,
                 ctypes.c_void_p, ctypes.c_void_p, ctypes.c_uint16, ctypes.c_void_p)
STEP_FAILED = 0xFFFFFFFFFFFFFFFF          # shm_step's "see shm_error" (never a wake time: see reply_check)


def step_function(so: ctypes.CDLL, name: str):
    """The library's function `name` with the lockstep step's signature: a new function object
    (not the library's cached attribute), so nothing else can change its types."""
    fn = so[name]
    fn.restype = STEP_RESTYPE
    fn.argtypes = list(STEP_ARGTYPES)
    return fn


def _load(path: Path, how: str) -> ctypes.CDLL:
    if not Path(path).exists():
        raise FirmwareError(f"{path} not found; build it with hexsil.sil.backends.build.{how}()")
    return ctypes.CDLL(str(path))


class FirmwareLibrary:
    """libhexsil_fw.so: fw_start(hello, n) (HELLO's key=value pairs; returns NULL or why it refused
    them), fw_step (the step signature) and fw_reboot(time_us): the SIL's reset, the firmware
    started again there."""

    def __init__(self, path: Path) -> None:
        so = _load(path, "build_inproc")
        so.fw_start.restype = ctypes.c_char_p
        so.fw_start.argtypes = [ctypes.c_char_p, ctypes.c_uint16]
        self.path = Path(path)
        self.fw_start = so.fw_start
        try:                                       # (a stand-in library in a test may have none)
            so.fw_reboot.restype = ctypes.c_uint64
            so.fw_reboot.argtypes = [ctypes.c_uint64]
            self.fw_reboot = so.fw_reboot
        except AttributeError:
            self.fw_reboot = None
        self.fw_step = step_function(so, "fw_step")


class PlantsideLibrary:
    """libhexsil_plantside.so: a mailbox context (shm_ctx_size bytes the caller owns), its
    exchanges and error report, and shm_step (the step signature) for the selected context."""

    def __init__(self, path: Path = PLANTSIDE_LIB) -> None:
        so = _load(path, "build_host")
        vp, u32 = ctypes.c_void_p, ctypes.c_uint32
        sig = {                                   # name: (restype, argtypes)
            "shm_ctx_size": (u32, []),
            "shm_init": (None, [vp, vp, ctypes.c_int, ctypes.c_double]),
            "shm_exchange": (ctypes.c_int, [vp, ctypes.c_char_p, u32, vp, u32]),
            "shm_post": (None, [vp, ctypes.c_char_p, u32]),
            "shm_select": (None, [vp]),
            "shm_error": (ctypes.c_int, [vp]),
            "shm_bad_field": (ctypes.c_int, [vp]),
            "shm_proto_seq": (u32, [vp]),
            "shm_take_seq": (u32, [vp]),
        }
        for name, (res, args) in sig.items():
            fn = getattr(so, name)
            fn.restype, fn.argtypes = res, args
            setattr(self, name, fn)
        self.path = Path(path)
        self.shm_step = step_function(so, "shm_step")


_PLANTSIDE: PlantsideLibrary | None = None


def plantside_library() -> PlantsideLibrary:
    """The plant-side library, loaded once per process (shm_step keeps its selected context in it)."""
    global _PLANTSIDE
    if _PLANTSIDE is None:
        _PLANTSIDE = PlantsideLibrary()
    return _PLANTSIDE
