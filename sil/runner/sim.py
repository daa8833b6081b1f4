"""The SIL: plant, firmware backend, XBee link, and the ground side (a pty, a scripted ground
station, or both), in lockstep on simulated time.

The plant owns time. Physics advances in fixed steps straight to the next event: the
firmware's wake-up, a byte due out of the link, the scripted ground station's next send, a
truth sample. There the firmware gets the ADC counts and the bytes that reached it and
answers with six pulses and what it sent. Pacing to wall time is an option of this loop only
(`pacing`: 0 = as fast as possible, 1.0 = real time); it decides when to sleep, never what
happens, so every pacing flies the same flight.

The control channel (control.py) acts between exchanges: a reset (the plant back to its initial
state, the firmware rebooted on its board) or a SIM_* parameter, at the firmware's next exchange,
from the control socket, a scenario or the Python API (`reset`, `set_sim_param`).
"""
from __future__ import annotations

import ctypes
import time
from dataclasses import MISSING, dataclass, field, fields, replace
from pathlib import Path

import numpy as np

from hexsil.protocol.frame_mode import FrameMode
from hexsil.protocol.params import CONTROL_TICK_NS, block_of as fw_param_block
from hexsil.protocol.vert_mode import VertMode
from hexsil.sil.airframe import DEFAULT_AIRFRAME, load_airframe
from hexsil.sil.airframe.board import load_board
from hexsil.sil.backends import BACKENDS, AvrOptions, open_backend
from hexsil.sil.runner import framing
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.runner.control import (ACCEPTED, DENIED, UNSUPPORTED, ControlLog, ControlRequest, ControlResult,
                                       ControlServer, FirmwareReports, queued)
from hexsil.sil.runner.fastloop import (DOWNLINK_CAP, FIRMWARE_BROKE_PROTOCOL, FIRMWARE_FAILED, RX_MAX,
                                        STOPPED_AT_BOUNDARY, TX_MAX, make_fast_loop)
from hexsil.sil.backends.process import StepReply
from hexsil.sil.backends.reply_check import describe
from hexsil.ranges import DT, PACING, SEED, UDP_PORT, Range
from hexsil.sil.plant import Plant, PlantConfig, SimParams, Truth
from hexsil.sil.link.dongle import GroundDongle
from hexsil.sil.link.pty_port import PtyPort
from hexsil.sil.link.udp_port import parse_host_port
from hexsil.sil.plant.truth import TruthPublisher
from hexsil.sil.link.xbee import LinkConfig, XBeeLink
from hexsil.defaults import NS

TRUTH_HZ = Range(1.0, 1000.0, "Hz")
MAX_STEP = Range(1e-4, 1.0, "s")


def check_physics_step(what: str, dt) -> float:
    """dt if the SIL can fly it: in DT's range, and a whole divisor of the firmware's control
    tick, so that every wake-up falls on a physics step and every backend ticks on the same
    state (docs/sil.md). Else ValueError naming `what`, the value and what is allowed."""
    dt = DT.check(what, dt)
    ns = dt * 1e9
    if abs(ns - round(ns)) > 1e-3 or CONTROL_TICK_NS % round(ns):
        tick_ms = CONTROL_TICK_NS / 1e6
        raise ValueError(f"{what} = {dt!r}: want a physics step that divides the firmware's {tick_ms:g} ms "
                         f"control tick (e.g. 0.0005 s, 2 kHz; or 0.00025, 0.00125, 0.0025)")
    return dt


