"""The plant's side of the lockstep frames (protocol/lockstep.md), shared by every transport and
backend. The layout itself is protocol/lockstep.toml, generated into
hexsil.protocol.generated.lockstep_layout (the C side into protocol/generated/c/lockstep_layout.h);
its names are re-exported here. This module adds the request encoder, the reply decoder that
checks a reply's framing, and `StepReply`, what every backend's step returns.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from hexsil.protocol.generated.lockstep_layout import (  # noqa: F401  (re-exported)
    ADC_CHANNELS, BYE, ERROR, EXIT_FAULT, EXIT_IO, EXIT_LOAD, EXIT_SEQUENCE, EXIT_VERSION, HELLO, HELLO_ACK, MAGIC,
    MAILBOX_ENV, MAILBOX_FW_SPIN_FLAT_OUT, MAILBOX_MAP_BYTES, MAILBOX_OFFSET, MAX_BYTES,
    PLANTSIDE_BAD_FIELDS, PLANTSIDE_BROKE, PLANTSIDE_DIED, PLANTSIDE_HUNG, PWM_CHANNELS,
    REBOOT, REBOOT_ACK, REPLY, REPLY_FRAME, REPLY_HEADER, REQ, REQ_FRAME, REQ_HEADER, STEP, STEP_ACK, VERSION,
)

ACK = {HELLO: HELLO_ACK, STEP: STEP_ACK, REBOOT: REBOOT_ACK}      # the reply each request kind expects


@dataclass(frozen=True)
class StepReply:
    time_us: int
    wake_us: int
    pulse_halfus: tuple[int, ...]
    tx: bytes

    @property
    def pulse_us(self) -> tuple[float, ...]:
        return tuple(p / 2.0 for p in self.pulse_halfus)


class BrokeProtocol(Exception):
    """A reply whose framing is wrong; the message says how (the backend adds status and stderr)."""


def encode_request(kind: int, seq: int, time_us: int, adc: Sequence[int], data: bytes = b"") -> bytes:
    if len(data) > MAX_BYTES:
        raise ValueError(f"at most {MAX_BYTES} bytes per request, got {len(data)}")
    adc8 = (list(adc) + [0] * ADC_CHANNELS)[:ADC_CHANNELS]
    return REQ.pack(MAGIC, VERSION, kind, seq, time_us, *adc8, len(data)) + data


def reply_header(buf) -> tuple[int, int, int, int, tuple[int, ...], int]:
    """(type, seq, time_us, wake_us, pulses, n) of a reply's header (REPLY_HEADER bytes), once its
    magic, version and length are right."""
    magic, version, kind, seq, t, wake, *rest = REPLY.unpack_from(buf)
    pulses, n = tuple(rest[:PWM_CHANNELS]), rest[PWM_CHANNELS]
    if magic != MAGIC or version != VERSION or n > MAX_BYTES:
        raise BrokeProtocol(f"firmware broke protocol: magic {magic:#x} version {version} length {n}")
    return kind, seq, t, wake, pulses, n


def check_framing(kind: int, seq: int, t: int, data: bytes, expect: int, want_seq: int, want_time: int | None) -> None:
    """An ERROR reply, or one of the wrong type, seq or (want_time not None) time echo, raises."""
    if kind == ERROR:
        raise BrokeProtocol(f"firmware reported a protocol error: {data.decode(errors='replace')}")
    if kind != expect or seq != want_seq:
        raise BrokeProtocol(f"firmware broke protocol: reply type {kind:#x} seq {seq}, expected {expect:#x} seq {want_seq}")
    if want_time is not None and t != want_time:
        raise BrokeProtocol(f"firmware broke protocol: time_us = {t}; want {want_time}, the request's")
