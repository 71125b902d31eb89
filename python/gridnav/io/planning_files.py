"""The files a planning run writes: the tree-and-path picture, a JSON summary and, for RRT*, the
convergence plot. Every file is written atomically."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from gridnav.config import PLANNER_TITLES
from gridnav.io.atomic import atomic_write
from gridnav.io.mapping_files import save_figure
from gridnav.pipelines.planning import PlanningRun
from gridnav.viz.plan_figures import convergence_figure, plan_figure


def _number(value: float | None) -> float | None:
    """JSON has no NaN: a missing value is null."""
    return None if value is None or not math.isfinite(value) else float(value)


def length_unit(run: PlanningRun) -> str:
    """The unit of lengths: metres on a metric map (a ROS map), else the world's units (cells)."""
    return "m" if run.frame == "metric" else "cells"


def plan_summary(run: PlanningRun) -> dict[str, Any]:
    """What plan.json holds: the outcome first, then the settings. Coordinates are the scenario's
    world coordinates (for the canonical map, the assignment's cell indices: x right, y down), or
    the map's (metres, y up, for a ROS map).

    Planning on a mapped grid adds ``occupied_above``, ``unknown`` and ``unknown_length`` (the
    length of the path inside cells never observed); planning on a map file adds ``map`` (the file)
    and ``frame``. Planning on the world writes none of them, so its file is what it always was."""
    r, s = run.result, run.spec
    summary: dict[str, Any] = {
        "status": r.status,
        "planner": s.planner,
        "seed": s.seed,
        "path": r.path.tolist(),
        "path_length": _number(r.path_length),
        "iterations": int(r.iterations),
        "tree_size": int(r.tree_size),
        "time_to_first_solution_s": _number(r.time_to_first_solution_s),
        "first_solution_iteration": int(r.first_solution_iteration) if r.solved else None,
        "elapsed_s": float(r.elapsed_s),
        "stop_reason": r.stop_reason,
        "improvements": [{"iteration": int(i), "time_s": float(t), "length": float(n)} for i, t, n in r.improvements],
        "start": list(s.start),
        "goal": list(s.goal),
        "goal_radius": s.goal_radius,
        "step": s.step,
        "goal_bias": s.goal_bias,
        "max_iterations": s.max_iterations,
        "time_limit_s": _number(s.time_limit),
        "keep_running": run.keep_running,
        "nearest": s.nearest,
        "gamma": _number(run.gamma) if run.gamma is not None else None,
        "robot_radius": s.robot_radius,
        "on": s.on,
    }
    if s.on == "map":
        summary["occupied_above"] = s.occupied_above
        summary["unknown"] = s.unknown
        if run.unknown_length is not None:
            summary["unknown_length"] = run.unknown_length
    if run.map_file is not None:
        summary["map"] = run.map_file
        summary["frame"] = run.frame
    return summary


def summary_json(summary: dict[str, Any]) -> str:
    """Strict JSON (no NaN), one top-level key a line so that the file reads well and diffs well."""
    lines = [f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)}" for k, v in summary.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def plan_title(run: PlanningRun) -> str:
    r, s = run.result, run.spec
    name = PLANNER_TITLES[s.planner]
    where = "the ground truth" if s.on == "world" else f"the mapped grid, unknown = {s.unknown}"
    if run.map_file is not None:
        where = f"{Path(run.map_file).name}, unknown = {s.unknown}"
    unit = " m" if length_unit(run) == "m" else ""
    if r.solved:
        outcome = f"path {r.path_length:.2f}{unit} long"
        if run.unknown_length is not None:
            outcome += f", {run.unknown_length:.2f}{unit} of it through unknown cells"
    else:
        outcome = "no path within the budget"
    stats = (f"{r.tree_size} vertices, {r.iterations} iterations, step {s.step:g}{unit}, "
             f"goal bias {s.goal_bias:g}, seed {s.seed}")
    if run.unknown_length is not None:  # on a map the unknown length makes the line too long: one more
        return f"{name} on {where}\n{outcome}\n{stats}"
    return f"{name} on {where}: {outcome}\n{stats}"


def write_planning_files(run: PlanningRun, out_dir: Path, stem: str = "plan", optimum: float | None = None,
                         outlines: np.ndarray | None = None,
                         progress: Callable[[str], None] | None = None) -> list[Path]:
    """Write ``{stem}.png`` (map, tree, path), ``{stem}.json`` and, for RRT*, ``{stem}_convergence.png``.

    On a mapped grid (``run.log_odds``) the picture shows the map's probabilities under the tree; on
    a metric map (a ROS map) y grows upward and the axes are in metres.

    optimum: the exact shortest length, drawn as the convergence plot's reference line (None: none).
    outlines: boxes (R, 4) drawn dashed over the map, e.g. the true obstacles when planning on a map.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    r, s = run.result, run.spec
    written = []
    path = out_dir / f"{stem}.png"
    metric = length_unit(run) == "m"
    fig = plan_figure(run.occupied, run.geometry, r.nodes, r.parents, r.path, s.start, s.goal, s.goal_radius,
                      plan_title(run), inflated=run.inflated if s.robot_radius > 0 else None, outlines=outlines,
                      log_odds=run.log_odds, y_up=metric, unit="m" if metric else "")
    save_figure(fig, path)
    written.append(path)
    if progress is not None:
        progress(f"wrote {path.name}")
    if s.planner == "rrt-star":
        path = out_dir / f"{stem}_convergence.png"
        title = f"RRT*: best path length, seed {s.seed}"
        save_figure(convergence_figure(r.improvements, r.iterations, r.elapsed_s, optimum, title, length_unit(run)),
                    path)
        written.append(path)
        if progress is not None:
            progress(f"wrote {path.name}")
    path = out_dir / f"{stem}.json"
    with atomic_write(path, "w") as f:
        f.write(summary_json(plan_summary(run)))
    written.append(path)
    if progress is not None:
        progress(f"wrote {path.name}")
    return written
