"""Drives the host-built firmware through the lockstep protocol, as a ground station would
talk to it, with synthetic accelerometer counts (no plant): for firmware-logic tests."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from hexsil.protocol import keys as K
from hexsil.sil.airframe import load_airframe
from hexsil.protocol.gcs import gcs_heartbeat
from hexsil.protocol.mav import Decoder, Encoder, mavlink
from hexsil.sil.backends.process import FirmwareProcess
from hexsil.sil.link.uart_rate import F_CPU, uart_frame_ns

CONTROL_DT_US = 2500        # the firmware's tick (firmware/config.toml [timing] control_hz = 400)


def level_seat(h: "Harness") -> tuple:
    """Level and at rest: 0 g, 0 g, -1 g (409 counts at 3.3 V and AREF 3.3 V). 0 g is exactly
    512.0 counts, a count boundary, so the real part's noise dithers x and y between 511 and
    512; so does this, deterministically, from one control tick to the next (the firmware
    samples only at its ticks: a dither at the harness's own step would alias against them)."""
    d = (h.t_us // CONTROL_DT_US) % 2
    return (511 + d, 512 - d, 409)


_ESC = load_airframe("paper_table1").esc
_CURVE_US, _CURVE_RPM = np.array(_ESC.curve_us, float), np.array(_ESC.curve_rpm, float)


def in_flight(h: "Harness") -> tuple:
    """Free flight: the ADXL335 reads thrust over mass on z, whatever the tilt: the thrust of the
    pulses the firmware writes now, each through the airframe's ESC curve (no motor lag); through
    the takeoff pulse, its ~4.5 g (so the firmware knows the craft is free, not on the seat); at
    the start and standby pulses, standing: 1 g."""
    pulse_us = np.asarray(h.last_pulse, float) / 2.0
    if pulse_us.max() <= 1144.0:            # start or standby pulses: standing on the ground, 1 g
        g = 1.0
    else:
        rpm = np.interp(pulse_us, _CURVE_US, _CURVE_RPM)
        g = float((2.3e-7 * rpm * rpm).sum()) / 3.5 / 9.80665
    d = (h.t_us // CONTROL_DT_US) % 2
    return (511 + d, 512 - d, int((1.65 - 0.33 * g) * 1024 / 3.3))


# The first PWM frame (0-2.5 ms) starts before the firmware writes its first widths: no pulse
# (0) on every board (firmware/hal/host/host_board.c, the timers' double buffering). `pulses`
# holds the frames after it; step() checks the first.
FIRST_FRAME_END_US = CONTROL_DT_US


@dataclass(frozen=True)
class Firmware:
    """What to run: a lockstep binary and its arguments (the emulated board takes the ELF)."""
    binary: object
    args: tuple = ()
    timeout_s: float = 5.0          # the transport's liveness limit (longer while gdb holds the core)


@dataclass
class Received:
    t_us: int
    msg: object


@dataclass
class Harness:
    binary: object                      # a path, or a Firmware
    baud: int = 57600
    frame: str = "x"
    # the paper's open-loop collective: these readings are no plant (in_flight's thrust is the collective
    # the telemetry last reported), so the vertical law would fly against its own echo; the law is
    # flown through the plant in tests/sil/test_vertical.py (the failsafe's descent uses it either way)
    vert_mode: str = "paper"
    dt_us: int = 1000
    adc: Callable[["Harness"], tuple] = in_flight
    t_us: int = 0
    rx: list[Received] = field(default_factory=list)
    pulses: list[tuple[int, tuple]] = field(default_factory=list)
    tx_bytes: int = 0
    tx_log: list[bytes] = field(default_factory=list)   # each exchange's bytes from the firmware
    last_send_us: int = 0
    sent_log: bytearray = field(default_factory=bytearray)   # every byte handed to the firmware's line
    params: bytes = b""                 # a parameter block for the board's EEPROM (protocol/params.py)
    env: dict | None = None             # the firmware process's environment (HEXSIL_EEPROM: its image file)

    def __post_init__(self) -> None:
        fw = self.binary if isinstance(self.binary, Firmware) else Firmware(self.binary)
        self.fw = FirmwareProcess(fw.binary, baud=self.baud, frame=self.frame, vert_mode=self.vert_mode, args=fw.args,
                                  timeout_s=fw.timeout_s, params=self.params, env=self.env)
        self.enc = Encoder()
        self.dec = Decoder()
        self._outbox = b""
        self.last_pulse = (1880,) * 6
        # the firmware's UART, at the rate its UBRR gives, paces what the harness hands over
        self.byte_us = uart_frame_ns(F_CPU, self.baud) / 1000
        self.line_free_us = 0.0
        self._last: dict[str, object] = {}      # the newest message of each kind (in_flight asks each step)

    def close(self) -> int:
        return self.fw.close()

    # --- time -------------------------------------------------------------------------
    def step(self) -> None:
        self.t_us += self.dt_us
        data, self._outbox = self._outbox[:1024], self._outbox[1024:]
        if data:
            self.sent_log += data
            self.line_free_us = max(self.line_free_us, self.t_us) + len(data) * self.byte_us
        r = self.fw.step(self.t_us, self.adc(self), data)
        self.last_pulse = r.pulse_halfus
        if self.t_us >= FIRST_FRAME_END_US:
            self.pulses.append((self.t_us, r.pulse_halfus))
        else:
            assert r.pulse_halfus == (0,) * 6, "the first PWM frame runs before the firmware sets a width"

        self.tx_bytes += len(r.tx)
        self.tx_log.append(r.tx)
        for m in self.dec.feed(r.tx):
            self.rx.append(Received(self.t_us, m))
            self._last[m.get_type()] = m

    def run(self, seconds: float, every: Callable[["Harness"], None] | None = None, period_s: float = 0.05) -> None:
        steps = round(seconds * 1e6 / self.dt_us)
        per = max(1, round(period_s * 1e6 / self.dt_us))
        for i in range(steps):
            if every is not None and i % per == 0:
                every(self)
            self.step()

    # --- ground station ---------------------------------------------------------------------
    def send(self, msg_or_bytes) -> None:
        self.last_send_us = self.t_us
        self._outbox += msg_or_bytes if isinstance(msg_or_bytes, bytes) else self.enc.pack(msg_or_bytes)

    def heartbeat(self) -> None:
        self.send(gcs_heartbeat())

    def unlock(self, unlock: bool = True) -> None:
        self.send(K.arm_command(unlock))

    def hold(self, codes: set[int], seconds: float) -> None:
        """Hold motion keys: MANUAL_CONTROL at 20 Hz, as the ground station does."""
        self.run(seconds, every=lambda h: h.send(K.manual_control(codes)), period_s=0.05)

    def keypad(self, key: int, seconds: float, gap_s: float = 0.05, heartbeats: bool = False,
               heartbeat_after_s: float | None = None, frame: bytes | None = None) -> None:
        """A key held on the paper's keypad: the digit alone on the line every gap_s (a keypad
        run, protocol/keys.toml [raw]); with `heartbeats`, a ground station's at 1 Hz between,
        half a gap after a digit, or heartbeat_after_s after one (a cadence that divides a second
        keeps that phase: a keypad's 50 ms, a terminal's 1/30 s). `frame` sends those bytes in the
        heartbeat's place (a bad frame, say). A digit and a heartbeat due in the same step go in
        that order, back to back; one due while the line is busy waits for it (line pacing)."""
        heartbeats = heartbeats or heartbeat_after_s is not None or frame is not None
        hb_us = (gap_s / 2 if heartbeat_after_s is None else heartbeat_after_s) * 1e6
        t0, gap_us = self.t_us, gap_s * 1e6
        n_key = n_hb = 0
        for _ in range(round(seconds * 1e6 / self.dt_us)):
            t = self.t_us - t0
            if t >= n_key * gap_us:
                self.send(str(key).encode())
                n_key += 1
            if heartbeats and t >= hb_us + n_hb * 1e6:
                if frame is None:
                    self.heartbeat()
                else:
                    self.send(frame)
                n_hb += 1
            self.step()

    def wait_line(self) -> None:
        """Run until everything sent has crossed the firmware's UART and been read (two ticks
        after the line's last stop bit: hal/sim/uart_timing.h)."""
        while self._outbox or self.t_us < self.line_free_us + 2 * CONTROL_DT_US:
            self.step()

    def idle(self, seconds: float) -> None:
        """No keys, link alive: heartbeats at 1 Hz."""
        self.run(seconds, every=lambda h: h.heartbeat(), period_s=1.0)

    # --- what came back -----------------------------------------------------------------
    def messages(self, kind: str, since_us: int = 0) -> list:
        return [r.msg for r in self.rx if r.msg.get_type() == kind and r.t_us >= since_us]

    def last(self, kind: str):
        return self._last.get(kind)

    def pulse_us(self) -> tuple[float, ...]:
        return tuple(p / 2 for p in self.last_pulse)

    def fly(self) -> None:
        """Unlock, wait out the ESC start, take off with a short ascend, settle flying."""
        self.unlock()
        self.idle(1.6)
        self.hold({7}, 0.05)
        self.idle(0.3)
