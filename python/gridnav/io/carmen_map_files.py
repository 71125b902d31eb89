"""The files a mapped CARMEN log (or ROS bag) is written to: a picture, the grid for gridnav, the map
for ROS.

``map.png``            the occupancy probabilities in metres, y up, with a colour bar and a scale bar;
``map.npz``            the grid, reloadable bit for bit (``gridnav.formats.saved_map``, frame "metric");
``map.yaml``, ``map.pgm``  a ROS map_server map (``gridnav.formats.ros_map``, trinary, its default thresholds).

Every file is written atomically.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Protocol

import numpy as np

from gridnav import _core
from gridnav.formats.ros_map import write_ros_map
from gridnav.formats.saved_map import save_map
from gridnav.io.mapping_files import save_figure
from gridnav.pipelines.carmen_mapping import CarmenMap
from gridnav.viz.probability_map import probability_map_figure


def carmen_map_title(run: CarmenMap) -> str:
    c = run.config
    name = run.survey.source.name
    return (f"{name}: {run.survey.scans} scans, {c.resolution:g} m cells, max range {c.max_range:g} m "
            f"({c.mode})")


class MappedGrid(Protocol):
    """What the files need of a mapped log (a CarmenMap, a BagMap): the grid in metres, y up, the
    model it was mapped with, and the laser's poses (S, 3) x, y, theta for the picture."""

    @property
    def grid(self) -> _core.LogOddsGrid: ...

    @property
    def model(self) -> _core.SensorModel: ...

    @property
    def poses(self) -> np.ndarray: ...

    @property
    def geometry(self) -> _core.GridGeometry: ...


def write_carmen_map_files(run: CarmenMap, out_dir: Path,
                           progress: Callable[[str], None] | None = None) -> list[Path]:
    """Write a mapped CARMEN log's files (see write_map_files), titled with carmen_map_title."""
    return write_map_files(run, out_dir, carmen_map_title(run), progress)


def write_map_files(run: MappedGrid, out_dir: Path, title: str,
                    progress: Callable[[str], None] | None = None) -> list[Path]:
    """Write map.png (titled ``title``), map.npz, map.yaml and map.pgm into ``out_dir`` (created if
    needed); returns their paths. ``progress(message)`` is called after each file."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def wrote(*paths: Path) -> None:
        written.extend(paths)
        if progress is not None:
            progress("wrote " + " + ".join(p.name for p in paths))

    path = out_dir / "map.png"
    save_figure(probability_map_figure(run.grid.log_odds, run.geometry, title, run.poses), path)
    wrote(path)
    wrote(save_map(out_dir / "map.npz", run.grid, run.model, "metric"))
    yaml_path = out_dir / "map.yaml"
    image = write_ros_map(yaml_path, run.grid)
    wrote(yaml_path, image)
    return written


__all__ = ["MappedGrid", "carmen_map_title", "write_carmen_map_files", "write_map_files"]
