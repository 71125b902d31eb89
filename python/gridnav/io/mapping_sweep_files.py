"""The files of a mapping sweep (``gridnav sweep``), every one written atomically:

- ``runs.csv``: one row a run: log, resolution, mode, scans, grid width and height, cells occupied,
  free and unknown, seconds;
- ``<log>_<resolution>m_<mode>/``: each run's map.png, map.npz, map.yaml + map.pgm, as ``gridnav carmen``
  writes them;
- ``sweep.json``: the sweep's settings, size, where it ran, its time, the tasks resumed, retried or failed.
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gridnav import _core
from gridnav.formats.atomic import atomic_write
from gridnav.io.carmen_map_files import write_map_files
from gridnav.pipelines.mapping_sweep import loaded_grid

CSV_COLUMNS = ("log", "resolution", "mode", "scans", "width", "height", "occupied_cells", "free_cells",
               "unknown_cells", "elapsed_s")


@dataclass(frozen=True)
class SweptMap:
    """What write_map_files needs of a run: the grid, its model, the poses, the geometry."""

    grid: _core.LogOddsGrid
    model: _core.SensorModel
    poses: np.ndarray

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry


def write_mapping_sweep(records: list[tuple[str, dict[str, Any]]], out_dir: Path, manifest: dict[str, Any]) -> None:
    """``records``: (run name, the task's record) of every run done, in the sweep's order."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, record in records:
        loaded = loaded_grid(record)
        run = SweptMap(loaded.grid, loaded.model, np.asarray(record["poses"], dtype=np.float64).reshape(-1, 3))
        title = (f"{record['log']}: {record['scans']} scans, {record['resolution']:g} m cells ({record['mode']})")
        write_map_files(run, out_dir / name, title)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_COLUMNS, lineterminator="\n", extrasaction="ignore")
    writer.writeheader()
    writer.writerows(record for _, record in records)
    with atomic_write(out_dir / "runs.csv", "w") as f:
        f.write(buffer.getvalue())
    with atomic_write(out_dir / "sweep.json", "w") as f:
        f.write(json.dumps(manifest, indent=1, allow_nan=False) + "\n")
