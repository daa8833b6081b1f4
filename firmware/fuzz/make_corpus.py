#!/usr/bin/env python3
"""The fuzzer's seed corpus (firmware/fuzz/corpus), made byte for byte the same every time.

Each seed is an input for fuzz_input.c in its record format (the comment at the top of
fuzz_input.c is the reference):
    [config] then records [hdr][time 1-2 B][adc 0 or 6 B][data 0..63 B]
The frames come from the project's own dialect and key definitions (hexsil.protocol), so
the seeds speak what a ground station speaks. No randomness but a seeded generator, no
time stamps: tests/firmware/test_fuzz.py checks the committed corpus against this script.

    make_corpus.py              rewrite firmware/fuzz/corpus (and drop files it no longer makes)
    make_corpus.py --out DIR    write the corpus to DIR instead
"""
from __future__ import annotations

import argparse
import random
import struct
import sys
from pathlib import Path

from hexsil.protocol import keys
from hexsil.protocol.mav import Encoder, mavlink

HERE = Path(__file__).resolve().parent
CORPUS = HERE / "corpus"

BAUDS = (1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400)   # fuzz_input.c's table
MAX_DATA = 63
REST = (512, 512, 410)          # level, at rest (z reads -1 g): also level hover
TOUCHDOWN = (512, 512, 400)     # more than the thrust explains: the ground pushes back
THRUST = (512, 512, 54)         # the takeoff pulse's ~4.5 g: a free craft, not held (src/attitude.c)
CLIMB = (512, 512, 397)         # hover + 300 rpm: 1.12 g
DESCENT = (512, 512, 414)       # the failsafe's descent, 80 rpm under hover: 0.96 g (no touchdown)
IMPACT = (512, 512, 0)          # z pinned at the rail: full scale (src/crash.c)
TIPPED = (600, 512, 461)        # lying at 60 degrees of roll, gravity on x and z
FORCE_CODE = 21196


class Seed:
    """One input, built record by record."""

    def __init__(self, baud: int = 57600, plus: bool = False, paper: bool = False) -> None:
        self.out = bytearray([BAUDS.index(baud) | (0x10 if plus else 0) | (0x20 if paper else 0)])
        self.enc = Encoder()    # a fresh ground station: sequence numbers from 0

    def record(self, *, delta_us: int = 0, ms: int | None = None, follow: bool = False,
               adc: tuple[int, int, int] | None = None, data: bytes = b"") -> Seed:
        assert len(data) <= MAX_DATA
        hdr = len(data) | (0x40 if adc is not None else 0)
        if ms is not None or follow:
            ms = ms or 0
            assert 0 <= ms <= 0x3FFF
            head = bytes([hdr | 0x80]) + struct.pack(">H", ms | (0x4000 if follow else 0))
        else:
            assert delta_us % 100 == 0 and 0 <= delta_us <= 25500
            head = bytes([hdr, delta_us // 100])
        if adc is not None:
            head += b"".join(struct.pack("<H", v & 0x3FF) for v in adc)
        self.out += head + data
        return self

    def send(self, data: bytes, *, delta_us: int = 0, adc=None) -> Seed:
        """Bytes on the line at one instant (split into records at the same time)."""
        first = True
        for i in range(0, max(len(data), 1), MAX_DATA):
            self.record(delta_us=delta_us if first else 0, adc=adc if first else None, data=data[i:i + MAX_DATA])
            first = False
        return self

    def msg(self, m, **kw) -> Seed:
        return self.send(self.enc.pack(m), **kw)

    def msg_from(self, station: Encoder, m, **kw) -> Seed:
        """A frame from another ground station (its own system id)."""
        return self.send(station.pack(m), **kw)

    def wait(self, ms: int, adc=None) -> Seed:
        """Let the firmware run at its own cadence (every wake-up) for ms."""
        while ms > 0:
            step = min(ms, 0x3FFF)
            self.record(ms=step, follow=True, adc=adc)
            adc = None
            ms -= step
        return self

    def jump(self, ms: int, adc=None) -> Seed:
        """One step ms later: the firmware catches up on every tick at once."""
        return self.record(ms=ms, adc=adc)

    def heartbeat(self, **kw) -> Seed:
        return self.msg(mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID,
                                                          0, 0, mavlink.MAV_STATE_ACTIVE, 3), **kw)

    def fly_for(self, ms: int, *, active: set[int] | None = None, adc=None) -> Seed:
        """Heartbeats at 1 Hz and, with keys held, MANUAL_CONTROL at 20 Hz, for ms."""
        t = 0
        while t < ms:
            if t % 1000 == 0:
                self.heartbeat()
            if active is not None:
                self.msg(keys.manual_control(active), adc=adc)
                adc = None
            self.wait(50, adc=adc)
            adc = None
            t += 50
        return self

    def unlock(self) -> Seed:
        return self.heartbeat().msg(keys.arm_command(True))

    def take_off(self) -> Seed:
        """From locked to flying: unlock, ESC start, then ascend until airborne."""
        self.unlock().fly_for(1600)
        return self.fly_for(400, active={keys.BY_NAME["ascend"].code}).fly_for(300, active=set())

    def take_off_free(self) -> Seed:
        """The same, reading the takeoff pulse's thrust (flying free, fc->held 0), then the
        climb's and a level hover's."""
        self.unlock().fly_for(1600)
        ascend = {keys.BY_NAME["ascend"].code}
        return (self.fly_for(150, active=ascend, adc=THRUST).fly_for(250, active=ascend, adc=CLIMB)
                .fly_for(300, active=set(), adc=REST))

    def raw_run(self, key: int, duration_s: float, gap_s: float = 0.05) -> Seed:
        """A held keypad key: lone digits at the remote's cadence (keys.raw_run)."""
        last = 0.0
        for t, byte in keys.raw_run(key, duration_s, gap_s):
            self.wait(int(round((t - last) * 1000)))
            self.send(byte)
            last = t
        return self.wait(50)

    def raw_run_framed(self, key: int, duration_s: float, gap_s: float = 0.05) -> Seed:
        """A held keypad key with a ground station's heartbeat against every digit, in turn: in
        the digit's record after it, before it, and split over its record and the next (1 ms
        later): never a digit alone in its record (issue 27: a good frame does not end a run)."""
        last = 0.0
        for i, (t, byte) in enumerate(keys.raw_run(key, duration_s, gap_s)):
            self.wait(int(round((t - last) * 1000)))
            hb = self.enc.pack(mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID,
                                                                 0, 0, mavlink.MAV_STATE_ACTIVE, 3))
            if i % 3 == 0:
                self.send(byte + hb)
                last = t
            elif i % 3 == 1:
                self.send(hb + byte)
                last = t
            else:
                self.send(byte + hb[:8]).send(hb[8:], delta_us=1000)
                last = t + 0.001
        return self.wait(50)

    def bytes(self) -> bytes:
        return bytes(self.out)


