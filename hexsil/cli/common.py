"""Option groups that several commands share, and what they become: the plant's and the SIL's
configuration. `hexsil run` takes every option of `hexsil sim`, because both call these.

Precedence (DESIGN.md, "Precedence"): an option given on the command line overrides a
scenario's [sim], which overrides the default. So every option that gives a SimConfig setting
is added with `_setting`: its argparse default is None (given or not), its real default is kept
in SETTING_OPTIONS (and shown in its help), `sim_config` and `plant_setup` resolve the options
not given to it, and `explicit_settings` is what the command line says on purpose."""
from __future__ import annotations

import argparse

from hexsil import defaults
from hexsil.protocol import vert_mode
from hexsil.protocol.frame_mode import SHORT_NAMES
from hexsil.ranges import DT, DURATION, INSTANCE, LATENCY_MS, PACING, PROBABILITY, SEED, UDP_PORT, baud_arg

# option dest -> (the flat SimConfig setting it gives (SimConfig.of's names), its default)
SETTING_OPTIONS: dict[str, tuple[str, object]] = {}
AVR_OPTIONS = {"avr_f_cpu": "f_cpu", "gdb": "gdb_port", "vcd": "vcd", "profile": "profile"}   # dest -> AvrOptions field


def _setting(p, flag: str, setting: str, default, **kw) -> None:
    """An option that gives `setting`: None unless given; `default` where it is not."""
    action = p.add_argument(flag, default=None, **kw)
    SETTING_OPTIONS[action.dest] = (setting, default)


def _value(args: argparse.Namespace, dest: str):
    """The option's value, or its default when the command line did not give it (the truth
    port's is the instance's)."""
    v = getattr(args, dest)
    if v is None and dest == "truth_port":
        return defaults.truth_port(getattr(args, "instance", 0))
    return SETTING_OPTIONS[dest][1] if v is None else v


def add_instance_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--instance", "-I", type=INSTANCE.arg, default=0, metavar="N",
                   help="run as instance N, as ArduPilot's -I: every default port +10 N (UDP out 14550+10N, "
                        "truth 14660+10N) and the pty /tmp/hexsil/xbeeN (default 0); ports and paths given "
                        "explicitly are taken as they are")


