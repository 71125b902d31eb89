"""The files a planning run writes: the tree-and-path picture, a JSON summary and, for the anytime
planners (RRT*, Informed RRT*), the convergence plot. Every file is written atomically."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from gridnav.config import PLANNER_TITLES, planner_info
from gridnav.formats.atomic import atomic_write
from gridnav.io.mapping_files import save_figure
from gridnav.pipelines.map_planning import MapPlanningRun
from gridnav.pipelines.planning import PlanningRun
from gridnav.pipelines.pose_planning import compass_pose, core_footprint, core_motion
from gridnav.viz.plan_figures import convergence_figure, plan_figure
from gridnav.viz.pose_figures import pose_plan_figure

# The planners whose plan.json is one of the canonical outputs (`gridnav run`'s plan_rrt.json and
# plan_rrt_star.json, without the shortcut): their key set stays what it was before the set-up time was
# measured, so that a file compared with an older run of the same seed differs only in its timings.
# Every other plan reports setup_s (see reports_setup).
CANONICAL_KEY_SET_PLANNERS = ("rrt", "rrt-star")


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

    Keys that apply to some runs only, each written only then, so that the canonical outputs keep
    their keys (see CANONICAL_KEY_SET_PLANNERS):

    - ``goal_tree_size`` (RRT-Connect): the vertices of the tree grown from the goal (``tree_size``
      counts the start tree's).
    - ``setup_s``: the seconds the planner's construction took (not in ``elapsed_s``), for every
      planner but RRT and RRT*, and for any plan with the shortcut.
    - ``length_before_shortcut``, ``path_before_shortcut``, ``shortcut_time_s`` and ``shortcut``
      (true), with the shortcut: the planner's own path and its length; ``path`` and
      ``path_length`` are the shortcut's, and ``shortcut_time_s`` is included in ``elapsed_s``.
    - Planning on a mapped grid adds ``occupied_above``, ``unknown`` and ``unknown_length`` (the
      length of the path inside cells never observed); planning on a map file adds ``map`` (the
      file) and ``frame``, and on a ROS map whose origin has a yaw ``origin_yaw`` (radians): the
      grid was planned on in its own frame, and ``path``, ``start`` and ``goal`` are in the map's
      world frame all the same.

    ``gamma`` is the RRT* radius constant the run ended with (Informed RRT*: the informed set's),
    null for the planners without one."""
    r, s = run.result, run.spec
    summary: dict[str, Any] = {
        "status": r.status,
        "planner": s.planner,
        "seed": s.seed,
        "path": world_path(run).tolist(),
        "path_length": _number(r.path_length),
        "iterations": int(r.iterations),
        "tree_size": 0 if r.tree is None else int(r.tree.size),
    }
    if r.goal_tree is not None:
        summary["goal_tree_size"] = int(r.goal_tree.size)
    if s.shortcut:
        summary["length_before_shortcut"] = _number(r.shortcut.length_before if r.shortcut else r.path_length)
        summary["path_before_shortcut"] = world_path(run, before_shortcut=True).tolist()
    summary |= {
        "time_to_first_solution_s": _number(r.time_to_first_solution_s),
        "first_solution_iteration": int(r.first_solution_iteration) if r.solved else None,
        "elapsed_s": float(r.elapsed_s),
    }
    if reports_setup(run):
        summary["setup_s"] = float(r.setup_s)
    if s.shortcut:
        summary["shortcut_time_s"] = float(r.shortcut.time_s) if r.shortcut else 0.0
    summary |= {
        "stop_reason": r.stop_reason,
        "improvements": [{"iteration": int(i), "time_s": float(t), "length": float(n)} for i, t, n in _convergence(r)],
        "start": list(s.start),
        "goal": list(s.goal),
        "goal_radius": s.goal_radius,
        "step": s.step,
        "goal_bias": s.goal_bias,
        "max_iterations": s.max_iterations,
        "time_limit_s": _number(s.time_limit),
        "keep_running": run.keep_running,
        "nearest": s.nearest,
        # From the result rather than run.gamma, so that every pipeline's run reports it alike.
        "gamma": _number(r.gamma),
        "robot_radius": s.robot_radius,
        "on": s.on,
    }
    if s.shortcut:
        summary["shortcut"] = True
    if s.on == "map":
        summary["occupied_above"] = s.occupied_above
        summary["unknown"] = s.unknown
        if run.unknown_length is not None:
            summary["unknown_length"] = run.unknown_length
    if run.map_file is not None:
        summary["map"] = run.map_file
        summary["frame"] = run.frame
    if isinstance(run, MapPlanningRun) and run.pose.turned:
        summary["origin_yaw"] = run.pose.yaw
    if run.robot is not None:
        summary |= pose_summary(run)
    return summary


