"""Planning: a grid and a query to the core's planners, with the settings (and their defaults) of
the configuration's schema."""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from gridnav import _core
from gridnav.config import PlannerSettings, PlanningConfig, Scenario, planner_info, planner_settings
from gridnav.config.robot import Robot
from gridnav.pipelines.pose_planning import PosePlanner, compass_pose, plan_poses
from gridnav.pipelines.unknown_length import unknown_length
from gridnav.sources.sensor import new_log_odds_grid
from gridnav.sources.world import build_world, check_point_free, check_scenario


class PointlessSettingWarning(UserWarning):
    """Settings that let a run go on but make it pointless: it will spend its whole budget without a
    path, or crawl. The run is not refused: such a setting can be a deliberate experiment."""


class Planner(_core.Planner):
    """The core's planners (the registry's: RRT, RRT*, RRT-Connect, Informed RRT*, the any-angle
    optimum) on an OccupancyGrid, with the defaults of PlannerSettings.

    Options (keywords): planner, nearest, step, goal_bias, goal_radius, max_iterations, time_limit,
    keep_running, gamma, robot_radius, seed, shortcut (see ``gridnav.PlannerSettings``). An unknown
    option raises TypeError, a bad value ValueError naming it.
    """

    def __init__(self, grid: _core.OccupancyGrid, settings: PlannerSettings | None = None, **options: Any) -> None:
        if settings is not None and options:
            raise TypeError("Planner: give either settings or options, not both")
        settings = settings if settings is not None else planner_settings(options, "Planner")
        super().__init__(grid, **settings.core_options())
        self._grid, self._settings = grid, settings
        resolution = grid.geometry.resolution
        if planner_info(settings.planner).uses("step") and settings.step < resolution:
            warnings.warn(f"Planner: step {settings.step:g} is below the cell size {resolution:g}: each edge "
                          f"advances less than a cell, so the tree needs about {resolution / settings.step:.3g}x the "
                          f"samples of a step of one cell to cross the same distance", PointlessSettingWarning, stacklevel=2)

    def plan(self, start, goal) -> _core.PlannerResult:
        """Plan from ``start`` to ``goal``; see the core's Planner.plan."""
        settings = self._settings
        if settings.goal_bias == 1 and planner_info(settings.planner).uses("goal_bias") and _line_blocked(self._grid, start, goal):
            warnings.warn(f"Planner: goal_bias 1 samples only the goal, and the straight line from {_point(start)} "
                          f"to {_point(goal)} is blocked: the tree can only grow toward the obstacle, so the run "
                          f"will end its budget without a path", PointlessSettingWarning, stacklevel=2)
        return super().plan(start, goal)


class RrtPlanner(Planner):
    """The name ``Planner`` had before it ran more than RRT; kept as a deprecated alias that warns."""

    def __init__(self, grid: _core.OccupancyGrid, settings: PlannerSettings | None = None, **options: Any) -> None:
        warnings.warn("gridnav.RrtPlanner is now gridnav.Planner (it runs every planner of the registry); the old "
                      "name is a deprecated alias", DeprecationWarning, stacklevel=2)
        super().__init__(grid, settings, **options)


def tree_vertices(result: _core.PlannerResult) -> int:
    """The vertices of every tree the run grew (RRT-Connect: both); 0 for an exact search."""
    return sum(t.size for t in (result.tree, result.goal_tree) if t is not None)


def _line_blocked(grid: _core.OccupancyGrid, start, goal) -> bool:
    """Whether the straight segment crosses an occupied cell (of the grid before any inflation);
    False for a query the planner itself will refuse (an end outside the map or on an obstacle, which
    a zero-length segment detects), so that its own error is the one raised."""
    try:
        ends_free = _core.segment_is_free(grid, start, start) and _core.segment_is_free(grid, goal, goal)
        return ends_free and not _core.segment_is_free(grid, start, goal)
    except (ValueError, TypeError, IndexError):
        return False


def _point(p) -> str:
    x, y = (float(v) for v in p)
    return f"({x:g}, {y:g})"


def plan(grid: _core.OccupancyGrid, start, goal, robot: Robot | None = None, **options: Any) -> _core.PlannerResult:
    """Plan once from ``start`` to ``goal`` ((x, y), world units) on ``grid``; see Planner. With a
    ``robot`` (gridnav.Robot: a footprint and a motion model), from pose to pose ((x, y, yaw), yaw in
    radians counter-clockwise in the grid's coordinates); see PosePlanner.

    Raises ValueError for a start or goal that is non-finite, outside the map or on an occupied
    (or inflated) cell, or where the robot's footprint overlaps one. Running out of budget is a status
    of the result, not an error.
    """
    if robot is not None:
        return plan_poses(grid, start, goal, robot, **options)
    return Planner(grid, planner_settings(options, "plan")).plan(start, goal)


@dataclass(frozen=True)
class PlanningRun:
    """The result of one planning call on a scenario.

    result:   the core's PlannerResult (path, tree, statistics).
    occupied: uint8 (height, width), the grid planned on before inflation, 1 = occupied.
    inflated: uint8 (height, width), the cells the planner avoided (occupied or within the robot
              radius of an occupied cell); equal to ``occupied`` without a robot radius.
    spec:     the settings used; keep_running and gamma as the planner resolved them (gamma is the
              one the run ended with, Informed RRT*'s from the informed set; None for the planners
              that do not read it).
    Planning on a mapped grid (``spec.on == "map"``) also keeps:
    log_odds:       float32 (height, width), the mapped grid planned on (None on the world).
    unknown_length: the length of the path inside cells never observed (see unknown_length; None on
                    the world, 0 without a path).
    frame:          "image" (y down, the canonical scene) or "metric" (y up, a ROS map).
    map_file:       the map file planned on, for a map read from a file (None otherwise).
    """

    result: _core.PlannerResult
    occupied: np.ndarray
    inflated: np.ndarray
    spec: PlanningConfig
    keep_running: bool
    gamma: float | None
    geometry: _core.GridGeometry
    log_odds: np.ndarray | None = None
    unknown_length: float | None = None
    frame: str = "image"
    map_file: str | None = None
    robot: Robot | None = None


