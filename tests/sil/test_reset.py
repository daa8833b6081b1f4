"""The SIL's control channel (sil/runner/control.py, docs/sil.md): the reset after a crash on every
backend, from a scenario and from the Python API; refused while unlocked unless forced; SIM_*
parameters mid-flight, in the log with their simulated time; the same control inputs replayed
fly the same flight, bit for bit; and the channel itself over UDP, bad input answered."""
from __future__ import annotations

import hashlib
import socket
import threading
import time

import pytest

from hexsil.protocol import sim_control
from hexsil.protocol.mav import mavlink
from hexsil.sil.backends import BACKENDS
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.sil.scenarios import load_control_log, run_scenario
from hexsil.sil.scenarios.scenario import Check, Event, Scenario, ScenarioError, parse_event
from tests.support.sil_process import free_udp_port

NS = 1_000_000_000
TAKEOFF = (2 * 1608,) * 6

# The realistic world's craft on the paper's accelerometer-only board tips over within seconds of a
# free takeoff and lies where it fell, tilted; its crash check locks it a second later
# (tests/sil/test_crash_check.py). At 15 s: crashed, locked, HEXSIL_STATE.crash 2 (tipped over).
CRASH = (Event(0.5, "unlock"), Event(2.5, "hold", keys=(7,), for_s=0.15))
RESET_S = 15.0
AGAIN = (Event(16.0, "unlock"), Event(18.0, "hold", keys=(7,), for_s=0.15))


def crash_and_reset(backend: str, **sim):
    checks = (
        Check(14.99, "crashed == 1 and crash == 2 and phase == 0 and resets == 0"),
        # the reset's instant: home, level, at rest, exactly (the plant's initial state)
        Check(15.0, "resets == 1 and crashed == 0 and x == 0 and y == 0 and z == 0 and vx == 0 and vy == 0 and "
                    "vz == 0 and roll_deg == 0 and pitch_deg == 0 and yaw_deg == 0 and "
                    "max(rpm1, rpm2, rpm3, rpm4, rpm5, rpm6) == 0 and on_ground == 1 and touchdowns == 0"),
        # ...and it stays there, locked: the firmware rebooted, its time since boot from 0, no crash
        Check(15.5, "abs(x) + abs(y) + abs(z) < 0.001 and abs(roll_deg) + abs(pitch_deg) < 0.1 and "
                    "max(rpm1, rpm2, rpm3, rpm4, rpm5, rpm6) == 0 and on_ground == 1 and crashed == 0"),
        Check(16.0, "boot_ms < 1000 and phase == 0 and crash == 0"),
        # unlocked again: the level calibration passes (it refused the tilted craft), it flies
        Check(19.5, "phase == 4 and alt > 0.5 and crash == 0"),
    )
    sc = Scenario("crash-and-reset", 20.0, CRASH + (Event(RESET_S, "reset"),) + AGAIN, checks, dict(sim))
    return run_scenario(sc, base=SimConfig.of(board="paper", mount="free", backend=backend, pacing=0.0))


@pytest.mark.parametrize("backend", BACKENDS)
def test_a_crashed_craft_is_reset_from_a_scenario_and_flies_again(backend):
    r = crash_and_reset(backend)
    assert r.passed, r.report()
    [res] = r.controls
    assert res.ok and res.request.kind == "reset" and res.request.source == "scenario"
    assert res.t_ns == 15_000_000_000             # the firmware's exchange at 15.0 s (a tick): before it
    st = r.gcs.last["HEXSIL_STATE"]
    assert st.level_refusals == 0 and st.crash_count == 0     # a fresh boot counts from 0


def test_every_backend_flies_the_same_reset():
    """The reset is part of the flight: process, inproc and avr give the same samples, bit for bit."""
    runs = {b: crash_and_reset(b) for b in BACKENDS}
    base = [c.values for c in runs["process"].checks]
    for b, r in runs.items():
        assert [c.values for c in r.checks] == base, b


def test_the_python_api_resets_and_refuses_while_unlocked():
    g = ScriptedGcs()
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="process"), g) as sim:
        sim.run(2.5)                                        # standby: the motors idle
        assert g.last["HEXSIL_STATE"].phase == 2
        refused = sim.reset()
        assert not refused.ok and refused.result == mavlink.MAV_RESULT_DENIED
        assert refused.text == "refused: the craft is unlocked (HEXSIL_STATE phase STANDBY); lock it, or force"
        sim.run(0.5)
        st = g.last["HEXSIL_STATE"]
        assert st.phase == 2 and st.time_boot_ms > 2500 and sim.resets == 0        # nothing happened:
        assert min(sim.truth_state().rpm) > 1000                                   # still idling
        t = sim.t_ns
        forced = sim.reset(force=True)
        assert forced.ok and forced.text.endswith("(forced)") and sim.resets == 1
        assert 0 < forced.t_ns - t <= 2_500_000 and forced.t_ns == sim.t_ns          # at the next exchange
        assert sim.truth_state().rpm == (0.0,) * 6                                  # the plant's initial state
        sim.run(0.5)
        st = g.last["HEXSIL_STATE"]
        assert st.phase == 0 and st.time_boot_ms < 500      # rebooted, locked


