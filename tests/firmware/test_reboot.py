"""MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN (246), as ArduPilot takes it (firmware/src/reboot.h): param1
= 1 reboots the autopilot, refused (DENIED) while unlocked unless param6 carries the force code
20190226; the ACK goes out, the UART is given its whole ring's time (19 ticks at 57600 baud),
then hal_reboot: the watchdog resets the board 16.384 ms later and the firmware starts from its
reset vector at the next control tick, its time since boot from 0, its EEPROM kept.

Every test runs on the host build, the ASan/UBSan build and the real AT90CAN128 ELF in the
emulator (tests/conftest.py fw_binary): the same figures on each."""
from __future__ import annotations

import pytest

from hexsil.protocol import params as P
from hexsil.protocol.mav import mavlink
from tests.support.fw_harness import CONTROL_DT_US

REBOOT = mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN
FORCE = 20190226                # REBOOT_SHUTDOWN_CONDITIONS_FORCE: ArduPilot's magic_force_reboot_value
LOCKED = (1880,) * 6            # 940 us, the ESC start pulse
ACCEPTED, DENIED, UNSUPPORTED = mavlink.MAV_RESULT_ACCEPTED, mavlink.MAV_RESULT_DENIED, mavlink.MAV_RESULT_UNSUPPORTED


def reboot_command(action: float = 1.0, conditions: float = 0.0, component: int = 1):
    return mavlink.MAVLink_command_long_message(1, component, REBOOT, 0, action, 0, 0, 0, 0, conditions, 0)


def acks(h, since_us: int) -> list[tuple[int, int]]:
    return [(r.t_us, r.msg.result) for r in h.rx
            if r.msg.get_type() == "COMMAND_ACK" and r.msg.command == REBOOT and r.t_us >= since_us]


def no_pulse_frames(h, since_us: int) -> list[int]:
    """The PWM frames (their start, us) after since_us in which no pin pulsed."""
    return sorted({t // CONTROL_DT_US * CONTROL_DT_US for t, p in h.pulses if t > since_us and p == (0,) * 6})


def reboot(h, command=None, gap_frames: int = 1) -> tuple[int, int]:
    """Send the command, run 0.4 s; (the time the harness heard its ACK, the boot's first frame).
    gap_frames: the frames in a row without a pulse, the new boot's first (and, with a stored
    parameter block, the next: its check, the CRC and 33 ranges, outlasts a frame on the AVR)."""
    t0 = h.t_us
    h.send(command or reboot_command())
    h.idle(0.4)
    got = acks(h, t0)
    assert [r for _, r in got] == [ACCEPTED], got
    boots = no_pulse_frames(h, t0)
    assert 1 <= len(boots) <= gap_frames and boots == [boots[0] + k * CONTROL_DT_US for k in range(len(boots))], boots
    return got[0][0], boots[0]


def test_a_locked_craft_reboots_and_starts_again_from_zero(harness):
    h = harness
    h.idle(1.0)
    before = h.last("HEXSIL_STATE")
    assert before.phase == 0 and before.time_boot_ms > 700
    t_ack, boot = reboot(h)
    # measured: the ACK heard 55.5 ms before the boot at 57600 baud (19 ticks for the UART's ring,
    # the watchdog's 16.384 ms, the next tick); nothing else came in between
    assert 45_000 <= boot - t_ack <= 70_000
    between = [r.msg.get_type() for r in h.rx if t_ack < r.t_us < boot]
    assert between == []
    after = [r for r in h.rx if r.t_us > boot]
    # a fresh boot: the first frame's sequence number is 0, its clock counts from the boot
    assert after[0].msg.get_type() == "HEARTBEAT" and after[0].msg.get_seq() == 0
    timed = [(r.t_us, r.msg.time_boot_ms) for r in after if hasattr(r.msg, "time_boot_ms")]
    assert timed and all(0 <= ms <= (t - boot) / 1000 for t, ms in timed)
    assert timed[0][1] < 30
    st = h.last("HEXSIL_STATE")
    assert st.phase == 0 and st.crash == 0 and st.time_boot_ms < 400
    # the outputs: the held 940 us up to the reset, none in the boot's frame, 940 us from the next
    assert [p for t, p in h.pulses if t > boot + CONTROL_DT_US] and \
        all(p == LOCKED for t, p in h.pulses if t >= boot + CONTROL_DT_US or t < boot - 20_000)


def test_the_eeprom_outlives_a_reboot(harness):
    h = harness
    h.idle(0.3)
    h.send(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 7.5, mavlink.MAV_PARAM_TYPE_REAL32))
    h.idle(0.3)
    assert [m.param_value for m in h.messages("PARAM_VALUE")] == [7.5]
    h.idle(P.BLOCK_BYTES * P.WRITE_S_PER_BYTE + 0.2)   # the whole block written
    reboot(h, gap_frames=2)
    t = h.t_us
    h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"FS_GCS_TIMEOUT", -1))
    h.idle(0.3)
    assert [m.param_value for m in h.messages("PARAM_VALUE", since_us=t)] == [7.5]


