"""Option groups that several commands share, and what they become: the plant's and the SIL's
configuration. `hexsil run` takes every option of `hexsil sim`, because both call these.

Precedence (DESIGN.md, "Precedence"): an option given on the command line overrides a
scenario's [sim], which overrides the default. So every option that gives a SimConfig setting
is added with `_setting`: its argparse default is None (given or not), its real default is read
from the configuration dataclass field it sets (`setting_default`: never a copy here) and kept in
SETTING_OPTIONS (and shown in its help, where "{default}" stands for it), `sim_config` and
`plant_setup` resolve the options not given to it, and `explicit_settings` is what the command
line says on purpose. PERSON_DEFAULTS lists the few options whose default is a person's, not
the dataclass's, and why (tests/sil/test_cli_defaults.py holds every other one to its field)."""
from __future__ import annotations

import argparse

from hexsil import defaults
from hexsil.protocol import vert_mode
from hexsil.protocol.frame_mode import SHORT_NAMES
from hexsil.ranges import DT, DURATION, INSTANCE, LATENCY_MS, PACING, PROBABILITY, SEED, UDP_PORT, baud_arg

# option dest -> (the flat SimConfig setting it gives (SimConfig.of's names), its default)
SETTING_OPTIONS: dict[str, tuple[str, object]] = {}
AVR_OPTIONS = {"avr_f_cpu": "f_cpu", "gdb": "gdb_port", "vcd": "vcd", "profile": "profile"}   # dest -> AvrOptions field
# settings whose command-line default is a person's, not the dataclass's (which is a batch's)
PERSON_DEFAULTS = {
    "pacing": (defaults.PERSON_PACING, "a person at the keyboard flies in real time; batches and tests as fast "
                                       "as possible"),
    "truth_port": (defaults.TRUTH_PORT, "the instance's truth port, where the station listens; a batch sends none"),
    "control_port": (defaults.CONTROL_PORT, "the instance's control port (its truth port + 1), where the station asks "
                                            "for a reset; a batch opens none"),
}
_FROM_CONFIG = object()


def _shown(value) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    if value in ((), [], None):
        return "none"
    if isinstance(value, tuple) and all(isinstance(v, float) for v in value):
        return ",".join(f"{v:.10g}" for v in value)
    return f"{value:g}" if isinstance(value, float) else str(getattr(value, "short", value))


def _setting(p, flag: str, setting: str, help: str, **kw) -> None:
    """An option that gives `setting`: None unless given; where it is not, the default of the
    dataclass field it sets (or its PERSON_DEFAULTS entry). "{default}" in `help` shows it."""
    from hexsil.sil.runner.sim import setting_default
    default = PERSON_DEFAULTS[setting][0] if setting in PERSON_DEFAULTS else setting_default(setting)
    if setting in ("params", "outages"):
        default = []                          # on the command line: NAME=VALUE pairs / START:DURATION, none given
    action = p.add_argument(flag, default=None, help=help.format(default=_shown(default)), **kw)
    SETTING_OPTIONS[action.dest] = (setting, default)


def _value(args: argparse.Namespace, dest: str):
    """The option's value, or its default when the command line did not give it (the truth
    port's is the instance's)."""
    v = getattr(args, dest)
    if v is None and dest == "truth_port":
        return defaults.truth_port(getattr(args, "instance", 0))
    if v is None and dest == "control_port":
        return defaults.control_port(getattr(args, "instance", 0), getattr(args, "truth_port", None))
    return SETTING_OPTIONS[dest][1] if v is None else v


def add_instance_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--instance", "-I", type=INSTANCE.arg, default=0, metavar="N",
                   help="run as instance N, as ArduPilot's -I: every default port +10 N (UDP out 14550+10N, "
                        "truth 14660+10N) and the pty /tmp/hexsil/xbeeN (default 0); ports and paths given "
                        "explicitly are taken as they are")


def _physics_step(text: str) -> float:
    from hexsil.sil.runner.sim import check_physics_step
    dt = DT.arg(text)
    try:
        return check_physics_step("dt", dt)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).replace(f"dt = {dt!r}: ", f"{text}: ")) from None


