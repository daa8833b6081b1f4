"""The runner: plant, firmware backend and XBee link in lockstep on simulated time (sim.py),
its compiled inner loop (fastloop.py), the scripted ground station the scenarios fly with
(scripted_gcs.py), and serving it to a real ground station (serve.py)."""
from .serve import SilChild, SilStartError, serve
from .sim import Sim, SimConfig

__all__ = ["Sim", "SimConfig", "serve", "SilChild", "SilStartError"]
