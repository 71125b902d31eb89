"""Mapping a ROS bag in metres: survey the bag (its poses, the laser's mount, the grid's size), then
stream its scans through ``map_scans`` and one reusable ScanInserter, keeping only the final map:
the same pipeline, grid sizing and files as a CARMEN log's."""

from __future__ import annotations

import os
from dataclasses import dataclass

from gridnav.config.bag import BagMappingConfig
from gridnav.formats.ros_bag import BagError
from gridnav.pipelines.log_mapping import MappedLog, map_surveyed_log
from gridnav.pipelines.mapping import Progress
from gridnav.sources.bag_scans import BagReport, BagSurvey, bag_scans, survey_ros_bag


@dataclass(frozen=True)
class BagMap(MappedLog):
    """A bag mapped into one grid (see MappedLog for the grid, model, poses and time; the frame is the
    poses' own, odom or map).

    survey:    what the first pass found (the poses, the mount, the scans within the poses' span).
    report:    what the mapping pass read, skipped and took as misses.
    config:    the settings used.
    """

    survey: BagSurvey
    report: BagReport
    config: BagMappingConfig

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
    report = BagReport()
    batches = bag_scans(path, survey, config.max_range, config.batch_size, report)
    mapped = map_surveyed_log(survey, config, batches, progress)
    if report.scans_mapped != survey.scans or report.scans_read != survey.scans_read:
        raise BagError(f"{path}: the bag changed while it was read: {survey.scans_read} scans ({survey.scans} within "
                       f"the poses' span) in the first pass, {report.scans_read} ({report.scans_mapped}) in the second")
    return BagMap(**vars(mapped), survey=survey, report=report, config=config)


__all__ = ["BagMap", "map_ros_bag"]
