"""The gyro board's GPS through the firmware in the SIL (issue 32's first part): the driver
(firmware/src/gps.c) finds the u-blox at its factory rate, sets it to 38400 baud and the NAV
messages, and reports each epoch in GPS_RAW_INT; the receiver's model (hal/sim/ublox_model.c)
on the host board and on the emulated AT90CAN128's USART1; the plant's solution
(sil/plant/gps.py). Realistic world, seeds 1-4, in simulated time."""
import math

import pytest

from hexsil.protocol.geodesy import radii
from hexsil.sil.plant import parts
from hexsil.sil.runner import SimConfig
from hexsil.sil.scenarios.run import run_scenario
from hexsil.sil.scenarios.scenario import Event, Scenario

T = parts.load_table()
REPORT_S = 0.5                      # GPS_RAW_INT at 2 Hz (telemetry.c)
HOME = (-35.363261, 149.165230)


def fly(seed: int, duration_s: float, events=(), backend: str = "inproc", **sim):
    sim = {"backend": backend, "seed": seed, "board": "gyro", "world": "realistic", "mount": "free", **sim}
    r = run_scenario(Scenario("gps", duration_s, tuple(events), (), sim), SimConfig(pacing=0.0), sample_dt=0.1)
    raw = [(t / 1e9, m) for t, m in r.gcs.messages if m.get_type() == "GPS_RAW_INT"]
    return r, raw


def error_m(m, x) -> tuple[float, float]:
    """GPS_RAW_INT's position against the truth's sample x (north, east from home): horizontal, vertical (m)."""
    north, east = radii(HOME[0], 0.0)
    dn = math.radians(m.lat * 1e-7 - HOME[0]) * north - x["x"]
    de = math.radians(m.lon * 1e-7 - HOME[1]) * east - x["y"]
    return math.hypot(dn, de), m.alt * 1e-3 - x["alt"]


@pytest.mark.parametrize("seed", range(1, 5))
def test_the_driver_brings_the_receiver_up_and_reports_its_fix(seed):
    """From power-on: no fix until the cold start's 27 s (fix type 1, the receiver heard: the
    driver set it up from its factory 9600 baud); the first 3D fix reported within 1 s of it; from
    then every report a 3D fix, ten satellites, within 4 sigma of the truth (the model's
    Gauss-Markov error: 1.5 m a horizontal axis, 3 m vertical), 2 reports a second."""
    r, raw = fly(seed, 40.0)
    heard = [t for t, m in raw if m.fix_type >= 1]
    assert heard and heard[0] < 5.0, [(t, m.fix_type) for t, m in raw[:12]]         # up at 38400 within seconds
    first = next(t for t, m in raw if m.fix_type == 3)
    assert T.gps_cold_start_s < first <= T.gps_cold_start_s + 1.0
    fixed = [(t, m) for t, m in raw if t >= first]
    assert all(m.fix_type == 3 and m.satellites_visible == 10 and m.eph == 120 for _, m in fixed)
    assert len(fixed) >= (40.0 - first) / REPORT_S - 1
    assert not [t for t, m in raw if t < first and m.get_type() == "HOME_POSITION"]
    homes = [t / 1e9 for t, m in r.gcs.messages if m.get_type() == "HOME_POSITION"]
    assert homes and homes[0] >= first - 0.5                     # no home before a fix: no frame at all
    seqs = [m.get_seq() for _, m in r.gcs.messages]
    assert all(b != a for a, b in zip(seqs, seqs[1:]))           # no frame sent twice
    by_t = {round(x["t"], 1): x for x in r.samples}
    for t, m in fixed:
        h, v = error_m(m, by_t[round(t - T.gps_latency_s - 0.05, 1)])     # the solution's epoch, near enough at rest
        assert h < 4 * math.hypot(*T.gps_position_sigma_m[:2]) and abs(v) < 4 * T.gps_position_sigma_m[2], (t, h, v)


