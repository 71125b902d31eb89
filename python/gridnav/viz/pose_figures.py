"""Pictures of a plan for a robot with a heading (a PosePlanner's result): the map, the path as the
robot drives it (forward and reverse apart, turns in place and changes of direction marked), the
footprint along it, the start and goal poses, the search tree as the curves its edges drive and
Hybrid A*'s expansions as a heat map. docs/pose-pictures.md describes what a reader sees.

Functions draw on a matplotlib Axes and return what they drew, or build a Figure (never plt.show()).
Nothing loops per tree vertex or per pose in Python: the tree's curves come from one call of
_core.tree_curve_points, the outlines from one call of Footprint.placed, the heat map from one 2D
histogram.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.colors import LinearSegmentedColormap, Normalize
from matplotlib.figure import Figure
from matplotlib.image import AxesImage
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, Patch

from gridnav import _core
from gridnav.viz.map_figures import grid_extent, plot_log_odds, plot_occupancy
from gridnav.viz.plan_figures import GOAL_TREE_COLOR, PATH_COLOR, START_TREE_COLOR, tree_style

# Forward keeps the path's red; reverse is a blue-violet that stays apart from the red for colour-blind
# readers too and is drawn dashed, so that it reads as reverse even in grey.
FORWARD_COLOR = PATH_COLOR
REVERSE_COLOR = "#5e3c99"
START_COLOR = "tab:green"
GOAL_COLOR = "gold"
OUTLINE_COLOR = "0.2"
# Footprint outlines drawn along the path besides the start and the goal, evenly by travelled length:
# about one per footprint reach, within these bounds.
OUTLINES_MIN = 10
OUTLINES_MAX = 25
# The tree is context, not the answer: thinner and lighter than the point planner's tree.
TREE_STYLE_FACTOR = (0.75, 0.55)  # (line width, alpha)
# Hybrid A*'s expansions: pale yellow to orange (no red, so that the forward path stands out on it), drawn
# translucent over the map and under everything else; cells never expanded are left out (transparent).
EXPANSION_CMAP = LinearSegmentedColormap.from_list("expansions", ["#fff7bc", "#fec44f", "#ec7014"])
EXPANSION_ALPHA = 0.5


def tree_curve_spacing(geometry: _core.GridGeometry, motion: _core.MotionModel) -> float:
    """The spacing (world units) at which the tree's curves are sampled: a 400th of the map's larger
    side, so that a piece is about two screen pixels of the figure, and at most a quarter of the
    turning radius, so that a piece of arc turns at most 0.25 rad and its chord leaves the arc by at
    most 0.8 % of the radius."""
    extent = max(geometry.width, geometry.height) * geometry.resolution
    spacing = extent / 400.0
    if motion.turning_radius is not None:
        spacing = min(spacing, motion.turning_radius / 4.0)
    return spacing


def tree_curve_segments(motion: _core.MotionModel, nodes: np.ndarray, parents: np.ndarray, spacing: float,
                        child_to_parent: bool = False) -> np.ndarray:
    """float64 (S, 2, 2): the tree's edges as the motion model drives them, cut into straight pieces
    at most ``spacing`` long (the polyline of _core.tree_curve_points, without its NaN separators).
    nodes (N, 3) poses, parents (N,), -1 for a root; child_to_parent for a goal tree (RRT-Connect)."""
    points = _core.tree_curve_points(motion, np.asarray(nodes, dtype=np.float64).reshape(-1, 3),
                                     np.asarray(parents, dtype=np.int64).reshape(-1), spacing, child_to_parent)
    pieces = np.stack([points[:-1], points[1:]], axis=1)
    return pieces[np.isfinite(pieces).all(axis=(1, 2))]


def plot_pose_tree(ax: Axes, motion: _core.MotionModel, nodes: np.ndarray, parents: np.ndarray, spacing: float,
                   color: str = START_TREE_COLOR, label: str | None = None,
                   child_to_parent: bool = False) -> LineCollection:
    """The tree's edges as thin light curves: plan_figures.tree_style scaled by TREE_STYLE_FACTOR."""
    width, alpha = tree_style(len(np.asarray(parents).reshape(-1)))
    lines = LineCollection(tree_curve_segments(motion, nodes, parents, spacing, child_to_parent), colors=color,
                           linewidths=width * TREE_STYLE_FACTOR[0], alpha=alpha * TREE_STYLE_FACTOR[1], label=label,
                           zorder=2,
                           capstyle="round")
    ax.add_collection(lines)
    return lines


