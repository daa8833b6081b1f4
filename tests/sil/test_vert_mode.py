"""The vertical mode (protocol/vert_mode.py) travels as the frame mode does: from the SIL's
configuration to each backend's firmware (the host process's and the emulated board's lockstep
HELLO, the library's fw_start, the AVR's EEPROM block) and back out in HEXSIL_STATE.vert_mode,
beside frame_mode. The EEPROM block itself: tests/emulator/test_board_settings.py; the command
line and scenarios: test_cli_precedence.py and test_bad_input.py."""
import subprocess

import pytest

from hexsil.protocol.mav import Decoder
from hexsil.protocol.vert_mode import VertMode
from hexsil.sil.backends import BACKENDS
from hexsil.sil.backends import lockstep as L
from hexsil.sil.backends.build import build_avr
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.scenarios import load_scenario, scenario_config


def _state(cfg: SimConfig, seconds: float = 0.5):
    g = ScriptedGcs()
    with Sim(cfg, g) as sim:
        sim.run(seconds)
    return g.last["HEXSIL_STATE"]


# (vert_mode, frame, HEXSIL_STATE's vert_mode and frame_mode): both modes move, independently
MODES = [("rate", "plus", 0, 1), ("paper", "x", 1, 0)]


@pytest.mark.parametrize("vert,frame,vert_code,frame_code", MODES, ids=[m[0] for m in MODES])
@pytest.mark.parametrize("backend", BACKENDS)
def test_hexsil_state_reports_the_configured_vert_mode_on_every_backend(backend, vert, frame, vert_code, frame_code):
    st = _state(SimConfig.of(backend=backend, vert_mode=vert, frame=frame))
    assert (st.vert_mode, st.frame_mode) == (vert_code, frame_code)


def test_the_default_is_rate():
    assert SimConfig().vert_mode is VertMode.RATE == "rate"
    assert _state(SimConfig.of(backend="inproc")).vert_mode == 0


def test_the_papers_scenarios_pin_paper_and_the_others_keep_the_default():
    for name in ("paper_5_1_takeoff", "paper_5_2_pitch", "paper_5_3_roll", "paper_5_4_yaw"):
        assert scenario_config(load_scenario(name)).vert_mode is VertMode.PAPER, name
    for name in ("seat_balance", "failsafe_outage"):
        assert scenario_config(load_scenario(name)).vert_mode is VertMode.RATE, name


@pytest.mark.parametrize("value", ["sideways", "", 2, True, None])
def test_a_bad_vert_mode_is_refused_naming_the_allowed_ones(value):
    with pytest.raises(ValueError, match=r"vert mode .*: want rate or paper \(0, 1\)"):
        SimConfig.of(vert_mode=value)


def _hello_modes(argv: list[str], hello: bytes) -> set[tuple[int, int]]:
    """HEXSIL_STATE's (frame_mode, vert_mode) in the first 1.5 s after this HELLO, over the
    lockstep pipe (no mailbox: every request written at once, the replies read after)."""
    frames = L.encode_request(L.HELLO, 0, 0, [0] * 8, hello)
    frames += b"".join(L.encode_request(L.STEP, i, i * 2500, [511, 512, 409]) for i in range(1, 601))
    frames += L.encode_request(L.BYE, 601, 601 * 2500, [0] * 8)
    r = subprocess.run(argv, input=frames, capture_output=True, timeout=60)
    assert r.returncode == 0, r.stderr.decode(errors="replace")
    tx, at = bytearray(), 0
    while at < len(r.stdout):
        n = L.reply_header(r.stdout[at:])[-1]
        tx += r.stdout[at + L.REPLY_HEADER:at + L.REPLY_HEADER + n]
        at += L.REPLY_HEADER + n
    return {(m.frame_mode, m.vert_mode) for m in Decoder().feed(bytes(tx)) if m.get_type() == "HEXSIL_STATE"}


# (HELLO, HEXSIL_STATE's (frame_mode, vert_mode)): an unknown value is ignored, as frame's is
HELLOS = [
    (b"baud=57600 frame=x vert=paper", (0, 1)),
    (b"baud=57600 vert=paper frame=plus", (1, 1)),
    (b"baud=57600 frame=plus vert=rate", (1, 0)),
    (b"baud=57600 frame=plus", (1, 0)),                   # a plant from before the vertical mode
    (b"baud=57600 frame=x vert=sideways", (0, 0)),
    (b"baud=57600 frame=x vert=paperx vertical=paper", (0, 0)),
]


@pytest.fixture(scope="module", params=["host", "avr"])
def lockstep_argv(request, host_binary):
    if request.param == "host":
        return [str(host_binary)]
    board, elf = build_avr()
    return [str(board), str(elf)]


@pytest.mark.parametrize("hello,modes", HELLOS, ids=[h.decode() for h, _ in HELLOS])
def test_the_hello_sets_the_vert_mode(lockstep_argv, hello, modes):
    assert _hello_modes(lockstep_argv, hello) == {modes}
