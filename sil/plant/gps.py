"""The gyro board's GPS in the plant: a u-blox NEO-6M class receiver's navigation solution (its
UBX bytes on USART1 are the C model's, firmware/hal/sim/ublox_model.c, as the SPI parts' registers
are). The figures are data (sil/airframe/board_parts.toml [neo6m]); what is modelled:

- **Epochs.** The receiver solves at 5 Hz, its top rate (the driver's CFG-RATE decides which of
  them it sends: ublox_model.c). At each epoch it measures the craft's position and velocity;
  the solution comes out `latency_s` later (under the epoch's period).
- **Position error.** A first-order Gauss-Markov process per axis (N, E, D): sigma, tau from the
  table, drawn from its stationary law at power-on, from the plant's own stream (RNG_GPS). The
  ideal world has none.
- **Velocity noise.** White, per epoch and axis.
- **The fix.** None until the time to first fix (a cold start in the realistic world, a hot one
  in the ideal), and none with fewer than 4 satellites (SIM_GPS_NUMSATS); then 3D.
- **Faults,** ArduPilot's names: SIM_GPS_DISABLE (the receiver falls silent), SIM_GPS_GLITCH_X/_Y/_Z
  (an offset of latitude and longitude in degrees and of altitude in metres, as ArduPilot's SITL
  adds it), SIM_GPS_NUMSATS.

Geodesy: a position north, east, down of home is latitude, longitude and height by the WGS-84
ellipsoid's radii of curvature at home (meridian M, prime vertical N): exact to first order, a
few millimetres off at 10 km. The truth channel (truth.py) uses the same conversion, so the GPS's
error is the only difference between the two. Heights are above mean sea level: the geoid's
separation is taken as 0 (NAV-POSLLH's height and hMSL are the same).
"""
from __future__ import annotations

import math

from hexsil.protocol.geodesy import radii
from hexsil.sil.plant.jit import kernel_jit
from hexsil.sil.plant.kernel import (A_GPS_ERR, A_GPS_PEND, A_GPS_PEND_AT, A_GPS_SOL, P_DT_NS, P_GPS_ACC,
                                     P_GPS_GLITCH, P_GPS_GM_A, P_GPS_GM_B, P_HOME, P_GPS_LATENCY_NS,
                                     P_GPS_PERIOD_NS, P_HOME_RAD, P_GPS_SATS, P_GPS_TTFF_NS, P_GPS_VSIG, RNG_GPS,
                                     X_POS, X_VEL)
from hexsil.sil.plant.rng import gauss

# a solution's fields (A_GPS_PEND, A_GPS_SOL): position NED (m), velocity NED (m/s), its epoch
# (ms since power-on; 0: none yet), the fix type (UBX's gpsFix: 0 none, 3 3D)
SOL_POS, SOL_VEL, SOL_MS, SOL_FIX = 0, 3, 6, 7
FIX_NONE, FIX_3D = 0, 3
MIN_SATS_3D = 4
WORD_MAX = 65535                             # the frame's accuracy words saturate here (mm, mm/s)
DEFAULT_HOME = (-35.363261, 149.165230, 0.0, 0.0)    # PlantConfig.home's: CMAC's site, at sea level, north
PDOP_K = 12.0          # pDOP = PDOP_K / satellites: 1.2 with ten, 3.0 with four (a rule of ours, not the part's)


def check_home(lat_deg: float, lon_deg: float, alt_m: float, heading_deg: float) -> None:
    """ValueError naming what is out of range in a home."""
    for name, v, lo, hi in (("latitude", lat_deg, -85.0, 85.0), ("longitude", lon_deg, -180.0, 180.0),
                            ("altitude", alt_m, -500.0, 9000.0), ("heading", heading_deg, -360.0, 360.0)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and lo <= v <= hi):
            raise ValueError(f"home {name} {v!r} is out of range [{lo:g}, {hi:g}]"
                             + (" (the poles' +-5 deg are not modelled)" if name == "latitude" else ""))


