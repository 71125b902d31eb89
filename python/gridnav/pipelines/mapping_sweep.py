"""A mapping sweep: each CARMEN log mapped at each resolution with each update mode, as the tasks of
``gridnav.pipelines.sweep_engine`` (in this process, on a local dask cluster or an existing one).

A task maps one log with ``map_carmen_log`` and returns JSON data: the counts (scans, grid size,
cells occupied, free and unknown), the seconds it took, the laser's poses, and the grid as the bytes
of its map.npz (``save_map``, base64), so that a remote worker needs no shared folder. Mapping is
deterministic: the same log and settings give the same grid, bit for bit, wherever it runs.
"""

from __future__ import annotations

import base64
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gridnav.config.mapping_sweep import MappingSweep
from gridnav.formats.saved_map import load_saved_map, save_map
from gridnav.pipelines.carmen_mapping import map_carmen_log
from gridnav.pipelines.sweep_engine import SweepTask


@dataclass(frozen=True)
class MappingTask:
    log: str
    config: dict[str, Any]  # CarmenMappingConfig's fields


def run_name(log: Path, resolution: float, mode: str) -> str:
    """The run's name and folder: intel-corrected_0.05m_per-scan."""
    stem = log.name.removesuffix(".gz").removesuffix(".log")
    safe = "".join(c if c.isalnum() or c in "._-" else "-" for c in stem)
    return f"{safe}_{resolution:g}m_{mode}"


def mapping_tasks(logs: list[Path], sweep: MappingSweep) -> list[SweepTask]:
    """Every log x resolution x mode, as SweepTasks (key: the run's name)."""
    tasks = []
    for log in logs:
        for resolution in sweep.resolutions:
            for mode in sweep.modes:
                config = sweep.config(resolution, mode).model_dump(mode="json")
                fingerprint = json.dumps({"log": log.name, "size": log.stat().st_size, "config": config},
                                         sort_keys=True)
                tasks.append(SweepTask(run_name(log, resolution, mode), map_log, MappingTask(str(log), config),
                                       fingerprint))
    return tasks


def map_log(task: MappingTask) -> dict[str, Any]:
    """Map one log (see the module's docstring)."""
    from gridnav.config.carmen import CarmenMappingConfig

    config = CarmenMappingConfig.model_validate(task.config)
    mapped = map_carmen_log(task.log, config)
    grid = mapped.grid
    known = grid.known_mask()
    occupied = int(np.count_nonzero(known & (grid.log_odds > 0)))
    free = int(np.count_nonzero(known & (grid.log_odds < 0)))
    buffer = io.BytesIO()
    _save_npz(buffer, mapped)
    return {
        "log": Path(task.log).name, "resolution": config.resolution, "mode": config.mode,
        "scans": mapped.survey.scans, "width": grid.geometry.width, "height": grid.geometry.height,
        "occupied_cells": occupied, "free_cells": free, "unknown_cells": int(known.size - np.count_nonzero(known)),
        "elapsed_s": mapped.elapsed_s, "poses": mapped.poses.tolist(),
        "map_npz": base64.b64encode(buffer.getvalue()).decode("ascii"),
    }


def _save_npz(buffer: io.BytesIO, mapped) -> None:
    """save_map writes a file (atomically); write it beside in a temporary folder, then keep its bytes."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        path = save_map(Path(tmp) / "map.npz", mapped.grid, mapped.model, "metric")
        buffer.write(path.read_bytes())


def loaded_grid(record: dict[str, Any]):
    """The record's map.npz read back (a LoadedMap: the grid and the sensor model, bit for bit)."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "map.npz"
        path.write_bytes(base64.b64decode(record["map_npz"]))
        return load_saved_map(path)


__all__ = ["MappingTask", "loaded_grid", "map_log", "mapping_tasks", "run_name"]
