"""The picture of a metric map: occupancy probabilities (white free, black occupied, grey unknown)
in metres with y up (north up in the map frame), a colour bar and a scale bar, cropped to the
surfaces seen. One Figure; never plt.show()."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

from gridnav import _core


def cell_window(cells: np.ndarray, pad_cells: int = 0) -> tuple[int, int, int, int]:
    """(ix0, ix1, iy0, iy1), half-open: the bounding box of the cells set in ``cells`` (bool
    (height, width), indexed [iy, ix]) widened by ``pad_cells`` and kept inside the array; the whole
    array when none is set."""
    height, width = cells.shape
    rows = np.flatnonzero(cells.any(axis=1))
    cols = np.flatnonzero(cells.any(axis=0))
    if len(rows) == 0:
        return 0, width, 0, height
    return (max(0, cols[0] - pad_cells), min(width, cols[-1] + 1 + pad_cells),
            max(0, rows[0] - pad_cells), min(height, rows[-1] + 1 + pad_cells))


def window_extent(window: tuple[int, int, int, int], geometry: _core.GridGeometry) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) in world units of a cell window (ix0, ix1, iy0, iy1), y up."""
    ix0, ix1, iy0, iy1 = window
    ox, oy = geometry.origin
    res = geometry.resolution
    return ox + ix0 * res, ox + ix1 * res, oy + iy0 * res, oy + iy1 * res


def cells_box(cells: np.ndarray, geometry: _core.GridGeometry, pad: float) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) in world units: the bounding box of the cells set in ``cells`` (bool (height,
    width), indexed [iy, ix], iy growing with y) widened by ``pad`` (rounded up to whole cells) and
    kept inside the grid; the whole grid when none is set."""
    return window_extent(cell_window(cells, math.ceil(pad / geometry.resolution)), geometry)


def scale_bar_length(span: float) -> float:
    """A round length (1, 2 or 5 times a power of ten) near a fifth of ``span``."""
    target = span / 5.0
    power = 10.0 ** math.floor(math.log10(target))
    return max(m * power for m in (1.0, 2.0, 5.0) if m * power <= target)


def probability_map_figure(log_odds: np.ndarray, geometry: _core.GridGeometry, title: str,
                           trajectory: np.ndarray | None = None, pad: float = 1.0) -> Figure:
    """The map's occupancy probabilities with a colour bar and a scale bar in metres, y up.

    log_odds: float32 (height, width) indexed [iy, ix], iy growing with y; cells at exactly 0 log-odds
    (the prior) show as p = 0.5 grey. trajectory: (S, 2+) x, y of the robot, drawn as a thin line
    (None: not drawn). The view is the bounding box of the occupied cells (p > 0.5) widened by ``pad``
    metres, or of the known cells when none is occupied: a laser that sees through a window or an
    open door frees cells up to its maximum range, and those rays would otherwise fill the picture.
    """
    lo = np.asarray(log_odds)
    occupied = lo > 0
    window = cell_window(occupied if occupied.any() else lo != 0, math.ceil(pad / geometry.resolution))
    ix0, ix1, iy0, iy1 = window
    # Only the window is drawn: a log's grid reaches max range beyond every pose, most of it unseen.
    view = lo[iy0:iy1, ix0:ix1].astype(np.float64)
    p = 1.0 / (1.0 + np.exp(-view))
    x0, x1, y0, y1 = window_extent(window, geometry)
    # The map's aspect ratio decides the figure's: a long corridor gets a wide, low picture.
    height = float(np.clip(7.5 * (y1 - y0) / (x1 - x0) + 1.0, 3.5, 9.0))
    fig = Figure(figsize=(9.0, height), dpi=150, layout="constrained")
    ax = fig.subplots()
    image = ax.imshow(p, cmap="gray_r", vmin=0.0, vmax=1.0, extent=(x0, x1, y0, y1), origin="lower",
                      interpolation="nearest")
    fig.colorbar(image, ax=ax, shrink=0.85, label="occupancy probability")
    if trajectory is not None and len(trajectory):
        path = np.asarray(trajectory, dtype=np.float64)
        ax.plot(path[:, 0], path[:, 1], "-", color="tab:blue", linewidth=0.6, alpha=0.6, label="robot path")
        ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    length = scale_bar_length(x1 - x0)
    ax.add_artist(AnchoredSizeBar(ax.transData, length, f"{length:g} m", loc="lower left", pad=0.6,
                                  color="tab:red", frameon=True, size_vertical=(y1 - y0) / 200.0,
                                  fontproperties=FontProperties(size=9)))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title)
    return fig


__all__ = ["cell_window", "cells_box", "probability_map_figure", "scale_bar_length", "window_extent"]
