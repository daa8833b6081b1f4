"""WGS-84 near a point: metres per radian of latitude and of longitude there (the meridian's and
the prime vertical's radii of curvature), so that a small offset north and east is latitude and
longitude to first order (a few millimetres off at 10 km). One definition for the plant's GPS and
truth (sil/plant/gps.py) and the ground station's distance and bearing to home."""
from __future__ import annotations

import math

WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
WGS84_E2 = WGS84_F * (2.0 - WGS84_F)


def radii(lat_deg: float, alt_m: float) -> tuple[float, float]:
    """Metres per radian of latitude and of longitude at this latitude and height."""
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1.0 - WGS84_E2 * s * s)
    meridian = WGS84_A * (1.0 - WGS84_E2) / (w * w * w)
    prime = WGS84_A / w
    return meridian + alt_m, (prime + alt_m) * math.cos(math.radians(lat_deg))


def distance_bearing(lat0_e7: int, lon0_e7: int, lat_e7: int, lon_e7: int) -> tuple[float, float]:
    """From the first point to the second (1e-7 degrees, as MAVLink gives them): metres, and the
    bearing in degrees from north."""
    north_m, east_m = radii(lat0_e7 * 1e-7, 0.0)
    dn = math.radians((lat_e7 - lat0_e7) * 1e-7) * north_m
    de = math.radians((lon_e7 - lon0_e7) * 1e-7) * east_m
    return math.hypot(dn, de), math.degrees(math.atan2(de, dn)) % 360.0
