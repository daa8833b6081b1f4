import subprocess
import sys

import pytest


def pytest_collection_modifyitems(items):
    """Everything under tests/e2e is end to end: `pytest -m "not e2e"` runs the rest alone."""
    for item in items:
        if "/tests/e2e/" in str(item.fspath):
            item.add_marker(pytest.mark.e2e)


WARM = """
from hexsil.sil.runner import Sim, SimConfig
for board in ("gyro", "paper"):          # the default board, and the paper's the older tests name
    for backend in ("process", "inproc"):
        with Sim(SimConfig.of(backend=backend, board=board)) as sim:
            sim.run(0.05)
print("warm")
"""


@pytest.fixture(scope="session", autouse=True)
def warm_caches():
    """The firmware built and the plant's numba kernels compiled into their cache once, before
    any test starts a SIL as a process. On a machine that never saw the project (./dev fresh) the
    first `hexsil sim` otherwise compiles them before its banner, past the banner's deadline on a
    busy machine; killed there, it never writes the cache, and the next test's SIL starts over
    (the fresh rehearsal's first e2e tests failed so, one after another). A bounded wait on the
    work itself, not on the clock."""
    r = subprocess.run([sys.executable, "-c", WARM], capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0 and r.stdout.strip().endswith("warm"), r.stdout + r.stderr
