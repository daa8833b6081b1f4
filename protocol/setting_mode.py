"""A firmware setting with a few named values, as one Enum type per setting: the frame mode
(frame_mode.py) and the vertical mode (vert_mode.py). Each value has its own spelling (the
Enum value), the command line's and the lockstep HELLO's (`short`), and the firmware's code
(`code`: its place in the definition, 0, 1, ...: hal_*_mode, HEXSIL_STATE.*_mode); `parse`
takes any of them and refuses anything else, naming what it wants."""
from __future__ import annotations

from enum import Enum, nonmember


class SettingMode(str, Enum):
    LABEL = nonmember("setting")          # what the error says it is ("frame mode")

    @classmethod
    def parse(cls, value: "SettingMode | str | int") -> "SettingMode":
        """Any spelling: a member, its value, its short name, or its code."""
        if isinstance(value, cls):
            return value
        if not isinstance(value, bool):
            for mode in cls:
                if value in (mode.value, mode.short, mode.code):
                    return mode
        raise ValueError(f"{cls.LABEL} {value!r}: want {cls.spellings()}")

    @classmethod
    def short_names(cls) -> tuple[str, ...]:
        """The command line's choices."""
        return tuple(m.short for m in cls)

    @classmethod
    def spellings(cls) -> str:
        """Every spelling parse takes, for a message: "x or plus (hexa_x, hexa_plus; 0, 1)"."""
        others = [m.value for m in cls if m.value != m.short]
        codes = ", ".join(str(m.code) for m in cls)
        return f"{' or '.join(cls.short_names())} ({', '.join(others) + '; ' if others else ''}{codes})"

    @property
    def short(self) -> str:
        """The command line's and the lockstep HELLO's spelling (the value, unless a type says)."""
        return self.value

    @property
    def code(self) -> int:
        """The firmware's: the value's place in the definition."""
        return list(type(self)).index(self)
