"""The plant: the compiled kernel (6-DOF rigid body, ESCs and motors, ADXL335, mounts, wind),
its Python face (plant.py), the SIM_* fault parameters and the truth channel."""
from .plant import MOUNTS, Plant, PlantConfig, Truth
from .simparams import SimParams

__all__ = ["MOUNTS", "Plant", "PlantConfig", "Truth", "SimParams"]