def check_home_items(home) -> tuple:
    """A home as four numbers, checked (check_home); ValueError otherwise."""
    if isinstance(home, str) or not hasattr(home, "__len__") or len(home) != 4:
        raise ValueError(f"home {home!r}: want LAT,LON,ALT,HEADING (four numbers, as ArduPilot's -L takes them)")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in home):
        raise ValueError(f"home {home!r}: LAT,LON,ALT,HEADING must be numbers")
    check_home(*home)
    return tuple(home)


def parse_home(text: str) -> tuple[float, float, float, float]:
    """"LAT,LON,ALT,HEADING" (ArduPilot's sim_vehicle.py -L form: degrees, metres above mean sea
    level, degrees from north) into four floats, checked; ValueError naming what is wrong."""
    items = [x.strip() for x in str(text).split(",")]
    if len(items) != 4:
        raise ValueError(f"home {text!r}: want LAT,LON,ALT,HEADING (four numbers, as ArduPilot's -L takes them)")
    try:
        home = tuple(float(x) for x in items)
    except ValueError:
        raise ValueError(f"home {text!r}: LAT,LON,ALT,HEADING must be numbers") from None
    check_home(*home)
    return home


def set_home(P, home: tuple[float, float, float]) -> None:
    """Home (lat, lon in degrees, altitude in m above mean sea level) into P, on every board: the
    truth's latitude and longitude come from it (geodetic)."""
    P[P_HOME:P_HOME + 3] = home
    P[P_HOME_RAD:P_HOME_RAD + 2] = radii(home[0], home[2])


def set_up(P, table, world: str) -> None:
    """The GPS's P fields from board_parts.toml [neo6m] (table: parts.PartsTable) in this world
    (home already set: set_home)."""
    period_s = 1.0 / table.gps_nav_rate_hz
    if not 0.0 < table.gps_latency_s < period_s:
        raise ValueError(f"board_parts.toml [neo6m]: latency {table.gps_latency_s} s must be under the epoch's "
                         f"{period_s} s")
    P[P_GPS_PERIOD_NS] = round(period_s * 1e9)
    P[P_GPS_LATENCY_NS] = round(table.gps_latency_s * 1e9)
    realistic = world == "realistic"
    a = math.exp(-period_s / table.gps_position_tau_s)
    for i, sigma in enumerate(table.gps_position_sigma_m):
        P[P_GPS_GM_A + i] = a
        P[P_GPS_GM_B + i] = sigma * math.sqrt(1.0 - a * a) if realistic else 0.0
        P[P_GPS_VSIG + i] = table.gps_velocity_sigma_mps[i] if realistic else 0.0
    P[P_GPS_TTFF_NS] = round((table.gps_cold_start_s if realistic else table.gps_hot_start_s) * 1e9)
    sn, se, sd = table.gps_position_sigma_m if realistic else (0.0, 0.0, 0.0)
    sv = table.gps_velocity_sigma_mps if realistic else (0.0, 0.0, 0.0)
    P[P_GPS_ACC:P_GPS_ACC + 3] = (math.hypot(sn, se), sd, math.sqrt(sum(v * v for v in sv)))


def power_on(AUX, RNG, P) -> None:
    """The receiver at power-on: its error drawn from the stationary law, nothing out yet."""
    for i in range(3):
        b, a = P[P_GPS_GM_B + i], P[P_GPS_GM_A + i]
        sigma = b / math.sqrt(1.0 - a * a) if b > 0.0 else 0.0
        AUX[A_GPS_ERR + i] = sigma * gauss(RNG, RNG_GPS)
    AUX[A_GPS_PEND:A_GPS_PEND + 8] = 0.0
    AUX[A_GPS_SOL:A_GPS_SOL + 8] = 0.0
    AUX[A_GPS_PEND_AT] = -1.0


def set_faults(P, sp) -> None:
    """SIM_GPS_GLITCH_* (degrees of latitude and longitude, metres of altitude) as NED metres,
    SIM_GPS_NUMSATS (SIM_GPS_DISABLE is a bit of P_PART_FAIL: parts.py)."""
    P[P_GPS_GLITCH] = math.radians(sp.SIM_GPS_GLITCH_X) * P[P_HOME_RAD]
    P[P_GPS_GLITCH + 1] = math.radians(sp.SIM_GPS_GLITCH_Y) * P[P_HOME_RAD + 1]
    P[P_GPS_GLITCH + 2] = -sp.SIM_GPS_GLITCH_Z
    P[P_GPS_SATS] = sp.SIM_GPS_NUMSATS


