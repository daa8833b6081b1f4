"""`hexsil fly`: a headless open-loop flight of the plant from a pulse or rpm schedule.

By default it flies the paper's sec. 5.1 schedule twice, side by side: with Table 1's mass
(3.5 kg, our physics) and with the 12.25 kg "paper-compatible" mass that reproduces the
paper's figures (see docs/plant.md for why).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hexsil.protocol.generated.gyro_board import PART_CFG
from hexsil.sil.airframe import Airframe
from hexsil.sil.plant import Plant, PlantConfig, WorldDraw
from hexsil.sil.openloop.schedule import Schedule
from hexsil.sil.openloop.trajectory import Recorder

PAPER_COMPAT_MASS_KG = 12.25  # 3.5^2: the mass the paper's figures imply


@dataclass(frozen=True)
class FlightResult:
    label: str
    airframe: Airframe
    recorder: Recorder
    max_altitude: float
    final_altitude: float
    final_vz_up: float
    touchdown_speed: float
    touchdowns: int
    world: WorldDraw                       # the craft the plant's world drew


def fly_schedule(airframe: Airframe, config: PlantConfig, schedule: Schedule,
                 sample_dt: float = 0.01, csv_path: Path | None = None, label: str = "") -> FlightResult:
    plant = Plant(airframe, config)
    prom = None
    if plant.parts_draw is not None:
        # no firmware here: configure the parts as the drivers do (the MPU-6000 powers on asleep);
        # the first row (t = 0) comes before their first sample at it
        plant.set_part_config(PART_CFG)
        prom = plant.ms5611_prom()
    rec = Recorder(csv_path, prom)
    per_sample = plant.steps_for(sample_dt)
    try:
        for seg in schedule.segments:
            if seg.kind == "rpm":
                plant.set_rpm(seg.values)
            else:
                plant.set_pulses(seg.values)
            n = plant.steps_for(seg.duration_s)
            done = 0
            if not rec.rows:
                rec.sample(plant, seg.values)
            while done < n:
                k = min(per_sample, n - done)
                plant.advance_steps(k)
                done += k
                rec.sample(plant, seg.values)
    finally:
        rec.close()
    alt = rec.column("alt")
    tr = plant.truth()
    return FlightResult(label or airframe.name, airframe, rec, max(alt), alt[-1], -tr.velocity_ned[2],
                        tr.touchdown_speed, tr.touchdowns, plant.world_draw)


def _at(rec: Recorder, t: float, col: str) -> float:
    ts = rec.column("t")
    i = min(range(len(ts)), key=lambda j: abs(ts[j] - t))
    return rec.column(col)[i]


def summary(results: list[FlightResult], schedule: Schedule) -> str:
    lines = [f"schedule {schedule.name}: " + ", ".join(
        f"{s.duration_s:g} s @ {s.values[0]:g} {'rpm' if s.kind == 'rpm' else 'us'}" for s in schedule.segments)]
    marks, t = [], 0.0
    for s in schedule.segments:
        t += s.duration_s
        marks.append(t)
    head = f"{'':28s}" + "".join(f"{'alt@' + format(m, 'g') + 's':>12s}" for m in marks) + f"{'max alt':>12s}{'vz_up end':>12s}"
    lines.append(head)
    for r in results:
        row = f"{r.label:28s}" + "".join(f"{_at(r.recorder, m, 'alt'):11.2f}m" for m in marks)
        row += f"{r.max_altitude:11.2f}m{r.final_vz_up:10.2f}m/s"
        lines.append(row)
    lines.append("paper (sec. 5.1): ~45.9 m with vz ~ 0 after 7 s, hovering at 46.26 m")
    lines.append(f"{results[0].label}, " + results[0].world.summary())
    return "\n".join(lines)


def plot(results: list[FlightResult], path: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    # each flight on its own altitude axis: the real-mass climb is ~30x the paper's
    ax, handles = axes[0], []
    for k, r in enumerate(results):
        a = ax if k == 0 else ax.twinx()
        (h,) = a.plot(r.recorder.column("t"), r.recorder.column("alt"), color=f"C{k}", label=r.label)
        a.set_ylabel(f"altitude (m), {r.label.split()[0]}", color=f"C{k}")
        handles.append(h)
    ax.legend(handles=handles, loc="upper left")
    axes[0].grid(True, alpha=0.3)
    r0 = results[0].recorder
    t = r0.column("t")
    for name in ("roll_deg", "pitch_deg", "yaw_deg"):
        axes[1].plot(t, r0.column(name), label=name.replace("_deg", ""))
    axes[1].set_ylabel(f"attitude (deg)\n{results[0].label}")
    axes[1].legend(loc="best")
    axes[1].grid(True, alpha=0.3)
    for i in range(1, 7):
        axes[2].plot(t, r0.column(f"rpm{i}"), label=f"m{i}", lw=1)
    axes[2].set_ylabel("rotor speed (rpm)")
    axes[2].set_xlabel("simulated time (s)")
    axes[2].legend(loc="best", ncol=6, fontsize=8)
    axes[2].grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def fly_with_paper_compat(af: Airframe, cfg: PlantConfig, sched: Schedule, out: Path, *,
                          paper_compat: bool = True, plot_png: bool = False) -> str:
    """Fly the schedule on this airframe and, unless told not to, on the paper's model (its
    implied mass, rotor speeds that jump to the command, in the ideal world); write the CSVs (and the plot) into
    `out`; return the summary and what was written."""
    from dataclasses import replace
    runs = [(af, cfg, f"{af.name} m={af.body.mass_kg:g} kg", out / "trajectory.csv")]
    if paper_compat:
        runs.append((af.with_mass(PAPER_COMPAT_MASS_KG), replace(cfg, ideal_motors=True, world="ideal"),
                     f"paper-compatible m={PAPER_COMPAT_MASS_KG:g} kg", out / "trajectory_paper_compat.csv"))
    results = [fly_schedule(a, c, sched, csv_path=path, label=label) for a, c, label, path in runs]
    lines = [summary(results, sched)] + [f"wrote {path}" for *_, path in runs]
    if plot_png:
        png = out / "fly.png"
        plot(results, png, f"hexsil fly: {sched.name} on {af.name} ({af.frame.geometry}, mount {cfg.effective_mount})")
        lines.append(f"wrote {png}")
    return "\n".join(lines)
