"""A MovingAI sweep's plan.png: one run of its longest query drawn beside the query's any-angle
optimum (see ``gridnav.pipelines.movingai_runs.pictured_run``), written atomically; a robot's run as
``gridnav.viz.pose_figures`` draws a pose plan (footprints, the path forward and reverse)."""

from __future__ import annotations

from pathlib import Path

from gridnav.io.mapping_files import save_figure
from gridnav.pipelines.movingai_runs import MovingAISweepResult, pictured_run
from gridnav.config import PLANNER_TITLES, Robot, planner_info
from gridnav.pipelines.pose_planning import core_footprint, core_motion
from gridnav.viz.movingai_figure import movingai_run_figure
from gridnav.viz.pose_figures import pose_plan_figure


def write_movingai_picture(result: MovingAISweepResult, out: Path) -> Path | None:
    """Write ``out/plan.png``; returns its path, or None when the sweep has no run to draw."""
    pictured = pictured_run(result)
    if pictured is None:
        return None
    record = pictured.record
    if "robot_fields" in record:
        robot = Robot.model_validate(record["robot_fields"])
        title = (f"{PLANNER_TITLES[record['planner']]} on {result.map_file.name}, query {record['query']} (bucket "
                 f"{record['bucket']}), seed {record['seed']}, a {robot.kind} ({robot.motion}); headings of seed "
                 f"{record['heading_seed']}")
        figure = pose_plan_figure(pictured.grid.cells, pictured.grid.geometry, pictured.result, core_footprint(robot),
                                  core_motion(robot), record["start"], record["goal"], title)
        path = out / "plan.png"
        save_figure(figure, path)
        return path
    goal_radius = record["settings"]["goal_radius"] if planner_info(record["planner"]).uses("goal_radius") else 0.0
    figure = movingai_run_figure(pictured.grid, record, pictured.result, pictured.optimum_path,
                                 result.map_file.name, goal_radius)
    path = out / "plan.png"
    save_figure(figure, path)
    return path


__all__ = ["write_movingai_picture"]
