"""Worlds: the ground-truth grid of a scenario, and the checks that a point stands on a free cell."""

from __future__ import annotations

import numpy as np

from gridnav import _core
from gridnav.config import Scenario, WorldConfig


def grid_geometry(world: WorldConfig) -> _core.GridGeometry:
    return _core.GridGeometry(world.width, world.height, world.resolution, world.origin)


def build_world(world: WorldConfig) -> _core.OccupancyGrid:
    """The ground truth: all free but the cells of the rectangles."""
    grid = _core.OccupancyGrid(grid_geometry(world))
    for r in world.obstacles:
        grid.add_rectangle(r.x_min, r.y_min, r.x_max, r.y_max)
    return grid


def obstacle_boxes(world: WorldConfig) -> np.ndarray:
    """float64 (R, 4): x0, y0, x1, y1 of the area each rectangle's cells cover (the rounding of
    OccupancyGrid.add_rectangle); rectangles that cover no cell of the grid are left out."""
    geometry = grid_geometry(world)
    boxes = [geometry.covered_box(r.x_min, r.y_min, r.x_max, r.y_max) for r in world.obstacles]
    return np.array([b for b in boxes if b is not None], dtype=np.float64).reshape(-1, 4)


def check_point_free(world: _core.OccupancyGrid, x: float, y: float, name: str) -> None:
    """Raise ValueError unless (x, y) lies on a free cell inside the world."""
    g = world.geometry
    if not g.contains_point(x, y):
        raise ValueError(f"{name} ({x:g}, {y:g}) lies outside the {g.width} x {g.height} map")
    if not world.is_free_point(x, y):
        raise ValueError(f"{name} ({x:g}, {y:g}) stands on an occupied cell")


def check_scenario(scenario: Scenario, world: _core.OccupancyGrid | None = None) -> _core.OccupancyGrid:
    """Check every pose, the extra pose and the planning query against the world, before any work;
    returns the world. Raises ValueError naming the file and the ``table.key``."""
    world = world if world is not None else build_world(scenario.world)
    points = [(f"mapping.poses[{i}]", p[0], p[1]) for i, p in enumerate(scenario.mapping.poses)]
    if scenario.mapping.extra_pose is not None:
        points.append(("mapping.extra_pose", *scenario.mapping.extra_pose[:2]))
    if scenario.planning is not None:
        points += [("planning.start", *scenario.planning.start[:2]), ("planning.goal", *scenario.planning.goal[:2])]
    try:
        for name, x, y in points:
            check_point_free(world, x, y, name)
    except ValueError as exc:
        raise ValueError(f"{scenario.source}: {exc}") from None
    return world