def _udp_out(text: str) -> str:
    from hexsil.sil.link.udp_port import parse_host_port
    try:
        host, port = parse_host_port(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return f"{host}:{port}"


OPEN_LOOP_MOUNT = "free"     # `hexsil fly`'s mount unless told: a schedule is a free flight, whatever the board


def add_plant_options(p: argparse.ArgumentParser, open_loop: bool = False) -> None:
    """open_loop: `hexsil fly`, the plant alone: no board's firmware flies, so no board's home
    applies (its mount is OPEN_LOOP_MOUNT unless told; plant_setup)."""
    from hexsil.sil.airframe import list_airframes
    from hexsil.sil.airframe.board import list_boards, load_board
    from hexsil.sil.plant import MOUNTS, WORLDS, SimParams
    from hexsil.sil.runner.sim import setting_default
    _setting(p, "--airframe", "airframe",
             help=f"bundled name ({', '.join(list_airframes())}) or a .toml path (default: {{default}})")
    _setting(p, "--frame", "frame", choices=SHORT_NAMES,
             help="quasi-* (x) or * (plus) (default: {default}: the airframe's)")
    homes = "; ".join(f"{b}: {load_board(b).home}" for b in list_boards())
    _setting(p, "--mount", "mount", choices=list(MOUNTS),
             help="free flight, the paper's lab seat (Fig. 16), a one-axis rig or the mast (default: "
                  + (f"{OPEN_LOOP_MOUNT}, whatever the board: a schedule is a free flight" if open_loop else
                     f"the board's home ({homes}), where its firmware can fly") + ")")
    _setting(p, "--board", "board", choices=list_boards(),
             help="the flight controller board (sil/airframe/boards): gyro, the paper's ADXL335 with an MPU-6000 "
                  "and an MS5611 on SPI as on APM 2.x; paper, the paper's ADXL335 alone, which cannot see its tilt "
                  "in free flight (default: {default})")
    _setting(p, "--world", "world", choices=WORLDS,
             help="realistic: motor spread, drag, sensor offsets, light turbulence drawn from the seed; "
                  "ideal: the paper's (default: {default})")
    _setting(p, "--seed", "seed", type=SEED.arg,
             help="seed of every random stream (same seed, same flight; default: {default})")
    hz = 1 / setting_default("dt")
    _setting(p, "--dt", "dt", type=_physics_step, metavar="S",
             help=f"physics step, s; it must divide the firmware's 2.5 ms control tick (default: {{default}} = "
                  f"{hz / 1000:g} kHz)")
    _setting(p, "--home", "home", type=_home, metavar="LAT,LON,ALT,HEADING",
             help="where the craft starts, as ArduPilot's sim_vehicle.py -L: degrees, metres above mean sea level, "
                  "its heading in degrees from north (the GPS's and the truth's latitude and longitude; default: "
                  "{default}: ArduPilot's CMAC at sea level, facing north)")
    _setting(p, "--param", "params", action="append", metavar="NAME=VALUE",
             help=f"environment/fault parameter, e.g. SIM_WIND_SPD=3 ({len(SimParams.names())} known; "
                  f"repeatable; default: {{default}})")


def _home(text: str) -> tuple[float, float, float, float]:
    from hexsil.sil.plant.gps import parse_home
    try:
        return parse_home(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def plant_setup(args: argparse.Namespace):
    """The airframe (with the frame option applied) and the open-loop plant's configuration
    (`hexsil fly`, and `hexsil run`'s headless replay): free flight unless --mount says (no
    board's home: no firmware flies)."""
    from hexsil.sil.airframe import load_airframe
    from hexsil.sil.plant import PlantConfig, SimParams
    from hexsil.sil.plant.world import check_wind, in_world
    af = load_airframe(_value(args, "airframe"))
    if args.frame:
        af = af.with_geometry(args.frame)
    cfg = PlantConfig(dt=_value(args, "dt"), mount=_value(args, "mount") or OPEN_LOOP_MOUNT, seed=_value(args, "seed"),
                      params=SimParams().with_pairs(_value(args, "param")), world=_value(args, "world"),
                      board=_value(args, "board"), home=_value(args, "home"))
    check_wind(in_world(af, cfg.world), cfg.world, cfg.params)      # now, not in the SIL's child process
    return af, cfg


def _settings(args: argparse.Namespace, given_only: bool) -> dict:
    """The flat SimConfig settings of this command's options: the given ones only, or all of
    them with the defaults where not given."""
    out = {}
    for dest, (setting, default) in SETTING_OPTIONS.items():
        if not hasattr(args, dest) or (given_only and getattr(args, dest) is None):
            continue
        v = _value(args, dest)
        if dest in ("param", "link_outage"):
            v = tuple(v)                      # params: NAME=VALUE pairs, on top of the scenario's (SimConfig.with_settings)
        elif dest in ("truth_port", "control_port"):
            v = v or None                     # 0: off
        out[setting] = v
    avr = {field: getattr(args, dest) for dest, field in AVR_OPTIONS.items() if getattr(args, dest, None) is not None}
    if hasattr(args, "gdb") and (avr or not given_only):
        from hexsil.sil.backends import AvrOptions
        out["avr"] = AvrOptions(**avr)
    return out


def explicit_settings(args: argparse.Namespace) -> dict:
    """The flat SimConfig settings the command line gives on purpose, which override a
    scenario's [sim] (run_scenario's `overrides`): every option given, none that was not."""
    return _settings(args, given_only=True)


def _outage(text: str) -> tuple[float, float]:
    from hexsil.sil.link.xbee import OUTAGE_DURATION, OUTAGE_START
    try:
        start, dur = (float(v) for v in text.split(":"))
        return OUTAGE_START.check("start", start), OUTAGE_DURATION.check("duration", dur)
    except ValueError as exc:
        why = f" ({exc})" if "want" in str(exc) else ""
        raise argparse.ArgumentTypeError(f"{text!r}: want START:DURATION in seconds, e.g. 10:3{why}") from None


def _avr_f_cpu(text: str) -> int:
    from hexsil.sil.backends.avr_options import F_CPU
    hz = F_CPU.arg(text)
    if hz % 2_000_000:
        raise argparse.ArgumentTypeError(f"{text}: the emulated board takes a multiple of 2 MHz")
    return hz


def _gdb_port(text: str) -> int:
    from hexsil.sil.backends.avr_options import GDB_PORT
    return GDB_PORT.arg(text)


def _fw_params(path: str) -> tuple:
    from hexsil.protocol.params import load_file
    try:
        return tuple(load_file(path).items())
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def add_sim_options(p: argparse.ArgumentParser) -> None:
    from hexsil.sil.airframe.board import list_boards
    from hexsil.sil.backends import BACKENDS
    add_plant_options(p)
    _setting(p, "--backend", "backend", choices=BACKENDS,
             help="process: the host build as a process; inproc: the same code as a library (fast); "
                  "avr: the real AT90CAN128 ELF in simavr (docs/emulator.md) (default: {default})")
    _setting(p, "--vert-mode", "vert_mode", choices=vert_mode.SHORT_NAMES,
             help="what keys 7/8 command: rate, a climb rate of +-1 m/s while held, and released the height "
                  "holds; paper, the paper's open-loop collective (default: {default})")
    _setting(p, "--params", "fw_params", type=_fw_params, metavar="FILE",
             help="the firmware's parameters from this file (NAME VALUE lines, as MAVProxy's `param save` writes; "
                  "docs/firmware.md); default: {default}, a SIL run starts from the firmware's defaults")
    _setting(p, "--firmware-board", "firmware_board", choices=["", *list_boards()], metavar="BOARD",
             help="run the firmware built for this board instead of the craft's (--board): it must find out at boot "
                  "that it sits on another board and refuse to unlock (default: the craft's)")
    _setting(p, "--asan", "asan", action="store_true",
             help="run the AddressSanitizer/UBSan firmware build (default: {default}: the plain build)")
    board = p.add_argument_group("the emulated board (--backend avr; docs/emulator.md)")
    board.add_argument("--avr-f-cpu", type=_avr_f_cpu, default=None, metavar="HZ",
                       help="run the AT90CAN128 at this clock, e.g. 8000000 as with its fuses never set "
                            "(the firmware is built for 16 MHz; docs/bring-up.md)")
    board.add_argument("--gdb", type=_gdb_port, metavar="PORT",
                       help="serve avr-gdb on this TCP port; the firmware waits for `target remote :PORT`")
    board.add_argument("--vcd", metavar="FILE", help="write the pins, UART lines, ADC mux and control ticks as a VCD")
    board.add_argument("--profile", metavar="FILE", help="write the control step's cycles per function at exit")
    _setting(p, "--pacing", "pacing", type=PACING.arg,
             help="1.0 real time, 0 as fast as possible (default: {default})")
    _setting(p, "--baud", "baud", type=baud_arg,
             help="XBee UART rate (default: {default}; 9600 is the module's default)")
    _setting(p, "--link-latency-ms", "latency_ms", type=LATENCY_MS.arg,
             help="radio latency per packet, each way (default: {default})")
    _setting(p, "--link-loss", "loss", type=PROBABILITY.arg, help="per-byte loss probability (default: {default})")
    _setting(p, "--link-corrupt", "corrupt", type=PROBABILITY.arg,
             help="per-byte bit-flip probability (default: {default})")
    _setting(p, "--link-outage", "outages", type=_outage, action="append", metavar="START:DURATION",
             help="a radio outage in simulated seconds (repeatable; default: {default})")
    _setting(p, "--ground-api", "ground_api", type=int, choices=[0, 1, 2],
             help="XBee API mode on the ground station's side (default: {default}, transparent)")
    add_instance_option(p)
    p.add_argument("--pty", default=None,
                   help=f"symlink for the ground-side serial port (default {defaults.PTY_PATH}, xbeeN for --instance N)")
    p.add_argument("--no-pty", action="store_true", help="headless: no serial port for a ground station")
    host, port = defaults.UDP_OUT
    p.add_argument("--udp-out", type=_udp_out, action="append", metavar="HOST:PORT",
                   help=f"also send the craft's MAVLink to this UDP peer and take its replies, as ArduPilot SITL's "
                        f"--out (repeatable; default {host}:{port}, +10 N for --instance N, where QGroundControl "
                        f"and MAVProxy listen)")
    p.add_argument("--no-udp", action="store_true", help="no UDP endpoint (the pty only)")
    _setting(p, "--truth-port", "truth_port", type=UDP_PORT.arg,
             help="UDP port on 127.0.0.1 for HEXSIL_TRUTH (default: {default}, +10 N for --instance N; 0: off)")
    _setting(p, "--control-port", "control_port", type=UDP_PORT.arg,
             help="UDP port on 127.0.0.1 for the SIL's control channel (reset, SIM_* parameters: HEXSIL_SIM_COMMAND; "
                  "docs/sil.md) (default: {default}, the truth port + 1: +10 N for --instance N, or a --truth-port given + 1; "
                  "0: off)")
    p.add_argument("--scenario", help="run a scenario file (or a bundled name) headless and report its checks; "
                                      "the options given here override its [sim]")


def add_duration_option(p: argparse.ArgumentParser) -> None:
    """`hexsil sim` only: `hexsil run`'s ground station runs until the pilot quits."""
    p.add_argument("--duration", type=DURATION.arg, default=0.0,
                   help="stop after this much simulated time (default: 0, run until Ctrl-C)")


def sim_config(args: argparse.Namespace):
    """The SIL's configuration: every option, the default where one was not given."""
    from hexsil.sil.runner import SimConfig
    plant_setup(args)                           # checks the airframe and the parameters now
    return SimConfig.of(**_settings(args, given_only=False), **endpoints(args))


def endpoints(args: argparse.Namespace) -> dict:
    """The ground-side dongle's hosts (SimConfig's pty_link and udp_out), the instance's defaults
    where not given; the truth port goes with the other settings (`_value`)."""
    if args.no_pty and args.pty:
        raise ValueError(f"--no-pty and --pty {args.pty}: choose one")
    if args.no_udp and args.udp_out:
        raise ValueError(f"--no-udp and --udp-out {args.udp_out[0]}: choose one")
    pty = None if args.no_pty else (args.pty or defaults.pty_path(args.instance))
    if args.no_udp:
        udp = ()
    elif args.udp_out:
        udp = tuple(dict.fromkeys(args.udp_out))          # each peer once
    else:
        host, port = defaults.udp_out(args.instance)
        udp = (f"{host}:{port}",)
    return {"pty_link": pty, "udp_out": udp}
