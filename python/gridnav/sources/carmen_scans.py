"""A CARMEN laser log as scans for the mapping pipeline, in metres.

The log is read twice, each time streaming (``gridnav.formats.carmen``): ``survey_carmen_log`` first
(the number of scans and the bounding box of the laser's positions, so that a grid can be sized
before any scan is inserted), then ``carmen_scans`` yields the scans as ``ScanBatch`` es of at most
``batch_size`` scans. Memory is one batch and a few numbers, however long the log.

The frame is the log's: x, y in metres, angles counter-clockwise from +x (REP 103). A ScanBatch
from a log holds the beam angles in degrees (gridnav's convention, degrees from +x toward +y) and
its poses as x, y, theta in radians, the laser's pose as logged.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from gridnav import _core
from gridnav.formats.carmen import CarmenReport, LaserScan, read_carmen_log
from gridnav.sources.scans import ScanBatch


@dataclass(frozen=True)
class LogSurvey:
    """What the first pass over a log found.

    scans:       laser scans that will be inserted.
    pose_min, pose_max: (x, y) corners of the bounding box of the laser's positions, metres.
    beam_counts: the distinct beam counts, in order of first appearance.
    report:      what the pass read and skipped (see CarmenReport).
    """

    source: Path
    scans: int
    pose_min: tuple[float, float]
    pose_max: tuple[float, float]
    beam_counts: tuple[int, ...]
    report: CarmenReport


def survey_carmen_log(path: str | os.PathLike[str], skip_bad_lines: bool = False) -> LogSurvey:
    """One streaming pass over the log for its size. Raises ValueError for a bad line (see
    read_carmen_log) and when the log holds no laser scan at all."""
    report = CarmenReport()
    lo = np.full(2, np.inf)
    hi = np.full(2, -np.inf)
    counts: dict[int, None] = {}
    for scan in read_carmen_log(path, skip_bad_lines, report):
        xy = scan.pose[:2]
        np.minimum(lo, xy, out=lo)
        np.maximum(hi, xy, out=hi)
        counts.setdefault(scan.beam_count)
    if report.scan_count == 0:
        raise ValueError(f"{path}: no laser scan (no FLASER or ROBOTLASER1 line that could be read); "
                         f"{report.summary()}")
    return LogSurvey(Path(path), report.scan_count, (float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1])),
                     tuple(counts), report)


class SurveyedPoses(Protocol):
    """What sizing a grid (and counting progress) needs of a first pass over a log: a LogSurvey, or a
    ROS bag's BagSurvey."""

    @property
    def source(self) -> Path: ...

    @property
    def scans(self) -> int: ...

    @property
    def pose_min(self) -> tuple[float, float]: ...

    @property
    def pose_max(self) -> tuple[float, float]: ...


def log_grid_geometry(survey: SurveyedPoses, resolution: float, max_range: float,
                      margin: float) -> _core.GridGeometry:
    """The grid every beam of the log can touch: the poses' bounding box widened by ``max_range``
    (no beam updates a cell farther than that from its origin) and ``margin``, at ``resolution``
    (metres per cell). The origin is the lower-left corner; y grows upward.

    Raises ValueError for a non-positive resolution or max_range, a negative margin, or a grid
    beyond the memory limit (gridnav.memory_limit): a log spanning kilometres at 5 cm wants a coarser
    resolution.
    """
    for name, value, ok in (("resolution", resolution, resolution > 0), ("max_range", max_range, max_range > 0),
                            ("margin", margin, margin >= 0)):
        if not (math.isfinite(value) and ok):
            raise ValueError(f"log_grid_geometry: {name} must be a finite number {'>= 0' if name == 'margin' else '> 0'}"
                             f", got {value!r}")
    reach = max_range + margin
    x0, y0 = survey.pose_min[0] - reach, survey.pose_min[1] - reach
    x1, y1 = survey.pose_max[0] + reach, survey.pose_max[1] + reach
    span_x, span_y = (x1 - x0) / resolution, (y1 - y0) / resolution
    if not (math.isfinite(span_x) and math.isfinite(span_y)):  # max_range + margin beyond any grid
        raise ValueError(f"{survey.source}: the grid would have infinitely many cells at {resolution:g} m (max_range "
                         f"{max_range:g} + margin {margin:g}); use a smaller --max-range or --margin")
    width = max(1, math.ceil(span_x))
    height = max(1, math.ceil(span_y))
    try:
        _core.require_memory(float(width) * float(height) * 4.0, f"the grid of {width} x {height} cells at {resolution:g} m for poses "
                             f"spanning {x1 - x0 - 2 * reach:.1f} x {y1 - y0 - 2 * reach:.1f} m", str(survey.source))
    except ValueError as exc:
        raise ValueError(f"{exc}; use a coarser --resolution or a smaller --max-range") from None
    return _core.GridGeometry(width, height, resolution, (x0, y0))


def miss_as_infinity(scan: LaserScan, max_range: float, no_return: float) -> np.ndarray:
    """float64 (B,): the scan's ranges with +inf for each miss: a reading above ``max_range``, or at
    or above the laser's no-return value (``no_return``, or the line's own maximum when smaller)."""
    sentinel = no_return if scan.sensor_max is None else min(no_return, scan.sensor_max)
    return np.where((scan.ranges > max_range) | (scan.ranges >= sentinel), np.inf, scan.ranges)


def carmen_scans(path: str | os.PathLike[str], max_range: float, no_return: float, batch_size: int = 256,
                 skip_bad_lines: bool = False, report: CarmenReport | None = None) -> Iterator[ScanBatch]:
    """The log's scans in file order as ScanBatch es of at most ``batch_size`` scans, all of one
    beam count (a batch ends early where the count changes).

    Each batch: origins (S, 2) metres; angles_deg (S, B), degrees counter-clockwise from +x; ranges
    (S, B) metres, +inf for a miss (see miss_as_infinity); poses (S, 3) x, y (metres), theta (radians).
    """
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise ValueError(f"carmen_scans: batch_size must be an integer >= 1, got {batch_size!r}")
    pending: list[LaserScan] = []
    first = 0
    for scan in read_carmen_log(path, skip_bad_lines, report):
        if pending and (len(pending) == batch_size or scan.beam_count != pending[0].beam_count):
            yield _batch(first, pending, max_range, no_return)
            first += len(pending)
            pending = []
        pending.append(scan)
    if pending:
        yield _batch(first, pending, max_range, no_return)


def _batch(first: int, scans: list[LaserScan], max_range: float, no_return: float) -> ScanBatch:
    """The scans (all of B beams) as one ScanBatch."""
    poses = np.array([s.pose for s in scans], dtype=np.float64)
    relative = np.stack([s.beam_angles() for s in scans])
    ranges = np.stack([miss_as_infinity(s, max_range, no_return) for s in scans])
    angles_deg = np.degrees(poses[:, 2:3] + relative)
    return ScanBatch(first, poses[:, :2].copy(), angles_deg, ranges, poses)


__all__ = ["LogSurvey", "SurveyedPoses", "carmen_scans", "log_grid_geometry", "miss_as_infinity",
           "survey_carmen_log"]
