"""The scheduled tasks' rates over a minute of simulated flight (firmware/src/tasks.c), counted
on the wire (the telemetry task's messages, at the rates fitted to 57600 baud) and by the board
(HEXSIL_PM's runs a window), on the host build in process and on the real ELF."""
import pytest

from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

SIM_S = 62.0
RATES_HZ = {"HEARTBEAT": 1, "ATTITUDE": 10, "HEXSIL_ROTORS": 10, "HEXSIL_STATE": 5, "VFR_HUD": 2, "SYS_STATUS": 1,
            "RAW_IMU": 5, "SERVO_OUTPUT_RAW": 5, "HEXSIL_PM": 1}
TASK_HZ = [400, 400, 400, 50]          # parser, telemetry, parameters, statistics


@pytest.mark.parametrize("backend", ["inproc", "avr"])
def test_a_minute_of_flight_runs_every_task_at_its_rate(backend):
    g = ScriptedGcs()
    g.unlock(0.5)
    g.hold({7}, 2.5, 0.05)
    for k in range(5):                 # keys through the minute: forward, then yaw, every 10 s
        g.hold({5}, 6.0 + 10 * k, 2.0)
        g.hold({2}, 11.0 + 10 * k, 2.0)
    with Sim(SimConfig.of(board="paper", mount="free", backend=backend, world="ideal"), g) as sim:
        sim.run(SIM_S)
    msgs = g.messages
    # by the firmware's own time (the ground script is fed in batches of simulated time)
    ms = lambda m: m.time_boot_ms if hasattr(m, "time_boot_ms") else m.time_usec // 1000  # noqa: E731
    minute = [(t, m) for t, m in msgs if (hasattr(m, "time_boot_ms") or hasattr(m, "time_usec")) and 1000 <= ms(m) < 61000]
    untimed = {"HEARTBEAT", "VFR_HUD", "SYS_STATUS"}       # no time field: by when they came
    minute += [(t, m) for t, m in msgs if m.get_type() in untimed and 1e9 <= t < 61e9]
    dropped = [m.tx_dropped for _, m in msgs if m.get_type() == "HEXSIL_STATE"]
    for kind, hz in RATES_HZ.items():
        n = sum(1 for _, m in minute if m.get_type() == kind)
        # a periodic message still unsent when it is due again is skipped once (counted in
        # HEXSIL_STATE.tx_dropped): behind a frame the credit had to wait for
        slack = 1 if kind not in untimed else hz + 1     # (a batch of the ground's feed either side)
        assert 60 * hz - max(slack, dropped[-1]) <= n <= 60 * hz + slack, (kind, n, dropped[-1])
    assert dropped[-1] <= 20
    pms = [m for t, m in msgs if m.get_type() == "HEXSIL_PM"][2:]
    assert len(pms) >= 58
    for m in pms:
        assert list(m.task_runs[:4]) == TASK_HZ and m.fast_runs == 400, m
        assert m.task_overruns == [0] * 5 and m.late_ticks == 0
    assert sum(m.task_runs[0] for m in pms) == 400 * len(pms)
