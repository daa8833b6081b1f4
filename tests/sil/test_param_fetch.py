"""A full parameter fetch (PARAM_REQUEST_LIST, every PARAM_VALUE back) over the SIL's XBee link
model, timed in simulated time, at the radio's two rates: the figures README.md and
docs/firmware.md state. The ground station is the scripted one (pymavlink's decoder), the
firmware the in-process build (every backend flies the same bytes: tests/sil/test_golden.py)."""
import pytest

from hexsil.protocol import params as P
from hexsil.protocol.mav import Encoder, mavlink
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.scripted_gcs import ScriptedGcs

ASK_S = 1.0
# the stated bounds (docs/firmware.md, Parameters: measured 0.61 s and 5.51 s for 34 parameters, the
# periodic telemetry flowing beside them; from the request's send to the last PARAM_VALUE's arrival)
BOUND_S = {57600: 0.75, 9600: 6.5}


def fetch_time(baud: int, backend: str = "inproc") -> float:
    g = ScriptedGcs()
    g.raw(ASK_S, Encoder().pack(mavlink.MAVLink_param_request_list_message(1, 1)))
    with Sim(SimConfig.of(board="paper", mount="free", pacing=0.0, backend=backend, baud=baud), g) as sim:
        # an observer: every exchange in Python, so what the link delivers reaches the station at
        # its exchange (2.5 ms), not at the station's next own event (its 1 Hz heartbeat)
        sim.observers.append(lambda s: None)
        sim.run(ASK_S + BOUND_S[baud] + 1.0)
    got = {}
    for t_ns, m in g.messages:
        if m.get_type() == "PARAM_VALUE" and t_ns >= ASK_S * 1e9:
            got.setdefault(m.param_index, (t_ns, m))
    assert sorted(got) == list(range(len(P.PARAMS))), sorted(got)
    assert {m.param_id: m.param_value for _, m in got.values()} == P.defaults()
    assert {m.param_count for _, m in got.values()} == {len(P.PARAMS)}
    return max(t for t, _ in got.values()) / 1e9 - ASK_S


@pytest.mark.parametrize("baud", [57600, 9600])
def test_a_full_param_fetch_finishes_in_its_stated_time(baud):
    t = fetch_time(baud)
    print(f"param fetch at {baud} baud: {t:.3f} s for {len(P.PARAMS)} parameters")
    assert t < BOUND_S[baud], t