def _udp_out(text: str) -> str:
    from hexsil.sil.link.udp_port import parse_host_port
    try:
        host, port = parse_host_port(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return f"{host}:{port}"


def add_plant_options(p: argparse.ArgumentParser) -> None:
    from hexsil.sil.airframe import DEFAULT_AIRFRAME, list_airframes
    from hexsil.sil.plant import DEFAULT_WORLD, MOUNTS, WORLDS, SimParams
    _setting(p, "--airframe", "airframe", DEFAULT_AIRFRAME,
             help=f"bundled name ({', '.join(list_airframes())}) or a .toml path (default: {DEFAULT_AIRFRAME})")
    _setting(p, "--frame", "frame", None, choices=SHORT_NAMES,
             help="quasi-* (x) or * (plus); default: the airframe's")
    _setting(p, "--mount", "mount", "free", choices=list(MOUNTS),
             help="free flight, the paper's lab seat (Fig. 16), or a one-axis rig (default: free)")
    _setting(p, "--world", "world", DEFAULT_WORLD, choices=WORLDS,
             help=f"realistic: motor spread, drag, sensor offsets, light turbulence drawn from the seed; "
                  f"ideal: the paper's (default: {DEFAULT_WORLD})")
    _setting(p, "--seed", "seed", 0, type=SEED.arg,
             help="seed of every random stream (same seed, same flight; default 0)")
    _setting(p, "--dt", "dt", 0.001, type=DT.arg, help="physics step, s (default 0.001 = 1 kHz)")
    _setting(p, "--param", "params", [], action="append", metavar="NAME=VALUE",
             help=f"environment/fault parameter, e.g. SIM_WIND_SPD=3 ({len(SimParams.names())} known; "
                  f"repeatable; default: none)")


def plant_setup(args: argparse.Namespace):
    """The airframe (with the frame option applied) and the plant's configuration."""
    from hexsil.sil.airframe import load_airframe
    from hexsil.sil.plant import PlantConfig, SimParams
    from hexsil.sil.plant.world import check_wind, in_world
    af = load_airframe(_value(args, "airframe"))
    if args.frame:
        af = af.with_geometry(args.frame)
    cfg = PlantConfig(dt=_value(args, "dt"), mount=_value(args, "mount"), seed=_value(args, "seed"),
                      params=SimParams().with_pairs(_value(args, "param")), world=_value(args, "world"))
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
        elif dest == "truth_port":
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
    from hexsil.sil.backends import BACKENDS
    add_plant_options(p)
    _setting(p, "--backend", "backend", "process", choices=BACKENDS,
             help="process: the host build as a process (the default); inproc: the same code as a library (fast); "
                  "avr: the real AT90CAN128 ELF in simavr (docs/emulator.md)")
    _setting(p, "--vert-mode", "vert_mode", vert_mode.DEFAULT.short, choices=vert_mode.SHORT_NAMES,
             help="what keys 7/8 command: rate, a climb rate of +-1 m/s while held, and released the height "
                  f"holds; paper, the paper's open-loop collective (default: {vert_mode.DEFAULT.short})")
    _setting(p, "--params", "fw_params", (), type=_fw_params, metavar="FILE",
             help="the firmware's parameters from this file (NAME VALUE lines, as MAVProxy's `param save` writes; "
                  "docs/firmware.md); default: none, a SIL run starts from the firmware's defaults")
    _setting(p, "--asan", "asan", False, action="store_true",
             help="run the AddressSanitizer/UBSan firmware build (default: the plain build)")
    board = p.add_argument_group("the emulated board (--backend avr; docs/emulator.md)")
    board.add_argument("--avr-f-cpu", type=_avr_f_cpu, default=None, metavar="HZ",
                       help="run the AT90CAN128 at this clock, e.g. 8000000 as with its fuses never set "
                            "(the firmware is built for 16 MHz; docs/bring-up.md)")
    board.add_argument("--gdb", type=_gdb_port, metavar="PORT",
                       help="serve avr-gdb on this TCP port; the firmware waits for `target remote :PORT`")
    board.add_argument("--vcd", metavar="FILE", help="write the pins, UART lines, ADC mux and control ticks as a VCD")
    board.add_argument("--profile", metavar="FILE", help="write the control step's cycles per function at exit")
    _setting(p, "--pacing", "pacing", 1.0, type=PACING.arg,
             help="1.0 real time (default), 0 as fast as possible")
    _setting(p, "--baud", "baud", defaults.BAUD, type=baud_arg,
             help=f"XBee UART rate (default {defaults.BAUD}; 9600 is the module's default)")
    _setting(p, "--link-latency-ms", "latency_ms", 8.0, type=LATENCY_MS.arg,
             help="radio latency per packet, each way (default 8)")
    _setting(p, "--link-loss", "loss", 0.0, type=PROBABILITY.arg, help="per-byte loss probability (default 0)")
    _setting(p, "--link-corrupt", "corrupt", 0.0, type=PROBABILITY.arg,
             help="per-byte bit-flip probability (default 0)")
    _setting(p, "--link-outage", "outages", [], type=_outage, action="append", metavar="START:DURATION",
             help="a radio outage in simulated seconds (repeatable; default: none)")
    _setting(p, "--ground-api", "ground_api", 0, type=int, choices=[0, 1, 2],
             help="XBee API mode on the ground station's side (default 0, transparent)")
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
    _setting(p, "--truth-port", "truth_port", defaults.TRUTH_PORT, type=UDP_PORT.arg,
             help=f"UDP port on 127.0.0.1 for HEXSIL_TRUTH (default {defaults.TRUTH_PORT}, +10 N for --instance N; "
                  f"0: off)")
    p.add_argument("--duration", type=DURATION.arg, default=0.0,
                   help="stop after this much simulated time (0: run until Ctrl-C)")
    p.add_argument("--scenario", help="run a scenario file (or a bundled name) headless and report its checks; "
                                      "the options given here override its [sim]")


def sim_config(args: argparse.Namespace):
    """The SIL's configuration: every option, the default where one was not given."""
    from hexsil.sil.runner import SimConfig
    plant_setup(args)                           # checks the airframe and the parameters now
    return SimConfig.of(**_settings(args, given_only=False), **endpoints(args))


def endpoints(args: argparse.Namespace) -> dict:
    """The ground-side dongle's hosts (SimConfig's pty_link and udp_out), the instance's defaults
    where not given; the truth port goes with the other settings (`_value`)."""
    pty = None if args.no_pty else (args.pty or defaults.pty_path(args.instance))
    if args.no_udp:
        udp = ()
    elif args.udp_out:
        udp = tuple(dict.fromkeys(args.udp_out))          # each peer once
    else:
        host, port = defaults.udp_out(args.instance)
        udp = (f"{host}:{port}",)
    return {"pty_link": pty, "udp_out": udp}
