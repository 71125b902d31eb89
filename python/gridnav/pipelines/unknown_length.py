"""What a path planned on a mapped grid assumes: how much of it runs through cells never observed
(cells still at the prior), which a planner with ``unknown = "free"`` treats as free."""

from __future__ import annotations

import numpy as np

from gridnav import _core


def unknown_length(grid: _core.LogOddsGrid, path: np.ndarray) -> float:
    """The length (world units) of ``path`` (K, 2) that lies inside unknown cells of ``grid``.

    Each segment ``a -> b`` of length ``L`` is cast through the grid with the core's exact traversal
    (``cast_ray``, the walker of mapping and of the planner's edge checks), which gives the cells it
    crosses in order with the distance ``e_i`` at which it enters each. Cell ``i`` holds the part
    ``[e_i, e_{i+1})`` of the segment (the last cell ``[e_n, L]``), so its length inside is
    ``min(e_{i+1}, L) - e_i``; these are summed over the cells that are unknown. A cell touched only
    at a corner or an edge is entered and left at the same distance and adds nothing. One core call
    per segment; the cells of a segment are handled by numpy. The path's centre line is measured,
    not the robot's footprint. An empty path (no solution) gives 0. Raises ValueError for a path that is
    not (K, 2) or has a point that is not finite or lies outside the grid.
    """
    points = _checked_path(grid, path)
    if len(points) < 2:
        return 0.0
    geometry = grid.geometry
    unknown = ~grid.known_mask()
    total = 0.0
    for a, b in zip(points[:-1], points[1:]):  # a path has few segments
        length = float(np.hypot(*(b - a)))
        if length == 0.0:
            continue
        cells, entries, _ = _core.cast_ray(geometry, a, (b - a) / length, length)
        if len(cells) == 0:
            continue
        exits = np.minimum(np.append(entries[1:], length), length)
        inside = exits - entries
        total += float(inside[unknown[cells[:, 1], cells[:, 0]]].sum())
    return total


def _checked_path(grid: _core.LogOddsGrid, path) -> np.ndarray:
    """``path`` as float64 (K, 2); TypeError for a grid that is not a LogOddsGrid or a path that is not
    numbers, ValueError for another shape or a point that is not finite or lies outside the grid."""
    if not isinstance(grid, _core.LogOddsGrid):
        raise TypeError(f"unknown_length: grid must be a gridnav.LogOddsGrid, got {type(grid).__name__}")
    try:
        points = np.asarray(path, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"unknown_length: path must be an array of numbers (K, 2), got {type(path).__name__}") from None
    if points.size == 0:
        return points.reshape(0, 2)
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"unknown_length: path must have shape (K, 2), got {points.shape}")
    g = grid.geometry
    for i, (x, y) in enumerate(points):  # a path has few points
        if not (np.isfinite(x) and np.isfinite(y)):
            raise ValueError(f"unknown_length: path[{i}] = ({x:g}, {y:g}) must be finite")
        if not g.contains_point(x, y):
            raise ValueError(f"unknown_length: path[{i}] = ({x:g}, {y:g}) lies outside the {g.width} x {g.height} grid")
    return points


__all__ = ["unknown_length"]
