"""Pictures of planning: the tree, the path, start and goal on the map, and RRT*'s convergence.

Functions draw on a matplotlib Axes and return it, or build a Figure (never plt.show()). The tree is
one LineCollection built from the node and parent arrays: no Python loop over the vertices.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from gridnav import _core
from gridnav.viz.map_figures import grid_extent, plot_log_odds, plot_occupancy, plot_outlines

# Grey level of cells that are free in the map but within the robot radius of an obstacle.
INFLATED_GREY = 0.35
# Over a probability map, those cells are tinted instead (RGBA), so that the map's greys still show.
INFLATED_TINT = (1.0, 0.55, 0.0, 0.35)


def tree_segments(nodes: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """float64 (N - 1, 2, 2): one (parent, child) segment per vertex that has a parent."""
    nodes = np.asarray(nodes, dtype=np.float64).reshape(-1, 2)
    parents = np.asarray(parents, dtype=np.int64).reshape(-1)
    child = np.flatnonzero(parents >= 0)
    return np.stack([nodes[parents[child]], nodes[child]], axis=1)


def plot_tree(ax: Axes, nodes: np.ndarray, parents: np.ndarray, color: str = "tab:blue",
              linewidth: float = 0.4, alpha: float = 0.75, label: str | None = None) -> Axes:
    """The whole tree in thin lines. nodes: (N, 2) world coordinates; parents: (N,), -1 for the root."""
    lines = LineCollection(tree_segments(nodes, parents), colors=color, linewidths=linewidth, alpha=alpha,
                           label=label, zorder=2)
    ax.add_collection(lines)
    return ax


def plot_path(ax: Axes, path: np.ndarray, color: str = "tab:red", linewidth: float = 2.5,
              label: str | None = None) -> Axes:
    """The path (K, 2) as a bold line with its vertices marked."""
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], "-", color=color, linewidth=linewidth, label=label, zorder=4,
                marker="o", markersize=2.5)
    return ax


def plot_start_goal(ax: Axes, start: Sequence[float], goal: Sequence[float], goal_radius: float) -> Axes:
    """Start (green disc), goal (star) and the goal radius (dashed circle)."""
    ax.plot([start[0]], [start[1]], "o", color="tab:green", markersize=9, markeredgecolor="k", label="start", zorder=5)
    ax.plot([goal[0]], [goal[1]], "*", color="gold", markersize=15, markeredgecolor="k", label="goal", zorder=5)
    if goal_radius > 0:
        ax.add_patch(Circle((goal[0], goal[1]), goal_radius, fill=False, linestyle="--", color="k",
                            linewidth=1.0, zorder=5, label=f"goal radius {goal_radius:g}"))
    return ax


def plot_inflation_tint(ax: Axes, cells: np.ndarray, geometry: _core.GridGeometry, y_up: bool = False) -> Axes:
    """Tint the cells of the bool mask ``cells`` (height, width), e.g. the robot radius's margin."""
    rgba = np.zeros((*cells.shape, 4), dtype=np.float64)
    rgba[cells] = INFLATED_TINT
    ax.imshow(rgba, extent=grid_extent(geometry, y_up), origin="lower" if y_up else "upper",
              interpolation="nearest", zorder=1)
    return ax


def plan_figure(occupied: np.ndarray, geometry: _core.GridGeometry, nodes: np.ndarray, parents: np.ndarray,
                path: np.ndarray, start: Sequence[float], goal: Sequence[float], goal_radius: float,
                title: str, inflated: np.ndarray | None = None, outlines: np.ndarray | None = None,
                log_odds: np.ndarray | None = None, y_up: bool = False, unit: str = "") -> Figure:
    """The map, the tree, the path, start, goal and goal radius.

    occupied, inflated: (height, width) arrays indexed [iy, ix], non-zero = occupied. Without
    ``log_odds`` the map is ``occupied`` (black) with the inflated margin grey; with ``log_odds``
    (float32 (height, width), a mapped grid) the map is its probabilities (white free, black
    occupied, grey unknown) with the inflated margin tinted. ``y_up``: a metric frame, y upward,
    axes in metres (see map_figures.grid_extent). ``unit`` follows lengths in the legend ("m").
    """
    background = np.asarray(occupied, dtype=np.float64) != 0
    margin = None if inflated is None else (np.asarray(inflated) != 0) & ~background
    fig = Figure(figsize=(8.5, 8.5), dpi=120, layout="constrained")
    ax = fig.subplots()
    if log_odds is not None:
        plot_log_odds(ax, log_odds, geometry, y_up=y_up)
        if margin is not None:
            plot_inflation_tint(ax, margin, geometry, y_up)
    else:
        shade = background.astype(np.float64)
        if margin is not None:
            shade[margin] = INFLATED_GREY
        plot_occupancy(ax, shade, geometry, y_up=y_up)
    n = len(np.asarray(nodes).reshape(-1, 2))
    plot_tree(ax, nodes, parents, label=f"tree ({n} vertices)")
    if outlines is not None and len(outlines):
        plot_outlines(ax, outlines, linewidth=1.2, label="true obstacle", zorder=3)
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    if len(path):
        length = float(np.sum(np.hypot(*np.diff(path, axis=0).T)))
        plot_path(ax, path, label=f"path ({length:.2f}{' ' + unit if unit else ''} long)")
    plot_start_goal(ax, start, goal, goal_radius)
    ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    ax.set_title(title)
    return fig


def convergence_figure(improvements: np.ndarray, iterations: int, elapsed_s: float, optimum: float | None = None,
                       title: str = "RRT*: best path length", unit: str = "cells") -> Figure:
    """Best length after each improvement, against iterations and against time.

    improvements: (M, 3) rows (iteration, time_s, length) as PlannerResult.improvements; the curves are
    held to the end of the run (iterations, elapsed_s). optimum: a reference line (e.g. the exact
    shortest path), or None. unit: of the lengths, for the axis label.
    """
    imp = np.asarray(improvements, dtype=np.float64).reshape(-1, 3)
    fig = Figure(figsize=(11, 4.5), dpi=110, layout="constrained")
    by_iteration, by_time = fig.subplots(1, 2)
    for ax, column, end, xlabel in ((by_iteration, 0, float(iterations), "iterations (samples)"),
                                    (by_time, 1, float(elapsed_s), "time (s)")):
        if len(imp):
            x = np.append(imp[:, column], max(end, imp[-1, column]))
            y = np.append(imp[:, 2], imp[-1, 2])
            ax.step(x, y, where="post", color="tab:blue", linewidth=1.5, label="best path length")
            ax.plot(imp[:, column], imp[:, 2], ".", color="tab:blue", markersize=4)
        if optimum is not None and np.isfinite(optimum):
            ax.axhline(optimum, color="k", linestyle="--", linewidth=1.0, label=f"optimum {optimum:.2f}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(f"path length ({unit})")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    if len(imp) and imp[-1, 1] > 0 and imp[0, 1] > 0:
        by_time.set_xscale("log")
    fig.suptitle(title)
    return fig
