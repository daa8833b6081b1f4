"""The gyro's temperature calibration (firmware/src/gyro_tcal.h), flown through the firmware in
the SIL on the gyro board, in the goals' realistic world (sil/scenarios/free_flight.py): the
MPU-6000's bias tempco drawn per seed (up to 0.31 deg/s per degC), the board warming ~8 K from
power-on (sil/airframe/board_parts.toml [board_temperature]).

MAV_CMD_PREFLIGHT_CALIBRATION param1 3 on a cold board left locked and still: the firmware learns
INS_TCAL1_GYR1_* and keeps them in its EEPROM; an unlock is refused while it learns; a board
that never warms enough gives up and says so."""
import math

import pytest

from hexsil.protocol import keys as K
from hexsil.protocol.mav import mavlink
from hexsil.sil.scenarios.free_flight import (TCAL_COMMAND_S, TCAL_PARAMS, TCAL_WITHIN_S, calibrated, conditions,
                                              learnt_calibration, true_gyro_tempco)
from hexsil.sil.scenarios.vertical import fly_live

SEEDS = range(1, 9)
PREARM_TCAL = "PreArm: temperature cal running"
LEARNT = "TCAL: learnt, INS_TCAL1_GYR1 saved"
FAILED = "TCAL: failed, not warm enough or out of range"


@pytest.mark.parametrize("seed", SEEDS)
def test_each_board_learns_its_own_tempco(seed):
    """The slopes the firmware learnt and sent are the part's own within 0.01 deg/s per degC
    (the tempcos drawn reach 0.31), on every axis, within the warm-up (900 s)."""
    r = learnt_calibration(seed)
    assert not r.failed(), r.report()
    assert r.said == LEARNT and r.learnt_after_s > 60.0, r.report()   # a 5 K rise: minutes, not a first window


def test_the_learnt_slopes_are_the_seeds_not_a_constant():
    """Two boards, two calibrations: each near its own part's, apart from the other's (seed 4's part
    has almost none, 0.009 at most; seed 1's up to 0.16)."""
    a, b = learnt_calibration(1), learnt_calibration(4)
    assert max(abs(x - y) for x, y in zip(a.true_slopes, b.true_slopes)) > 0.05
    assert max(abs(x - y) for x, y in zip(a.slopes, b.slopes)) > 0.05


def _messages(gcs, kind: str) -> list:
    return [m for _, m in gcs.messages if m.get_type() == kind]


class Heard:
    """The STATUSTEXTs a ground station has heard, read on from where it last looked (a pilot
    looks every sample: reading all its messages each time would be quadratic)."""

    def __init__(self) -> None:
        self.texts: list[str] = []
        self._seen = 0

    def __call__(self, gcs) -> list[str]:
        messages = gcs.messages
        self.texts += [m.text for _, m in messages[self._seen:] if m.get_type() == "STATUSTEXT"]
        self._seen = len(messages)
        return self.texts


def _acks(gcs, command: int) -> list[int]:
    return [m.result for m in _messages(gcs, "COMMAND_ACK") if m.command == command]


def _param(name: str):
    return mavlink.MAVLink_param_request_read_message(1, 1, name.encode(), -1)


def _reboot():
    return mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN, 0, 1.0,
                                               0, 0, 0, 0, 0, 0)


def test_an_unlock_is_refused_while_it_learns_and_the_result_survives_a_reboot():
    """Seed 3: the command at 1 s; an unlock at 10 s is refused with ArduPilot's words and the craft
    stays locked. Once learnt (and written back), a reboot: the parameters read back as learnt, from
    the EEPROM, and the next unlock goes through."""
    seen, heard = {}, Heard()

    def pilot(t, now, gcs):
        texts = heard(gcs)
        if t == 0.0:
            gcs.at(TCAL_COMMAND_S, "send", K.gyro_tcal_command())
            gcs.unlock(10.0)
        if "phase_at_12" not in seen and t >= 12.0:
            seen["phase_at_12"] = now["phase"]
        if LEARNT in texts and "learnt_s" not in seen:
            seen["learnt_s"] = t
            gcs.at(t + 10.0, "send", _reboot())          # the write-back: ~50 bytes at 8.5 ms each
        rebooted = 0 <= now["boot_ms"] < seen.get("boot_ms", -1)
        seen["boot_ms"] = now["boot_ms"]
        if rebooted and "learnt_s" in seen and "reread_s" not in seen:
            seen["reread_s"] = t
            for name in TCAL_PARAMS:
                gcs.at(t, "send", _param(name))
            gcs.unlock(t + 3.0)                              # after the boot's gyro calibration
        seen["gcs"] = gcs
        return not ("reread_s" in seen and t > seen["reread_s"] + 8.0) and t < TCAL_WITHIN_S + 60.0

    f = fly_live("tcal-prearm", TCAL_WITHIN_S + 60.0, conditions(3), pilot)
    gcs = seen["gcs"]
    assert PREARM_TCAL in f.texts, f.texts
    assert seen["phase_at_12"] == mavlink.HEXSIL_PHASE_LOCKED
    assert _acks(gcs, mavlink.MAV_CMD_PREFLIGHT_CALIBRATION) == [mavlink.MAV_RESULT_ACCEPTED]
    assert "reread_s" in seen, f"never learnt, or the reboot never came: {f.texts}"
    learnt = learnt_calibration(3).slopes
    values = {}
    for m in _messages(gcs, "PARAM_VALUE"):
        if m.param_id in TCAL_PARAMS:
            values.setdefault(m.param_id, []).append(m.param_value)
    for name, v in zip(TCAL_PARAMS, learnt):
        assert values[name][-1] == pytest.approx(v, abs=1e-7), f"{name} after the reboot"
        assert v != 0.0
    assert f.samples[-1]["phase"] >= mavlink.HEXSIL_PHASE_STANDBY, "unlocked after the reboot"