def test_a_reboot_waits_for_the_parameters_write_back(harness):
    """A set, then a reboot at once: the reboot comes only once the block is written (a reset in
    the middle of it would tear the block, and every parameter would fall back to its default)."""
    h = harness
    h.idle(0.3)
    h.send(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 7.5, mavlink.MAV_PARAM_TYPE_REAL32))
    h.idle(0.05)
    t0 = h.t_us
    h.send(reboot_command())
    h.idle(P.BLOCK_BYTES * P.WRITE_S_PER_BYTE + 0.6)
    assert [r for _, r in acks(h, t0)] == [ACCEPTED]
    boots = no_pulse_frames(h, t0)
    # after the write-back: a byte a tick at the fastest (the host's EEPROM is always ready; the
    # AVR's takes 8.5 ms a byte), where an immediate reboot comes ~70 ms after the command
    assert boots and boots[0] - t0 > P.BLOCK_BYTES * P.CONTROL_TICK_NS / 1e3, boots
    t = h.t_us
    h.send(mavlink.MAVLink_param_request_read_message(1, 1, b"FS_GCS_TIMEOUT", -1))
    h.idle(0.3)
    assert [m.param_value for m in h.messages("PARAM_VALUE", since_us=t)] == [7.5]


def test_refused_while_unlocked_and_nothing_stops(harness):
    h = harness
    h.idle(0.5)
    h.unlock()
    h.idle(1.0)
    assert h.last("HEXSIL_STATE").phase in (1, 2)
    t0 = h.t_us
    h.send(reboot_command())
    h.idle(0.5)
    assert [r for _, r in acks(h, t0)] == [DENIED]
    texts = [m.text for m in h.messages("STATUSTEXT", since_us=t0)]
    assert "Reboot refused: unlocked" in texts
    assert no_pulse_frames(h, t0) == []
    st = h.last("HEXSIL_STATE")
    assert st.phase in (1, 2) and st.time_boot_ms > 1800        # still the same boot, still unlocked


def test_the_force_code_reboots_an_unlocked_craft(harness):
    h = harness
    h.idle(0.5)
    h.unlock()
    h.idle(1.6)                                                 # the ESC start, then standby
    assert h.last("HEXSIL_STATE").phase == 2                    # the motors idle
    reboot(h, reboot_command(conditions=FORCE))
    st = h.last("HEXSIL_STATE")
    assert st.phase == 0 and st.time_boot_ms < 400


@pytest.mark.parametrize("action", [0.0, 2.0, 3.0])
def test_other_actions_are_unsupported(harness, action):
    """0 nothing, 2 shut down, 3 stay in the bootloader: none of them here (ArduPilot: UNSUPPORTED)."""
    h = harness
    h.idle(0.3)
    t0 = h.t_us
    h.send(reboot_command(action=action))
    h.idle(0.3)
    assert [r for _, r in acks(h, t0)] == [UNSUPPORTED]
    assert no_pulse_frames(h, t0) == [] and h.last("HEXSIL_STATE").time_boot_ms > 350   # the same boot


def test_a_reboot_for_another_component_is_denied(harness):
    h = harness
    h.idle(0.3)
    t0 = h.t_us
    h.send(reboot_command(component=mavlink.MAV_COMP_ID_CAMERA))
    h.idle(0.3)
    assert [r for _, r in acks(h, t0)] == [DENIED]
    assert no_pulse_frames(h, t0) == []
