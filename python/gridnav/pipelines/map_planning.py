"""Planning on a map read from a file (a ROS map_server map, a saved map.npz): a query in the map's
own units (metres for a ROS map), the planner's distances scaled to the map, and the result with
what the path assumes (its length through unknown cells).

Distances. PlannerSettings' defaults (step 25, goal radius 10) are designed for the canonical map,
1000 units on a side. On a map from a file they scale with the map: a distance option that is not
given is the schema's default times ``side / 1000``, where ``side`` is the map's larger side in its
units; on a 60.8 m map (Willow Garage, 608 cells of 0.1 m) step 1.52 m and goal radius 0.608 m. The
robot radius stays 0 (a point) unless given. Unknown cells count as occupied unless asked otherwise:
on a real map, unobserved space is where walls and clutter were not seen, not free floor.

Frames. The query is in the map's world frame, as a ROS map's users and simulators give it. A ROS
map whose origin has a yaw lies turned in that frame: the planner works in the grid's own frame, so
start and goal are carried into it through the origin's pose (``LoadedMap.pose``), and the path back
(``MapPlanningRun.path``). With yaw 0 the frames are one and nothing is converted.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from gridnav import _core
from gridnav.config import PlannerSettings, PlanningConfig
from gridnav.config.planner_settings import validated
from gridnav.formats.grid_pose import GridPose
from gridnav.formats.loaded_map import LoadedMap
from gridnav.config.robot import Robot
from gridnav.pipelines.planning import PlanningRun, Planner, planning_run
from gridnav.pipelines.pose_planning import PosePlanner
from gridnav.pipelines.unknown_length import unknown_length
from gridnav.sources.world import check_point_free

# The side, in world units, of the map PlannerSettings' distance defaults are designed for.
CANONICAL_SIDE = 1000.0
SCALED_DISTANCES = ("step", "goal_radius")
MAP_DEFAULT_UNKNOWN = "occupied"


def scaled_distances(geometry: _core.GridGeometry) -> dict[str, float]:
    """The defaults of ``SCALED_DISTANCES`` for a map of ``geometry``: the schema's, times the map's
    larger side over CANONICAL_SIDE (so the canonical map gets exactly the schema's defaults)."""
    side = max(geometry.width, geometry.height) * geometry.resolution
    return {name: PlannerSettings.model_fields[name].default * side / CANONICAL_SIDE for name in SCALED_DISTANCES}


def map_planning_spec(geometry: _core.GridGeometry, start: Sequence[float], goal: Sequence[float],
                      occupied_above: float, source: str, name: Callable | None = None,
                      **options: Any) -> PlanningConfig:
    """The validated query and settings of planning on a map: ``options`` (PlanningConfig's keys but
    start, goal and on) over the map's defaults (scaled distances, unknown "occupied",
    ``occupied_above``). Raises ConfigError (ValueError) naming ``source`` and the option; TypeError
    for an option PlanningConfig does not have."""
    fixed = {"start", "goal", "on"} & set(options)
    unknown_options = set(options) - set(PlanningConfig.model_fields)
    if fixed or unknown_options:
        raise TypeError(f"{source}: option {sorted(fixed | unknown_options)[0]!r} cannot be given here")
    data: dict[str, Any] = {**scaled_distances(geometry), "unknown": MAP_DEFAULT_UNKNOWN,
                            "occupied_above": occupied_above, **options}
    data.update(start=tuple(start), goal=tuple(goal), on="map")
    return validated(PlanningConfig, data, source, name)


@dataclass(frozen=True)
class MapPlanningRun(PlanningRun):
    """A PlanningRun on a map read from a file. ``spec`` holds the query as given, in the map's world
    frame; ``result`` (path, tree), ``occupied`` and ``inflated`` are in the grid's frame, where the
    planner works. ``pose`` is the grid's pose in the world frame (the identity but for a ROS map whose
    origin has a yaw); ``path`` and ``path_before_shortcut`` are the path in the world frame."""

    pose: GridPose = GridPose()

    @property
    def path(self) -> np.ndarray:
        """The path (K, 2) in the map's world frame (``result.path`` itself with yaw 0)."""
        return self._in_world(self.result.path)

    @property
    def path_before_shortcut(self) -> np.ndarray:
        """The planner's own path before the shortcut (K, 2; the path itself without one), in the map's world
        frame."""
        r = self.result
        return self._in_world(r.path if r.shortcut is None else r.shortcut.path_before)

    def _in_world(self, path: np.ndarray) -> np.ndarray:
        world = self.pose.to_world(path).reshape(-1, 2)
        if self.pose.turned and len(world):
            # A path runs from the start to the goal exactly: the query's own points, not their
            # round trip through the grid's frame (which may differ in the last bit).
            world[0], world[-1] = self.spec.start, self.spec.goal
        return world

    def in_grid(self, point: Sequence[float]) -> tuple[float, float]:
        """A point of the world frame (the start, the goal) in the grid's frame."""
        x, y = self.pose.to_grid(point)
        return float(x), float(y)


def run_map_planning(loaded: LoadedMap, spec: PlanningConfig, robot: Robot | None = None) -> MapPlanningRun:
    """Plan ``spec``'s query (in the map's world frame) on ``loaded``'s grid thresholded by ``spec``
    (occupied_above, unknown), with the core's Planner (or, for a ``robot`` with a heading, its
    PosePlanner: the query is then poses (x, y, yaw), yaw in radians counter-clockwise), in the grid's
    frame. Raises ValueError when the start or goal lies outside the map or on a cell that is occupied
    (unknown under "occupied", or within the robot radius of an obstacle, or under the footprint)."""
    grid, pose, map_file = loaded.grid, loaded.pose, str(loaded.source)
    occupancy = _core.OccupancyGrid.from_log_odds(grid, spec.occupied_above, spec.unknown)
    query = spec
    if pose.turned:
        start, goal = (tuple(float(v) for v in pose.to_grid(p[:2])) + tuple(float(v) - pose.yaw for v in p[2:])
                       for p in (spec.start, spec.goal))
        query = spec.model_copy(update={"start": start, "goal": goal})
    known = grid.known_mask()
    try:
        for what, given, point in (("start", spec.start, query.start), ("goal", spec.goal, query.goal)):
            # On a turned map the message gives the point as the user did, then where it is on the grid.
            name = f"{what} ({given[0]:g}, {given[1]:g}), in the grid's frame" if pose.turned else what
            if spec.unknown == "occupied" and grid.geometry.contains_point(*point[:2]):
                ix, iy = grid.geometry.world_to_cell(*point[:2])
                if not known[iy, ix]:
                    raise ValueError(f"{name} ({point[0]:g}, {point[1]:g}) stands on an unknown cell, which "
                                     f"counts as occupied")
            if robot is None:
                check_point_free(occupancy, *point, name)
        if robot is not None:
            planner = PosePlanner(occupancy, robot, **query.settings().model_dump())
            result = planner.plan(query.start, query.goal)
        else:
            planner = Planner(occupancy, query.settings())
            result = planner.plan(query.start, query.goal)
    except ValueError as exc:
        raise ValueError(f"{map_file}: planning on the map (unknown cells {spec.unknown}): {exc}") from None
    if robot is not None:
        run = PlanningRun(result=result, occupied=occupancy.cells.copy(), inflated=occupancy.cells.copy(), spec=spec,
                          keep_running=planner.keep_running, gamma=result.gamma, geometry=occupancy.geometry,
                          log_odds=grid.log_odds.copy(), unknown_length=unknown_length(grid, result.path),
                          frame=loaded.frame, map_file=map_file, robot=robot)
    else:
        run = planning_run(occupancy, planner, result, spec, grid, frame=loaded.frame, map_file=map_file)
    return MapPlanningRun(**{f.name: getattr(run, f.name) for f in dataclasses.fields(run)}, pose=pose)


def plan_on_map(loaded: LoadedMap, start: Sequence[float], goal: Sequence[float], robot: Robot | None = None,
                **options: Any) -> MapPlanningRun:
    """Plan from ``start`` to ``goal`` ((x, y) in the map's world frame and units: metres for a ROS
    map) on a map read from a file (``gridnav.load_map``).

    options: PlanningConfig's keys but start, goal and on (planner, seed, step, goal_radius,
    robot_radius, unknown, occupied_above, ...). Defaults: unknown "occupied", occupied_above the
    map's ``default_occupied_above``, step and goal radius scaled to the map's size (see the
    module's docstring). The MapPlanningRun keeps the grid's log-odds, the path's
    ``unknown_length``, and the path in the world frame (``path``; a ROS map whose origin has a yaw
    is planned in its grid's frame, see the module's docstring). Raises ValueError for a bad option
    or a start or goal that is not on a free cell. With a ``robot`` (gridnav.Robot), start and goal
    are poses (x, y, yaw), yaw in radians counter-clockwise from the map frame's x axis.
    """
    spec = map_planning_spec(loaded.geometry, start, goal, loaded.default_occupied_above, "plan_on_map", **options)
    return run_map_planning(loaded, spec, robot)


__all__ = ["CANONICAL_SIDE", "MapPlanningRun", "map_planning_spec", "plan_on_map", "run_map_planning",
           "scaled_distances"]