def test_the_avr_build_hears_the_same_receiver_bit_for_bit():
    """The real ELF on the emulated USART1: the same reports, byte for byte in their fields."""
    key = lambda raw: [(t, m.fix_type, m.lat, m.lon, m.alt, m.vel, m.cog, m.satellites_visible, m.h_acc)  # noqa: E731
                       for t, m in raw]
    _, avr = fly(2, 32.0, backend="avr")
    _, host = fly(2, 32.0)
    assert key(avr) == key(host) and sum(m.fix_type == 3 for _, m in host) >= 6


def test_after_a_reset_of_the_board_alone_it_finds_the_receiver_set_at_once():
    """The SIL's reset reboots the firmware, not the receiver: the driver hears NAV frames at
    38400 and reports the fix again within 1.5 s, without setting it up again."""
    r, raw = fly(3, 36.0, (Event(31.0, "reset"),))
    after = [(t, m.fix_type) for t, m in raw if t > 31.0]
    back = next(t for t, f in after if f == 3)
    assert back - 31.0 <= 1.5, after[:8]


def test_a_silent_receiver_is_lost_and_found_again():
    """SIM_GPS_DISABLE at 32 s: the reports say no GPS (fix type 0) within the driver's 2 s and
    half a second more; back at 40 s: the 3D fix again within 3 s (the driver seeks at 38400)."""
    ev = (Event(32.0, "param", params=("SIM_GPS_DISABLE=1",)), Event(40.0, "param", params=("SIM_GPS_DISABLE=0",)))
    _, raw = fly(1, 46.0, ev)
    lost = next(t for t, m in raw if t > 32.0 and m.fix_type == 0)
    assert lost - 32.0 <= 2.5
    found = next(t for t, m in raw if t > 40.0 and m.fix_type == 3)
    assert found - 40.0 <= 3.0


def test_too_few_satellites_is_no_fix():
    _, raw = fly(4, 32.0, (Event(29.0, "param", params=("SIM_GPS_NUMSATS=3",)),))
    late = [m for t, m in raw if t > 30.0]
    assert late and all(m.fix_type == 1 and m.eph == 65535 for m in late)


@pytest.mark.parametrize("seed", (1, 2))
def test_home_is_where_the_flight_began_and_the_position_follows_the_craft(seed):
    """HOME_POSITION: the last 3D fix while locked, frozen at the unlock (ArduPilot sets it at
    arming); GLOBAL_POSITION_INT: the GPS's position, which moves as the truth does (the error
    wanders slowly: the displacement within 2 m of the truth's over ~10 s of flight), and the
    firmware's height over home within 0.5 m of the truth's."""
    ev = (Event(29.0, "unlock"), Event(31.0, "hold", keys=(7,), for_s=3.0), Event(34.5, "hold", keys=(5,), for_s=2.0))
    r, _ = fly(seed, 42.0, ev)
    msgs = [(t / 1e9, m) for t, m in r.gcs.messages if m.get_type() in ("HOME_POSITION", "GLOBAL_POSITION_INT")]
    homes = [(t, (m.latitude, m.longitude, m.altitude)) for t, m in msgs if m.get_type() == "HOME_POSITION"]
    assert homes and len({h for t, h in homes if t > 30.0}) == 1            # frozen once unlocked
    pos = [(t, m) for t, m in msgs if m.get_type() == "GLOBAL_POSITION_INT"]
    by_t = {round(x["t"], 1): x for x in r.samples}
    (t0, p0), (t1, p1) = next((t, m) for t, m in pos if t >= 30.0), pos[-1]
    north, east = radii(HOME[0], 0.0)
    moved = (math.radians((p1.lat - p0.lat) * 1e-7) * north, math.radians((p1.lon - p0.lon) * 1e-7) * east)
    x0, x1 = by_t[round(t0 - 0.1, 1)], by_t[round(t1 - 0.1, 1)]             # the solution's epoch and latency, near enough
    truth = (x1["x"] - x0["x"], x1["y"] - x0["y"])
    assert math.hypot(*truth) > 10.0, truth                                  # it flew
    assert math.hypot(moved[0] - truth[0], moved[1] - truth[1]) < 2.0, (moved, truth)
    assert abs(p1.relative_alt / 1000 - x1["alt"]) < 0.5, (p1.relative_alt, x1["alt"])
