import pytest


def pytest_collection_modifyitems(items):
    """Everything under tests/e2e is end to end: `pytest -m "not e2e"` runs the rest alone."""
    for item in items:
        if "/tests/e2e/" in str(item.fspath):
            item.add_marker(pytest.mark.e2e)
