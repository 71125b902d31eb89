"""Scans as an iterator of batches: what the mapping pipeline inserts. Simulated scans are cast by
the core against the ground truth; a log of real scans (next) yields the same batches."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from gridnav import _core
from gridnav.config import Pose


def compass_to_angle(heading_deg):
    """A compass heading (0 = toward -y, clockwise) as gridnav's angle (degrees from +x toward +y)."""
    return heading_deg - 90.0


@dataclass(frozen=True)
class ScanBatch:
    """Scans ``first`` .. ``first + len(origins) - 1`` of a run, B beams each.

    origins: float64 (S, 2); angles_deg: float64 (S, B) in gridnav's convention; ranges: float64
    (S, B), +inf for a miss; poses: float64 (S, 3), for pictures, in the source's frame: x, y,
    compass heading in degrees for the canonical scene (``simulated_scans``); x, y in metres and
    theta in radians counter-clockwise from +x (REP 103) for a robot log (``carmen_scans``).
    """

    first: int
    origins: np.ndarray
    angles_deg: np.ndarray
    ranges: np.ndarray
    poses: np.ndarray

    def __len__(self) -> int:
        return len(self.origins)


def simulated_scans(world: _core.OccupancyGrid, fan: _core.BeamFan, poses: tuple[Pose, ...],
                    batch_size: int = 1024) -> Iterator[ScanBatch]:
    """One scan per pose, simulated exactly against ``world`` in batches of ``batch_size`` scans."""
    if batch_size < 1:
        raise ValueError(f"simulated_scans: batch_size must be >= 1, got {batch_size}")
    all_poses = np.array([(p.x, p.y, p.heading) for p in poses], dtype=np.float64).reshape(-1, 3)
    for first in range(0, len(all_poses), batch_size):
        compass = all_poses[first:first + batch_size]
        sim = compass.copy()
        sim[:, 2] = compass_to_angle(compass[:, 2])
        ranges = fan.simulate_many(world, sim)
        angles = np.array([fan.angles_deg(h) for h in sim[:, 2]]).reshape(len(sim), fan.beam_count)
        yield ScanBatch(first, sim[:, :2].copy(), angles, ranges, compass)
