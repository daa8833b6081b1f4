"""hexsil: software-in-the-loop for the paper's six-rotor UAV.

The package root. Its sub-packages are the design card's top-level folders: `hexsil.protocol`
(protocol/), `hexsil.sil` (sil/), `hexsil.groundstation` (groundstation/); the firmware's
sources (firmware/) ship beside them. This root holds only the shared defaults, the checked
ranges and the command line. docs/architecture.md draws the layers.
"""
from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("hexsil")
except PackageNotFoundError:          # run from a checkout that was never installed
    __version__ = "0+unknown"
