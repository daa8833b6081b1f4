"""The vertical mode, a firmware setting as the frame mode is (setting_mode.py): what keys 7
and 8 command. "rate" (the default, code 0): a climb rate of +-1 m/s while held, and a
released key holds the height; "paper" (code 1): the paper's open-loop collective, in which a
tilt loses height. Spelled "rate"/"paper" on the command line, in a scenario's [sim] and in
the lockstep HELLO (vert=rate), 0/1 in the firmware (hal_vert_mode, fc->vert_mode), the
EEPROM settings block and HEXSIL_STATE.vert_mode."""
from __future__ import annotations

from enum import nonmember

from .setting_mode import SettingMode


class VertMode(SettingMode):
    RATE = "rate"         # keys command a climb rate; released, the height holds; code 0
    PAPER = "paper"       # the paper's open-loop collective; code 1
    LABEL = nonmember("vert mode")


DEFAULT = VertMode.RATE
SHORT_NAMES = VertMode.short_names()
