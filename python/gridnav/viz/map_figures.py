"""Pictures of maps: functions that draw on a matplotlib Axes and return it (never plt.show())."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from gridnav import _core


def grid_extent(geometry: _core.GridGeometry, y_up: bool = False) -> tuple[float, float, float, float]:
    """imshow extent (left, right, bottom, top) in world units.

    By default y grows downward, as in the assignment (draw with ``origin="upper"``); with ``y_up``
    it grows upward, as in a metric map frame (REP 103, ROS maps, robot logs: draw with
    ``origin="lower"``), so that row 0 of the array is at the bottom.
    """
    ox, oy = geometry.origin
    x1 = ox + geometry.width * geometry.resolution
    y1 = oy + geometry.height * geometry.resolution
    return (ox, x1, oy, y1) if y_up else (ox, x1, y1, oy)


def _image_origin(y_up: bool) -> str:
    """imshow's origin for an array indexed [iy, ix]: row 0 at the top unless y grows upward."""
    return "lower" if y_up else "upper"


def _label_axes(ax: Axes, y_up: bool) -> None:
    """Cells with y downward for the canonical frame; metres with y upward for a metric map."""
    if y_up:
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    else:
        ax.set_xlabel("x (cells)")
        ax.set_ylabel("y (cells, downward)")


def plot_log_odds(ax: Axes, log_odds: np.ndarray, geometry: _core.GridGeometry,
                  mark_occupied: bool = True, y_up: bool = False) -> Axes:
    """The probability map: white free, black occupied, grey unknown (p = 0.5).

    log_odds: (height, width) indexed [iy, ix]. A single occupied cell is far smaller than a screen
    pixel on a whole 1000 x 1000 map, so with ``mark_occupied`` the cells with p > 0.5 are also drawn
    as small black squares that stay visible at any zoom. ``y_up``: a metric frame, y upward and the
    axes labelled in metres (default: the canonical frame, y downward, in cells); see grid_extent.
    """
    lo = np.asarray(log_odds, dtype=np.float64)
    p = 1.0 / (1.0 + np.exp(-lo))
    ax.imshow(1.0 - p, cmap="gray", norm=Normalize(0.0, 1.0), extent=grid_extent(geometry, y_up),
              origin=_image_origin(y_up), interpolation="nearest")
    if mark_occupied:
        iy, ix = np.nonzero(lo > 0)
        ox, oy = geometry.origin
        res = geometry.resolution
        ax.scatter(ox + (ix + 0.5) * res, oy + (iy + 0.5) * res, s=2.0, marker="s", c="black",
                   linewidths=0, zorder=3)
    _label_axes(ax, y_up)
    return ax


def plot_outlines(ax: Axes, boxes, linewidth: float = 0.8, label: str | None = None, zorder: int = 2) -> Axes:
    """Dashed outlines of the ground-truth obstacles, boxes (R, 4) as x0, y0, x1, y1 in world units;
    ``label`` names the first one in a legend."""
    for i, (x0, y0, x1, y1) in enumerate(np.asarray(boxes, dtype=np.float64).reshape(-1, 4)):  # a few boxes
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="tab:orange", linestyle="--",
                               linewidth=linewidth, zorder=zorder, label=label if i == 0 else None))
    return ax


def plot_occupancy(ax: Axes, occupied: np.ndarray, geometry: _core.GridGeometry, y_up: bool = False) -> Axes:
    """A binary world (height, width) indexed [iy, ix]: black occupied, white free (values in [0, 1]
    are grey levels). ``y_up`` as in plot_log_odds."""
    ax.imshow(np.asarray(occupied, dtype=np.float64), cmap="gray_r", norm=Normalize(0.0, 1.0),
              extent=grid_extent(geometry, y_up), origin=_image_origin(y_up), interpolation="nearest")
    _label_axes(ax, y_up)
    return ax


