"""The files a mapped CARMEN log is written to: a picture, the grid for gridnav, the map for ROS.

``map.png``            the occupancy probabilities in metres, y up, with a colour bar and a scale bar;
``map.npz``            the grid, reloadable bit for bit (``gridnav.io.saved_map``, frame "metric");
``map.yaml``, ``map.pgm``  a ROS map_server map (``gridnav.io.ros_map``, trinary, its default thresholds).

Every file is written atomically.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from gridnav.io.mapping_files import save_figure
from gridnav.io.ros_map import write_ros_map
from gridnav.io.saved_map import save_map
from gridnav.pipelines.carmen_mapping import CarmenMap
from gridnav.viz.probability_map import probability_map_figure


def carmen_map_title(run: CarmenMap) -> str:
    c = run.config
    name = run.survey.source.name
    return (f"{name}: {run.survey.scans} scans, {c.resolution:g} m cells, max range {c.max_range:g} m "
            f"({c.mode})")


def write_carmen_map_files(run: CarmenMap, out_dir: Path,
                           progress: Callable[[str], None] | None = None) -> list[Path]:
    """Write map.png, map.npz, map.yaml and map.pgm into ``out_dir`` (created if needed); returns
    their paths. ``progress(message)`` is called after each file."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []

    def wrote(*paths: Path) -> None:
        written.extend(paths)
        if progress is not None:
            progress("wrote " + " + ".join(p.name for p in paths))

    path = out_dir / "map.png"
    save_figure(probability_map_figure(run.grid.log_odds, run.geometry, carmen_map_title(run), run.poses), path)
    wrote(path)
    wrote(save_map(out_dir / "map.npz", run.grid, run.model, "metric"))
    yaml_path = out_dir / "map.yaml"
    image = write_ros_map(yaml_path, run.grid)
    wrote(yaml_path, image)
    return written


__all__ = ["carmen_map_title", "write_carmen_map_files"]
