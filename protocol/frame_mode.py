"""The frame mode, one type for every spelling of it: the airframe files' "hexa_x"/"hexa_plus",
the command line's and the lockstep HELLO's "x"/"plus", the firmware's and HEXSIL_STATE's
0/1, and the generated header's X/PLUS tags."""
from __future__ import annotations

from enum import Enum


class FrameMode(str, Enum):
    X = "hexa_x"          # quasi-* (the paper's Fig. 6): forward between m1 and m4
    PLUS = "hexa_plus"    # * (Fig. 5): m1 points forward

    @classmethod
    def parse(cls, value: "FrameMode | str | int") -> "FrameMode":
        """Any spelling: a FrameMode, "hexa_x"/"hexa_plus", "x"/"plus", or the code 0/1."""
        if isinstance(value, cls):
            return value
        for mode in cls:
            if value in (mode.value, mode.short, mode.code) and not isinstance(value, bool):
                return mode
        raise ValueError(f"frame mode {value!r}: want x or plus (hexa_x, hexa_plus; 0, 1)")

    @property
    def short(self) -> str:
        """The command line's and the lockstep HELLO's spelling."""
        return "x" if self is FrameMode.X else "plus"

    @property
    def code(self) -> int:
        """The firmware's (hal_frame_mode, HEXSIL_STATE.frame_mode)."""
        return 0 if self is FrameMode.X else 1

    @property
    def tag(self) -> str:
        """The generated header's (FW_X_..., FW_PLUS_...)."""
        return self.name


SHORT_NAMES = tuple(m.short for m in FrameMode)
