"""The radio link, on its own thread: the serial port, the truth socket, the .tlog.

Everything that can block lives here, never on the UI thread. The port is reopened whenever
it vanishes (a dongle pulled out, the SIL stopped); until then the snapshot says link lost.
Sends are paced on the link clock: the SIL's simulated time when its truth channel is
heard, the wall clock otherwise, so heartbeats keep their meaning at any SIL pacing.
"""
from __future__ import annotations

import copy
import math
import select
import socket
import threading
import time
from pathlib import Path

import serial

from hexsil.protocol import keys as K
from hexsil.protocol.gcs import GcsPacer, gcs_heartbeat
from hexsil.protocol.mav import GCS_COMPID, GCS_SYSID, Decoder, Encoder, mavlink
from hexsil.protocol import xbee_api

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.state import RESULTS, Snapshot
from hexsil.groundstation.tlog import TlogWriter


class RadioLink:
    def __init__(self, cfg: GsConfig) -> None:
        self.cfg = cfg
        self._lock = threading.Lock()
        self._snap = Snapshot()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._port: serial.Serial | None = None
        self._enc = Encoder(GCS_SYSID, GCS_COMPID)
        self._dec = Decoder()
        self._truth_dec = Decoder()
        self._api = xbee_api.ApiParser(cfg.api_mode) if cfg.api_mode else None
        self._outbox: list[bytes] = []
        self._active: dict[int, float] = {}          # motion key -> wall time it stops being active
        self._truth_sock = None
        self.truth_note = ""
        if cfg.truth_port:
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            try:
                s.bind(("127.0.0.1", cfg.truth_port))
                s.setblocking(False)
                self._truth_sock = s
            except OSError as exc:     # another listener has it: fly on telemetry alone
                s.close()
                self.truth_note = f"truth port {cfg.truth_port} unavailable ({exc.strerror})"
        tlog = cfg.tlog or Path("out/gs") / time.strftime("%Y%m%d-%H%M%S.tlog")
        self.tlog = TlogWriter(Path(tlog))
        self._pacer = GcsPacer(1.0, cfg.heartbeat_hz, cfg.manual_hz)   # on the link clock, seconds
        self._last_now = -math.inf
        self._last_hb_rx: float | None = None
        self._rx_times: list[float] = []
        self._seq_expected: int | None = None
        self._seq_got = self._seq_lost = 0
        self._truth_clock: tuple[float, float] | None = None    # (sim time, wall time heard)

    # --- from the UI thread -------------------------------------------------------------------
    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="radio-link", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        self._close_port()
        if self._truth_sock is not None:
            self._truth_sock.close()
        self.tlog.close()

    def snapshot(self) -> Snapshot:
        with self._lock:
            s = copy.copy(self._snap)
            s.commands = list(self._snap.commands)
            s.history = list(self._snap.history)
            s.trail = list(self._snap.trail)
        now = time.monotonic()
        s.heartbeat_age = None if self._last_hb_rx is None else now - self._last_hb_rx
        s.link_lost = not s.connected or s.heartbeat_age is None or s.heartbeat_age > self.cfg.link_lost_s
        return s

    def press(self, code: int) -> None:
        """A key from the keyboard: 9 unlocks or locks (the app asks first in flight); motion
        keys become active for a while."""
        k = K.KEYS[code]
        if k.wire == "arm_toggle":
            self.arm(not self.snapshot().armed)
            return
        with self._lock:
            new = code not in self._active
            self._active[code] = time.monotonic() + self.cfg.key_hold_s
            if new:
                self._snap.commands.append(f"{code} {k.name}: MANUAL_CONTROL {k.axis}={k.sign * K.FULL_SCALE:+d}")
        self._pacer.manual_now()                # send at once

    def arm(self, unlock: bool, force: bool = False) -> None:
        """COMMAND_LONG 400: unlock, lock, or (force) lock in flight: the motors stop, it falls."""
        what = "unlock" if unlock else "FORCED lock" if force else "lock"
        note = f"9 {what}: COMMAND_LONG 400 param1={int(unlock)}" + (f" param2={K.FORCE_CODE}" if force else "")
        self._queue(K.arm_command(unlock, force=force), note)

    def active_keys(self) -> set[int]:
        now = time.monotonic()
        with self._lock:
            return {k for k, until in self._active.items() if until > now}

    def _queue(self, msg, note: str) -> None:
        with self._lock:
            self._outbox.append(self._enc.pack(msg))
            self._snap.commands.append(note)

    # --- the link thread --------------------------------------------------------------------
    def _close_port(self) -> None:
        if self._port is not None:
            try:
                self._port.close()
            except Exception:
                pass
            self._port = None

    def _open_port(self) -> None:
        try:
            self._port = serial.Serial(self.cfg.port, self.cfg.baud, timeout=0)
            with self._lock:
                self._snap.connected, self._snap.port_error = True, ""
        except (serial.SerialException, OSError, ValueError) as exc:
            self._port = None
            with self._lock:
                self._snap.connected, self._snap.port_error = False, str(exc).split(":")[0][:60]

    def _link_clock(self) -> float:
        if self._truth_clock is not None:
            sim_t, heard = self._truth_clock
            if time.monotonic() - heard < 1.0:
                return sim_t
        return time.monotonic()

    def _periodic(self) -> None:
        now = self._link_clock()
        if now < self._last_now:                          # clocks switched: start over
            self._pacer.reset()
        self._last_now = now
        if self._pacer.heartbeat_due(now):
            with self._lock:
                self._outbox.append(self._enc.pack(gcs_heartbeat()))
        keys = self.active_keys()
        if self._pacer.manual_due(now, bool(keys)):
            with self._lock:
                self._outbox.append(self._enc.pack(K.manual_control(keys)))

    def _write_out(self) -> None:
        with self._lock:
            out, self._outbox = self._outbox, []
        for raw in out:
            self.tlog.write(raw)
            data = xbee_api.tx_request(raw, self.cfg.api_mode) if self.cfg.api_mode else raw
            if self._port is not None:
                try:
                    self._port.write(data)
                except (serial.SerialException, OSError):
                    self._lost("write failed")
                    return

    def _lost(self, why: str) -> None:
        self._close_port()
        with self._lock:
            self._snap.connected, self._snap.port_error = False, why

    def _on_message(self, m) -> None:
        kind = m.get_type()
        now = time.monotonic()
        s = self._snap
        if m.get_srcSystem() == 1:
            seq = m.get_seq()
            if self._seq_expected is not None:
                gap = (seq - self._seq_expected) % 256
                self._seq_lost += gap if gap < 128 else 0
            self._seq_expected = (seq + 1) % 256
            self._seq_got += 1
        if kind == "HEARTBEAT":
            self._last_hb_rx = now
            s.armed = bool(m.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        elif kind == "ATTITUDE":
            s.roll, s.pitch, s.yaw = m.roll, m.pitch, m.yaw
            alt = -s.truth.z if s.truth is not None else 0.0
            s.history.append((m.time_boot_ms / 1000.0, math.degrees(m.roll), math.degrees(m.pitch), alt))
        elif kind == "HEXSIL_ROTORS":
            s.rpm, s.pulse_us = tuple(m.rpm_cmd), tuple(m.pulse_us)
        elif kind == "HEXSIL_STATE":
            s.phase, s.failsafe, s.fc_parse_errors, s.landed = m.phase, m.failsafe, m.parse_errors, bool(m.landed)
            if m.clock_hz:                 # 0: a firmware without the clock check (no extension)
                s.clock_hz, s.clock_ok = m.clock_hz, bool(m.clock_ok)
                s.held, s.level_refusals = bool(m.held), m.level_refusals
                if m.phase >= 2:          # standby and on: that unlock went through
                    s.level_refusals_ok = m.level_refusals
                s.level_refused = m.level_refusals > s.level_refusals_ok
                s.crash, s.crash_count = m.crash, m.crash_count     # 0: none, or no crash check
        elif kind == "COMMAND_ACK":
            s.last_ack = f"COMMAND_ACK {m.command}: {RESULTS.get(m.result, m.result)}"
            s.ack_seq, s.ack_command, s.ack_result = s.ack_seq + 1, m.command, m.result
            s.commands.append(s.last_ack)

    def _read_port(self) -> None:
        try:
            data = self._port.read(4096)
        except (serial.SerialException, OSError, TypeError):
            self._lost("port vanished")
            return
        if not data:
            return
        if self._api is not None:
            data = b"".join(xbee_api.payload_of(f) or b"" for f in self._api.feed(data))
        msgs = self._dec.feed(data)
        now = time.monotonic()
        with self._lock:
            for m in msgs:
                self.tlog.write(m.get_msgbuf())
                self._on_message(m)
            self._rx_times = [t for t in self._rx_times if now - t < 1.0] + [now] * len(msgs)
            self._snap.packets_per_s = len(self._rx_times)
            self._snap.rx_errors = self._dec.mav.total_receive_errors
            total = self._seq_got + self._seq_lost
            self._snap.quality = 100.0 * self._seq_got / total if total else 0.0

    def _read_truth(self) -> None:
        while True:
            try:
                data = self._truth_sock.recv(4096)
            except (BlockingIOError, OSError):
                return
            for m in self._truth_dec.feed(data):
                if m.get_type() == "HEXSIL_TRUTH":
                    with self._lock:
                        s = self._snap
                        s.truth = m
                        if not s.trail or math.dist(s.trail[-1], (m.x, m.y, -m.z)) > 0.05:
                            s.trail.append((m.x, m.y, -m.z))
                    self._truth_clock = (m.time_usec / 1e6, time.monotonic())

    def _run(self) -> None:
        next_open = 0.0
        while not self._stop.is_set():
            if self._port is None and time.monotonic() >= next_open:
                self._open_port()
                next_open = time.monotonic() + 0.5
            self._periodic()
            if self._port is not None:
                self._write_out()
            else:
                with self._lock:
                    dropped, self._outbox = self._outbox, []
                for raw in dropped:                         # logged, though they could not go out
                    self.tlog.write(raw)
            fds = [s for s in (self._port, self._truth_sock) if s is not None]
            try:
                ready = select.select(fds, [], [], 0.01)[0] if fds else []
            except (OSError, ValueError):
                ready = []
                self._lost("port vanished")
            if self._port is not None and self._port in ready:
                self._read_port()
            if self._truth_sock is not None and self._truth_sock in ready:
                self._read_truth()
            if not fds:
                time.sleep(0.01)
