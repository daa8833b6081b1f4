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
