"""``gridnav plan``: plan the scenario's query; the tree-and-path picture, plan.json and, for RRT*,
the convergence plot."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from gridnav.cli.common import add_common, add_schema_options, changes, option_name, say, scenario_from
from gridnav.config import PLANNER_TITLES, PlanningConfig, Scenario
from gridnav.io.planning_files import write_planning_files
from gridnav.pipelines.planning import PlanningRun, run_planning, shortest_path
from gridnav.sources.world import build_world, check_scenario, obstacle_boxes

PLANNING_OPTIONS = tuple(PlanningConfig.model_fields)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="plan the scenario's query: plan.png (map, tree, path) and plan.json",
                       description="Plan with RRT or RRT* from the scenario's start to its goal (options "
                                   "override the scenario's [planning] table). Writes DIR/plan.png, "
                                   "DIR/plan.json and, for RRT*, DIR/plan_convergence.png. Exit code 1 when "
                                   "no path was found within the budget.")
    add_common(p)
    add_schema_options(p, PlanningConfig, PLANNING_OPTIONS)
    p.set_defaults(func=run)


def plan_scenario(scenario: Scenario, out: Path, stem: str, log_odds: np.ndarray | None = None) -> PlanningRun:
    """Plan the scenario's query and write {stem}.png / .json (and {stem}_convergence.png for RRT*)."""
    spec = scenario.planning
    name = PLANNER_TITLES[spec.planner]
    where = "the ground truth" if spec.on == "world" else f"the mapped grid (unknown cells {spec.unknown})"
    say(f"plan: {name} on {where} from {spec.start} to {spec.goal}, seed {spec.seed}, "
        f"up to {spec.max_iterations} iterations / {spec.time_limit:g} s")
    result = run_planning(scenario, spec, log_odds)
    r = result.result
    if r.solved:
        say(f"plan: {name} solved: path {r.path_length:.2f} long, {r.tree_size} vertices, {r.iterations} iterations "
            f"in {r.elapsed_s:.2f} s (first solution after {r.first_solution_iteration} iterations, "
            f"{r.time_to_first_solution_s:.3f} s)")
    else:
        say(f"plan: {name} found no path: {r.iterations} iterations in {r.elapsed_s:.2f} s ({r.stop_reason})")
    optimum = None
    outlines = None
    if spec.on == "world" and spec.robot_radius == 0:
        optimum, _ = shortest_path(build_world(scenario.world), spec.start, spec.goal)
        if spec.planner == "rrt-star" and r.solved:
            say(f"plan: {name} is {100 * (r.path_length / optimum - 1):.2f} % longer than the optimum {optimum:.2f}")
    if spec.on == "map":
        outlines = obstacle_boxes(scenario.world)
    write_planning_files(result, out, stem, optimum=optimum, outlines=outlines, progress=lambda m: say(f"plan: {m}"))
    return result


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from(args)
    planning = changes(args, PLANNING_OPTIONS)
    scenario = scenario.replaced_in("planning", "command line", option_name, **planning)
    check_scenario(scenario)
    result = plan_scenario(scenario, args.out, "plan")
    say(f"plan: files in {args.out}/")
    return 0 if result.result.solved else 1
