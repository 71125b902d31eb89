"""What ``gridnav report`` reads when no file is named: the copies shipped inside the package, so that
the installed command runs from any folder. CMakeLists.txt installs them into ``gridnav/report/data/``
from the repository at build time: the benchmark's record ``docs/performance.json`` as ``make bench``
last wrote it, and the Intel log ``data/carmen/intel-corrected.log.gz`` (GPL-3.0, its licence and
credit beside it)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

BENCHMARK = "performance.json"
CARMEN_LOG = "intel-corrected.log.gz"


def shipped(name: str) -> Path:
    """The path of the shipped copy ``name`` (an installed package is a folder of files)."""
    return Path(str(resources.files("gridnav.report").joinpath("data", name)))
