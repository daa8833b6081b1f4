"""The radio link, on its own thread: the MAVLink connection (pymavlink's mavutil), the truth
socket, the SIL's control socket, the .tlog.

The connection is whatever `mavutil.mavlink_connection` opens: a serial port (a real XBee
dongle, or the SIL's pty), `udpin:HOST:PORT` (listen, as QGroundControl does for the SIL's UDP
endpoint), `udpout:HOST:PORT` or `tcp:HOST:PORT`. mavutil parses, counts lost packets by
sequence number (`mav_loss`, `mav_count`) and parse errors, and reopens a vanished serial
port (`mavserial.reset`) or TCP peer (`autoreconnect`). A dongle in XBee API mode is an
adapter between the port and mavutil (`ApiModeSerial`): mavutil sees MAVLink only.

The SIL's control channel (protocol/sim_control.py: HEXSIL_SIM_COMMAND to 127.0.0.1 at the control
port, HEXSIL_SIM_COMMAND_ACK back) is a plain UDP socket beside the truth's, never the radio: it
carries what only a simulator can do (the reset), and only while the station flies a SIL.

Everything that can block lives here, never on the UI thread. Until the port is back the
snapshot says link lost, with why. Sends are paced on the link clock: the SIL's simulated
time when its truth channel is heard, the wall clock otherwise, so heartbeats keep their
meaning at any SIL pacing.
"""
from __future__ import annotations

import copy
import math
import os
import re
import select
import socket
import threading
import time
from collections import deque
from pathlib import Path

import serial

from hexsil.protocol import keys as K
from hexsil.protocol.gcs import GcsPacer, gcs_heartbeat
from hexsil.protocol.mav import DIALECT, GCS_COMPID, GCS_SYSID, Decoder, Encoder, install_dialect, mavlink
from hexsil.protocol import sim_control, xbee_api

from hexsil.groundstation.config import GsConfig
from hexsil.groundstation.state import GYRO_BOARD, IN_PROGRESS, RESULTS, Snapshot, ack_text, gyro_dps
from hexsil.groundstation.tlog import TlogWriter

install_dialect()                     # mavutil on the hexsil dialect (before mavutil makes any port)
from pymavlink import mavutil        # noqa: E402

NET_PREFIXES = ("udpin:", "udpout:", "udp:", "udpbcast:", "tcp:", "tcpin:")
REOPEN_S = 0.5                        # how often a lost port is tried again (wall time)
MAX_MSGS_PER_READ = 500               # one pass over the port parses at most this many
RECV_BYTES = 65536                    # one read of the port takes what it holds, up to this
PACE_BASELINE_S = 1.0                 # the SIL's pace (sim s a wall s) is measured over this long
RX_EVERY_S = 0.01                     # the port and the truth socket are read at most this often:
                                      # each pass costs the same at 1 message or 10, and the screen
                                      # draws every ~31 ms (sends do not wait: the UI wakes the thread)


def is_serial(port: str) -> bool:
    return not port.startswith(NET_PREFIXES)


class ApiModeSerial(mavutil.mavserial):
    """A dongle in XBee API mode, as mavutil's serial port: what arrives in 0x90 frames goes to
    mavutil's parser as MAVLink, and what mavutil sends goes out in 0x10 frames."""

    def __init__(self, device: str, baud: int, api_mode: int, **kw) -> None:
        self.api_mode = api_mode
        self.api = xbee_api.ApiParser(api_mode)
        super().__init__(device, baud=baud, **kw)

    def recv(self, n=None) -> bytes:
        raw = self.port.read(4096)
        return b"".join(xbee_api.payload_of(f) or b"" for f in self.api.feed(raw))

    def write(self, buf) -> int:
        return super().write(xbee_api.tx_request(bytes(buf), self.api_mode))


