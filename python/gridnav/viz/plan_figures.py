"""Pictures of planning: the trees, the path, start and goal on the map, and the convergence of the
anytime planners (RRT*, Informed RRT*).

Functions draw on a matplotlib Axes and return it, or build a Figure (never plt.show()). A tree is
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
# The tree grown from the start, RRT-Connect's tree grown from the goal, the path, and the path as the
# planner found it before the shortcut. Blue and orange stay apart for colour-blind readers too; the path
# keeps the red it always had.
START_TREE_COLOR = "tab:blue"
GOAL_TREE_COLOR = "tab:orange"
PATH_COLOR = "tab:red"
BEFORE_SHORTCUT_COLOR = "tab:purple"
# A tree of up to SPARSE_TREE vertices (RRT's, RRT-Connect's: a few hundred) is drawn in lines that
# show every branch; a denser one (RRT* draws tens of thousands) gets thinner and fainter as it
# grows, so that it reads as a texture under the path rather than a solid field of blue. The
# constants were chosen by looking at the canonical pictures.
SPARSE_TREE = 2000
SPARSE_STYLE = (0.8, 0.8)  # (line width, alpha)
DENSE_STYLE_FLOOR = (0.25, 0.22)


def tree_segments(nodes: np.ndarray, parents: np.ndarray) -> np.ndarray:
    """float64 (N - 1, 2, 2): one (parent, child) segment per vertex that has a parent."""
    nodes = np.asarray(nodes, dtype=np.float64).reshape(-1, 2)
    parents = np.asarray(parents, dtype=np.int64).reshape(-1)
    child = np.flatnonzero(parents >= 0)
    return np.stack([nodes[parents[child]], nodes[child]], axis=1)


def tree_style(n: int) -> tuple[float, float]:
    """(line width, alpha) for a tree of ``n`` vertices: SPARSE_STYLE up to SPARSE_TREE vertices,
    then thinner and fainter as 1 / sqrt(n) (the ink per area of a uniform tree grows like n, its
    edges shrink like 1 / sqrt(n)), never below DENSE_STYLE_FLOOR."""
    if n <= SPARSE_TREE:
        return SPARSE_STYLE
    shrink = float(np.sqrt(SPARSE_TREE / n))
    return (max(DENSE_STYLE_FLOOR[0], SPARSE_STYLE[0] * shrink), max(DENSE_STYLE_FLOOR[1], SPARSE_STYLE[1] * shrink))


def plot_tree(ax: Axes, nodes: np.ndarray, parents: np.ndarray, color: str = START_TREE_COLOR,
              linewidth: float | None = None, alpha: float | None = None, label: str | None = None) -> Axes:
    """The whole tree in thin lines. nodes: (N, 2) world coordinates; parents: (N,), -1 for the root.
    linewidth, alpha: None for tree_style(N)."""
    segments = tree_segments(nodes, parents)
    width, opacity = tree_style(len(segments) + 1)
    lines = LineCollection(segments, colors=color, linewidths=width if linewidth is None else linewidth,
                           alpha=opacity if alpha is None else alpha, label=label, zorder=2)
    ax.add_collection(lines)
    return ax


def plot_path(ax: Axes, path: np.ndarray, color: str = PATH_COLOR, linewidth: float = 2.5,
              label: str | None = None, linestyle: str = "-", marker: str | None = "o", zorder: float = 4) -> Axes:
    """The path (K, 2) as a bold line with its vertices marked."""
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], linestyle=linestyle, color=color, linewidth=linewidth, label=label,
                zorder=zorder, marker=marker, markersize=2.5)
    return ax


def plot_corners(ax: Axes, path: np.ndarray, label: str | None = None) -> Axes:
    """The vertices a polyline (K, 2) bends at (all but its two ends), as open diamonds: for an exact
    shortest path these are the obstacle corners it wraps around."""
    inner = np.asarray(path, dtype=np.float64).reshape(-1, 2)[1:-1]
    if len(inner):
        ax.plot(inner[:, 0], inner[:, 1], "D", markersize=7, markerfacecolor="white", markeredgecolor="k",
                markeredgewidth=1.2, linestyle="none", zorder=5, label=label)
    return ax


def tree_junctions(path: np.ndarray, nodes: np.ndarray, goal_nodes: np.ndarray) -> np.ndarray:
    """float64 (J, 2): the path's vertices that are vertices of both trees, where RRT-Connect joined
    its start tree to its goal tree (the path runs along the start tree up to there, then along the
    goal tree). Exact comparison: the path's vertices are copies of the trees'."""
    def as_complex(points: np.ndarray) -> np.ndarray:  # one comparable number per point, for np.isin
        points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        return points[:, 0] + 1j * points[:, 1]

    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    key = as_complex(path)
    return path[np.isin(key, as_complex(nodes)) & np.isin(key, as_complex(goal_nodes))]


def plot_start_goal(ax: Axes, start: Sequence[float], goal: Sequence[float], goal_radius: float,
                    unit: str = "") -> Axes:
    """Start (green disc), goal (star) and, if positive, the goal radius.

    The radius (10 cells on a 1000-cell map) is about as wide as a goal marker of the usual size, so
    with a radius the star is drawn smaller and the radius as a filled disc with a solid rim above
    the trees: it stays visible around the star instead of hidden under it.
    """
    ax.plot([start[0]], [start[1]], "o", color="tab:green", markersize=9, markeredgecolor="k", label="start", zorder=6)
    ax.plot([goal[0]], [goal[1]], "*", color="gold", markersize=9 if goal_radius > 0 else 15, markeredgecolor="k",
            markeredgewidth=0.8, label="goal", zorder=6)
    if goal_radius > 0:
        ax.add_patch(Circle((goal[0], goal[1]), goal_radius, facecolor=(1.0, 0.84, 0.0, 0.35), edgecolor="k",
                            linewidth=1.2, zorder=5, label=f"goal radius {goal_radius:g}{' ' + unit if unit else ''}"))
    return ax


def plot_inflation_tint(ax: Axes, cells: np.ndarray, geometry: _core.GridGeometry, y_up: bool = False) -> Axes:
    """Tint the cells of the bool mask ``cells`` (height, width), e.g. the robot radius's margin."""
    rgba = np.zeros((*cells.shape, 4), dtype=np.float64)
    rgba[cells] = INFLATED_TINT
    ax.imshow(rgba, extent=grid_extent(geometry, y_up), origin="lower" if y_up else "upper",
              interpolation="nearest", zorder=1)
    return ax


