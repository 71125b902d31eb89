"""Planning for a robot with a heading (``gridnav.Robot``): the core's PosePlanner built from the robot's
footprint and motion model, with the schema's planner settings.

Poses are (x, y, yaw), yaw in radians counter-clockwise in the grid's coordinates (x along columns, y
along rows), as the core takes them; the scenario and the CLI convert the canonical scene's compass
degrees (``gridnav.compass_to_angle``) before they come here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from gridnav import _core
from gridnav.config import planner_info, planner_settings
from gridnav.config.robot import Robot


def core_footprint(robot: Robot) -> _core.Footprint:
    """The robot's footprint as the core's Footprint."""
    shape = robot.shape
    if shape == "circle":
        return _core.Footprint.circle(robot.footprint[0])
    if shape == "rectangle":
        length, width = robot.footprint
        return _core.Footprint.rectangle(length, width, robot.reference_offset)
    return _core.Footprint.polygon(robot.footprint)


def core_motion(robot: Robot) -> _core.MotionModel:
    """The robot's motion model as the core's MotionModel."""
    if robot.motion == "point-turn":
        return _core.MotionModel("point-turn", rotation_cost=robot.rotation_cost)
    if robot.motion == "dubins":
        return _core.MotionModel("dubins", turning_radius=robot.turning_radius)
    return _core.MotionModel("reeds-shepp", turning_radius=robot.turning_radius, reverse_cost=robot.reverse_cost,
                             gear_change_cost=robot.gear_change_cost)


def check_tolerance(robot: Robot, grid: _core.OccupancyGrid) -> float:
    """The robot's check tolerance, or a twentieth of a cell of ``grid``."""
    return robot.check_tolerance if robot.check_tolerance is not None else grid.geometry.resolution / 20.0


def pose(value: Sequence[float], what: str) -> tuple[float, float, float]:
    """(x, y, yaw) as floats; a ValueError that says a heading is needed for a point (x, y)."""
    values = tuple(value)
    if len(values) == 2:
        raise ValueError(f"{what} {values} has no heading: a robot with a heading plans between poses (x, y, yaw)")
    if len(values) != 3:
        raise ValueError(f"{what} must be a pose (x, y, yaw), got {values}")
    x, y, yaw = (float(v) for v in values)
    if not all(math.isfinite(v) for v in (x, y, yaw)):
        raise ValueError(f"{what} must be finite, got {values}")
    return x, y, yaw


def compass_pose(value: Sequence[float]) -> tuple[float, float, float]:
    """A pose of the canonical scene's frame, heading in compass degrees (0 toward smaller y,
    clockwise), as the core's (x, y, yaw): yaw = radians(heading - 90), as compass_to_angle turns a
    heading into gridnav's angle."""
    x, y, heading = pose(value, "pose")
    return x, y, math.radians(heading - 90.0)


def angle_to_compass(yaw: float) -> float:
    """The core's yaw (radians) as a compass heading in degrees, in [0, 360)."""
    return (math.degrees(yaw) + 90.0) % 360.0


class PosePlanner(_core.PosePlanner):
    """The core's PosePlanner for ``robot`` on ``grid``, with the defaults of PlannerSettings.

    Options (keywords): planner, nearest, step, goal_bias, goal_radius, max_iterations, time_limit,
    keep_running, gamma, seed, shortcut (see ``gridnav.PlannerSettings``); robot_radius does not apply
    (the footprint is the robot's shape). nearest "gnat" needs a symmetric cost: for a model whose cost
    is not (Dubins; Reeds-Shepp with reverse_cost != 1; point-turn with rotation_cost > 0) the core
    searches linearly, which is exact for any distance. An unknown option raises TypeError, a bad value
    ValueError."""

    def __init__(self, grid: _core.OccupancyGrid, robot: Robot, **options: Any) -> None:
        if not isinstance(robot, Robot):
            raise TypeError(f"PosePlanner: robot must be a gridnav.Robot, got {type(robot).__name__}")
        if options.get("robot_radius"):
            raise ValueError("PosePlanner: robot_radius does not apply to a robot with a footprint (its shape is "
                             "the footprint)")
        settings = planner_settings(options, "PosePlanner")
        if not planner_info(settings.planner).poses:
            raise ValueError(f"PosePlanner: planner {settings.planner!r} plans for a point robot only")
        core = settings.core_options()
        core.pop("robot_radius", None)
        super().__init__(grid, core_footprint(robot), core_motion(robot), **core,
                         check_tolerance=check_tolerance(robot, grid))
        self.robot = robot

    def plan(self, start, goal) -> _core.PlannerResult:
        """Plan from pose ``start`` to pose ``goal`` ((x, y, yaw) each)."""
        return super().plan(pose(start, "start"), pose(goal, "goal"))


def plan_poses(grid: _core.OccupancyGrid, start, goal, robot: Robot, **options: Any) -> _core.PlannerResult:
    """Plan once for ``robot`` from pose ``start`` to pose ``goal`` on ``grid``; see PosePlanner."""
    return PosePlanner(grid, robot, **options).plan(start, goal)


__all__ = ["PosePlanner", "angle_to_compass", "check_tolerance", "compass_pose", "core_footprint", "core_motion",
           "plan_poses", "pose"]
