"""Mapping a ROS bag in metres: survey the bag (its poses, the laser's mount, the grid's size), then
stream its scans through ``map_scans`` and one reusable ScanInserter, keeping only the final map:
the same pipeline, grid sizing and files as a CARMEN log's."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from gridnav import _core
from gridnav.config.bag import BagMappingConfig
from gridnav.io.ros_bag import BagError
from gridnav.pipelines.mapping import Progress, map_scans
from gridnav.sources.bag_scans import BagReport, BagSurvey, bag_scans, survey_ros_bag
from gridnav.sources.carmen_scans import log_grid_geometry
from gridnav.sources.sensor import sensor_model


@dataclass(frozen=True)
class BagMap:
    """A bag mapped into one grid.

    grid:      the final map, a LogOddsGrid in the poses' frame (odom or map; y up, metres), indexed [iy, ix].
    model:     the SensorModel it was mapped with.
    poses:     float64 (S, 3): x, y (metres), heading (radians, counter-clockwise) of the laser at each
               scan mapped.
    survey:    what the first pass found (the poses, the mount, the scans within the poses' span).
    report:    what the mapping pass read, skipped and took as misses.
    config:    the settings used.
    elapsed_s: seconds spent mapping (the second pass: reading, posing and inserting).
    """

    grid: _core.LogOddsGrid
    model: _core.SensorModel
    poses: np.ndarray
    survey: BagSurvey
    report: BagReport
    config: BagMappingConfig
    elapsed_s: float

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry

    def title(self) -> str:
        """The picture's title: the bag, the scans, the settings."""
        c = self.config
        return (f"{self.survey.source.name}: {self.report.scans_mapped} scans on {self.survey.scan_topic}, "
                f"{c.resolution:g} m cells, max range {c.max_range:g} m ({c.mode})")


def map_ros_bag(path: str | os.PathLike[str], config: BagMappingConfig | None = None,
                progress: Progress | None = None) -> BagMap:
    """Map the laser scans of a ROS 1 bag (.bag) or a ROS 2 bag (a folder, sqlite3 or mcap) into a
    fresh grid sized from the laser's positions, each scan posed at its stamp from the odometry or tf.

    config: the settings (default ``BagMappingConfig()``: /scan, /odom else /tf, 5 cm, 30 m, OctoMap's
    sensor model). progress(done, total) is called after each call to the core, with the number of
    scans known from the first pass. Raises BagError (a ValueError) for a missing topic, a topic of
    another type, an empty topic, no poses, no scan within the poses' time span, or a bag that
    changed between the two passes; ValueError for a grid too large; FileNotFoundError for a missing
    path.
    """
    config = config if config is not None else BagMappingConfig()
    if not isinstance(config, BagMappingConfig):
        raise TypeError(f"map_ros_bag: config must be a gridnav.BagMappingConfig, got {type(config).__name__}")
    survey = survey_ros_bag(path, config)
    geometry = log_grid_geometry(survey, config.resolution, config.max_range, config.margin)
    m = config.sensor_model
    grid = _core.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
    model = sensor_model(m)
    inserter = _core.ScanInserter(model, config.mode)
    report = BagReport()
    batches = bag_scans(path, survey, config.max_range, config.batch_size, report)
    t0 = time.perf_counter()
    _, _, poses, _, _ = map_scans(grid, inserter, batches, config.max_range, snapshot_every=0, total=survey.scans,
                                  progress=progress)
    elapsed = time.perf_counter() - t0
    if report.scans_mapped != survey.scans or report.scans_read != survey.scans_read:
        raise BagError(f"{path}: the bag changed while it was read: {survey.scans_read} scans ({survey.scans} within "
                       f"the poses' span) in the first pass, {report.scans_read} ({report.scans_mapped}) in the second")
    return BagMap(grid, model, poses, survey, report, config, elapsed)


__all__ = ["BagMap", "map_ros_bag"]
