"""What mapping a recorded laser log shares whatever its format (a CARMEN log, a ROS bag): a grid
sized from the first pass's survey, then the scans streamed through ``map_scans`` and one reusable
ScanInserter, keeping only the final map."""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from gridnav import _core
from gridnav.config.carmen import LaserMappingConfig
from gridnav.pipelines.mapping import Progress, map_scans
from gridnav.sources.carmen_scans import SurveyedPoses, log_grid_geometry
from gridnav.sources.scans import ScanBatch
from gridnav.sources.sensor import sensor_model


@dataclass(frozen=True)
class MappedLog:
    """A log's scans mapped into one grid.

    grid:      the final map, a LogOddsGrid in the log's frame (y up, metres), indexed [iy, ix].
    model:     the SensorModel it was mapped with.
    poses:     float64 (S, 3): x, y (metres), heading (radians, counter-clockwise) of the laser at each
               scan mapped.
    elapsed_s: seconds spent mapping (the second pass: reading and inserting).
    """

    grid: _core.LogOddsGrid
    model: _core.SensorModel
    poses: np.ndarray
    elapsed_s: float

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry


def map_surveyed_log(survey: SurveyedPoses, config: LaserMappingConfig, batches: Iterable[ScanBatch],
                     progress: Progress | None = None) -> MappedLog:
    """Map ``batches`` (the second pass over a log whose first pass gave ``survey``) into a fresh
    grid sized from the survey, with ``config``'s resolution, range, mode and sensor model;
    progress(done, total) counts toward the survey's scans."""
    geometry = log_grid_geometry(survey, config.resolution, config.max_range, config.margin)
    m = config.sensor_model
    grid = _core.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
    model = sensor_model(m)
    inserter = _core.ScanInserter(model, config.mode)
    t0 = time.perf_counter()
    _, _, poses, _, _ = map_scans(grid, inserter, batches, config.max_range, snapshot_every=0, total=survey.scans,
                                  progress=progress)
    return MappedLog(grid, model, poses, time.perf_counter() - t0)
