"""Running a scenario on the SIL and judging its checks."""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from hexsil.sil.runner.scripted_gcs import ScriptedGcs
from hexsil.ranges import check_baud
from hexsil.sil.plant import WorldDraw
from hexsil.sil.runner import Sim, SimConfig
from hexsil.sil.runner.control import ControlRequest
from hexsil.sil.runner.sim import SETTINGS
from hexsil.sil.scenarios.scenario import Scenario, ScenarioError, evaluate
from hexsil.defaults import NS


@dataclass
class CheckResult:
    t: float
    expect: str
    passed: bool
    values: dict


@dataclass
class ScenarioResult:
    scenario: Scenario
    checks: list[CheckResult] = field(default_factory=list)
    samples: list[dict] = field(default_factory=list)
    gcs: ScriptedGcs | None = None
    backend: str = ""
    world: WorldDraw | None = None          # the craft the plant's world drew
    controls: list = field(default_factory=list)   # the control requests taken (resets), ControlResult


    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    def report(self) -> str:
        on = f" (backend {self.backend})" if self.backend else ""
        lines = [f"scenario {self.scenario.name}: {'PASS' if self.passed else 'FAIL'}{on}"]
        if self.world is not None:
            lines += ["  " + line for line in self.world.summary().splitlines()]
        for r in self.controls:
            lines.append(f"  t={r.t_ns / NS:6.2f}  {r.request.describe()}: {'ok' if r.ok else 'refused'}: {r.text}")
        for c in self.checks:
            v = c.values
            lines.append(f"  t={c.t:6.2f}  {'ok  ' if c.passed else 'FAIL'}  {c.expect}   "
                         f"(alt {v['alt']:.2f} vz {v['vz']:.2f} x {v['x']:.2f} y {v['y']:.2f} roll {v['roll_deg']:.1f} "
                         f"pitch {v['pitch_deg']:.1f} yaw {v['yaw_deg']:.1f} phase {v['phase']})")
        return "\n".join(lines)


def names(sim: Sim, gcs: ScriptedGcs) -> dict:
    tr = sim.truth_state()
    x, y, z = tr.position_ned
    roll, pitch, yaw = (math.degrees(a) for a in tr.euler_rad)
    st = gcs.last.get("HEXSIL_STATE")
    hb = gcs.last.get("HEARTBEAT")
    d = dict(t=tr.t, x=x, y=y, z=z, alt=-z, vx=tr.velocity_ned[0], vy=tr.velocity_ned[1], vz=tr.velocity_ned[2],
             roll_deg=roll, pitch_deg=pitch, yaw_deg=yaw, p=tr.rates_body[0], q=tr.rates_body[1], r=tr.rates_body[2],
             on_ground=int(tr.on_ground), touchdowns=tr.touchdowns, first_touchdown_speed=tr.first_touchdown_speed,
             worst_touchdown_speed=tr.worst_touchdown_speed, last_touchdown_speed=tr.touchdown_speed,
             worst_touchdown_decel=tr.worst_touchdown_speed ** 2 / (2 * sim.airframe.landing.gear_stroke_m),
             crashed=int(tr.crashed),
             phase=st.phase if st else -1, failsafe=st.failsafe if st else -1, landed=st.landed if st else -1,
             crash=st.crash if st else -1,
             armed=int(bool(hb.base_mode & 128)) if hb else 0,
             boot_ms=st.time_boot_ms if st else -1, resets=sim.resets,
             # the firmware's own view beside the truth (nan before its first HEXSIL_STATE)
             height_est=st.height_est_dm / 10.0 if st else math.nan, climb_est=st.climb_est_cms / 100.0 if st else math.nan,
             roll_est_deg=st.roll_est_cdeg / 100.0 if st else math.nan,
             pitch_est_deg=st.pitch_est_cdeg / 100.0 if st else math.nan)
    for i, w in enumerate(tr.rpm):
        d[f"rpm{i + 1}"] = w
    return d


def scenario_config(sc: Scenario, base: SimConfig = SimConfig(pacing=0.0), overrides: dict | None = None) -> SimConfig:
    """What the scenario flies with: `base` (the defaults), then its [sim] on top, then
    `overrides` (flat settings the command line gives on purpose: each wins over the
    scenario's; params per parameter). The scenario's outage events add to the link's outages."""
    unknown = set(sc.sim) - SETTINGS
    if unknown:
        raise ScenarioError(f"scenario {sc.name}: unknown [sim] settings {sorted(unknown)}")
    if "baud" in sc.sim:
        check_baud(f"scenario {sc.name}: [sim] baud", sc.sim["baud"])
    try:
        cfg = base.with_settings(**sc.sim, pty_link=None)
    except (TypeError, ValueError) as exc:
        raise ScenarioError(f"scenario {sc.name}: [sim]: {exc}") from None
    cfg = cfg.with_settings(**(overrides or {}))
    outages = tuple(cfg.link.outages) + tuple((e.t, e.for_s) for e in sc.events if e.do == "outage")
    return replace(cfg, link=replace(cfg.link, outages=outages))


def run_scenario(sc: Scenario, base: SimConfig = SimConfig(pacing=0.0), sample_dt: float = 0.0,
                 observers=(), overrides: dict | None = None) -> ScenarioResult:
    """Fly the scenario and judge its checks. `observers` are called (with the Sim) after every
    firmware exchange; they switch the run to the Python loop, which flies the same flight.
    `overrides`: flat settings that win over the scenario's [sim] (scenario_config)."""
    cfg = scenario_config(sc, base, overrides)
    gcs = ScriptedGcs(api_mode=cfg.link.ground_api)
    param_events = []
    for e in sc.events:
        if e.do == "unlock":
            gcs.unlock(e.t)
        elif e.do == "lock":
            gcs.lock(e.t)
        elif e.do == "hold":
            gcs.hold(set(e.keys), e.t, e.for_s)
        elif e.do == "raw":
            gcs.raw(e.t, e.data)
        elif e.do == "silence":
            gcs.silence(e.t, e.for_s)
        elif e.do == "param":
            param_events.append(e)
    result = ScenarioResult(sc, gcs=gcs, backend=cfg.backend)
    stops = sorted({round(c.t * NS) for c in sc.checks} | {round(e.t * NS) for e in param_events}
                   | {round(sc.duration_s * NS)})
    if sample_dt > 0:
        stops = sorted(set(stops) | set(range(0, round(sc.duration_s * NS) + 1, round(sample_dt * NS))))
    with Sim(cfg, gcs) as sim:
        result.world = sim.plant.world_draw
        sim.observers.extend(observers)
        for e in sc.events:                   # the SIL's reset acts at the firmware's first exchange from t
            if e.do == "reset":
                sim.request(ControlRequest("reset", force=e.force, source="scenario", at_ns=round(e.t * NS)))
        for stop in stops:
            if stop > sim.t_ns:
                sim.run((stop - sim.t_ns) / NS)
            for e in param_events:
                if round(e.t * NS) == stop:
                    sim.plant.set_params(sim.plant.params.with_pairs(list(e.params)))
            now = names(sim, gcs)
            if sample_dt > 0:
                result.samples.append(now)
            result.controls = list(sim.control_results)
            for c in sc.checks:
                if round(c.t * NS) == stop:
                    try:
                        ok = bool(evaluate(c.expect, now))
                    except ScenarioError as exc:
                        raise ScenarioError(f"scenario {sc.name}: at t = {c.t:g} s: {exc}") from None
                    result.checks.append(CheckResult(c.t, c.expect, ok, now))
    return result
