"""The frame mode, one type for every spelling of it: the airframe files' "hexa_x"/"hexa_plus",
the command line's and the lockstep HELLO's "x"/"plus", the firmware's and HEXSIL_STATE's
0/1, and the generated header's X/PLUS tags."""
from __future__ import annotations

from enum import nonmember

from .setting_mode import SettingMode


class FrameMode(SettingMode):
    X = "hexa_x"          # quasi-* (the paper's Fig. 6): forward between m1 and m4; code 0
    PLUS = "hexa_plus"    # * (Fig. 5): m1 points forward; code 1
    LABEL = nonmember("frame mode")

    @property
    def short(self) -> str:
        """The command line's and the lockstep HELLO's spelling."""
        return "x" if self is FrameMode.X else "plus"

    @property
    def tag(self) -> str:
        """The generated header's (FW_X_..., FW_PLUS_...)."""
        return self.name


SHORT_NAMES = FrameMode.short_names()
