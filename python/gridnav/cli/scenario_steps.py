"""The two steps of a scenario as the commands run them, with what they print and the files they
write: mapping (``gridnav map``, ``gridnav run``) and planning (``gridnav plan``, ``gridnav run``)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from gridnav.cli.common import say
from gridnav.config import PLANNER_TITLES, PlannerSettings, Scenario, planner_info
from gridnav.io.mapping_files import write_mapping_files
from gridnav.io.planning_files import length_unit, write_planning_files
from gridnav.pipelines.mapping import MappingRun, run_mapping
from gridnav.pipelines.planning import PlanningRun
from gridnav.pipelines.scenario_planning import run_scenario_planning


def map_scenario(scenario: Scenario, out: Path) -> MappingRun:
    """Map the scenario's scans and write the pictures and map.npz (see write_mapping_files)."""
    t0 = time.perf_counter()
    total = len(scenario.mapping.all_poses())
    result = run_mapping(scenario, progress=lambda done, n: say(f"map: scan {done}/{n} inserted"))
    say(f"map: {total} scans in {time.perf_counter() - t0:.2f} s ({scenario.mapping.mode})")
    write_mapping_files(result, out, progress=lambda m: say(f"map: {m}"))
    return result


def report_planning(name: str, run: PlanningRun) -> None:
    """The lines that say how a planning run ended: its path, its tree and its budget."""
    r, s = run.result, run.spec
    info = planner_info(s.planner)
    unit = " m" if length_unit(run) == "m" else ""
    if not r.solved and r.stop_reason == "search_complete":
        say(f"plan: {name}: no path exists (the search is complete, {r.elapsed_s:.3f} s)")
        return
    if not r.solved:
        say(f"plan: {name} found no path: {r.iterations} iterations in {r.elapsed_s:.2f} s ({r.stop_reason})")
        return
    unknown = "" if run.unknown_length is None else f", {run.unknown_length:.2f}{unit} through unknown cells"
    if r.poses is not None:
        work = (f"{r.iterations} expansions" if info.kind == "lattice-search"
                else f"{r.iterations} iterations, {r.tree.size} vertices")
        say(f"plan: {name} solved: path cost {r.path_length:.2f}{unit}, {r.poses.travelled:.2f}{unit} driven, "
            f"{r.poses.direction_changes} changes of direction{unknown}, {work} in {r.elapsed_s:.3f} s")
        if r.shortcut is not None:
            say(f"plan: the shortcut: {r.shortcut.length_before:.2f}{unit} -> {r.path_length:.2f}{unit} in "
                f"{1000 * r.shortcut.time_s:.2f} ms")
        return
    if not info.samples:
        say(f"plan: {name} solved: path {r.path_length:.2f}{unit} long{unknown}, {len(r.path) - 2} corners, "
            f"in {r.elapsed_s:.3f} s")
    else:
        vertices = (f"{r.tree.size} + {r.goal_tree.size} vertices" if info.two_trees else f"{r.tree.size} vertices")
        say(f"plan: {name} solved: path {r.path_length:.2f}{unit} long{unknown}, {vertices}, "
            f"{r.iterations} iterations in {r.elapsed_s:.2f} s (first solution after {r.first_solution_iteration} "
            f"iterations, {r.time_to_first_solution_s:.3f} s)")
    if r.shortcut is not None:
        say(f"plan: the shortcut: {r.shortcut.length_before:.2f}{unit} -> {r.path_length:.2f}{unit} in "
            f"{1000 * r.shortcut.time_s:.2f} ms")


def budget_text(spec: PlannerSettings) -> str:
    """'up to 50000 iterations / 10 s', or 'for 1 s' without an iteration budget."""
    if spec.max_iterations is None:
        return f"for {spec.time_limit:g} s"
    return f"up to {spec.max_iterations} iterations / {spec.time_limit:g} s"


def plan_scenario(scenario: Scenario, out: Path, stem: str, log_odds: np.ndarray | None = None) -> PlanningRun:
    """Plan the scenario's query and write {stem}.png / .json (and {stem}_convergence.png for RRT* and
    Informed RRT*)."""
    spec = scenario.planning
    name = PLANNER_TITLES[spec.planner]
    where = "the ground truth" if spec.on == "world" else f"the mapped grid (unknown cells {spec.unknown})"
    say(f"plan: {name} on {where} from {spec.start} to {spec.goal}, seed {spec.seed}, "
        f"{budget_text(spec)}")
    planned = run_scenario_planning(scenario, log_odds)
    report_planning(name, planned.run)
    if planned.gap is not None:
        say(f"plan: {name} is {100 * planned.gap:.2f} % longer than the optimum {planned.optimum:.2f}")
    # On the mapped grid the picture shows the map's probabilities, not the ground truth.
    write_planning_files(planned.run, out, stem, optimum=planned.optimum, progress=lambda m: say(f"plan: {m}"))
    return planned.run
