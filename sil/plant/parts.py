"""The gyro board's parts in the plant: the table of their figures (sil/airframe/board_parts.toml),
their set-up into the kernel's P fields, the board temperature, the compiled sub-step the kernel
runs only on a board that has them (P_PARTS != 0; the paper board never runs it), and the two
compiled calls for the lockstep frame (the lead's API, also on Plant: part_words, set_part_config):

    alive = parts.sense(AUX, P, imu_u16[7], baro_u32[2])   # the frame's words, and the parts bitmask
    parts.configure(P, cfg_u8[8])                            # a reply's part_cfg: from the next sample on

sense fills imu with the MPU-6000's data registers 0x3B-0x48 (ACCEL_X, _Y, _Z, TEMP, GYRO_X, _Y,
_Z, int16 as u16 two's complement) of its last sample at or before the plant's time, and baro with
the MS5611's D1, D2 a conversion begun now would return; it draws nothing (it can be called any
number of times). Its return value, like the frame's `parts`: bit 0 the MPU-6000 answers, bit 1
the MS5611 (0 for a part the board lacks or a fault failed, SIM_GYR_FAIL_MSK / SIM_BARO_DISABLE).
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields
from functools import cache
from pathlib import Path

import numpy as np

from hexsil.sil.plant import gps, mpu6000, ms5611
from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_ALIVE, A_BARO_D, A_BOARD_DRIFT, A_BOARD_HEAT, A_BOARD_T, A_MPU_REG,
                                     P_BARO_FREEZE, P_DT_NS, P_PART_CFG, P_PART_FAIL, P_PARTS, P_TB_AMBIENT, P_TB_DRIFT_A,
                                     P_TB_DRIFT_B, P_TB_HEAT, P_TB_K, RNG_BOARD_T)
from hexsil.sil.plant.rng import gauss

TABLE_PATH = Path(__file__).resolve().parents[1] / "airframe" / "board_parts.toml"
MPU6000, MS5611, GPS = 1, 2, 4               # bits of P_PARTS, P_PART_FAIL and the alive mask
# part_cfg after the parts' power-on (the spec's byte order): PWR_MGMT_1 0x40 (asleep), no conversion yet
POWER_ON_CFG = bytes((0, 0, 0, 0, 0x40, ms5611.NO_COMMAND, ms5611.NO_COMMAND, 0))


@dataclass(frozen=True)
class PartsTable:
    """board_parts.toml, flattened: [mpu6000], [mpu6000.tolerances], [ms5611], ... keys as fields."""
    gyro_lsb_per_dps: tuple[float, ...]
    accel_lsb_per_g: tuple[float, ...]
    gyro_noise_dps_rthz: float
    accel_noise_ug_rthz: float
    temp_lsb_per_c: float
    temp_zero_c: float
    dlpf_accel_hz: tuple[float, ...]
    dlpf_accel_delay_ms: tuple[float, ...]
    dlpf_gyro_hz: tuple[float, ...]
    dlpf_gyro_delay_ms: tuple[float, ...]
    gyro_offset_limit_dps: float
    gyro_offset_tempco_limit_dps_per_c: float
    gyro_sensitivity_limit: float
    gyro_cross_axis_limit: float
    accel_offset_limit_g: tuple[float, ...]
    accel_offset_tempco_limit_g_per_c: tuple[float, ...]
    accel_sensitivity_limit: float
    accel_cross_axis_limit: float
    prom_c: tuple[int, ...]
    pressure_rms_mbar: tuple[float, ...]
    temperature_rms_c: tuple[float, ...]
    conversion_max_ms: tuple[float, ...]
    reset_ms: float
    pressure_offset_limit_mbar: float
    temperature_offset_limit_c: float
    prom_coefficient_limit: float
    gps_nav_rate_hz: float
    gps_factory_baud: int
    gps_cold_start_s: float
    gps_hot_start_s: float
    gps_position_sigma_m: tuple[float, ...]
    gps_position_tau_s: float
    gps_velocity_sigma_mps: tuple[float, ...]
    gps_latency_s: float
    self_heating_c: float
    time_constant_s: float
    drift_rms_c: float
    drift_correlation_s: float


@cache
def load_table(path: Path = TABLE_PATH) -> PartsTable:
    data = tomllib.loads(path.read_text())
    flat = {}
    for section in ("mpu6000", "ms5611", "neo6m", "board_temperature"):
        for key, v in data[section].items():
            if isinstance(v, dict):                      # the [*.tolerances] sub-table
                flat.update(v)
            else:
                flat[key] = v
    names = {f.name for f in fields(PartsTable)}
    if set(flat) != names:
        raise ValueError(f"{path}: keys differ from PartsTable: {sorted(set(flat) ^ names)}")
    return PartsTable(**{k: tuple(v) if isinstance(v, list) else v for k, v in flat.items()})


def set_up(P: np.ndarray, fitted: int, table: PartsTable, draw, axis_signs, dt_s: float,
           ambient_c: float, home: tuple[float, float, float], qnh_pa: float, world: str) -> None:
    """The parts' P fields for a board with `fitted` (MPU6000 | MS5611 | GPS bits) from the table
    and the world's draw (world.PartsDraw), home (lat, lon in degrees, altitude above mean sea
    level in m); then the power-on registers (configure)."""
    from hexsil.sil.plant import kernel as K
    t = table
    home_alt_m = home[2]
    P[K.P_PARTS] = fitted
    if fitted & GPS:
        gps.set_up(P, table, world)
    P[K.P_TB_AMBIENT], P[K.P_TB_HEAT] = ambient_c, t.self_heating_c
    P[K.P_TB_K] = 1.0 - math.exp(-dt_s / t.time_constant_s)
    if world == "realistic":                                     # the drift: realistic world only
        a = math.exp(-dt_s / t.drift_correlation_s)
        P[K.P_TB_DRIFT_A], P[K.P_TB_DRIFT_B] = a, t.drift_rms_c * math.sqrt(1.0 - a * a)
    P[K.P_MPU_GM:K.P_MPU_GM + 9] = mpu6000.axis_matrix(axis_signs, draw.gyro_sensitivity_error,
                                                       draw.gyro_cross_axis).ravel()
    P[K.P_MPU_AM:K.P_MPU_AM + 9] = mpu6000.axis_matrix(axis_signs, draw.accel_sensitivity_error,
                                                       draw.accel_cross_axis).ravel()
    P[K.P_MPU_GOFF:K.P_MPU_GOFF + 3] = draw.gyro_offset_dps
    P[K.P_MPU_GTC:K.P_MPU_GTC + 3] = draw.gyro_offset_tempco_dps_per_c
    P[K.P_MPU_AOFF:K.P_MPU_AOFF + 3] = draw.accel_offset_g
    P[K.P_MPU_ATC:K.P_MPU_ATC + 3] = draw.accel_offset_tempco_g_per_c
    P[K.P_MPU_GND] = t.gyro_noise_dps_rthz
    P[K.P_MPU_AND] = t.accel_noise_ug_rthz * 1e-6
    P[K.P_MPU_GLSB:K.P_MPU_GLSB + 4] = t.gyro_lsb_per_dps
    P[K.P_MPU_ALSB:K.P_MPU_ALSB + 4] = t.accel_lsb_per_g
    P[K.P_MPU_TLSB], P[K.P_MPU_TZERO] = t.temp_lsb_per_c, t.temp_zero_c
    P[K.P_MPU_GBW:K.P_MPU_GBW + 8] = t.dlpf_gyro_hz
    P[K.P_MPU_ABW:K.P_MPU_ABW + 8] = t.dlpf_accel_hz
    for cfg in range(8):
        # a gyro update is an internal sample (1 kHz), or in 8 kHz mode a plant step (four held samples)
        period = max(mpu6000.gyro_period_ns(cfg) * 1e-9, dt_s)
        gd = mpu6000.dlpf_delay_samples(t.dlpf_gyro_hz[cfg], t.dlpf_gyro_delay_ms[cfg] * 1e-3, period)
        ad = mpu6000.dlpf_delay_samples(t.dlpf_accel_hz[cfg], t.dlpf_accel_delay_ms[cfg] * 1e-3,
                                        mpu6000.SLOW_NS * 1e-9)
        if gd > 1 or ad > 1:
            raise ValueError(f"dt = {dt_s:g} s: the MPU-6000's DLPF_CFG {cfg} is a delay of {gd}, {ad} samples at "
                             f"this physics step, and its model holds one: a board with an MPU-6000 (the gyro "
                             f"board) takes a step of 0.00025 s or longer; the paper's board (--board paper) any")
        P[K.P_MPU_GDLY + cfg], P[K.P_MPU_ADLY + cfg] = gd, ad
    P[K.P_MS_C:K.P_MS_C + 6] = draw.prom_c
    P[K.P_MS_PSIG:K.P_MS_PSIG + 5] = [100.0 * v for v in t.pressure_rms_mbar]
    P[K.P_MS_TSIG:K.P_MS_TSIG + 5] = t.temperature_rms_c
    P[K.P_MS_POFF] = 100.0 * draw.pressure_offset_mbar
    P[K.P_MS_TOFF] = draw.temperature_offset_c
    P[K.P_HOME_ALT], P[K.P_QNH] = home_alt_m, qnh_pa
    configure(P, np.frombuffer(POWER_ON_CFG, dtype=np.uint8), True)


@kernel_jit
def configure(P, cfg, force=False):
    """A reply's part_cfg (u8[8]) into P: the MPU-6000's registers and the MS5611's OSRs, acting
    from the next sample on. Cheap when nothing changed (called at every exchange)."""
    same = not force
    for i in range(8):
        if P[P_PART_CFG + i] != cfg[i]:
            same = False
            P[P_PART_CFG + i] = cfg[i]
    if not same:
        mpu6000.configure(P)


@kernel_jit
def alive(P):
    return int(P[P_PARTS]) & ~int(P[P_PART_FAIL])


@kernel_jit
def sense(AUX, P, imu, baro):
    """The frame's words (imu u16[7], baro u32[2]) from the parts' state; returns the alive mask."""
    for i in range(7):
        imu[i] = int(AUX[A_MPU_REG + i]) & 0xFFFF
    baro[0] = int(AUX[A_BARO_D])
    baro[1] = int(AUX[A_BARO_D + 1])
    return alive(P)


@kernel_jit(inline="always")
def step(k, X, AUX, RNG, P):
    """The end of step k: the board temperature, then the parts the board has."""
    AUX[A_BOARD_HEAT] += (P[P_TB_HEAT] - AUX[A_BOARD_HEAT]) * P[P_TB_K]
    if P[P_TB_DRIFT_B] > 0.0:
        AUX[A_BOARD_DRIFT] = P[P_TB_DRIFT_A] * AUX[A_BOARD_DRIFT] + P[P_TB_DRIFT_B] * gauss(RNG, RNG_BOARD_T)
    AUX[A_BOARD_T] = P[P_TB_AMBIENT] + AUX[A_BOARD_HEAT] + AUX[A_BOARD_DRIFT]
    fitted = int(P[P_PARTS])
    if fitted & MPU6000:
        mpu6000.sample(k, X, AUX, RNG, P)
    dt_ns = int(P[P_DT_NS])
    if fitted & MS5611 and (k * dt_ns) // 1_000_000 != ((k - 1) * dt_ns) // 1_000_000 and P[P_BARO_FREEZE] == 0.0:
        ms5611.raw(X, AUX, RNG, P)          # at 1 kHz: plenty, a conversion takes 0.6-9 ms (frozen: the last)
    if fitted & GPS:
        gps.step(k, X, AUX, RNG, P)
    AUX[A_ALIVE] = alive(P)