def pose_summary(run: PlanningRun) -> dict[str, Any]:
    """What a plan for a robot with a heading adds to plan.json: the robot as given; ``segments``, the
    path exactly (from ``start``: kind, signed length (< 0 in reverse; radians for a turn in place),
    turning radius), so that anyone can rebuild it; ``poses``, its poses sampled every ``pose_spacing``
    at most, each [x, y, yaw, direction] (yaw in radians counter-clockwise in the grid's coordinates,
    direction 1 forward, -1 reverse, 0 turning in place); ``travelled`` (the distance the reference
    point drives; ``path_length`` is the cost under the motion model) and ``direction_changes``. A
    run without a path has none of them but the robot."""
    out: dict[str, Any] = {"robot": run.robot.model_dump(exclude_none=True)}
    path = run.result.poses
    if path is None:
        return out
    start = [float(v) for v in path.start]
    out["segments"] = [{"kind": k, "length": float(n), "radius": float(r)}
                       for k, n, r in zip(path.kinds, path.lengths, path.radii)]
    out["segments_start"] = start
    out["poses"] = np.column_stack([path.poses, path.directions]).tolist()
    out["pose_spacing"] = float(path.spacing)
    out["travelled"] = float(path.travelled)
    out["direction_changes"] = int(path.direction_changes)
    return out


def _convergence(r) -> np.ndarray:
    """The run's (iteration, time_s, length) rows: its convergence, or for an exact search its one
    solution at iteration 0."""
    if r.convergence is not None:
        return r.convergence
    return np.array([[0.0, r.time_to_first_solution_s, r.path_length]]) if r.solved else np.zeros((0, 3))


def world_path(run: PlanningRun, before_shortcut: bool = False) -> np.ndarray:
    """The run's path (or, with the shortcut, its path before it) in the frame of its query: a map
    file's world frame (see MapPlanningRun), else the grid's, which is then the same."""
    if isinstance(run, MapPlanningRun):
        return run.path_before_shortcut if before_shortcut else run.path
    r = run.result
    return r.shortcut.path_before if before_shortcut and r.shortcut is not None else r.path


def reports_setup(run: PlanningRun) -> bool:
    """Whether plan.json has ``setup_s``: not for the canonical outputs' planners without the shortcut
    (CANONICAL_KEY_SET_PLANNERS), for every other plan."""
    return run.spec.planner not in CANONICAL_KEY_SET_PLANNERS or run.spec.shortcut


