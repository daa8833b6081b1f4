"""The plant's side of the lockstep frames (protocol/lockstep.md), shared by every transport and
backend. The layout itself is protocol/lockstep.toml, generated into
hexsil.protocol.generated.lockstep_layout (the C side into protocol/generated/c/lockstep_layout.h);
its names are re-exported here. This module adds the request encoder, the reply decoder that
checks a reply's framing, and `StepReply`, what every backend's step returns.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field
from typing import Sequence, Union

from hexsil.protocol.generated.lockstep_layout import (  # noqa: F401  (re-exported)
    ADC_CHANNELS, BARO_WORDS, BYE, ERROR, EXIT_FAULT, EXIT_IO, EXIT_LOAD, EXIT_SEQUENCE, EXIT_VERSION, HELLO, HELLO_ACK, MAGIC,
    IMU_WORDS, MAILBOX_ENV, MAILBOX_FW_SPIN_FLAT_OUT, MAILBOX_MAP_BYTES, MAILBOX_OFFSET, MAX_BYTES, OUT_AT, OUT_BYTES,
    OUT_OFFSET, PART_CFG_BYTES, PLANTSIDE_BAD_FIELDS, PLANTSIDE_BROKE, PLANTSIDE_DIED, PLANTSIDE_HUNG, PWM_CHANNELS,
    REBOOT, REBOOT_ACK, REPLY, REPLY_FRAME, REPLY_HEADER, REQ, REQ_FRAME, REQ_HEADER, SENSE_AT, SENSE_BYTES, SENSE_FIELDS, SENSE_OFFSET,
    STEP, STEP_ACK, VERSION,
)

ACK = {HELLO: HELLO_ACK, STEP: STEP_ACK, REBOOT: REBOOT_ACK}      # the reply each request kind expects


NO_PART_CFG = bytes(PART_CFG_BYTES)
PROM_WORDS = 8


@dataclass(frozen=True)
class StepReply:
    time_us: int
    wake_us: int
    pulse_halfus: tuple[int, ...]
    tx: bytes
    part_cfg: bytes = field(default=NO_PART_CFG)      # the parts' configuration (protocol/lockstep.md)

    @property
    def pulse_us(self) -> tuple[float, ...]:
        return tuple(p / 2.0 for p in self.pulse_halfus)


class BrokeProtocol(Exception):
    """A reply whose framing is wrong; the message says how (the backend adds status and stderr)."""


_SENSE_VALUES = sum(count for _, _, _, count in SENSE_FIELDS)     # the block's values in REQ's format
# What a step's sensors give: a sense block (SENSE_BYTES, the request's layout) or, for a board
# with nothing but its ADC, the ADC counts alone.
Sense = Union[bytes, bytearray, memoryview, Sequence[int]]


GPS_WORDS = 13      # sil/plant/gps.py sense(): lat, lon, alt, vN, vE, vD, epoch, hAcc, vAcc, sAcc, fix, sats, pDOP x 10


def sense_block(adc: Sequence[int] = (), imu: Sequence[int] = (0,) * IMU_WORDS, baro: Sequence[int] = (0,) * BARO_WORDS,
                parts: int = 0, gps: Sequence[int] = (0,) * GPS_WORDS) -> bytes:
    """The request's sense block: ADC counts (channels 0.., the rest 0), the MPU-6000's seven
    words (int16 values or their u16 forms), the MS5611's D1 and D2, the parts-alive bits, the
    GPS's solution (gps.sense's thirteen words: signed ones as they are)."""
    adc8 = (list(adc) + [0] * ADC_CHANNELS)[:ADC_CHANNELS]
    if len(imu) != IMU_WORDS or len(baro) != BARO_WORDS:
        raise ValueError(f"imu takes {IMU_WORDS} words and baro {BARO_WORDS}")
    out = bytearray(SENSE_BYTES)
    struct.pack_into(f"<{ADC_CHANNELS}H", out, SENSE_OFFSET["adc"], *adc8)
    struct.pack_into(f"<{BARO_WORDS}I", out, SENSE_OFFSET["baro"], *baro)
    struct.pack_into(f"<{IMU_WORDS}H", out, SENSE_OFFSET["imu"], *(int(v) & 0xFFFF for v in imu))
    struct.pack_into("<H", out, SENSE_OFFSET["parts"], parts)
    if len(gps) != GPS_WORDS:
        raise ValueError(f"gps takes {GPS_WORDS} words")
    struct.pack_into("<3I", out, SENSE_OFFSET["gps_pos"], *(int(v) & 0xFFFFFFFF for v in gps[0:3]))
    struct.pack_into("<3I", out, SENSE_OFFSET["gps_vel"], *(int(v) & 0xFFFFFFFF for v in gps[3:6]))
    struct.pack_into("<I", out, SENSE_OFFSET["gps_epoch_ms"], gps[6])
    struct.pack_into("<3H", out, SENSE_OFFSET["gps_acc"], *gps[7:10])
    struct.pack_into("<3B", out, SENSE_OFFSET["gps_fix"], *gps[10:13])
    return bytes(out)


def as_sense(sense: Sense) -> bytes:
    """A sense block as given, or one made from ADC counts."""
    if isinstance(sense, (bytes, bytearray, memoryview)):
        if len(sense) != SENSE_BYTES:
            raise ValueError(f"a sense block is {SENSE_BYTES} bytes, got {len(sense)}")
        return bytes(sense)
    return sense_block(adc=sense)


def hello_text(*, baud: int, frame: str, vert: str, params: bytes = b"", board_id: int = 0,
               prom: Sequence[int] | None = None) -> bytes:
    """HELLO's payload: the key=value pairs of protocol/lockstep.md. board_id 0 (the paper's
    board) and no PROM say nothing, as before the gyro board."""
    hello = f"baud={baud} frame={frame} vert={vert}"
    if board_id:
        hello += f" board={board_id}"
    if prom is not None:
        if len(prom) != PROM_WORDS or not all(0 <= w <= 0xFFFF for w in prom):
            raise ValueError(f"the MS5611's PROM is {PROM_WORDS} 16-bit words")
        hello += " prom=" + "".join(f"{w:04x}" for w in prom)
    if params:          # the parameter block (protocol/params.py) the board writes into its EEPROM first
        hello += " params=" + params.hex()
    return hello.encode()


def encode_request(kind: int, seq: int, time_us: int, sense: Sense, data: bytes = b"") -> bytes:
    if len(data) > MAX_BYTES:
        raise ValueError(f"at most {MAX_BYTES} bytes per request, got {len(data)}")
    frame = bytearray(REQ.pack(MAGIC, VERSION, kind, seq, time_us, *[0] * _SENSE_VALUES, len(data)))
    frame[SENSE_AT:SENSE_AT + SENSE_BYTES] = as_sense(sense)
    return bytes(frame) + data


def reply_header(buf) -> tuple[int, int, int, int, tuple[int, ...], bytes, int]:
    """(type, seq, time_us, wake_us, pulses, part_cfg, n) of a reply's header (REPLY_HEADER bytes),
    once its magic, version and length are right."""
    magic, version, kind, seq, t, wake, *rest = REPLY.unpack_from(buf)
    n = rest[-1]
    if magic != MAGIC or version != VERSION or n > MAX_BYTES:
        raise BrokeProtocol(f"firmware broke protocol: magic {magic:#x} version {version} length {n}")
    pulses = tuple(rest[:PWM_CHANNELS])
    cfg = bytes(buf[OUT_AT + OUT_OFFSET["part_cfg"]:OUT_AT + OUT_OFFSET["part_cfg"] + PART_CFG_BYTES])
    return kind, seq, t, wake, pulses, cfg, n


def check_framing(kind: int, seq: int, t: int, data: bytes, expect: int, want_seq: int, want_time: int | None) -> None:
    """An ERROR reply, or one of the wrong type, seq or (want_time not None) time echo, raises."""
    if kind == ERROR:
        raise BrokeProtocol(f"firmware reported a protocol error: {data.decode(errors='replace')}")
    if kind != expect or seq != want_seq:
        raise BrokeProtocol(f"firmware broke protocol: reply type {kind:#x} seq {seq}, expected {expect:#x} seq {want_seq}")
    if want_time is not None and t != want_time:
        raise BrokeProtocol(f"firmware broke protocol: time_us = {t}; want {want_time}, the request's")