def planning_grid(scenario: Scenario, spec: PlanningConfig, log_odds: np.ndarray | None = None) -> _core.OccupancyGrid:
    """The grid to plan on: the world, or the mapped grid thresholded (see PlanningConfig.on).

    For ``on == "map"``, ``log_odds`` (float32 (height, width)) is the map to threshold; without it
    the scenario's mapping is run first and its final map used.
    """
    if spec.on == "world":
        return build_world(scenario.world)
    return _core.OccupancyGrid.from_log_odds(mapped_grid(scenario, log_odds), spec.occupied_above, spec.unknown)


def mapped_grid(scenario: Scenario, log_odds: np.ndarray | None = None) -> _core.LogOddsGrid:
    """The scenario's mapped grid holding ``log_odds`` (float32 (height, width)); without it the
    scenario's mapping is run first and its final map used."""
    if log_odds is None:
        from gridnav.pipelines.mapping import run_mapping

        log_odds = run_mapping(scenario, snapshot_every=0).log_odds[-1]
    grid = new_log_odds_grid(scenario)
    grid.log_odds[...] = log_odds
    return grid


def run_planning(scenario: Scenario, spec: PlanningConfig | None = None,
                 log_odds: np.ndarray | None = None) -> PlanningRun:
    """Plan the scenario's query (or ``spec``'s) with the core's Planner.

    Raises ValueError when the scenario has no [planning] table, or when the start or goal is not on a
    free cell of the grid planned on (occupied, inflated, or unknown under the "occupied" policy).
    """
    spec = spec if spec is not None else scenario.planning
    if spec is None:
        raise ValueError(f"{scenario.source}: the scenario has no [planning] table")
    if scenario.robot is not None:
        return run_pose_planning(scenario, spec, log_odds)
    world = check_scenario(scenario)
    for name, point in (("planning.start", spec.start), ("planning.goal", spec.goal)):
        check_point_free(world, *point, name)
    mapped = mapped_grid(scenario, log_odds) if spec.on == "map" else None
    grid = (build_world(scenario.world) if mapped is None
            else _core.OccupancyGrid.from_log_odds(mapped, spec.occupied_above, spec.unknown))
    planner = Planner(grid, spec.settings())
    try:
        result = planner.plan(spec.start, spec.goal)
    except ValueError as exc:
        if spec.on == "map":
            raise ValueError(f"planning on the mapped grid (unknown cells {spec.unknown}): {exc}") from None
        raise
    return planning_run(grid, planner, result, spec, mapped)


def run_pose_planning(scenario: Scenario, spec: PlanningConfig, log_odds: np.ndarray | None = None) -> PlanningRun:
    """Plan the scenario's query for its [robot]: poses with compass headings (the scenario's frame),
    the footprint checked along every motion. Raises ValueError where the footprint cannot stand at
    the start or the goal."""
    robot = scenario.robot
    check_scenario(scenario)
    mapped = mapped_grid(scenario, log_odds) if spec.on == "map" else None
    grid = (build_world(scenario.world) if mapped is None
            else _core.OccupancyGrid.from_log_odds(mapped, spec.occupied_above, spec.unknown))
    planner = PosePlanner(grid, robot, **spec.settings().model_dump())
    try:
        result = planner.plan(compass_pose(spec.start), compass_pose(spec.goal))
    except ValueError as exc:
        where = f"planning on the mapped grid (unknown cells {spec.unknown})" if spec.on == "map" else "planning"
        raise ValueError(f"{where}: {exc}") from None
    return PlanningRun(
        result=result, occupied=grid.cells.copy(), inflated=grid.cells.copy(), spec=spec,
        keep_running=planner.keep_running, gamma=result.gamma, geometry=grid.geometry,
        log_odds=None if mapped is None else mapped.log_odds.copy(),
        unknown_length=None if mapped is None else unknown_length(mapped, result.path), robot=robot)


def planning_run(grid: _core.OccupancyGrid, planner: Planner, result: _core.PlannerResult,
                 spec: PlanningConfig, mapped: _core.LogOddsGrid | None = None, **source: Any) -> PlanningRun:
    """What one planning call on ``grid`` gives; planned on a mapped grid, also its log-odds and the
    length of the path through unknown cells. ``source``: frame and map_file of a map read from a file."""
    return PlanningRun(
        result=result,
        occupied=grid.cells.copy(),
        inflated=planner.planning_grid.cells.copy(),
        spec=spec,
        keep_running=planner.keep_running,
        gamma=result.gamma,
        geometry=grid.geometry,
        log_odds=None if mapped is None else mapped.log_odds.copy(),
        unknown_length=None if mapped is None else unknown_length(mapped, result.path),
        **source,
    )


def shortest_path(grid: _core.OccupancyGrid, start, goal) -> tuple[float, np.ndarray]:
    """(length, vertices (K, 2)) of the exact any-angle shortest path for a point robot on ``grid``:
    the optimum RRT* converges to (the core's visibility-graph search); (inf, (0, 2)) if none."""
    optimum = _core.any_angle_optimum(grid, start, goal)
    return float(optimum.length), np.asarray(optimum.path).reshape(-1, 2)


__all__ = ["PlannerSettings", "PlanningRun", "Planner", "RrtPlanner",
           "mapped_grid", "plan", "planning_grid", "run_planning", "tree_vertices",
           "shortest_path"]
