"""Airframes as data: the TOML files (airframes/, frames/), their loader and the rotor
geometry. Light on purpose (numpy, no numba): the ground station's 3D view imports it."""
from .loader import (AIRFRAME_DIR, DEFAULT_AIRFRAME, FRAME_DIR, Adxl335, Airframe, AirframeError, list_airframes,
                     load_airframe)

__all__ = ["AIRFRAME_DIR", "DEFAULT_AIRFRAME", "FRAME_DIR", "Adxl335", "Airframe", "AirframeError", "list_airframes",
           "load_airframe"]
