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
from gridnav.viz.map_figures import grid_extent


def cells_box(cells: np.ndarray, geometry: _core.GridGeometry, pad: float) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) in world units: the bounding box of the cells set in ``cells`` (bool (height,
    width), indexed [iy, ix], iy growing with y) widened by ``pad`` and kept inside the grid; the
    whole grid when none is set."""
    left, right, bottom, top = grid_extent(geometry, y_up=True)
    rows = np.flatnonzero(cells.any(axis=1))
    cols = np.flatnonzero(cells.any(axis=0))
    if len(rows) == 0:
        return left, right, bottom, top
    ox, oy = geometry.origin
    res = geometry.resolution
    return (max(left, ox + cols[0] * res - pad), min(right, ox + (cols[-1] + 1) * res + pad),
            max(bottom, oy + rows[0] * res - pad), min(top, oy + (rows[-1] + 1) * res + pad))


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
    lo = np.asarray(log_odds, dtype=np.float64)
    p = 1.0 / (1.0 + np.exp(-lo))
    occupied = lo > 0
    x0, x1, y0, y1 = cells_box(occupied if occupied.any() else lo != 0, geometry, pad)
    # The map's aspect ratio decides the figure's: a long corridor gets a wide, low picture.
    height = float(np.clip(7.5 * (y1 - y0) / (x1 - x0) + 1.0, 3.5, 9.0))
    fig = Figure(figsize=(9.0, height), dpi=150, layout="constrained")
    ax = fig.subplots()
    image = ax.imshow(p, cmap="gray_r", vmin=0.0, vmax=1.0, extent=grid_extent(geometry, y_up=True),
                      origin="lower", interpolation="nearest")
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


__all__ = ["cells_box", "probability_map_figure", "scale_bar_length"]
