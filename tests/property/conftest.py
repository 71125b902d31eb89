"""Property-based tests (hypothesis): generated inputs, valid and invalid, over the Python API and the
readers. A fixed profile keeps CI reproducible: derandomized (the same examples every run), no
deadline (timings vary on a shared machine), no example database. Every test body counts its
inputs, and the session prints the total."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, settings

import counting

settings.register_profile(
    "gridnav",
    derandomize=True,
    deadline=None,
    database=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
)
settings.load_profile("gridnav")


def pytest_terminal_summary(terminalreporter):
    if counting.TRIED:
        total = sum(counting.TRIED.values())
        terminalreporter.write_line(f"property tests: {total} generated inputs tried "
                                    f"({len(counting.TRIED)} properties)")


def pytest_collection_modifyitems(items):
    # Generated settings are often pointless on purpose (a step below the cell size): the warning is
    # tested elsewhere, here it would turn every such input into a failure (filterwarnings = error).
    for item in items:
        if "tests/property/" in str(item.fspath).replace("\\", "/"):
            item.add_marker(pytest.mark.filterwarnings("ignore::gridnav.PointlessSettingWarning"))


@pytest.fixture(autouse=True)
def _default_memory_limit():
    """Every test starts and ends with the default memory limit."""
    import gridnav

    gridnav.set_memory_limit(None)
    yield
    gridnav.set_memory_limit(None)
