"""Planning on a map read from a file (a ROS map_server map, a saved map.npz): a query in the map's
own units (metres for a ROS map), the planner's distances scaled to the map, and the result with
what the path assumes (its length through unknown cells).

Distances. PlannerSettings' defaults (step 25, goal radius 10) are designed for the canonical map,
1000 units on a side. On a map from a file they scale with the map: a distance option that is not
given is the schema's default times ``side / 1000``, where ``side`` is the map's larger side in its
units; on a 60.8 m map (Willow Garage, 608 cells of 0.1 m) step 1.52 m and goal radius 0.608 m. The
robot radius stays 0 (a point) unless given. Unknown cells count as occupied unless asked otherwise:
on a real map, unobserved space is where walls and clutter were not seen, not free floor.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from gridnav import _core
from gridnav.config import PlannerSettings, PlanningConfig
from gridnav.config.planner_settings import validated
from gridnav.formats.loaded_map import LoadedMap
from gridnav.pipelines.planning import PlanningRun, RrtPlanner, planning_run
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


def run_map_planning(grid: _core.LogOddsGrid, spec: PlanningConfig, frame: str = "metric",
                     map_file: str | None = None) -> PlanningRun:
    """Plan ``spec``'s query on ``grid`` thresholded by ``spec`` (occupied_above, unknown), with the
    core's RrtPlanner. Raises ValueError when the start or goal lies outside the map or on a cell
    that is occupied (unknown under "occupied", or within the robot radius of an obstacle)."""
    occupancy = _core.OccupancyGrid.from_log_odds(grid, spec.occupied_above, spec.unknown)
    where = f"{map_file}: " if map_file else ""
    known = grid.known_mask()
    try:
        for what, point in (("start", spec.start), ("goal", spec.goal)):
            if spec.unknown == "occupied" and grid.geometry.contains_point(*point):
                ix, iy = grid.geometry.world_to_cell(*point)
                if not known[iy, ix]:
                    raise ValueError(f"{what} ({point[0]:g}, {point[1]:g}) stands on an unknown cell, which "
                                     f"counts as occupied")
            check_point_free(occupancy, *point, what)
        planner = RrtPlanner(occupancy, spec.settings())
        result = planner.plan(spec.start, spec.goal)
    except ValueError as exc:
        raise ValueError(f"{where}planning on the map (unknown cells {spec.unknown}): {exc}") from None
    return planning_run(occupancy, planner, result, spec, grid, frame=frame, map_file=map_file)


def plan_on_map(loaded: LoadedMap, start: Sequence[float], goal: Sequence[float], **options: Any) -> PlanningRun:
    """Plan from ``start`` to ``goal`` ((x, y) in the map's units: metres for a ROS map) on a map read
    from a file (``gridnav.load_map``).

    options: PlanningConfig's keys but start, goal and on (planner, seed, step, goal_radius,
    robot_radius, unknown, occupied_above, ...). Defaults: unknown "occupied", occupied_above the
    map's ``default_occupied_above``, step and goal radius scaled to the map's size (see the
    module's docstring). The PlanningRun keeps the grid's log-odds and the path's
    ``unknown_length``. Raises ValueError for a bad option, a start or goal that is not on a free
    cell, or a map with a nonzero yaw.
    """
    loaded.check_plannable()
    spec = map_planning_spec(loaded.geometry, start, goal, loaded.default_occupied_above, "plan_on_map", **options)
    return run_map_planning(loaded.grid, spec, loaded.frame, str(loaded.source))


__all__ = ["CANONICAL_SIDE", "map_planning_spec", "plan_on_map", "run_map_planning", "scaled_distances"]