@dataclass(frozen=True)
class SimConfig:
    """One SIL run. The plant's and the link's settings are theirs (PlantConfig, LinkConfig),
    nested, not repeated; `SimConfig.of(...)` takes them flat, as a scenario's [sim] table does."""
    airframe: str = DEFAULT_AIRFRAME
    frame: FrameMode | None = None        # any spelling (x, plus, hexa_x, ...); default: the airframe's
    vert_mode: VertMode = VertMode.RATE   # what keys 7/8 command: "rate" (a climb rate) or "paper" (its collective)
    plant: PlantConfig = field(default_factory=PlantConfig)    # dt, mount, seed, params, ...
    link: LinkConfig = field(default_factory=LinkConfig)       # baud, latency, loss, ... (seed 0: the plant's)
    backend: str = "process"
    asan: bool = False
    avr: AvrOptions = AvrOptions()        # the avr backend's board: its clock, gdb server, VCD, profile
    pacing: float = 0.0                   # 0: as fast as possible; 1.0: real time
    truth_port: int | None = None         # UDP port on 127.0.0.1 for HEXSIL_TRUTH
    control_port: int | None = None       # UDP port on 127.0.0.1 for the control channel (HEXSIL_SIM_COMMAND)
    control_log: str | None = None        # a new file: the control requests that acted, at their simulated time
    truth_hz: float = 50.0
    pty_link: str | None = None           # symlink for the ground-side pty; None: no pty
    udp_out: tuple[tuple[str, int], ...] = ()   # UDP peers on the ground-side dongle ("HOST:PORT" or pairs)
    max_step_s: float = 0.005             # with a pty: look at it at least this often (simulated)
    fast: bool = True                     # the compiled inner loop where the backend allows it
    fw_params: tuple = ()                 # firmware parameters (NAME, VALUE) for its EEPROM (--params FILE); (): defaults
    firmware_board: str = ""              # the board the firmware is built for; "": the craft's (plant.board)

    def __post_init__(self) -> None:
        if self.backend not in BACKENDS:
            raise ValueError(f"backend {self.backend!r} unknown; choose one of {', '.join(BACKENDS)}")
        if self.asan and self.backend == "avr":
            raise ValueError("--asan builds the host firmware; the avr backend runs the AVR ELF (choose one)")
        if self.avr.active and self.backend != "avr":
            raise ValueError("the emulated board's options (its clock, --gdb, --vcd, --profile) need --backend avr")
        if self.frame is not None:
            object.__setattr__(self, "frame", FrameMode.parse(self.frame))
        object.__setattr__(self, "vert_mode", VertMode.parse(self.vert_mode))
        object.__setattr__(self, "fw_params", tuple(dict(self.fw_params).items()))
        if self.firmware_board:
            load_board(self.firmware_board)            # an unknown board: BoardError (a ValueError) naming the boards
        fw_param_block(self.fw_params)                  # a name or value the firmware would refuse: ValueError now
        PACING.check("pacing", self.pacing)
        SEED.check("seed", self.plant.seed)
        check_physics_step("dt", self.plant.dt)
        if self.truth_port is not None:
            UDP_PORT.check("truth_port", self.truth_port)
        if self.control_port is not None:
            UDP_PORT.check("control_port", self.control_port)
            if self.control_port == self.truth_port:
                raise ValueError(f"control_port = truth_port = {self.control_port}: the control channel needs its own "
                                 f"port (the default is the truth port + 1)")
        TRUTH_HZ.check("truth_hz", self.truth_hz)
        MAX_STEP.check("max_step_s", self.max_step_s)
        if isinstance(self.udp_out, str):
            raise ValueError(f"udp_out = {self.udp_out!r}: want a list of \"HOST:PORT\"")
        object.__setattr__(self, "udp_out", tuple(
            parse_host_port(u) if isinstance(u, str) else parse_host_port(f"{u[0]}:{u[1]}") for u in self.udp_out))

    @property
    def seed(self) -> int:
        return self.plant.seed

    @classmethod
    def of(cls, **settings) -> "SimConfig":
        """From flat settings: PlantConfig's and LinkConfig's fields go to them, the rest here."""
        return cls().with_settings(**settings)

    def with_settings(self, **settings) -> "SimConfig":
        """These flat settings on top of this configuration (unknown names raise ValueError);
        a whole `plant=` or `link=` is taken first, then single fields on top. `params` is a
        SimParams (it replaces the parameters) or a list of "NAME=VALUE" strings (set on top
        of the current ones, as a scenario's [sim] and the command line's --param give them)."""
        base = replace(self, **{k: settings.pop(k) for k in ("plant", "link") if k in settings})
        if "params" in settings and not isinstance(settings["params"], SimParams):
            pairs = settings["params"]
            if isinstance(pairs, str) or not isinstance(pairs, (list, tuple)) or \
                    not all(isinstance(x, str) for x in pairs):
                raise ValueError(f"params = {pairs!r}: want a list of \"NAME=VALUE\" strings")
            settings["params"] = base.plant.params.with_pairs(list(pairs))
        if "outages" in settings:
            settings["outages"] = tuple(tuple(o) for o in settings["outages"])
        mine, plant, link = {}, {}, {}
        for name, value in settings.items():
            if name in _PLANT_FIELDS:
                plant[name] = value
            elif name in _LINK_FIELDS:
                link[name] = value
            elif name in _OWN_FIELDS:
                mine[name] = value
            else:
                raise ValueError(f"unknown setting {name!r}; known: {', '.join(sorted(SETTINGS))}")
        return replace(base, **mine, plant=replace(base.plant, **plant), link=replace(base.link, **link))