def plot_scan(ax: Axes, pose: np.ndarray, beam_ends: np.ndarray, arrow_length: float = 20.0) -> Axes:
    """The robot as an arrow along its compass heading and its beams as thin lines.

    pose: (3,) x, y, compass heading; beam_ends: (B, 2) where each beam stops.
    """
    x, y, heading = (float(v) for v in pose)
    from matplotlib.collections import LineCollection

    segments = np.stack([np.broadcast_to([x, y], beam_ends.shape), beam_ends], axis=1)
    ax.add_collection(LineCollection(segments, colors="tab:red", linewidths=0.6, alpha=0.6, zorder=2))
    rad = np.radians(heading)
    ax.annotate("", xy=(x + arrow_length * np.sin(rad), y - arrow_length * np.cos(rad)), xytext=(x, y),
                arrowprops=dict(arrowstyle="-|>", color="tab:blue", linewidth=1.5))
    ax.plot([x], [y], "o", color="tab:blue", markersize=3)
    return ax


def map_step_figure(log_odds: np.ndarray, geometry: _core.GridGeometry, pose: np.ndarray,
                    beam_ends: np.ndarray, title: str, zoom: tuple[float, float, float, float],
                    outlines: list[tuple[float, float, float, float]] = (), close_up: float = 60.0) -> Figure:
    """Three panels: the whole map, a zoom (x0, x1, y0, y1) where the scans are, and a close-up of
    +- close_up around the robot in which single cells can be seen."""
    fig = Figure(figsize=(16, 5.6), dpi=110, layout="constrained")
    full, near, robot = fig.subplots(1, 3)
    for ax in (full, near, robot):
        plot_log_odds(ax, log_odds, geometry, mark_occupied=ax is not robot)
        plot_outlines(ax, list(outlines))
        plot_scan(ax, pose, beam_ends)
    full.set_title("whole map")
    near.set_xlim(zoom[0], zoom[1])
    near.set_ylim(zoom[3], zoom[2])
    near.set_title("around the obstacles")
    x, y = float(pose[0]), float(pose[1])
    robot.set_xlim(x - close_up, x + close_up)
    robot.set_ylim(y + close_up, y - close_up)
    robot.set_title("close-up: one pixel block per cell")
    fig.suptitle(title)
    return fig


def steps_montage(log_odds: np.ndarray, geometry: _core.GridGeometry, poses: np.ndarray,
                  beam_ends: np.ndarray, zoom: tuple[float, float, float, float],
                  outlines: list[tuple[float, float, float, float]] = (), steps=None) -> Figure:
    """All steps side by side (zoomed), two rows; ``steps`` numbers them (default 1, 2, ...)."""
    n = len(poses)
    cols = (n + 1) // 2
    fig = Figure(figsize=(3.2 * cols, 7), dpi=110, layout="constrained")
    axes = np.atleast_1d(fig.subplots(2, cols)).ravel()
    for i, ax in enumerate(axes):
        if i >= n:
            ax.set_axis_off()
            continue
        plot_log_odds(ax, log_odds[i], geometry)
        plot_outlines(ax, list(outlines))
        plot_scan(ax, poses[i], beam_ends[i])
        ax.set_xlim(zoom[0], zoom[1])
        ax.set_ylim(zoom[3], zoom[2])
        x, y, h = poses[i]
        ax.set_title(f"step {i + 1 if steps is None else steps[i]}: ({x:g}, {y:g}) {h:g}°", fontsize=9)
        ax.set_xlabel("")
        ax.set_ylabel("")
    return fig


def zoom_box(poses: np.ndarray, margin: float, geometry: _core.GridGeometry,
             boxes: np.ndarray | None = None) -> tuple[float, float, float, float]:
    """A square (x0, x1, y0, y1) around the poses widened by margin and around every obstacle box
    (R, 4) as x0, y0, x1, y1 widened by a tenth of margin, kept inside the grid: a scenario whose
    obstacles lie beyond the robot's reach still shows them all."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    x0, y0 = poses[:, 0].min() - margin, poses[:, 1].min() - margin
    x1, y1 = poses[:, 0].max() + margin, poses[:, 1].max() + margin
    if boxes is not None and len(boxes):
        b = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
        pad = margin / 10.0
        x0, y0 = min(x0, b[:, 0].min() - pad), min(y0, b[:, 1].min() - pad)
        x1, y1 = max(x1, b[:, 2].max() + pad), max(y1, b[:, 3].max() + pad)
    side = max(x1 - x0, y1 - y0)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    left, right, bottom, top = grid_extent(geometry)
    return (max(left, cx - side / 2), min(right, cx + side / 2), max(top, cy - side / 2), min(bottom, cy + side / 2))