def force_lock():
    """A lock in flight: param2 = the force code (keys.arm_command(..., force=True))."""
    try:
        return keys.arm_command(False, force=True)
    except TypeError:   # a keys module from before the force code
        return mavlink.MAVLink_command_long_message(1, mavlink.MAV_COMP_ID_AUTOPILOT1,
                                                   mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0,
                                                   0.0, float(FORCE_CODE), 0, 0, 0, 0, 0)


def seeds() -> dict[str, bytes]:
    s: dict[str, bytes] = {}
    k = keys.BY_NAME

    s["heartbeats"] = Seed().heartbeat().wait(1000).heartbeat().wait(1000).heartbeat().wait(200).bytes()

    s["unlock"] = Seed().unlock().fly_for(2000).bytes()

    s["unlock_refused_ascending"] = (Seed().heartbeat().msg(keys.manual_control({k["ascend"].code}))
                                     .msg(keys.arm_command(True), delta_us=1000).wait(500).bytes())

    s["takeoff"] = Seed().take_off().fly_for(1000).bytes()

    s["takeoff_plus_9600"] = Seed(baud=9600, plus=True).take_off().fly_for(600).bytes()

    tilts = Seed().take_off()
    for name, adc in (("tilt_left", (560, 512, 405)), ("tilt_right", (464, 512, 405)),
                      ("forward", (512, 560, 405)), ("backward", (512, 464, 405)),
                      ("rotate_left", REST), ("rotate_right", REST)):
        tilts.fly_for(300, active={k[name].code}, adc=adc)
    s["tilts"] = tilts.fly_for(300, active=set(), adc=REST).bytes()

    s["lock_on_ground"] = Seed().unlock().fly_for(2000).msg(keys.arm_command(False)).wait(100).bytes()

    s["lock_refused_in_flight"] = (Seed().take_off().msg(keys.arm_command(False)).fly_for(500)
                                   .bytes())

    s["forced_lock_in_flight"] = Seed().take_off().msg(force_lock()).wait(100).bytes()

    s["lock_after_touchdown"] = (Seed().take_off().fly_for(600, adc=TOUCHDOWN)
                                 .msg(keys.arm_command(False)).wait(100).bytes())

    s["link_loss_descent_touchdown"] = (Seed().take_off().wait(5500).wait(500, adc=TOUCHDOWN)
                                        .heartbeat().wait(100).bytes())

    s["link_loss_before_flight"] = Seed().unlock().wait(6000).bytes()

    s["keypad_unlock_run"] = Seed().raw_run(9, 1.2).wait(1600).bytes()

    s["keypad_takeoff_estop"] = (Seed().raw_run(9, 1.2).wait(1600).raw_run(k["ascend"].code, 0.5)
                                 .wait(300).raw_run(9, 3.3).wait(100).bytes())

    s["keypad_digit_runs"] = (Seed().raw_run(1, 0.3).raw_run(2, 0.3, gap_s=0.03).raw_run(5, 0.3)
                              .raw_run(9, 0.4, gap_s=0.2).raw_run(8, 0.3).bytes())

    s["keypad_lone_digits_in_bursts"] = Seed().send(b"9").wait(5).send(b"99").wait(50).send(b"19").wait(50).bytes()

    rng = random.Random(0x6865)          # "he": any fixed seed; the garbage is the same every time
    g = Seed()
    for _ in range(12):
        g.send(bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64))), delta_us=rng.randrange(0, 256) * 100)
    s["garbage"] = g.bytes()

    stx_noise = Seed()
    for n in (1, 2, 5, 11, 40):
        stx_noise.send(bytes([0xFD]) * n).wait(30).send(bytes([0xFE, 0xFF] * n)[:MAX_DATA]).wait(30)
    s["stx_noise"] = stx_noise.bytes()

    t = Seed().heartbeat()
    arm = t.enc.pack(keys.arm_command(True))
    hb = t.enc.pack(mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID,
                                                      0, 0, mavlink.MAV_STATE_ACTIVE, 3))
    t.send(arm[:len(arm) // 2]).wait(30).send(hb)              # cut short: timed out, then a whole frame
    t.send(arm[:7]).send(arm, delta_us=2000)                   # cut short: a new frame right behind it
    t.send(hb[:-1]).wait(10).send(hb[-1:])                     # the last byte late, within the timeout
    s["truncated_frames"] = t.wait(200).bytes()

    b = Seed().heartbeat()
    arm = bytearray(b.enc.pack(keys.arm_command(True)))
    arm[-1] ^= 0x5A
    b.send(bytes(arm)).wait(100)
    big = bytearray(b.enc.pack(keys.arm_command(True)))
    big[1] = 200                                               # longer than this dialect carries
    b.send(bytes(big[:MAX_DATA])).wait(100)
    s["bad_crc"] = b.bytes()

    v1 = Seed()
    v1.send(keys.arm_command(True).pack(v1.enc.mav, force_mavlink1=True)).wait(1700)
    s["mavlink1_unlock"] = v1.bytes()

    s["time_jumps"] = (Seed().unlock().jump(16000).heartbeat().jump(1).heartbeat()
                       .msg(keys.manual_control({k["ascend"].code})).jump(200).jump(4000).jump(16383).bytes())

    s["climb_descend_vert_paper"] = (Seed(paper=True).take_off().fly_for(400, active={k["ascend"].code})
                                     .fly_for(400, active={k["descend"].code}).fly_for(300, active=set()).bytes())

    # the crash check (src/crash.h): an impact in flight, then an unlock on level ground
    s["crash_impact"] = (Seed().take_off_free().fly_for(500).wait(20, adc=IMPACT).wait(200, adc=REST)
                         .unlock().fly_for(2000).bytes())

    s["crash_tipped_after_flight"] = Seed().take_off_free().fly_for(1500, adc=TIPPED).bytes()

    s["crash_tipped_in_standby"] = Seed().unlock().fly_for(1600).fly_for(1500, adc=TIPPED).bytes()

    s["crash_in_failsafe_descent"] = (Seed().take_off_free().wait(5500, adc=DESCENT).wait(20, adc=IMPACT)
                                      .wait(200, adc=REST).heartbeat().wait(100).bytes())

    # issue 16: parameters (list, read, a set in range, one out of range, one for a failsafe of 1 s),
    # RC_CHANNELS_OVERRIDE onto the keys (throttle up in standby takes off), the requests tools send
    p = Seed().heartbeat()
    p.msg(mavlink.MAVLink_param_request_list_message(1, 1)).wait(300)
    p.msg(mavlink.MAVLink_param_request_read_message(1, 1, b"ANGLE_MAX", -1)).wait(50)
    p.msg(mavlink.MAVLink_param_set_message(1, 1, b"ANGLE_MAX", 2000.0, mavlink.MAV_PARAM_TYPE_REAL32)).wait(50)
    p.msg(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 99.0, mavlink.MAV_PARAM_TYPE_REAL32)).wait(50)
    p.msg(mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 1.0, mavlink.MAV_PARAM_TYPE_REAL32)).wait(50)
    s["params_set_then_link_loss"] = p.take_off().wait(1500).bytes()

    def rc(ch3: int, ch1: int = 1500):
        return mavlink.MAVLink_rc_channels_override_message(1, 1, ch1, 1500, ch3, 1500, 0, 0, 0, 0)
    s["rc_override_takeoff"] = (Seed().unlock().fly_for(1700).msg(rc(1900)).wait(900).msg(rc(1900)).wait(500)
                                .msg(rc(1500, ch1=1100)).wait(500).msg(rc(1100)).wait(300).bytes())

    def cmd(command: int, *params: float):
        p7 = (list(params) + [0.0] * 7)[:7]
        return mavlink.MAVLink_command_long_message(1, 1, command, 0, *p7)
    s["tool_requests"] = (Seed().heartbeat().msg(mavlink.MAVLink_request_data_stream_message(1, 1, 0, 4, 1))
                          .msg(cmd(mavlink.MAV_CMD_REQUEST_MESSAGE, mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION)).wait(100)
                          .msg(cmd(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_ATTITUDE, 500000))
                          .msg(cmd(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink.MAVLINK_MSG_ID_VFR_HUD, -1)).wait(100)
                          .msg(cmd(mavlink.MAV_CMD_DO_MOTOR_TEST, 1, 0, 50, 2)).take_off()
                          .msg(cmd(mavlink.MAV_CMD_DO_MOTOR_TEST, 1, 0, 50, 2)).fly_for(300).bytes())

    # issue 27: the keypad's runs with a heartbeat next to every digit: unlock, take off, emergency stop
    s["keypad_runs_through_heartbeats"] = (Seed().raw_run_framed(9, 1.2).wait(1600)
                                           .raw_run_framed(k["ascend"].code, 0.5).wait(300)
                                           .raw_run_framed(9, 3.3).wait(100).bytes())

    # issue 27: the craft obeys one station (SYSID_MYGCS, 255). Another (66) tries everything:
    # an unlock, the throttle up in standby, MANUAL_CONTROL to every system and a forced lock in
    # flight, a PARAM_SET; then the bound one falls silent while 66's heartbeats go on (the failsafe)
    other = Encoder(66)
    o_hb = mavlink.MAVLink_heartbeat_message(mavlink.MAV_TYPE_GCS, mavlink.MAV_AUTOPILOT_INVALID, 0, 0,
                                             mavlink.MAV_STATE_ACTIVE, 3)
    f = Seed().heartbeat().msg_from(other, o_hb).msg_from(other, keys.arm_command(True)).wait(300)
    f.msg_from(other, mavlink.MAVLink_param_set_message(1, 1, b"FS_GCS_TIMEOUT", 60.0, mavlink.MAV_PARAM_TYPE_REAL32))
    f.unlock().fly_for(1700).msg_from(other, rc(1900)).wait(400)
    f.fly_for(400, active={k["ascend"].code}).fly_for(300, active=set())
    f.msg_from(other, keys.manual_control({k["descend"].code}, target=0)).wait(50)
    f.msg_from(other, force_lock()).wait(100)
    for _ in range(7):
        f.msg_from(other, o_hb).wait(1000)
    s["another_station"] = f.bytes()

    # ...and bound to it: the bound station sets SYSID_MYGCS 66 (and refused values), then 66 flies
    b66 = Seed().heartbeat()
    for v in (0.0, 256.0, 66.5, 66.0):
        b66.msg(mavlink.MAVLink_param_set_message(1, 1, b"SYSID_MYGCS", v, mavlink.MAV_PARAM_TYPE_REAL32)).wait(50)
    b66.unlock().wait(100).msg_from(other, o_hb).msg_from(other, keys.arm_command(True)).wait(1700)
    b66.msg_from(other, keys.manual_control({k["ascend"].code})).wait(300).msg_from(other, force_lock()).wait(100)
    s["bound_to_another_station"] = b66.bytes()

    return {f"{i:02d}-{name}": data for i, (name, data) in enumerate(s.items(), 1)}


def write(out: Path, prune: bool) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    made = seeds()
    if prune:
        for f in out.iterdir():
            if f.is_file() and f.name not in made:
                f.unlink()
    paths = []
    for name, data in made.items():
        p = out / name
        p.write_bytes(data)
        paths.append(p)
    return paths


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, help="write here instead of firmware/fuzz/corpus")
    a = ap.parse_args(argv)
    paths = write(a.out or CORPUS, prune=a.out is None)
    print(f"{len(paths)} seeds, {sum(p.stat().st_size for p in paths)} bytes in {a.out or CORPUS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
