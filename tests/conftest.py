import dataclasses

import pytest

from sil.airframe import load_airframe


@pytest.fixture(scope="session")
def airframe():
    return load_airframe()


@pytest.fixture(scope="session")
def quiet_airframe(airframe):
    """Table 1 with a noise-free ADXL335, for exact datasheet arithmetic."""
    s = dataclasses.replace(airframe.adxl335, noise_density_ug_rthz=(0.0, 0.0, 0.0))
    return dataclasses.replace(airframe, adxl335=s)
