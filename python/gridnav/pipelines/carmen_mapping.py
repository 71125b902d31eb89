"""Mapping a CARMEN laser log in metres: size the grid from a first pass over the log, then stream
its scans through ``map_scans`` and one reusable ScanInserter, keeping only the final map."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from gridnav import _core
from gridnav.config import CarmenMappingConfig
from gridnav.io.carmen import CarmenReport
from gridnav.pipelines.mapping import Progress, map_scans
from gridnav.sources.carmen_scans import LogSurvey, carmen_scans, log_grid_geometry, survey_carmen_log
from gridnav.sources.sensor import sensor_model


@dataclass(frozen=True)
class CarmenMap:
    """A log mapped into one grid.

    grid:      the final map, a LogOddsGrid in the log's frame (y up, metres), indexed [iy, ix].
    model:     the SensorModel it was mapped with.
    poses:     float64 (S, 3): x, y (metres), theta (radians, counter-clockwise) of every scan's laser.
    survey:    what the first pass found (its scan count, the poses' bounding box, the beam counts).
    report:    what the mapping pass read and skipped.
    config:    the settings used.
    elapsed_s: seconds spent mapping (the second pass: parsing and inserting).
    """

    grid: _core.LogOddsGrid
    model: _core.SensorModel
    poses: np.ndarray
    survey: LogSurvey
    report: CarmenReport
    config: CarmenMappingConfig
    elapsed_s: float

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry


def map_carmen_log(path: str | os.PathLike[str], config: CarmenMappingConfig | None = None,
                   progress: Progress | None = None) -> CarmenMap:
    """Map every laser scan of a CARMEN log (gzipped or plain) into a fresh grid sized from the log.

    config: the settings (default ``CarmenMappingConfig()``: 5 cm, 30 m, OctoMap's sensor model).
    progress(done, total) is called after each call to the core, with the scan count known from the
    first pass. Raises ValueError for a bad laser line (unless ``config.skip_bad_lines``), a log
    without laser scans, a grid too large, or a log that changed between the two passes.
    """
    config = config if config is not None else CarmenMappingConfig()
    if not isinstance(config, CarmenMappingConfig):
        raise TypeError(f"map_carmen_log: config must be a gridnav.CarmenMappingConfig, got {type(config).__name__}")
    survey = survey_carmen_log(path, config.skip_bad_lines)
    geometry = log_grid_geometry(survey, config.resolution, config.max_range, config.margin)
    m = config.sensor_model
    grid = _core.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
    model = sensor_model(m)
    inserter = _core.ScanInserter(model, config.mode)
    report = CarmenReport()
    batches = carmen_scans(path, config.max_range, config.no_return, config.batch_size, config.skip_bad_lines,
                           report)
    t0 = time.perf_counter()
    _, _, poses, _, _ = map_scans(grid, inserter, batches, config.max_range, snapshot_every=0, total=survey.scans,
                                  progress=progress)
    elapsed = time.perf_counter() - t0
    if report.scan_count != survey.scans:
        raise ValueError(f"{path}: the log changed while it was read: {survey.scans} scans in the first pass, "
                         f"{report.scan_count} in the second")
    return CarmenMap(grid, model, poses, survey, report, config, elapsed)


__all__ = ["CarmenMap", "map_carmen_log"]