def test_a_scenario_forces_a_reset_in_flight():
    events = CRASH + (Event(3.5, "reset"), Event(4.0, "reset", force=True))
    checks = (Check(3.6, "resets == 0 and phase == 4"), Check(4.5, "resets == 1 and phase == 0 and alt == 0"))
    r = run_scenario(Scenario("forced", 5.0, events, checks), base=SimConfig.of(board="paper", mount="free",
                                                                                backend="inproc"))
    assert r.passed, r.report()
    assert [(c.ok, c.request.force) for c in r.controls] == [(False, False), (True, True)]


def test_a_sim_param_mid_flight_takes_effect_and_is_logged(tmp_path):
    """SIM_WIND_SPD = 8 m/s from the north, 0.5 s after the takeoff: the craft drifts south with
    it (measured: x -0.47 m a second later, +0.11 m in calm air); the log holds it at the
    simulated time it acted, exactly, as a scenario event."""
    def fly(wind: bool, log=None):
        g = ScriptedGcs()
        g.unlock(0.5)
        g.hold({7}, 2.5, 0.15)
        with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", control_log=log), g) as sim:
            sim.run(3.0)
            res = sim.set_sim_param("SIM_WIND_SPD", 8.0) if wind else None
            sim.run(1.0)
            return sim.truth_state(), res
    calm, _ = fly(False)
    log = tmp_path / "run.control.toml"
    windy, res = fly(True, str(log))
    assert res.ok and res.t_ns == 3_002_500_000 and res.text == "SIM_WIND_SPD = 8"
    assert calm.position_ned[0] > 0.0 and windy.position_ned[0] < -0.4
    assert windy.velocity_ned[0] - calm.velocity_ned[0] < -1.0          # pushed south
    [ev] = load_control_log(log)
    assert (ev.do, ev.params, round(ev.t * NS)) == ("param", ("SIM_WIND_SPD=8.0",), 3_002_500_000)
    assert "t_ns = 3002500000" in log.read_text()


def test_bad_parameters_are_refused_with_the_reason_and_change_nothing():
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc")) as sim:
        with pytest.raises(ValueError, match="unknown parameter"):
            sim.set_sim_param("SIM_WIND_SPEED", 3)
        with pytest.raises(ValueError, match=r"out of range \[0, 50\]"):
            sim.set_sim_param("SIM_WIND_SPD", 99)
        assert sim.plant.params.SIM_WIND_SPD == 0.0 and sim.control_results == []
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", world="ideal")) as sim:
        with pytest.raises(ValueError, match="ideal world"):
            sim.set_sim_param("SIM_WIND_SPD", 3)


def state_digest(observed: list):
    def observe(sim):
        observed.append(sim.plant.state_vector().tobytes())
    return observe


def test_the_same_control_inputs_replayed_fly_the_same_flight(tmp_path):
    """Live: a tool sends requests on the control socket while the SIL runs (wall-clock moments,
    so simulated times nobody chose); replayed: the same scenario with the log's events. The plant's
    state after every exchange is the same, bit for bit."""
    port = free_udp_port()
    log = tmp_path / "live.control.toml"
    sc = Scenario("live", 12.0, CRASH + (Event(8.0, "unlock"), Event(10.0, "hold", keys=(7,), for_s=0.15)),
                  (Check(12.0, "t > 0"),))
    replies = []

    def tool():
        with sim_control.SimControlClient(port, timeout_s=30.0) as c:
            time.sleep(0.3)
            replies.append(c.set_param("SIM_WIND_SPD", 4.0))
            time.sleep(0.3)
            replies.append(c.reset(force=True))
            replies.append(c.set_param("SIM_WIND_TURB", 0.5))

    live: list = []
    th = threading.Thread(target=tool)
    th.start()
    base = SimConfig.of(board="paper", mount="free",
                        backend="inproc", pacing=6.0, control_port=port, control_log=str(log))
    run_scenario(sc, base=base, observers=[state_digest(live)])
    th.join()
    assert [r.result for r in replies] == [mavlink.MAV_RESULT_ACCEPTED] * 3, replies
    events = load_control_log(log)
    assert [e.do for e in events] == ["param", "reset", "param"]
    assert [round(e.t * NS) for e in events] == [r.time_usec * 1000 for r in replies]
    again: list = []
    replay = Scenario("replay", 12.0, sc.events + events, sc.checks)
    run_scenario(replay, base=SimConfig.of(board="paper", mount="free",
                                           backend="inproc"), observers=[state_digest(again)])
    assert len(again) == len(live) > 4000
    assert hashlib.sha256(b"".join(again)).digest() == hashlib.sha256(b"".join(live)).digest()


