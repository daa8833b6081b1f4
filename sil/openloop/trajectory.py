"""Recording a flight: one row per sample, written to CSV and flushed as it goes. On a board with
the MPU-6000 and MS5611 (gyro) the parts' readings too, in units, as their drivers would see them."""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from hexsil.protocol.generated import gyro_board as GB
from hexsil.sil.plant import Plant
from hexsil.sil.plant.ms5611 import compensate

COLUMNS = (["t", "x", "y", "z", "alt", "vx", "vy", "vz", "roll_deg", "pitch_deg", "yaw_deg"]
           + [f"rpm{i}" for i in range(1, 7)] + [f"cmd{i}" for i in range(1, 7)]
           + ["adc_x", "adc_y", "adc_z", "on_ground"])
# the gyro board's parts: the MPU-6000's gyro (deg/s), accel (g) and die temperature, the MS5611's
# compensated pressure and temperature (sensor axes, as the registers give them)
PART_COLUMNS = ("gyro_x_dps", "gyro_y_dps", "gyro_z_dps", "acc_x_g", "acc_y_g", "acc_z_g", "mpu_temp_c",
                "baro_pa", "baro_temp_c")


def _s16(w: int) -> int:
    return w - 0x10000 if w & 0x8000 else w


def part_readings(plant: Plant, prom: tuple[int, ...]) -> list[float]:
    """PART_COLUMNS from the parts' registers now, at the drivers' configuration (gyro_board.PART_CFG):
    ACCEL_XOUT..GYRO_ZOUT in LSB sizes, TEMP_OUT as RM sec. 4.18, D1/D2 through the datasheet's
    compensation with the part's PROM (C1..C6 in words 1-6)."""
    imu, (d1, d2), _ = plant.part_words()
    w = [_s16(v) for v in imu]          # ACCEL_X, Y, Z, TEMP, GYRO_X, Y, Z
    temp, p = compensate(d1, d2, prom[1:7])
    return ([v / GB.GYRO_LSB_PER_DPS for v in w[4:7]] + [v / GB.ACCEL_LSB_PER_G for v in w[0:3]]
            + [w[3] / GB.TEMP_LSB_PER_C + GB.TEMP_ZERO_C, float(p), temp / 100])


@dataclass
class Recorder:
    """Keeps rows in memory (for plots and summaries) and streams them to a CSV file; with `prom`
    (the MS5611's PROM words) the parts' PART_COLUMNS too."""
    path: Path | None = None
    prom: tuple[int, ...] | None = None
    columns: list[str] = field(default_factory=list)
    rows: list[list[float]] = field(default_factory=list)
    _fh: IO[str] | None = None
    _writer: "csv._writer | None" = None

    def __post_init__(self) -> None:
        self.columns = COLUMNS + (list(PART_COLUMNS) if self.prom is not None else [])
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = open(self.path, "w", newline="")
            self._writer = csv.writer(self._fh)
            self._writer.writerow(self.columns)
            self._fh.flush()

    def sample(self, plant: Plant, command: tuple[float, ...]) -> None:
        tr = plant.truth()
        x, y, z = tr.position_ned
        row = [tr.t, x, y, z, -z, *tr.velocity_ned, *(math.degrees(a) for a in tr.euler_rad),
               *tr.rpm, *command, *plant.adc_counts(), float(tr.on_ground)]
        if self.prom is not None:
            row += part_readings(plant, self.prom)
        self.rows.append(row)
        if self._writer is not None:
            self._writer.writerow(f"{v:.9g}" for v in row)
            self._fh.flush()

    def column(self, name: str) -> list[float]:
        i = self.columns.index(name)
        return [r[i] for r in self.rows]

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None