def expansion_counts(expanded: np.ndarray, geometry: _core.GridGeometry) -> np.ndarray:
    """int64 (height, width) indexed [iy, ix]: how many expanded poses (N, 3) lie in each cell."""
    poses = np.asarray(expanded, dtype=np.float64).reshape(-1, 3)
    ox, oy = geometry.origin
    res = geometry.resolution
    counts, _, _ = np.histogram2d(poses[:, 1], poses[:, 0], bins=(geometry.height, geometry.width),
                                  range=((oy, oy + geometry.height * res), (ox, ox + geometry.width * res)))
    return counts.astype(np.int64)


def plot_expansions(ax: Axes, expanded: np.ndarray, geometry: _core.GridGeometry, y_up: bool = False) -> AxesImage:
    """Hybrid A*'s expanded poses as a faint heat map of counts per cell, cells never expanded left
    transparent, under the tree and the path (over the map)."""
    counts = expansion_counts(expanded, geometry)
    shown = np.ma.masked_equal(counts, 0)
    image = ax.imshow(shown, cmap=EXPANSION_CMAP, norm=Normalize(1, max(int(counts.max()), 2)),
                      extent=grid_extent(geometry, y_up), origin="lower" if y_up else "upper",
                      interpolation="nearest", alpha=EXPANSION_ALPHA, zorder=1)
    return image


def plot_footprints(ax: Axes, footprint: _core.Footprint, poses: np.ndarray, *, edgecolor=OUTLINE_COLOR,
                    facecolor="none", linewidth: float = 0.8, alpha: float = 0.7, zorder: float = 3,
                    label: str | None = None) -> PolyCollection:
    """The footprint's outline at each pose (N, 3), one PolyCollection."""
    outlines = footprint.placed(np.asarray(poses, dtype=np.float64).reshape(-1, 3))
    polygons = PolyCollection(outlines, closed=True, edgecolors=edgecolor, facecolors=facecolor, linewidths=linewidth,
                              alpha=alpha, zorder=zorder, label=label)
    ax.add_collection(polygons)
    return polygons


def outline_poses(poses: np.ndarray, count: int) -> np.ndarray:
    """float64 (<= count, 3): poses of a sampled path (N, 3) spread evenly by the length travelled,
    its two ends left out (they have their own outlines); each the first sample at or past its share
    of the length (so within the path's spacing of it), no sample twice; none when the path does not
    move (a turn on the spot)."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) < 2:
        return poses[:0]
    travelled = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poses[:, :2], axis=0).T))])
    if travelled[-1] <= 0.0:
        return poses[:0]
    targets = np.linspace(0.0, travelled[-1], count + 2)[1:-1]
    index = np.clip(np.searchsorted(travelled, targets), 1, len(poses) - 2) if len(poses) > 2 else np.zeros(0, int)
    return poses[np.unique(index)]


def direction_runs(directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For the sampled path's directions (N,) int8: the indices of the samples where the robot turns on
    the spot (the first sample of each run of turning, 0), and of the cusps (the last sample driven in
    one direction before the other one starts, turns in between ignored)."""
    d = np.asarray(directions, dtype=np.int8).reshape(-1)
    turns = np.flatnonzero((d == 0) & np.concatenate([[True], d[:-1] != 0]))
    # The start carries its first segment's direction; 0 there is a path that begins with a turn.
    moving = np.flatnonzero(d != 0)
    cusps = moving[:-1][d[moving[1:]] != d[moving[:-1]]]
    return turns, cusps


