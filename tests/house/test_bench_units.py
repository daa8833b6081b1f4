"""The benchmarks' arithmetic: a figure is per what it says (issue 26: bench_plant divided by
1,000 steps a simulated second while the plant takes 2,000, so its "us per physics step" was the
cost of a simulated millisecond)."""
from bench import bench_plant
from hexsil.sil.airframe import load_airframe
from hexsil.sil.plant import Plant, PlantConfig


def test_the_plant_bench_divides_by_the_plants_own_steps():
    steps = Plant(load_airframe(), PlantConfig()).steps_for(bench_plant.SIM_SECONDS)
    assert steps == round(bench_plant.SIM_SECONDS / PlantConfig().dt) == 20_000
    f = bench_plant.figures(2.0, steps)                   # 2 s of wall time for 10 s simulated
    assert f["us_per_step"] == 100.0 and f["rtf"] == 5.0
