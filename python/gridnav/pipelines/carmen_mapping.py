"""Mapping a CARMEN laser log in metres: size the grid from a first pass over the log, then stream
its scans through ``map_scans`` and one reusable ScanInserter, keeping only the final map."""

from __future__ import annotations

import os
from dataclasses import dataclass

from gridnav.config import CarmenMappingConfig
from gridnav.formats.carmen import CarmenReport
from gridnav.pipelines.log_mapping import MappedLog, map_surveyed_log
from gridnav.pipelines.mapping import Progress
from gridnav.sources.carmen_scans import LogSurvey, carmen_scans, survey_carmen_log


@dataclass(frozen=True)
class CarmenMap(MappedLog):
    """A CARMEN log mapped into one grid (see MappedLog for the grid, model, poses and time).

    survey:    what the first pass found (its scan count, the poses' bounding box, the beam counts).
    report:    what the mapping pass read and skipped.
    config:    the settings used.
    """

    survey: LogSurvey
    report: CarmenReport
    config: CarmenMappingConfig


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
    report = CarmenReport()
    batches = carmen_scans(path, config.max_range, config.no_return, config.batch_size, config.skip_bad_lines,
                           report)
    mapped = map_surveyed_log(survey, config, batches, progress)
    if report.scan_count != survey.scans:
        raise ValueError(f"{path}: the log changed while it was read: {survey.scans} scans in the first pass, "
                         f"{report.scan_count} in the second")
    return CarmenMap(**vars(mapped), survey=survey, report=report, config=config)


__all__ = ["CarmenMap", "map_carmen_log"]