_PLANT_FIELDS = {f.name for f in fields(PlantConfig)}
_LINK_FIELDS = {f.name for f in fields(LinkConfig)} - _PLANT_FIELDS          # (seed: the plant's)
_OWN_FIELDS = {f.name for f in fields(SimConfig)} - {"plant", "link"}
SETTINGS = _PLANT_FIELDS | _LINK_FIELDS | _OWN_FIELDS                        # flat names SimConfig.of takes


def setting_default(name: str):
    """The default of one flat setting (SimConfig.of's names), read from the field that holds
    it, so the command line never keeps a copy that can go stale."""
    for cls in (PlantConfig, LinkConfig, SimConfig):      # seed: the plant's (the link's 0 means "the plant's")
        for f in fields(cls):
            if f.name == name and f.name not in ("plant", "link"):
                return f.default_factory() if f.default is MISSING else f.default
    raise KeyError(f"unknown setting {name!r}")


class Sim:
    """One craft's SIL. Use as a context manager; run(seconds) advances simulated time."""

    def __init__(self, cfg: SimConfig = SimConfig(), gcs: ScriptedGcs | None = None) -> None:
        self.cfg = cfg
        af = load_airframe(cfg.airframe)
        if cfg.frame:
            af = af.with_geometry(cfg.frame)
        self.airframe = af
        self.plant = Plant(af, cfg.plant)
        self.dt_ns = self.plant.dt_ns
        if self.dt_ns % 1000:
            raise ValueError("dt must be a whole number of microseconds (the firmware's clock)")
        self.link = XBeeLink(replace(cfg.link, seed=cfg.link.seed or cfg.seed))
        self.gcs = gcs
        self.ground: GroundDongle | None = None      # the dongle's hosts: the pty, UDP peers
        self.truth: TruthPublisher | None = None
        self.control: ControlServer | None = None    # the control socket (control_port)
        self.control_log: ControlLog | None = None
        self.control_results: list[ControlResult] = []   # every request taken, in order
        self.resets = 0                              # resets applied
        self.fw_reports = FirmwareReports()          # the firmware's last words on its UART (armed?)
        self._pending: list[ControlRequest] = []
        self._serial = 0
        board = self.plant.board
        self.fw = open_backend(cfg.backend, baud=cfg.link.baud, frame=af.frame_mode, vert_mode=cfg.vert_mode,
                               asan=cfg.asan, avr=cfg.avr,
                               params=fw_param_block(cfg.fw_params, cfg.firmware_board or board.name),
                               firmware_board=cfg.firmware_board or board.name, board_id=board.id,
                               prom=self.plant.ms5611_prom() if board.has("ms5611") else None)
        if cfg.pacing > 0:
            self.fw.set_spin(0)                # paced: the firmware sleeps between exchanges
        try:
            if cfg.pty_link is not None or cfg.udp_out:
                self.ground = GroundDongle(cfg.pty_link, cfg.udp_out, cfg.link.ground_api)
            if cfg.truth_port:
                self.truth = TruthPublisher(cfg.truth_port)
            if cfg.control_port:
                self.control = ControlServer(cfg.control_port)
            if cfg.control_log:
                try:
                    self.control_log = ControlLog(cfg.control_log, header=self._log_header())
                except FileExistsError:
                    raise ValueError(f"control log {cfg.control_log}: exists already (a log is never overwritten)") from None
                except OSError as exc:
                    raise ValueError(f"control log {cfg.control_log}: cannot write it: {exc.strerror}") from None
        except Exception:
            self.close()
            raise
        self.last_reply = StepReply(0, 0, (1880,) * 6, b"")
        self.exchanges = 0
        self._next_truth = 0
        self._truth_period = round(NS / cfg.truth_hz)
        self._wall0: float | None = None
        self._sim0 = 0
        self.observers: list = []          # callables (sim) run after every exchange (Python loop)
        self._rx_carry_t = np.zeros(0, dtype=np.int64)
        self._rx_carry = b""
        self._sense = framing.buffers()[0]          # the Python path's sense block
        self._has_parts = bool(self.plant.board.spi_parts)
        self._fast = None
        if cfg.fast and self.fw.c_step is not None:
            self._fast = _fast_loop_for(self.fw.c_step)
            self._fb = _FastBuffers()

    # --- lifecycle -----------------------------------------------------------------------
    def close(self) -> int:
        status = 0
        if getattr(self, "fw", None) is not None:
            status = self.fw.close()
            self.fw = None
        if self.ground is not None:
            self.ground.close()
            self.ground = None
        if self.truth is not None:
            self.truth.close()
            self.truth = None
        if getattr(self, "control", None) is not None:
            self.control.close()
            self.control = None
        if getattr(self, "control_log", None) is not None:
            self.control_log.close()
            self.control_log = None
        return status

    def __enter__(self) -> "Sim":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def pty(self) -> PtyPort | None:
        return self.ground.pty if self.ground is not None else None

    @property
    def t_ns(self) -> int:
        return self.plant.time_ns

    def truth_state(self) -> Truth:
        return self.plant.truth()

    # --- the loop ------------------------------------------------------------------------
    def _next_event(self, t: int, end: int, with_firmware: bool = True) -> int:
        # link bytes wait for these events: the firmware takes input only at its wake-ups, and
        # the ground side is looked at every max_step_s (pty) or at the script's own events
        ev = [end, self.fw.wake_us * 1000] if with_firmware else [end]
        if self.gcs is not None:
            ev.append(self.gcs.next_event_ns())
        if self.truth is not None:
            ev.append(self._next_truth)
        if self._pending:                              # a control request acts at an exchange
            ev.append(max(min(r.at_ns for r in self._pending), self.fw.wake_us * 1000))
        if self.ground is not None or self.cfg.pacing > 0 or self.control is not None:
            ev.append(t + round(self.cfg.max_step_s * NS))
        nxt = min(ev)
        # whole physics steps, at least one
        steps = max(1, -(-(nxt - t) // self.dt_ns))
        return t + steps * self.dt_ns

    # Paced and behind wall time by more than this (a stall: a compile, a loaded machine), the
    # reference slips instead of the loop bursting to catch up: a burst would squeeze seconds of
    # simulated time into a moment of wall time, and a wall-clock ground station's heartbeats
    # would then land seconds apart for the firmware (ArduPilot SITL caps its sleep debt alike).
    MAX_LAG_S = 0.1

    def _pace(self, t: int) -> None:
        """Sleep until wall time catches up with simulated time; decides when, never what."""
        if self.cfg.pacing <= 0:
            return
        now = time.monotonic()
        if self._wall0 is None:
            self._wall0, self._sim0 = now, t
        ahead = (t - self._sim0) / NS / self.cfg.pacing - (now - self._wall0)
        if ahead > 0:
            time.sleep(ahead)
        elif ahead < -self.MAX_LAG_S:
            self._wall0 += -self.MAX_LAG_S - ahead      # slip: at most MAX_LAG_S left to catch up

    def run(self, seconds: float) -> None:
        end = self.t_ns + round(seconds * NS)
        while self.t_ns < end:
            t = self.t_ns
            if self._fast is not None and not self.observers:
                boundary = min(self._next_event(t, end, with_firmware=False), end)
                self._run_fast(boundary)
            else:
                target = min(self._next_event(t, end), end)
                self.plant.advance_steps(max(1, (target - t) // self.dt_ns))
            self._iterate(self.t_ns)

    def _iterate(self, t: int) -> None:
        """Everything at one event time, after physics has reached it."""
        plant, link = self.plant, self.link
        if self.control is not None:
            for req, request_id, addr in self.control.poll():
                self.control.expect(self.request(replace(req, at_ns=t)).serial, request_id, addr)
        if self.gcs is not None:
            link.up.push(self.gcs.poll(t), t)
        if self.ground is not None:
            for chunk in self.ground.read(t):          # whole frames from each source, merged
                link.up.push(chunk, t)
        if t >= self.fw.wake_us * 1000:
            rebooted = self._pending and self._apply_due(t)
            if not rebooted:
                rx = self._rx_carry + link.up.pop_due(t)
                self._rx_carry = b""
                framing.fill_sense(plant.kernel_state, self._sense)
                r = self.fw.step(t // 1000, self._sense.tobytes(), rx)
                plant.set_pulses(r.pulse_us)
                if self._has_parts:
                    plant.set_part_config(r.part_cfg)
                link.down.push(r.tx, t)
                self.fw_reports.add(r.tx)
                self.last_reply = r
                self.exchanges += 1
            for obs in self.observers:
                obs(self)
        down = link.down.pop_due(t)
        if down:
            if self.ground is not None:
                self.ground.write(down)
            if self.gcs is not None:
                self.gcs.feed(down, t)
        if self.truth is not None and t >= self._next_truth:
            self.truth.publish(plant.truth())
            self._next_truth = t + self._truth_period
        self._pace(t)

    def _run_fast(self, boundary: int) -> None:
        """Physics and firmware exchanges in compiled code, up to (and advanced to) the boundary."""
        p, fb = self.plant, self._fb
        up_t, up_b = self.link.up.pop_due_timed(boundary)
        if self._rx_carry:
            up_t = np.concatenate([self._rx_carry_t, up_t])
            up_b = self._rx_carry + up_b
        # writable, always: a read-only array is another numba signature, and a second compile
        # in the first second of a paced run is a stall the pacing then has to absorb
        up_arr = np.frombuffer(bytearray(up_b), dtype=np.uint8) if up_b else np.zeros(0, dtype=np.uint8)
        fb.wake[0] = self.fw.wake_us * 1000
        fb.up_pos[0] = 0
        self.fw.select()                          # c_step (shm_step) talks to this firmware process
        while True:
            fb.down_n[0] = 0
            fb.exchanges[0] = 0
            status = self._fast(boundary, self.dt_ns, p.kernel_state, fb.wake, up_t, up_arr, fb.up_pos,
                                fb.sense, fb.rx, fb.out, fb.pwm, fb.tx, fb.ntx, fb.down_t, fb.down_b, fb.down_n,
                                fb.exchanges, fb.fault)
            self._flush_downlink(fb)
            if fb.exchanges[0]:
                self.exchanges += int(fb.exchanges[0])
                self.fw.wake_us = int(fb.wake[0]) // 1000
                self.last_reply = StepReply(int(p.time_ns // 1000), self.fw.wake_us, tuple(int(v) for v in fb.pwm), b"",
                                            fb.out[framing.OUT_PART_CFG:].tobytes())
            if status == FIRMWARE_FAILED:
                raise self.fw.failure()
            if status == FIRMWARE_BROKE_PROTOCOL:
                code, t_us, w_us = (int(v) for v in fb.fault)
                raise self.fw.broke_protocol(describe(code, t_us, w_us, fb.pwm, int(fb.ntx[0]), len(fb.tx)))
            if status == STOPPED_AT_BOUNDARY:
                break
            # DOWNLINK_FULL: flushed above, so go on
        k = int(fb.up_pos[0])
        self._rx_carry_t, self._rx_carry = up_t[k:], bytes(up_b[k:])

    def _flush_downlink(self, fb: "_FastBuffers") -> None:
        n = int(fb.down_n[0])
        if not n:
            return
        times, data = fb.down_t[:n], fb.down_b[:n].tobytes()
        cuts = np.flatnonzero(np.diff(times)) + 1
        start = 0
        for stop in list(cuts) + [n]:
            self.link.down.push(data[start:stop], int(times[start]))
            start = stop
        self.fw_reports.add(data)

    # --- the control channel (control.py) -------------------------------------------------
    def request(self, req: ControlRequest) -> ControlRequest:
        """Queue a control request: it acts at the firmware's first exchange at or after
        req.at_ns (and not before now); returns it as queued (its serial set)."""
        self._serial += 1
        q = queued(req, self._serial, self.t_ns)
        self._pending.append(q)
        return q

    def reset(self, force: bool = False) -> ControlResult:
        """The craft back home, level, at rest (the plant's initial state, its random streams drawn
        again from the seed) and the firmware rebooted on its board, at the firmware's next exchange
        (this runs the simulation up to it: at most one 2.5 ms tick). Refused while the firmware
        reports itself unlocked, unless `force`. The SIM_* parameters in force stay."""
        return self._act(ControlRequest("reset", force=force))

    def set_sim_param(self, name: str, value: float) -> ControlResult:
        """One SIM_* parameter, by name, from the firmware's next exchange on (this runs the
        simulation up to it). A name or value the plant refuses: ValueError, and nothing changes."""
        self.plant.check_params(self.plant.params.with_pairs([f"{name}={value!r}"]))   # the plant's checks, now
        return self._act(ControlRequest("param", name=str(name).strip().upper(), value=float(value)))

    def _act(self, req: ControlRequest) -> ControlResult:
        q = self.request(req)
        while True:
            for res in reversed(self.control_results):
                if res.request.serial == q.serial:
                    return res
            self.run(self.dt_ns / NS)

    def _apply_due(self, t: int) -> bool:
        """Apply the requests due at this exchange, in order; True if a reset rebooted the
        firmware (its REBOOT was this exchange)."""
        due = [r for r in self._pending if r.at_ns <= t]
        self._pending = [r for r in self._pending if r.at_ns > t]
        rebooted = False
        for req in due:
            res = self._apply(req, t)
            rebooted = rebooted or (res.ok and req.kind == "reset")
            self.control_results.append(res)
            if self.control_log is not None:
                self.control_log.write(res)
            if self.control is not None:
                self.control.answer(res)
        return rebooted

    def _apply(self, req: ControlRequest, t: int) -> ControlResult:
        if req.kind == "param":
            name = req.name.strip().upper()
            try:
                params = self.plant.params.with_pairs([f"{name}={req.value!r}"])
                self.plant.set_params(params)
            except ValueError as exc:
                return ControlResult(req, DENIED, str(exc), t)
            return ControlResult(req, ACCEPTED, f"{name} = {getattr(params, name):g}", t)
        if req.kind == "keys":
            return ControlResult(req, UNSUPPORTED, "reserved for the keypad remote's key states", t)
        unlocked, said = self.fw_reports.armed()
        if unlocked and not req.force:
            return ControlResult(req, DENIED, f"refused: the craft is unlocked ({said}); lock it, or force", t)
        self.plant.reset()
        r = self.fw.reboot(t // 1000)                  # the firmware's board reset: this exchange
        self.plant.set_pulses(r.pulse_us)              # no pulse: the ESCs see none
        if self._has_parts:
            self.plant.set_part_config(r.part_cfg)     # the parts kept theirs through the reboot
        self.fw_reports.clear()
        self.last_reply = r
        self.exchanges += 1
        self.resets += 1
        return ControlResult(req, ACCEPTED, f"home, level, at rest; firmware rebooted ({self.cfg.backend})"
                             + (" (forced)" if req.force and unlocked else ""), t)

    def _log_header(self) -> str:
        c = self.cfg
        return (f"run: backend {c.backend}, airframe {c.airframe}, board {c.plant.board}, "
                f"mount {c.plant.effective_mount}, world {c.plant.world}, "
                f"seed {c.seed}, dt {c.plant.dt:g} s, vert {c.vert_mode.short}, baud {c.link.baud}")


class _FastBuffers:
    """Arrays the compiled loop reads and writes, allocated once per Sim (sizes: fastloop.py)."""

    def __init__(self) -> None:
        self.wake = np.zeros(1, dtype=np.int64)
        self.up_pos = np.zeros(1, dtype=np.int64)
        self.sense, self.out, self.pwm = framing.buffers()
        self.rx = np.zeros(RX_MAX, dtype=np.uint8)
        self.tx = np.zeros(TX_MAX, dtype=np.uint8)
        self.ntx = np.zeros(1, dtype=np.uint16)
        self.down_t = np.zeros(DOWNLINK_CAP, dtype=np.int64)
        self.down_b = np.zeros(DOWNLINK_CAP, dtype=np.uint8)
        self.down_n = np.zeros(1, dtype=np.int64)
        self.exchanges = np.zeros(1, dtype=np.int64)
        self.fault = np.zeros(3, dtype=np.uint64)          # a bad reply: code, time_us, wake_us


_FAST_LOOPS: dict[int, object] = {}


def _fast_loop_for(c_step) -> object:
    """One compiled loop per C step function per process (compiling takes a second or two)."""
    key = ctypes.cast(c_step, ctypes.c_void_p).value
    if key not in _FAST_LOOPS:
        _FAST_LOOPS[key] = make_fast_loop(c_step)
    return _FAST_LOOPS[key]