def open_connection(port: str, baud: int, api_mode: int = 0, sysid: int = GCS_SYSID):
    """mavutil's connection for `port` (a serial device, udpin:, udpout:, tcp:), sending as
    `sysid`; raises with a short reason if it cannot be opened now."""
    ids = dict(source_system=sysid, source_component=GCS_COMPID)
    if is_serial(port):
        if os.path.isfile(port):
            raise ValueError(f"{port} is a file, not a serial port")
        if api_mode:
            return ApiModeSerial(port, baud, api_mode, autoreconnect=True, **ids)
        return mavutil.mavserial(port, baud=baud, autoreconnect=True, **ids)
    if api_mode:
        raise ValueError(f"XBee API mode is a serial dongle's; {port} carries MAVLink itself")
    return mavutil.mavlink_connection(port, baud=baud, dialect=DIALECT, autoreconnect=True, retries=0,
                                      **ids)


class RadioLink:
    def __init__(self, cfg: GsConfig) -> None:
        self.cfg = cfg
        self._lock = threading.Lock()
        self._snap = Snapshot(sil_told=cfg.sil)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._conn = None                            # mavutil's connection, while open
        self._conn_lost = False                      # open, but its port vanished: mavutil reopens it
        self._enc = Encoder(cfg.sysid, GCS_COMPID)   # packs what cannot go out, for the log
        self._truth_dec = Decoder()
        self._outbox: list = []                      # messages, sent through mavutil's MAVLink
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
        self._control_sock = None
        self._control_out: list = []                 # HEXSIL_SIM_COMMANDs to send to the SIL
        self._control_enc = Encoder(GCS_SYSID, GCS_COMPID)
        self._control_dec = Decoder()
        self._control_id = 0
        self._expect_restart = False                 # a reboot or reset accepted: the craft's sequence starts over
        if cfg.control_port:
            c = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            c.bind(("127.0.0.1", 0))
            c.setblocking(False)
            self._control_sock = c
        tlog = cfg.tlog or Path("out/gs") / time.strftime("%Y%m%d-%H%M%S.tlog")
        self.tlog = TlogWriter(Path(tlog))
        self._pacer = GcsPacer(1.0, cfg.heartbeat_hz, cfg.manual_hz)   # on the link clock, seconds
        self._last_now = -math.inf
        self._last_hb_rx: float | None = None
        self._rx_times: deque = deque()              # (wall time, messages) of the last second's reads
        self._rx_count = 0
        self._truth_clock: tuple[float, float] | None = None    # (sim time, wall time heard)
        self._pace = 1.0                             # sim seconds a wall second, from the truth samples
        self._pace_ref: tuple[float, float] | None = None   # (sim, wall) the pace is measured from
        self._sim_shown = -math.inf                  # the link clock's latest sim time
        # a send from the UI wakes the radio thread's select at once (without it a key waited up
        # to the 10 ms poll: bench/bench_gs_latency.py)
        self._wake_r, self._wake_w = os.pipe()
        os.set_blocking(self._wake_r, False)
        os.set_blocking(self._wake_w, False)

    # --- from the UI thread -------------------------------------------------------------------
    def start(self) -> None:
        self._thread = threading.Thread(target=self._run, name="radio-link", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._wake()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        for fd in (self._wake_r, self._wake_w):
            os.close(fd)
        self._close_port()
        if self._truth_sock is not None:
            self._truth_sock.close()
        if self._control_sock is not None:
            self._control_sock.close()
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
        self._wake()

    def release(self, code: int) -> None:
        """A motion key let go: inactive at once, no more MANUAL_CONTROL for it (a terminal
        reports no key-up, so a press holds key_hold_s; a test ends a hold here, on its own
        clock: tests/e2e/test_groundstation.py holds 7 for a span of simulated time)."""
        with self._lock:
            self._active.pop(code, None)
        self._wake()

    def arm(self, unlock: bool, force: bool = False) -> None:
        """COMMAND_LONG 400: unlock, lock, or (force) lock in flight: the motors stop, it falls."""
        what = "unlock" if unlock else "FORCED lock" if force else "lock"
        note = f"9 {what}: COMMAND_LONG 400 param1={int(unlock)}" + (f" param2={K.FORCE_CODE}" if force else "")
        self._queue(K.arm_command(unlock, force=force), note)

    def gyro_tcal(self) -> None:
        """COMMAND_LONG 241 param1 3: learn the gyro's temperature calibration (the gyro board, locked)."""
        self._queue(K.gyro_tcal_command(), "t gyro temperature calibration: COMMAND_LONG 241 param1=3")

    def sim_reset(self, force: bool = False) -> bool:
        """Ask the SIL for a reset (its control channel: the craft home, level, at rest, the
        firmware rebooted); force: even while the craft is unlocked. False, and nothing sent,
        without a control channel."""
        return self._to_sil([lambda i: sim_control.reset_request(i, force)], f"r {'FORCED ' if force else ''}reset")

    def _to_sil(self, requests, what: str) -> bool:
        """Requests (each made from its id) on the SIL's control channel, and the command log's line;
        False, and nothing sent, without a control channel."""
        if self._control_sock is None:
            return False
        with self._lock:
            for make in requests:
                self._control_id += 1
                self._control_out.append(make(self._control_id))
            self._snap.commands.append(f"{what}: HEXSIL_SIM_COMMAND to the SIL (udp 127.0.0.1:{self.cfg.control_port})")
        self._wake()
        return True

    def sim_fail_motor(self, motor: int) -> bool:
        """Ask the SIL to fail a motor (its control channel: SIM_ENGINE_MUL 0 on SIM_ENGINE_FAIL's
        bit, 1..6), or with 0 to give every motor back. False, and nothing sent, without a control
        channel."""
        sets = (("SIM_ENGINE_MUL", 0.0), ("SIM_ENGINE_FAIL", float(1 << (motor - 1) if motor else 0)))
        return self._to_sil([lambda i, n=n, v=v: sim_control.param_request(i, n, v) for n, v in sets],
                            f"f {'motor m%d failed' % motor if motor else 'motors back'}")

    def active_keys(self) -> set[int]:
        now = time.monotonic()
        with self._lock:
            return {k for k, until in self._active.items() if until > now}

    def _queue(self, msg, note: str) -> None:
        with self._lock:
            self._outbox.append(msg)
            self._snap.commands.append(note)
        self._wake()

    def _wake(self) -> None:
        try:
            os.write(self._wake_w, b"w")
        except (BlockingIOError, OSError):     # full (it is awake anyway) or closed (stopping)
            pass

    @property
    def connection(self):
        """mavutil's connection (None while the port is not open): its loss counters and state."""
        return self._conn

    # --- the link thread --------------------------------------------------------------------
    def _close_port(self) -> None:
        if self._conn is not None:
            try:
                self._conn.close()
            except Exception:
                pass
            self._conn = None
        self._conn_lost = False

    def _set_state(self, connected: bool, why: str = "") -> None:
        with self._lock:
            self._snap.connected, self._snap.port_error = connected, why[:60]

    def _open_port(self) -> None:
        """Open the port, or (a serial port that vanished) let mavutil reopen it."""
        if self._conn is not None and self._conn_lost:
            try:
                back = self._conn.reset()            # mavserial's reconnect: True once reopened
            except Exception:
                back = False
            if back:
                self._conn_lost = False
                self._conn.last_seq.clear()          # a restarted craft's sequence is no loss
                self._set_state(True)
            return
        try:
            self._conn = open_connection(self.cfg.port, self.cfg.baud, self.cfg.api_mode, self.cfg.sysid)
            self._set_state(True)
        except (serial.SerialException, OSError, ValueError) as exc:
            self._conn = None
            self._set_state(False, _reason(exc))

    def _link_clock(self) -> tuple[float, float]:
        """(now, its seconds a wall second): the SIL's simulated time while its truth channel is
        heard, run on at the SIL's measured pace since the newest sample (read every RX_EVERY_S:
        at 10x pacing the samples alone would step it 100 ms) and never turned back by a sample
        behind that (the pacer would start over); the wall clock otherwise."""
        if self._truth_clock is not None:
            sim_t, heard = self._truth_clock
            age = time.monotonic() - heard
            if age < 1.0:
                t = sim_t + min(age, 2 * RX_EVERY_S) * self._pace
                if self._sim_shown - 1.0 < t < self._sim_shown:
                    t = self._sim_shown
                self._sim_shown = t
                return t, self._pace
        return time.monotonic(), 1.0

    def _heard_truth(self, sim_t: float) -> None:
        """The newest sample, and the SIL's pace measured over PACE_BASELINE_S of wall time (on a
        busy machine samples come in bursts: a pace from two of them can be far off)."""
        now = time.monotonic()
        ref = self._pace_ref
        if ref is None or sim_t < ref[0] or now - ref[1] > 5 * PACE_BASELINE_S:   # first, restarted, a gap
            self._pace_ref = (sim_t, now)
        elif now - ref[1] >= PACE_BASELINE_S:
            self._pace = min(max((sim_t - ref[0]) / (now - ref[1]), 0.01), 1000.0)
            self._pace_ref = (sim_t, now)
        self._truth_clock = (sim_t, now)

    def _periodic(self) -> float:
        """Queue the heartbeat and MANUAL_CONTROL when due; the wall seconds until the next is due
        (the radio thread wakes for it)."""
        now, pace = self._link_clock()
        if now < self._last_now:                          # clocks switched: start over
            self._pacer.reset()
        self._last_now = now
        if self._pacer.heartbeat_due(now):
            with self._lock:
                self._outbox.append(gcs_heartbeat())
        keys = self.active_keys()
        if self._pacer.manual_due(now, bool(keys)):
            with self._lock:
                self._outbox.append(K.manual_control(keys))
        due = self._pacer.next_due(bool(keys))
        return 0.0 if due is None else max(0.0, (due - now) / pace)

    def _write_out(self) -> None:
        with self._lock:
            out, self._outbox = self._outbox, []
        logged = []
        for m in out:
            if self._conn is None or self._conn_lost:
                logged.append(self._enc.pack(m))         # logged, though it could not go out
                continue
            self._conn.mav.send(m)                       # mavutil's sequence numbers
            logged.append(m.get_msgbuf())
            if getattr(self._conn, "portdead", False):   # mavserial: the write failed
                self._lost("write failed")
        self.tlog.write_many(logged)

    def _lost(self, why: str) -> None:
        """The port vanished: a serial port stays mavutil's to reopen (reset); others are reopened."""
        if self._conn is not None and isinstance(self._conn, mavutil.mavserial):
            self._conn_lost = True
        else:
            self._close_port()
        self._set_state(False, why)

    def _on_message(self, m) -> None:
        kind = m.get_type()
        now = time.monotonic()
        s = self._snap
        if kind == "HEARTBEAT":
            self._last_hb_rx = now
            s.armed = bool(m.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        elif kind == "ATTITUDE":
            s.roll, s.pitch, s.yaw = m.roll, m.pitch, m.yaw
            if s.history and m.time_boot_ms / 1000.0 < s.history[-1][0] - 1.0:
                s.history.clear()                   # the craft rebooted: its clock starts over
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
                s.board = m.board          # the paper board's 0 is truncated on the wire: still 0
            else:
                s.board = None
        elif kind == "SYS_STATUS":
            s.sensors_present, s.sensors_health = m.onboard_control_sensors_present, m.onboard_control_sensors_health
            s.sensors_enabled = m.onboard_control_sensors_enabled
        elif kind == "SCALED_PRESSURE":
            s.press_hpa, s.baro_temp_c = m.press_abs, m.temperature / 100
        elif kind == "GPS_RAW_INT":
            s.gps = m
        elif kind == "HOME_POSITION":
            s.home = m
        elif kind == "GLOBAL_POSITION_INT":
            s.position = m
        elif kind == "RAW_IMU":
            # the gyro board's MPU-6000; on the paper's the ADXL335's counts (its accel only)
            s.gyro_dps = gyro_dps(m) if s.board == GYRO_BOARD else None
        elif kind == "COMMAND_ACK":
            text = "COMMAND_ACK " + ack_text(m, self.cfg.sysid)
            mine = m.target_system in (0, self.cfg.sysid)    # an answer to this station
            if mine:
                s.last_ack = text
                s.ack_seq, s.ack_command, s.ack_result = s.ack_seq + 1, m.command, m.result
            waiting = f"COMMAND_ACK {m.command}: {RESULTS[IN_PROGRESS]}"
            if mine and m.result != IN_PROGRESS and waiting in s.commands:   # the outcome replaces "in progress"
                i = len(s.commands) - 1 - list(reversed(s.commands)).index(waiting)
                s.commands[i] = text
            else:
                s.commands.append(text)
            if mine and m.command == mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN and m.result == mavlink.MAV_RESULT_ACCEPTED:
                self._expect_restart = True
        elif kind == "HEXSIL_SIM_COMMAND_ACK":
            s.sim_ack_seq, s.sim_ack_command, s.sim_ack_result = s.sim_ack_seq + 1, m.command, m.result
            s.sim_ack_text = sim_control.text_of(m.text)
            s.commands.append(f"SIL {sim_control.NAMES.get(m.command, m.command)}: "
                              f"{RESULTS.get(m.result, m.result)}: {s.sim_ack_text}")
            if m.command == sim_control.RESET and m.result == mavlink.MAV_RESULT_ACCEPTED:
                self._expect_restart = True
                s.trail.clear()                     # back home: the old path is another flight's

    def _read_port(self) -> None:
        conn, msgs = self._conn, []
        try:
            while len(msgs) < MAX_MSGS_PER_READ:
                data = conn.recv(RECV_BYTES)
                for m in _parse(conn, data, self._before_post):
                    if m.get_type() != "BAD_DATA":
                        msgs.append(m)
                if not data:
                    break
        except (serial.SerialException, OSError, TypeError, ValueError) as exc:
            self._lost(f"port vanished ({_reason(exc)})" if not isinstance(exc, TypeError) else "port vanished")
        if not msgs:
            return
        now = time.monotonic()
        self.tlog.write_many([m.get_msgbuf() for m in msgs])
        with self._lock:
            for m in msgs:
                self._on_message(m)
            self._rx_times.append((now, len(msgs)))
            self._rx_count += len(msgs)
            while now - self._rx_times[0][0] >= 1.0:
                self._rx_count -= self._rx_times.popleft()[1]
            self._snap.packets_per_s = self._rx_count
            self._snap.rx_errors = conn.mav.total_receive_errors
            got, lost = conn.mav_count, conn.mav_loss           # mavutil's, by sequence number
            self._snap.quality = 100.0 * got / (got + lost) if got else 0.0

    def _before_post(self, conn, m) -> None:
        """A craft that rebooted numbers its messages from 0 again: after an accepted reboot or
        reset, its first message numbered 0 starts the count over (mavutil would count the jump
        as lost packets)."""
        if self._expect_restart and m.get_seq() == 0 and m.get_srcSystem() == 1:
            self._expect_restart = False
            conn.last_seq.clear()

    def _write_control(self) -> None:
        with self._lock:
            out, self._control_out = self._control_out, []
        for m in out:
            try:
                self._control_sock.sendto(self._control_enc.pack(m), ("127.0.0.1", self.cfg.control_port))
            except OSError as exc:
                with self._lock:
                    self._snap.commands.append(f"SIL control: not sent ({_reason(exc)})")

    def _read_control(self) -> None:
        while True:
            try:
                data = self._control_sock.recv(4096)
            except (BlockingIOError, InterruptedError):
                return
            except OSError as exc:                   # ICMP: nobody at the SIL's control port
                with self._lock:
                    self._snap.commands.append(f"SIL control: no answer ({_reason(exc)}): is this a SIL?")
                continue
            m = self._control_dec.frame(data)
            if m is not None and m.get_type() == "HEXSIL_SIM_COMMAND_ACK":
                with self._lock:
                    self._on_message(m)

    def _read_truth(self) -> None:
        """Every sample waiting; the newest is decoded (the pose shown, the trail's next point,
        the link clock), the older ones of the pass skipped: at 5x pacing they come at 250 Hz."""
        datagrams = []
        while len(datagrams) < 1000:
            try:
                datagrams.append(self._truth_sock.recv(4096))
            except (BlockingIOError, OSError):
                break
        for data in reversed(datagrams):
            m = self._truth_dec.frame(data)         # (a datagram is one frame: no stream parsing)
            if m is not None and m.get_type() == "HEXSIL_TRUTH":
                with self._lock:
                    s = self._snap
                    s.truth = m
                    if not s.trail or math.dist(s.trail[-1], (m.x, m.y, -m.z)) > 0.05:
                        s.trail.append((m.x, m.y, -m.z))
                self._heard_truth(m.time_usec / 1e6)
                return

    def _fd(self):
        """What select waits on for the port: its fd, or None (closed, lost, or no fd)."""
        if self._conn is None or self._conn_lost:
            return None
        fd = getattr(self._conn, "fd", None)
        return fd if isinstance(fd, int) and fd >= 0 else None

    def _run(self) -> None:
        next_open = last_rx = 0.0
        while not self._stop.is_set():
            if (self._conn is None or self._conn_lost) and time.monotonic() >= next_open:
                self._open_port()
                next_open = time.monotonic() + REOPEN_S
            send_wait = self._periodic()
            self._write_out()
            if self._control_out:
                self._write_control()
            port_fd = self._fd()
            rx_wait = last_rx + RX_EVERY_S - time.monotonic()
            if rx_wait > 0:                  # read a moment ago: only a send wakes it before then
                fds, timeout = [], rx_wait
            else:
                fds, timeout = [x for x in (port_fd, self._truth_sock, self._control_sock) if x is not None], 0.01
            timeout = min(timeout, send_wait)     # (at high pacing a send is due sooner)
            try:
                ready = select.select(fds + [self._wake_r], [], [], timeout)[0]
            except (OSError, ValueError):
                ready = []
                self._lost("port vanished")
            if self._wake_r in ready:
                try:
                    os.read(self._wake_r, 4096)
                except BlockingIOError:
                    pass
            if port_fd is not None and port_fd in ready:
                last_rx = time.monotonic()
                self._read_port()
            if self._truth_sock is not None and self._truth_sock in ready:
                last_rx = time.monotonic()
                self._read_truth()
            if self._control_sock is not None and self._control_sock in ready:
                self._read_control()

def _parse(conn, data, before_post=None) -> list:
    """What `data` (a read of conn) completes, as mavutil's recv_msg would give it, message by
    message: its version switch, its parser, and post_message's bookkeeping (loss by sequence,
    the last message of each type). recv_msg itself reads a few bytes a call (a header, then the
    rest): three reads a message, where one read takes all that has arrived."""
    if data and conn.first_byte:
        conn.auto_mavlink_version(data)
    got = conn.mav.parse_buffer(data) or []
    for m in got:
        if before_post is not None:
            before_post(conn, m)
        conn.post_message(m)
    return got


def _reason(exc: BaseException) -> str:
    """A port error in a few words, without the port's name (shown beside it):
    "[Errno 2] could not open port x: [Errno 2] No such file or directory: 'x'" -> "No such file or directory"."""
    text = getattr(exc, "strerror", None) or str(exc) or type(exc).__name__
    return re.sub(r": '[^']*'$", "", text.rsplit("] ", 1)[-1].split(": [Errno")[0])
