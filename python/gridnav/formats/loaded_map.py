"""A map read back from a file: the log-odds grid, the sensor model it was mapped with (if known), its
frame, and for a ROS map_server map the keys of its YAML. ``gridnav.load_map`` returns one;
``gridnav.plan_on_map`` plans on it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal, get_args

import numpy as np

from gridnav import _core
from gridnav.config.choices import UNKNOWN_POLICIES
from gridnav.config.ros_map import RosMapYaml
from gridnav.formats.grid_pose import GridPose

MapFrame = Literal["image", "metric"]
# "image": y grows downward and headings are compass degrees (the canonical scene, its figures);
# "metric": y grows upward, x forward, angles counter-clockwise (REP 103; every ROS map).
MAP_FRAMES: tuple[str, ...] = get_args(MapFrame)


@dataclass(frozen=True)
class LoadedMap:
    """A map read from ``source``.

    grid:   the LogOddsGrid, indexed [iy, ix] with iy growing with y; unknown cells hold the prior.
    model:  the SensorModel the grid was mapped with, when the file says (None for a ROS map).
    frame:  "image" (y down) or "metric" (y up); a ROS map is always "metric".
    source: the file read (the YAML for a ROS map).
    ros:    for a ROS map, its YAML's keys (thresholds, mode, negate, origin with its yaw); else None.
    """

    grid: _core.LogOddsGrid
    model: _core.SensorModel | None
    frame: MapFrame
    source: Path
    ros: RosMapYaml | None = None

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry

    @property
    def yaw(self) -> float:
        """The ROS map's origin yaw in radians (0 for a saved map.npz)."""
        return self.ros.yaw if self.ros is not None else 0.0

    @property
    def default_occupied_above(self) -> float:
        """The probability above which a cell is occupied for planning: a ROS map's own
        occupied_thresh (map_server's rule; just below 1 for a threshold of 1, which nothing
        exceeds), otherwise 0.5."""
        if self.ros is None:
            return 0.5
        return min(self.ros.occupied_thresh, float(np.nextafter(1.0, 0.0)))

    @property
    def pose(self) -> GridPose:
        """The grid's pose in the map's world frame: its corner and, for a ROS map, the origin's yaw.
        Points given in the world frame go into the grid's with ``pose.to_grid``."""
        ox, oy = self.geometry.origin
        return GridPose(float(ox), float(oy), self.yaw)

    def occupancy(self, unknown: str = "occupied", occupied_above: float | None = None) -> _core.OccupancyGrid:
        """The binary grid to plan on: occupied where p > ``occupied_above`` (default
        ``default_occupied_above``), cells still at the prior ``unknown`` ("occupied", the safe
        choice on a real map, or "free").

        The grid is in its own frame: on a ROS map whose origin has a yaw, a point of the map's
        world frame is at ``pose.to_grid(point)`` on it (``gridnav.plan_on_map`` does that itself).
        """
        if unknown not in UNKNOWN_POLICIES:
            raise ValueError(f"LoadedMap.occupancy: unknown must be one of {UNKNOWN_POLICIES}, got {unknown!r}")
        threshold = self.default_occupied_above if occupied_above is None else occupied_above
        return _core.OccupancyGrid.from_log_odds(self.grid, threshold, unknown)


__all__ = ["MAP_FRAMES", "LoadedMap", "MapFrame"]
