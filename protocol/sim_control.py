"""The SIL's control channel, on the wire: what a ground station or a tool asks of the simulator
itself (docs/sil.md, "The control channel"). Simulation only, never on the radio link.

Transport: MAVLink 2 datagrams of the hexsil dialect, one frame a datagram, on UDP 127.0.0.1 at
the SIL's control port (its truth port + 1: 14661, + 10 N with --instance N; `--control-port`).
A request is HEXSIL_SIM_COMMAND; the SIL answers each with HEXSIL_SIM_COMMAND_ACK to the address
it came from, once the request has been applied (at the firmware's next exchange, in simulated
time) or refused. The kinds (HEXSIL_SIM_CMD): RESET (flags FORCE: also while unlocked),
SET_PARAM (param_id, value: a SIM_* parameter), KEYS (reserved for the keypad remote's key
states: answered UNSUPPORTED for now).

    client = SimControlClient(port)              # a tool's blocking client (wall-clock timeout)
    ack = client.reset(force=False)              # -> HEXSIL_SIM_COMMAND_ACK, or None on timeout
    ack = client.set_param("SIM_WIND_SPD", 3.0)

This module is the protocol only (the ground station imports it); the SIL's side is
hexsil.sil.runner.control.
"""
from __future__ import annotations

import socket
import time

from hexsil.protocol.mav import Decoder, Encoder, mavlink

RESET = mavlink.HEXSIL_SIM_CMD_RESET
SET_PARAM = mavlink.HEXSIL_SIM_CMD_SET_PARAM
KEYS = mavlink.HEXSIL_SIM_CMD_KEYS
FLAG_FORCE = mavlink.HEXSIL_SIM_FLAG_FORCE
NAMES = {RESET: "reset", SET_PARAM: "param", KEYS: "keys"}
SIL_SYSID, SIL_COMPID = 1, 250          # the truth channel's ids: the simulator, not the craft
PARAM_ID_LEN = 16


def reset_request(request_id: int, force: bool = False):
    return mavlink.MAVLink_hexsil_sim_command_message(request_id, RESET, FLAG_FORCE if force else 0, b"", 0.0, 0)


def param_request(request_id: int, name: str, value: float):
    data = name.encode()
    if len(data) > PARAM_ID_LEN:
        raise ValueError(f"parameter name {name!r}: at most {PARAM_ID_LEN} characters")
    return mavlink.MAVLink_hexsil_sim_command_message(request_id, SET_PARAM, 0, data, float(value), 0)


def keys_request(request_id: int, keys: int):
    """Reserved: the keypad remote's key states (bit k-1 for key k)."""
    return mavlink.MAVLink_hexsil_sim_command_message(request_id, KEYS, 0, b"", 0.0, keys & 0x1FF)


def ack_message(request_id: int, command: int, result: int, time_ns: int, text: str):
    return mavlink.MAVLink_hexsil_sim_command_ack_message(request_id, command, result, time_ns // 1000,
                                                          text.encode()[:50])


def text_of(field) -> str:
    """A char[] field as pymavlink gives it (str or bytes), without its padding."""
    if isinstance(field, bytes):
        field = field.decode(errors="replace")
    return field.rstrip("\x00")


class SimControlClient:
    """A blocking client for tools and tests: one request, its answer (the wall clock bounds the
    wait; the SIL itself never reads it)."""

    def __init__(self, port: int, host: str = "127.0.0.1", timeout_s: float = 10.0) -> None:
        self.addr = (host, port)
        self.timeout_s = timeout_s
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.connect(self.addr)                # hears only the SIL; its absence comes back as ECONNREFUSED
        self.enc = Encoder()
        self.dec = Decoder()
        self._next_id = 1

    def close(self) -> None:
        self.sock.close()

    def __enter__(self) -> "SimControlClient":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def request(self, msg):
        """Send one HEXSIL_SIM_COMMAND (its request_id set here); its ACK, or None on timeout."""
        msg.request_id = self._next_id
        self._next_id += 1
        data = self.enc.pack(msg)
        self._send(data)
        end = time.monotonic() + self.timeout_s
        while (left := end - time.monotonic()) > 0:
            self.sock.settimeout(left)
            try:
                data_in = self.sock.recv(4096)
            except socket.timeout:
                continue
            except ConnectionRefusedError:          # nobody there (yet: a SIL starting): it never got it
                time.sleep(min(0.2, max(0.0, end - time.monotonic())))
                self._send(data)
                continue
            m = self.dec.frame(data_in)
            if m is not None and m.get_type() == "HEXSIL_SIM_COMMAND_ACK" and m.request_id == msg.request_id:
                return m
        return None

    def _send(self, data: bytes) -> None:
        try:
            self.sock.send(data)
        except ConnectionRefusedError:              # an earlier one's ICMP: sent on the next turn
            pass

    def reset(self, force: bool = False):
        return self.request(reset_request(0, force))

    def set_param(self, name: str, value: float):
        return self.request(param_request(0, name, value))
