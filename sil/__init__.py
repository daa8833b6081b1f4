"""hexsil.sil, the simulator: one sub-package per role, imported one way (docs/architecture.md):
airframe <- plant <- runner <- scenarios / openloop, with link and backends used by the runner.
Kept empty on purpose: importing hexsil.sil.airframe must not pull in numba."""