def direction_polyline(points: np.ndarray, piece_mask: np.ndarray) -> np.ndarray:
    """float64 (M, 2): the pieces of a polyline (N, 2) with piece_mask (N - 1,) true (piece j runs from
    point j to point j + 1), as one polyline with a row of NaN between runs of consecutive pieces, so
    that one dashed line runs on across the vertices of a run and never bridges two runs."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    chosen = np.flatnonzero(piece_mask)
    if not len(chosen):
        return points[:0]
    last = np.append(chosen[np.flatnonzero(np.diff(chosen) > 1)], chosen[-1])  # each run's last piece
    # A run of pieces a..b draws points a..b+1; runs are at least one piece apart, so no point repeats.
    index = np.sort(np.concatenate([chosen, last + 1]))
    gaps = np.flatnonzero(np.isin(index, last[:-1] + 1)) + 1  # after the end point of every run but the last
    return np.insert(points[index], gaps, np.nan, axis=0)


def outline_count(travelled: float, footprint: _core.Footprint) -> int:
    """How many outlines to draw along a path of length ``travelled``: about one per footprint reach
    (the outlines then just touch along a straight), between OUTLINES_MIN and OUTLINES_MAX."""
    if footprint.reach <= 0 or not np.isfinite(travelled):
        return OUTLINES_MIN
    return int(np.clip(round(travelled / footprint.reach), OUTLINES_MIN, OUTLINES_MAX))


def plot_pose_path(ax: Axes, path: _core.PosePath, unit: str = "") -> dict[str, Line2D]:
    """The path as the robot drives it: its forward pieces in FORWARD_COLOR, its reverse pieces in
    REVERSE_COLOR dashed, the turns on the spot as open circles and the cusps (changes between forward
    and reverse) as white diamonds. Lengths in the labels are the segments' exact lengths. Returns the
    lines drawn by name: "forward", "reverse", "turns", "cusps" (those that occur)."""
    poses = path.poses
    directions = path.directions
    lengths = path.lengths
    moving = np.array([k != "turn-in-place" for k in path.kinds], dtype=bool)
    suffix = f" {unit}" if unit else ""
    drawn: dict[str, Line2D] = {}
    piece_direction = directions[1:]  # the piece from sample j to j + 1 lies on sample j + 1's segment
    for name, sign, color, style in (("forward", 1, FORWARD_COLOR, "-"), ("reverse", -1, REVERSE_COLOR, (0, (2.2, 1.1)))):
        line = direction_polyline(poses[:, :2], piece_direction == sign)
        if not len(line):
            continue
        length = float(np.abs(lengths[moving & (np.sign(lengths) == sign)]).sum())
        (drawn[name],) = ax.plot(line[:, 0], line[:, 1], color=color, linewidth=2.6, linestyle=style,
                                 solid_capstyle="round", dash_capstyle="butt", zorder=4,
                                 label=f"{name} ({length:.2f}{suffix})")
    turns, cusps = direction_runs(directions)
    if len(turns):
        (drawn["turns"],) = ax.plot(poses[turns, 0], poses[turns, 1], "o", markersize=9, markerfacecolor="none",
                                    markeredgecolor="k", markeredgewidth=1.5, linestyle="none", zorder=5,
                                    label=f"turn in place ({len(turns)})")
    if len(cusps):
        (drawn["cusps"],) = ax.plot(poses[cusps, 0], poses[cusps, 1], "D", markersize=6.5, markerfacecolor="white",
                                    markeredgecolor="k", markeredgewidth=1.2, linestyle="none", zorder=5.5,
                                    label=f"change of direction ({len(cusps)})")
    return drawn


def plot_pose_arrow(ax: Axes, pose: Sequence[float], length: float, color: str) -> FancyArrowPatch:
    """A filled arrow with a black rim from the pose's position along its heading (yaw, radians, from +x
    toward +y), and a dot at the position: the rim keeps a gold or green arrow visible on white, on
    black and on the heat map."""
    x, y, yaw = (float(v) for v in pose)
    arrow = FancyArrowPatch((x, y), (x + length * np.cos(yaw), y + length * np.sin(yaw)),
                            arrowstyle="simple,head_length=0.8,head_width=0.8,tail_width=0.22", mutation_scale=14,
                            facecolor=color, edgecolor="k", linewidth=0.9, zorder=6.5, shrinkA=0, shrinkB=0)
    ax.add_patch(arrow)
    ax.plot([x], [y], "o", color=color, markeredgecolor="k", markersize=5, zorder=6.6)
    return arrow


def _degrees(yaw: float) -> str:
    return f"{np.degrees(yaw):.0f}°"


def figure_size(geometry: _core.GridGeometry, colour_bar: bool) -> tuple[float, float]:
    """(width, height) in inches: the map 7.2 inches wide (or 7.2 high when taller than wide), with
    room for the two-line title, the axis labels, the legend below and the colour bar."""
    aspect = geometry.width / geometry.height
    map_w, map_h = (7.2, 7.2 / aspect) if aspect >= 1 else (7.2 * aspect, 7.2)
    return map_w + 1.0 + (1.1 if colour_bar else 0.0), map_h + 2.4


def pose_plan_figure(occupied: np.ndarray, geometry: _core.GridGeometry, result: _core.PlannerResult,
                     footprint: _core.Footprint, motion: _core.MotionModel, start: Sequence[float],
                     goal: Sequence[float], title: str, *, y_up: bool = False, unit: str = "",
                     log_odds: np.ndarray | None = None) -> Figure:
    """The picture of a PosePlanner's result: the map, Hybrid A*'s expansions (heat map), the tree(s)
    as curves, the footprint along the path, the path forward and reverse, start and goal poses.

    occupied: (height, width) indexed [iy, ix], non-zero = occupied; with ``log_odds`` (float32, a
    mapped grid) the map is drawn as its probabilities instead, as plan_figures.plan_figure does.
    result: what PosePlanner.plan returned (solved or not); footprint and motion: the robot planned
    for; start, goal: (x, y, yaw), yaw in radians counter-clockwise in the grid's coordinates. ``y_up``:
    a metric frame, y upward (map_figures.grid_extent); ``unit`` follows lengths in the legend ("m").
    The title gets a second line: the length driven, forward and reverse, the direction changes and
    the cost. The legend, below the map, names every kind of thing drawn.
    """
    expanded = result.expanded
    heat = expanded is not None and len(expanded) > 0
    fig = Figure(figsize=figure_size(geometry, heat), dpi=120, layout="constrained")
    ax = fig.subplots()
    if log_odds is not None:
        plot_log_odds(ax, log_odds, geometry, y_up=y_up)
    else:
        plot_occupancy(ax, (np.asarray(occupied) != 0).astype(np.float64), geometry, y_up=y_up)
    suffix = f" {unit}" if unit else ""
    handles: list = []
    if heat:
        image = plot_expansions(ax, expanded, geometry, y_up)
        fig.colorbar(image, ax=ax, shrink=0.8, pad=0.015, label="Hybrid A*: poses expanded per cell")
        handles.append(Patch(facecolor=EXPANSION_CMAP(0.6), alpha=EXPANSION_ALPHA, edgecolor="none",
                             label=f"expanded poses ({len(expanded)}): heat map per cell"))
    spacing = tree_curve_spacing(geometry, motion)
    two_trees = result.goal_tree is not None and result.goal_tree.size > 0
    trees = []
    if result.tree is not None and result.tree.size > 0:
        name = "start tree" if two_trees else ("search tree" if expanded is not None else "tree")
        trees.append(plot_pose_tree(ax, motion, result.tree.nodes, result.tree.parents, spacing, START_TREE_COLOR,
                                    f"{name} ({result.tree.size} vertices), edges as driven"))
    if two_trees:
        trees.append(plot_pose_tree(ax, motion, result.goal_tree.nodes, result.goal_tree.parents, spacing,
                                    GOAL_TREE_COLOR, f"goal tree ({result.goal_tree.size} vertices)",
                                    child_to_parent=True))
    handles.extend(trees)
    path = result.poses
    if path is not None:
        along = outline_poses(path.poses, outline_count(path.travelled, footprint))
        if len(along):
            handles.append(plot_footprints(ax, footprint, along, label=f"footprint along the path ({len(along)})"))
        handles.extend(plot_pose_path(ax, path, unit).values())
    extent = max(geometry.width, geometry.height) * geometry.resolution
    arrow = max(footprint.reach, 0.025 * extent)
    for pose, color, name in ((start, START_COLOR, "start"), (goal, GOAL_COLOR, "goal")):
        plot_footprints(ax, footprint, [pose], edgecolor="k", facecolor=color, linewidth=1.1, alpha=0.4, zorder=3.5)
        plot_pose_arrow(ax, pose, arrow, color)
        handles.append(Line2D([], [], color=color, marker=">", markersize=9, markeredgecolor="k", linewidth=2.2,
                              label=f"{name} ({pose[0]:g}, {pose[1]:g}, {_degrees(pose[2])}), footprint"))
    left, right, bottom, top = grid_extent(geometry, y_up)
    ax.set_xlim(left, right)
    ax.set_ylim(bottom, top)
    if path is not None:
        forward = float(np.abs(path.lengths[(path.lengths > 0) & (np.asarray(path.kinds) != "turn-in-place")]).sum())
        reverse = float(np.abs(path.lengths[(path.lengths < 0) & (np.asarray(path.kinds) != "turn-in-place")]).sum())
        changes = path.direction_changes
        outcome = (f"driven {path.travelled:.2f}{suffix} ({forward:.2f} forward, {reverse:.2f} reverse), "
                   f"{changes} direction change{'' if changes == 1 else 's'}, cost {result.path_length:.2f}")
    else:
        outcome = f"no path ({result.status}, {result.stop_reason})"
    ax.set_title(f"{title}\n{outcome}", fontsize=10)
    legend = fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=7.5, frameon=False)
    for handle, artist in zip(legend.legend_handles, handles):  # the trees' entries in full colour
        if any(artist is tree for tree in trees):
            handle.set_alpha(1.0)
            handle.set_linewidth(1.5)
    return fig