def _length(path: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(path, axis=0).T)))


def plan_figure(occupied: np.ndarray, geometry: _core.GridGeometry, nodes: np.ndarray, parents: np.ndarray,
                path: np.ndarray, start: Sequence[float], goal: Sequence[float], goal_radius: float,
                title: str, inflated: np.ndarray | None = None, outlines: np.ndarray | None = None,
                log_odds: np.ndarray | None = None, y_up: bool = False, unit: str = "", *,
                goal_nodes: np.ndarray | None = None, goal_parents: np.ndarray | None = None,
                path_before_shortcut: np.ndarray | None = None, corners: bool = False,
                path_name: str = "path") -> Figure:
    """The map, the tree(s), the path, start, goal and goal radius.

    occupied, inflated: (height, width) arrays indexed [iy, ix], non-zero = occupied. Without
    ``log_odds`` the map is ``occupied`` (black) with the inflated margin grey; with ``log_odds``
    (float32 (height, width), a mapped grid) the map is its probabilities (white free, black
    occupied, grey unknown) with the inflated margin tinted. ``y_up``: a metric frame, y upward,
    axes in metres (see map_figures.grid_extent). ``unit`` follows lengths in the legend ("m").

    nodes, parents: the tree grown from the start, (N, 2) and (N,); none drawn when N is 0 (the
    exact optimum has no tree). goal_nodes, goal_parents: a second tree grown from the goal
    (RRT-Connect), drawn in its own colour; then both trees are named in the legend. goal_radius: 0
    draws none (for planners that connect to the goal exactly). path_before_shortcut: (K, 2), the
    planner's own path, drawn dashed under the shortcut path, which is ``path``. corners: mark the
    vertices the path bends at. path_name: the path's name in the legend.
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
    suffix = f" {unit}" if unit else ""
    n = len(np.asarray(nodes).reshape(-1, 2))
    m = 0 if goal_nodes is None else len(np.asarray(goal_nodes).reshape(-1, 2))
    two_trees = goal_nodes is not None and m > 0
    if n:
        plot_tree(ax, nodes, parents, START_TREE_COLOR,
                  label=f"start tree ({n} vertices)" if two_trees else f"tree ({n} vertices)")
    if two_trees:
        plot_tree(ax, goal_nodes, goal_parents, GOAL_TREE_COLOR, label=f"goal tree ({m} vertices)")
    if outlines is not None and len(outlines):
        plot_outlines(ax, outlines, linewidth=1.2, label="true obstacle", zorder=3)
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    before = None if path_before_shortcut is None else np.asarray(path_before_shortcut, np.float64).reshape(-1, 2)
    if before is not None and len(before):
        plot_path(ax, before, BEFORE_SHORTCUT_COLOR, linewidth=1.6, linestyle="--", marker=None, zorder=3.5,
                  label=f"before the shortcut ({_length(before):.2f}{suffix} long)")
    if len(path):
        shortcut = before is not None and len(before) > 0
        name = "after the shortcut" if shortcut else path_name
        plot_path(ax, path, linewidth=3.0 if shortcut else 2.5, label=f"{name} ({_length(path):.2f}{suffix} long)")
        if corners:
            plot_corners(ax, path, label=f"corners it bends at ({max(len(path) - 2, 0)})")
        joined = tree_junctions(before if shortcut else path, nodes, goal_nodes) if two_trees else ()
        if len(joined):
            ax.plot(joined[:, 0], joined[:, 1], "X", markersize=9, color="white", markeredgecolor="k",
                    linestyle="none", zorder=5, label="where the trees met")
    plot_start_goal(ax, start, goal, goal_radius, unit)
    named, _ = ax.get_legend_handles_labels()  # the artists, in the legend's order
    legend = ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    # A faint dense tree would give a faint legend entry: the entries show the trees' colours in full.
    for handle, artist in zip(legend.legend_handles, named):
        if isinstance(artist, LineCollection):
            handle.set_alpha(1.0)
            handle.set_linewidth(1.5)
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