def summary_json(summary: dict[str, Any]) -> str:
    """Strict JSON (no NaN), one top-level key a line so that the file reads well and diffs well."""
    lines = [f" {json.dumps(k)}: {json.dumps(v, allow_nan=False)}" for k, v in summary.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def plan_title(run: PlanningRun) -> str:
    """Two lines (three on a map, where the unknown length needs its own): the planner and the grid,
    the outcome, then what the planner did, in the terms it has (two trees for RRT-Connect, corners
    and no tree for the exact optimum)."""
    r, s = run.result, run.spec
    info = planner_info(s.planner)
    name = PLANNER_TITLES[s.planner]
    name = name[:1].upper() + name[1:]  # it begins the title: "Any-angle optimum"
    where = "the ground truth" if s.on == "world" else f"the mapped grid, unknown = {s.unknown}"
    if run.map_file is not None:
        where = f"{Path(run.map_file).name}, unknown = {s.unknown}"
    unit = " m" if length_unit(run) == "m" else ""
    if r.solved:
        outcome = f"path {r.path_length:.2f}{unit} long"
        if s.shortcut:
            outcome += f" after the shortcut ({r.shortcut.length_before:.2f}{unit} before)"
        if run.unknown_length is not None:
            outcome += f", {run.unknown_length:.2f}{unit} of it through unknown cells"
    else:
        outcome = "no path" if r.stop_reason == "search_complete" else "no path within the budget"
    if run.robot is not None:
        robot = run.robot
        turning = f", turning radius {robot.turning_radius:g}{unit}" if robot.turning_radius is not None else ""
        work = (f"{r.iterations} expansions" if info.kind == "lattice-search"
                else f"{r.tree.size} vertices, {r.iterations} iterations, step {s.step:g}{unit}, seed {s.seed}")
        stats = f"{robot.motion}{turning}, footprint {robot.footprint}; {work}"
    elif not info.samples:
        bends = f"{len(r.path) - 2} corners" if r.solved else "no corners"
        stats = f"the exact shortest path for a point robot: {bends}, no tree"
    elif info.two_trees:  # no goal bias: the goal tree grows towards the start tree instead
        stats = (f"{r.tree.size} + {r.goal_tree.size} vertices (start + goal tree), {r.iterations} iterations, "
                 f"step {s.step:g}{unit}, seed {s.seed}")
    else:
        stats = (f"{r.tree.size} vertices, {r.iterations} iterations, step {s.step:g}{unit}, "
                 f"goal bias {s.goal_bias:g}, seed {s.seed}")
    if run.unknown_length is not None or s.shortcut:  # too long for one line with the planner's name
        return f"{name} on {where}\n{outcome}\n{stats}"
    return f"{name} on {where}: {outcome}\n{stats}"


def run_figure(run: PlanningRun, outlines: np.ndarray | None = None) -> Figure:
    """The picture of a run (a matplotlib Figure): the map, the tree or RRT-Connect's two trees, the
    path (with the shortcut, the planner's own path dashed under it; for the exact optimum, the
    corners it bends at), start, goal and, for the planners that use one, the goal radius."""
    r, s = run.result, run.spec
    info = planner_info(s.planner)
    metric = length_unit(run) == "m"
    if run.robot is not None:
        return pose_run_figure(run, metric)
    no_tree = np.zeros((0, 2)), np.zeros(0, dtype=np.int64)
    nodes, parents = no_tree if r.tree is None else (r.tree.nodes[:, :2], r.tree.parents)
    # The picture is the grid as it is stored, in its own frame: so are the tree and the path; the
    # query is brought there from a turned map's world frame.
    turned = isinstance(run, MapPlanningRun) and run.pose.turned
    start, goal = (run.in_grid(s.start[:2]), run.in_grid(s.goal[:2])) if turned else (s.start[:2], s.goal[:2])
    fig = plan_figure(
        run.occupied, run.geometry, nodes, parents, r.path, start, goal,
        s.goal_radius if info.uses("goal_radius") else 0.0, plan_title(run),
        inflated=run.inflated if s.robot_radius > 0 else None, outlines=outlines, log_odds=run.log_odds,
        y_up=metric, unit="m" if metric else "",
        goal_nodes=None if r.goal_tree is None else r.goal_tree.nodes[:, :2],
        goal_parents=None if r.goal_tree is None else r.goal_tree.parents,
        path_before_shortcut=None if r.shortcut is None else r.shortcut.path_before,
        corners=not info.samples and r.poses is None,
        path_name="exact shortest path" if not info.samples and not s.shortcut else "path")
    if turned:
        ax = fig.axes[0]
        ax.set_xlabel(f"x along the grid (m): the map frame turned {run.pose.yaw:g} rad about the corner "
                      f"({run.pose.x:g}, {run.pose.y:g})")
        ax.set_ylabel("y along the grid (m)")
    return fig


def core_query(run: PlanningRun) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """A pose run's start and goal as the core planned them: yaw in radians in the grid's frame (the
    canonical scene's compass headings converted; a turned map's world poses carried into its grid)."""
    s = run.spec
    if run.frame == "image":
        return compass_pose(s.start), compass_pose(s.goal)
    if isinstance(run, MapPlanningRun) and run.pose.turned:
        return tuple((*run.in_grid(p[:2]), p[2] - run.pose.yaw) for p in (s.start, s.goal))
    return tuple(s.start), tuple(s.goal)


def pose_run_figure(run: PlanningRun, metric: bool) -> Figure:
    """The picture of a plan for a robot with a heading (viz/pose_figures.py)."""
    start, goal = core_query(run)
    return pose_plan_figure(run.occupied, run.geometry, run.result, core_footprint(run.robot), core_motion(run.robot),
                            start, goal, plan_title(run), y_up=metric, unit="m" if metric else "",
                            log_odds=run.log_odds)


def write_planning_files(run: PlanningRun, out_dir: Path, stem: str = "plan", optimum: float | None = None,
                         outlines: np.ndarray | None = None,
                         progress: Callable[[str], None] | None = None) -> list[Path]:
    """Write ``{stem}.png`` (see run_figure), ``{stem}.json`` (see plan_summary) and, for the anytime
    planners (RRT*, Informed RRT*), ``{stem}_convergence.png``.

    On a mapped grid (``run.log_odds``) the picture shows the map's probabilities under the tree; on
    a metric map (a ROS map) y grows upward and the axes are in metres.

    optimum: the exact shortest length, drawn as the convergence plot's reference line (None: none).
    outlines: boxes (R, 4) drawn dashed over the map, e.g. the true obstacles when planning on a map.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    r, s = run.result, run.spec
    written = []
    path = out_dir / f"{stem}.png"
    save_figure(run_figure(run, outlines), path)
    written.append(path)
    if progress is not None:
        progress(f"wrote {path.name}")
    if planner_info(s.planner).anytime:
        path = out_dir / f"{stem}_convergence.png"
        title = f"{PLANNER_TITLES[s.planner]}: best path length, seed {s.seed}"
        save_figure(convergence_figure(r.convergence, r.iterations, r.elapsed_s, optimum, title, length_unit(run)),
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
