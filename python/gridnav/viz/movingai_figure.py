"""The picture of one MovingAI run: the map, the planner's tree(s) and path, and the query's exact
any-angle optimum dashed beside it, with both optimums in the title."""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from gridnav import _core
from gridnav.config import PLANNER_TITLES
from gridnav.viz.plan_figures import plan_figure, plot_path

OPTIMUM_COLOR = "tab:green"


def movingai_run_figure(grid: _core.OccupancyGrid, record: dict[str, Any], result: _core.PlannerResult,
                        optimum_path: np.ndarray | None, map_name: str, goal_radius: float = 0.0) -> Figure:
    """``record`` (a run record of ``gridnav.pipelines.movingai_runs``) drawn from ``result``, its run
    planned again for the tree; ``optimum_path`` (K, 2), the any-angle optimum (None: no path);
    ``goal_radius``, the circle drawn around the goal (0: none, for a planner that uses none)."""
    planner = record["planner"]
    settings = record["settings"]
    outcome = (f"path {result.path_length:.2f} long" if result.solved else "no path within the budget")
    optimum = record.get("any_angle_optimum")
    title = (f"{PLANNER_TITLES[planner]} on {map_name}, query {record['query']} (bucket {record['bucket']}), "
             f"seed {record['seed']}: {outcome}\n.scen octile optimum {record['octile_optimum']:.2f}, "
             f"any-angle optimum {'-' if optimum is None else f'{optimum:.2f}'}; "
             f"{result.iterations} iterations, step {settings['step']:g}")
    goal_tree = result.goal_tree
    fig = plan_figure(grid.cells, grid.geometry, result.tree.nodes, result.tree.parents, result.path, record["start"],
                      record["goal"], goal_radius, title, goal_nodes=None if goal_tree is None else goal_tree.nodes,
                      goal_parents=None if goal_tree is None else goal_tree.parents)
    ax = fig.axes[0]
    if optimum_path is not None and len(optimum_path):
        plot_path(ax, np.asarray(optimum_path, dtype=np.float64), OPTIMUM_COLOR, linewidth=1.8, linestyle="--",
                  marker=None, zorder=3.6, label=f"any-angle optimum ({optimum:.2f} long)")
        named, _ = ax.get_legend_handles_labels()
        legend = ax.legend(loc="best", fontsize=8, framealpha=0.9)
        for handle, artist in zip(legend.legend_handles, named):  # the trees' entries in full colour
            if isinstance(artist, LineCollection):
                handle.set_alpha(1.0)
                handle.set_linewidth(1.5)
    return fig
