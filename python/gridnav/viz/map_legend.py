"""What the map figures (make run's and the report's) add to their panels so that a new reader can
read them: a colour bar of the occupancy probability and a legend of the beams, the robot's arrow
(with the heading convention) and the true obstacles."""

from __future__ import annotations

from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

# viz.map_figures.plot_log_odds draws 1 - p in "gray": the same as p in "gray_r" (p = 1 black).
PROBABILITY_COLOURS = ScalarMappable(norm=Normalize(0.0, 1.0), cmap="gray_r")


def add_probability_bar(fig: Figure, axes: Sequence[Axes] | Axes, **kwargs) -> None:
    fig.colorbar(PROBABILITY_COLOURS, ax=axes, label="occupancy probability p (0.5: unknown)", **kwargs)


def map_legend_handles(beams: int, step_deg: float, max_range: float) -> list:
    return [
        Line2D([], [], color="tab:red", linewidth=1.0, alpha=0.8,
               label=f"beams ({beams}, {step_deg:g}° apart, to the hit or max range {max_range:g})"),
        Line2D([], [], color="tab:blue", marker=">", markersize=7, linewidth=1.5,
               label="robot and heading (compass: 0° = up, clockwise)"),
        Patch(facecolor="none", edgecolor="tab:orange", linestyle="--", label="true obstacle"),
        Line2D([], [], color="black", marker="s", markersize=4, linestyle="none", label="occupied (p > 0.5)"),
    ]


def add_map_legend(fig: Figure, beams: int, step_deg: float, max_range: float) -> None:
    handles = map_legend_handles(beams, step_deg, max_range)
    try:  # below the panels, in the constrained layout's own space (matplotlib >= 3.7)
        fig.legend(handles=handles, loc="outside lower center", ncols=4, fontsize=9, frameon=False)
    except ValueError:  # older matplotlib: at the bottom edge, over the figure's margin
        fig.legend(handles=handles, loc="lower center", ncols=4, fontsize=9, frameon=False)
