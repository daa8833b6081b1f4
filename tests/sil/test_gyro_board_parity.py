"""The gyro board (sil/airframe/boards/gyro.toml) flown alike by the host build and the real ELF:
the firmware built for it talks to the emulated MPU-6000 and MS5611 over SPI (the register
models of firmware/hal/sim/, behind hal_spi_* on the host and on the emulated AT90CAN128's SPI),
and the pulses, the telemetry bytes (the board's measurements of itself masked, as the golden
traces do) and the plant's state agree bit for bit, exchange by exchange, on every backend, over
bundled scenarios in the realistic world. The telemetry must show the parts: RAW_IMU from the
MPU-6000 and SCALED_PRESSURE from the MS5611 near the standard atmosphere's."""
import numpy as np
import pytest
from pymavlink.dialects.v20 import common as mav

from tests.support.golden_trace import record, scenarios

GYRO = {"board": "gyro"}
SCENARIOS = tuple(scenarios())          # every bundled one: the gyro board flies them all


def _messages(tx: bytes, name: str) -> list:
    m = mav.MAVLink(None)
    m.robust_parsing = True
    out = []
    for b in m.parse_buffer(tx) or []:
        if b.get_type() == name:
            out.append(b)
    return out


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_backend_flies_the_gyro_board_alike(name):
    traces = {b: record(name, b, GYRO) for b in ("inproc", "process", "avr")}
    ref = traces["inproc"]
    assert len(ref["t_ns"]) > 1000
    for backend in ("process", "avr"):
        tr = traces[backend]
        np.testing.assert_array_equal(tr["t_ns"], ref["t_ns"], err_msg=f"{backend}: exchange times")
        np.testing.assert_array_equal(tr["pwm_halfus"], ref["pwm_halfus"], err_msg=f"{backend}: pulses")
        assert tr["tx"].tobytes() == ref["tx"].tobytes(), f"{backend}: telemetry bytes differ"
        assert tr["state_sha256"].tobytes() == ref["state_sha256"].tobytes(), f"{backend}: plant state differs"
    tx = ref["tx"].tobytes()
    press = _messages(tx, "SCALED_PRESSURE")
    assert len(press) > 10
    assert all(1005.0 < p.press_abs < 1020.0 for p in press[2:])          # 1013.25 hPa at 0 m, the world's error
    imu = _messages(tx, "RAW_IMU")
    assert len(imu) > 10
    # at rest on the seat before the unlock: the MPU-6000's accelerometer reads about 1 g on z (its own units)
    assert any(abs(m.zacc) > 1000 for m in imu)


def _reset_flight(backend: str, seed: int) -> tuple[list, bytes, list]:
    """The gyro board reset by the SIL (the plant home, the firmware rebooted; the parts keep
    their state, as a real board's would) and its drivers' bring-up again."""
    from hexsil.sil.runner import Sim, SimConfig
    from hexsil.sil.runner.scripted_gcs import ScriptedGcs
    from tests.support.golden_trace import mask_measured
    pulses, tx, states = [], [], []

    def observe(sim) -> None:
        pulses.append(sim.last_reply.pulse_halfus)
        tx.append(sim.last_reply.tx)
        states.append(sim.plant.state_vector().tobytes())
    g = ScriptedGcs()
    with Sim(SimConfig.of(backend=backend, board="gyro", mount="free", world="realistic", seed=seed), g) as sim:
        sim.observers.append(observe)
        sim.run(1.0)
        assert sim.reset().result == 0
        sim.run(1.5)
    return pulses, mask_measured(b"".join(tx)), states


@pytest.mark.parametrize("seed", (1, 2))
def test_a_reset_on_the_gyro_board_flies_alike_on_the_host_and_the_avr(seed):
    host, avr = _reset_flight("inproc", seed), _reset_flight("avr", seed)
    assert avr[0] == host[0]
    assert avr[1] == host[1], "telemetry bytes differ"
    assert avr[2] == host[2], "plant state differs"
    press = _messages(host[1], "SCALED_PRESSURE")
    assert len(press) > 8                    # the barometer came back after the reboot