def test_the_command_only_locked_and_only_param1_3_on_the_gyro_board():
    """Unlocked (standby), the command is DENIED and nothing is learnt; param1 1 is UNSUPPORTED (no
    separate gyro calibration: the boot's and the ESC start's are automatic); on the paper board
    (no MPU-6000) param1 3 is UNSUPPORTED."""
    box = {}

    def pilot(t, now, gcs):
        box["gcs"] = gcs
        if t == 0.0:
            gcs.unlock(1.5)
            gcs.at(6.0, "send", K.gyro_tcal_command())
            gcs.at(6.5, "send", mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_PREFLIGHT_CALIBRATION, 0,
                                                                    1.0, 0, 0, 0, 0, 0, 0))
        return t < 8.0

    f = fly_live("tcal-unlocked", 8.0, conditions(1), pilot)
    assert f.samples[-1]["phase"] == mavlink.HEXSIL_PHASE_STANDBY
    assert _acks(box["gcs"], mavlink.MAV_CMD_PREFLIGHT_CALIBRATION) == [mavlink.MAV_RESULT_DENIED,
                                                                        mavlink.MAV_RESULT_UNSUPPORTED]
    assert not any(t.startswith("TCAL") for t in f.texts)

    def paper(t, now, gcs):
        box["gcs"] = gcs
        if t == 0.0:
            gcs.at(1.0, "send", K.gyro_tcal_command())
        return t < 3.0

    fly_live("tcal-paper", 3.0, conditions(1, board="paper", mount="seat"), paper)
    assert _acks(box["gcs"], mavlink.MAV_CMD_PREFLIGHT_CALIBRATION) == [mavlink.MAV_RESULT_UNSUPPORTED]


def test_a_board_already_warm_gives_up_and_keeps_its_parameters():
    """The command 25 minutes after power-on (the self-heating done: < 0.2 K left to rise): after
    tcal_give_up_s the firmware says it failed, stores nothing (the slopes stay 0), and the
    unlock is no longer refused."""
    late = 1500.0
    box, heard = {}, Heard()

    def pilot(t, now, gcs):
        box["gcs"] = gcs
        texts = heard(gcs)
        if t == 0.0:
            gcs.at(late, "send", K.gyro_tcal_command())
        if FAILED in texts and "failed_s" not in box:
            box["failed_s"] = t
            for name in TCAL_PARAMS:
                gcs.at(t, "send", _param(name))
            gcs.unlock(t + 1.0)
        return not ("failed_s" in box and t > box["failed_s"] + 8.0) and t < late + TCAL_WITHIN_S + 30.0

    f = fly_live("tcal-warm", late + TCAL_WITHIN_S + 30.0, conditions(4), pilot)
    assert "failed_s" in box, f.texts
    assert TCAL_WITHIN_S - 5.0 < box["failed_s"] - late < TCAL_WITHIN_S + 5.0
    values = {m.param_id: m.param_value for m in _messages(box["gcs"], "PARAM_VALUE") if m.param_id in TCAL_PARAMS}
    assert values == {name: 0.0 for name in TCAL_PARAMS}
    assert f.samples[-1]["phase"] >= mavlink.HEXSIL_PHASE_STANDBY


def test_the_truth_the_tests_compare_against_is_the_plants_draw():
    """true_gyro_tempco is the plant's own draw for the seed, in body axes (the board's axis signs:
    y and z flipped), and all 0 in the ideal world."""
    from hexsil.sil.plant import parts, world as worlds
    d = worlds.draw_parts(parts.load_table(), "realistic", worlds.parts_seed(5)).gyro_offset_tempco_dps_per_c
    assert true_gyro_tempco(5) == (d[0], -d[1], -d[2])
    assert true_gyro_tempco(5, "ideal") == (0.0, 0.0, 0.0)


def test_calibrated_adds_the_learnt_parameters_to_any_sim():
    """...and a value the sim sets itself wins over the learnt one (a person's --fw-param)."""
    sim = calibrated(1, {"seed": 1, "fw_params": (("ATC_ANG_RLL_P", 3.0), ("INS_TCAL1_GYR1_Z", 0.0))})
    p = dict(sim["fw_params"])
    assert p["ATC_ANG_RLL_P"] == 3.0 and p["INS_TCAL1_GYR1_Z"] == 0.0
    assert all(not math.isnan(p[n]) and p[n] != 0.0 for n in TCAL_PARAMS[:2])