@kernel_jit(inline="always")
def step(k, X, AUX, RNG, P):
    """The end of plant step k: a solution whose latency is over comes out; at an epoch, the next
    is measured (the error's step and the velocity's noise are drawn at every epoch, fix or not,
    so the stream's draws never depend on the fix)."""
    dt_ns = int(P[P_DT_NS])
    t_ns = k * dt_ns
    at = AUX[A_GPS_PEND_AT]
    if at >= 0.0 and t_ns >= at:
        for i in range(8):
            AUX[A_GPS_SOL + i] = AUX[A_GPS_PEND + i]
        AUX[A_GPS_PEND_AT] = -1.0
    period = int(P[P_GPS_PERIOD_NS])
    if t_ns // period == (t_ns - dt_ns) // period:
        return
    for i in range(3):
        AUX[A_GPS_ERR + i] = P[P_GPS_GM_A + i] * AUX[A_GPS_ERR + i] + P[P_GPS_GM_B + i] * gauss(RNG, RNG_GPS)
        AUX[A_GPS_PEND + SOL_POS + i] = X[X_POS + i] + AUX[A_GPS_ERR + i] + P[P_GPS_GLITCH + i]
        AUX[A_GPS_PEND + SOL_VEL + i] = X[X_VEL + i] + P[P_GPS_VSIG + i] * gauss(RNG, RNG_GPS)
    AUX[A_GPS_PEND + SOL_MS] = float(t_ns // 1_000_000)
    fixed = t_ns >= P[P_GPS_TTFF_NS] and P[P_GPS_SATS] >= MIN_SATS_3D
    AUX[A_GPS_PEND + SOL_FIX] = FIX_3D if fixed else FIX_NONE
    AUX[A_GPS_PEND_AT] = float(t_ns + int(P[P_GPS_LATENCY_NS]))


@kernel_jit
def geodetic(P, n, e, d):
    """(lat, lon in degrees, altitude above mean sea level in m) of a point n, e, d m from home."""
    lat = P[P_HOME] + math.degrees(n / P[P_HOME_RAD])
    lon = P[P_HOME + 1] + math.degrees(e / P[P_HOME_RAD + 1])
    lon = (lon + 180.0) % 360.0 - 180.0
    return lat, lon, P[P_HOME + 2] - d


@kernel_jit
def _word(v):
    return min(max(int(round(v)), 0), WORD_MAX)


@kernel_jit
def sense(AUX, P, out):
    """The frame's GPS words (out: int64[13]) from the solution the receiver puts out now:
    lat, lon (1e-7 deg), height (mm above mean sea level), velocity N, E, D (mm/s), the epoch (ms;
    0 before the first), hAcc, vAcc (mm), sAcc (mm/s), the fix type, the satellites used, pDOP x 10.
    Before a fix: position and velocity 0, accuracies at their maximum, no satellites."""
    fix = int(AUX[A_GPS_SOL + SOL_FIX])
    out[6] = int(AUX[A_GPS_SOL + SOL_MS])
    out[10] = fix
    if fix == FIX_NONE:
        for i in range(6):
            out[i] = 0
        out[7] = out[8] = out[9] = WORD_MAX
        out[11] = 0
        out[12] = 0
        return
    lat, lon, alt = geodetic(P, AUX[A_GPS_SOL + SOL_POS], AUX[A_GPS_SOL + SOL_POS + 1], AUX[A_GPS_SOL + SOL_POS + 2])
    out[0] = int(round(lat * 1e7))
    out[1] = int(round(lon * 1e7))
    out[2] = int(round(alt * 1000.0))
    for i in range(3):
        out[3 + i] = int(round(AUX[A_GPS_SOL + SOL_VEL + i] * 1000.0))
    out[7] = _word(P[P_GPS_ACC] * 1000.0)
    out[8] = _word(P[P_GPS_ACC + 1] * 1000.0)
    out[9] = _word(P[P_GPS_ACC + 2] * 1000.0)
    sats = int(P[P_GPS_SATS])
    out[11] = sats
    out[12] = min(int(round(10.0 * PDOP_K / sats)), 255)

