"""A MovingAI sweep's plan.png: one run of its longest query drawn beside the query's any-angle
optimum (see ``gridnav.pipelines.movingai_runs.pictured_run``), written atomically."""

from __future__ import annotations

from pathlib import Path

from gridnav.io.mapping_files import save_figure
from gridnav.pipelines.movingai_runs import MovingAISweepResult, pictured_run
from gridnav.config import planner_info
from gridnav.viz.movingai_figure import movingai_run_figure


def write_movingai_picture(result: MovingAISweepResult, out: Path) -> Path | None:
    """Write ``out/plan.png``; returns its path, or None when the sweep has no run to draw."""
    pictured = pictured_run(result)
    if pictured is None:
        return None
    record = pictured.record
    goal_radius = record["settings"]["goal_radius"] if planner_info(record["planner"]).uses("goal_radius") else 0.0
    figure = movingai_run_figure(pictured.grid, record, pictured.result, pictured.optimum_path,
                                 result.map_file.name, goal_radius)
    path = out / "plan.png"
    save_figure(figure, path)
    return path


__all__ = ["write_movingai_picture"]