def test_the_channel_answers_bad_input_and_ignores_noise():
    port = free_udp_port()
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", control_port=port)) as sim:
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind(("127.0.0.1", 0))
        s.settimeout(0)
        s.sendto(b"\xfd garbage", ("127.0.0.1", port))
        client = sim_control.SimControlClient(port)
        sent = []
        for m in (sim_control.param_request(7, "SIM_NOPE", 1.0), sim_control.keys_request(8, 0b1),
                  mavlink.MAVLink_hexsil_sim_command_message(9, 77, 0, b"", 0.0, 0)):
            client.sock.sendto(client.enc.pack(m), ("127.0.0.1", port))
            sent.append(m.request_id)
        sim.run(0.1)
        got = {}
        client.sock.settimeout(1.0)
        while len(got) < 3:
            m = client.dec.frame(client.sock.recv(4096))
            got[m.request_id] = m
        client.close()
        s.close()
        assert got[7].result == mavlink.MAV_RESULT_DENIED and "unknown parameter" in sim_control.text_of(got[7].text)
        assert got[8].result == mavlink.MAV_RESULT_UNSUPPORTED and "reserved" in sim_control.text_of(got[8].text)
        assert got[9].result == mavlink.MAV_RESULT_UNSUPPORTED
        assert sim.control.ignored == 1 and sim.plant.params == type(sim.plant.params)()
        assert 0 < got[7].time_usec <= 100_000                       # when it was taken, simulated


def test_a_taken_or_clashing_port_is_a_clear_error():
    port = free_udp_port()
    with pytest.raises(ValueError, match="the control channel needs its own port"):
        SimConfig.of(control_port=port, truth_port=port)
    holder = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    holder.bind(("127.0.0.1", port))
    try:
        with pytest.raises(ValueError, match=f"control port {port}: taken"):
            Sim(SimConfig.of(board="paper", mount="free", backend="inproc", control_port=port))
    finally:
        holder.close()


def test_a_reset_event_is_checked():
    assert parse_event("e", {"t": 1.0, "do": "reset", "force": True}, 5.0).force
    with pytest.raises(ScenarioError, match="force is 1: want true or false"):
        parse_event("e", {"t": 1.0, "do": "reset", "force": 1}, 5.0)


def test_a_control_log_with_a_wrong_time_is_refused(tmp_path):
    p = tmp_path / "bad.control.toml"
    p.write_text('[[event]]\nt = 1.0\nt_ns = 2000000000\ndo = "reset"\n')
    with pytest.raises(ScenarioError, match="is not its t"):
        load_control_log(p)
    p.write_text('[[event]]\nt = 1.0\ndo = "unlock"\n')
    with pytest.raises(ScenarioError, match="allowed: reset, param"):
        load_control_log(p)


def test_refused_requests_are_logged_as_comments(tmp_path):
    log = tmp_path / "r.control.toml"
    g = ScriptedGcs()
    g.unlock(0.5)
    with Sim(SimConfig.of(board="paper", mount="free", backend="inproc", control_log=str(log)), g) as sim:
        sim.run(2.0)
        assert not sim.reset().ok
    text = log.read_text()
    assert "# t = 2.0025 (t_ns = 2002500000): reset from api: refused: refused: the craft is unlocked" in text
    assert load_control_log(log) == ()


def test_a_commanded_reboot_in_the_sil_is_the_same_on_every_backend():
    """MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN from the ground, through the link and the plant: every
    backend reboots its firmware (the library and the process through their boards' watchdog
    wait, the ELF through the part's watchdog), the SIL goes on, telemetry resumes from a fresh
    boot; the pulses and the plant state at every exchange are the same on all three."""
    cmd = mavlink.MAVLink_command_long_message(1, 1, mavlink.MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN, 0, 1.0,
                                               0, 0, 0, 0, 0, 0)
    runs = {}
    for backend in BACKENDS:
        g = ScriptedGcs()
        g.at(1.0, "send", cmd)
        seen: list = []

        def observe(sim, seen=seen):
            seen.append((sim.t_ns, sim.last_reply.pulse_halfus, sim.plant.state_vector().tobytes()))
        with Sim(SimConfig.of(board="paper", mount="free", backend=backend), g) as sim:
            sim.observers.append(observe)
            sim.run(2.0)
        acks = [(t, m.result) for t, m in g.messages if m.get_type() == "COMMAND_ACK"]
        assert [r for _, r in acks] == [mavlink.MAV_RESULT_ACCEPTED], backend
        boots = [t for t, p, _ in seen if t > 1_000_000_000 and p == (0,) * 6]
        assert len(boots) == 1, (backend, boots)                          # the boot's frame: no pulse
        st = g.last["HEXSIL_STATE"]
        assert st.phase == 0 and st.time_boot_ms <= (2_000_000_000 - boots[0]) // 1_000_000, backend
        runs[backend] = seen
    assert runs["process"] == runs["inproc"] == runs["avr"]
