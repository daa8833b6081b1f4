"""Recording a flight: one row per sample, written to CSV and flushed as it goes."""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from hexsil.sil.plant import Plant

COLUMNS = (["t", "x", "y", "z", "alt", "vx", "vy", "vz", "roll_deg", "pitch_deg", "yaw_deg"]
           + [f"rpm{i}" for i in range(1, 7)] + [f"cmd{i}" for i in range(1, 7)]
           + ["adc_x", "adc_y", "adc_z", "on_ground"])


@dataclass
class Recorder:
    """Keeps rows in memory (for plots and summaries) and streams them to a CSV file."""
    path: Path | None = None
    rows: list[list[float]] = field(default_factory=list)
    _fh: IO[str] | None = None
    _writer: "csv._writer | None" = None

    def __post_init__(self) -> None:
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = open(self.path, "w", newline="")
            self._writer = csv.writer(self._fh)
            self._writer.writerow(COLUMNS)
            self._fh.flush()

    def sample(self, plant: Plant, command: tuple[float, ...]) -> None:
        tr = plant.truth()
        x, y, z = tr.position_ned
        row = [tr.t, x, y, z, -z, *tr.velocity_ned, *(math.degrees(a) for a in tr.euler_rad),
               *tr.rpm, *command, *plant.adc_counts(), float(tr.on_ground)]
        self.rows.append(row)
        if self._writer is not None:
            self._writer.writerow(f"{v:.9g}" for v in row)
            self._fh.flush()

    def column(self, name: str) -> list[float]:
        i = COLUMNS.index(name)
        return [r[i] for r in self.rows]

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None
