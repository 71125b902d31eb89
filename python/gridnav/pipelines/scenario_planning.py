"""Planning the scenario's query as ``gridnav plan`` and ``gridnav run`` do: the run and, on the
ground truth for a point robot, the exact any-angle optimum it is measured against."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gridnav.config import Scenario, planner_info
from gridnav.pipelines.planning import PlanningRun, run_planning, shortest_path
from gridnav.sources.world import build_world


@dataclass(frozen=True)
class ScenarioPlanning:
    """run:     the PlanningRun of the scenario's query.
    optimum: the exact shortest length for a point robot on the ground truth (inf without a path);
             None on the mapped grid or with a robot radius, where it is not the path's reference.
    gap:     how much longer the path is than the optimum, as a fraction (0.02: 2 % longer), for the
             anytime planners (which converge to it) when they found a path; None otherwise."""

    run: PlanningRun
    optimum: float | None
    gap: float | None


def run_scenario_planning(scenario: Scenario, log_odds: np.ndarray | None = None) -> ScenarioPlanning:
    """Plan ``scenario``'s query (on the mapped grid ``log_odds`` when the query is planned on the map,
    see ``run_planning``), with the optimum and the gap when they apply."""
    spec = scenario.planning
    run = run_planning(scenario, spec, log_odds)
    optimum = gap = None
    if spec.on == "world" and spec.robot_radius == 0 and scenario.robot is None:
        optimum, _ = shortest_path(build_world(scenario.world), spec.start, spec.goal)
        if planner_info(spec.planner).anytime and run.result.solved:
            gap = run.result.path_length / optimum - 1
    return ScenarioPlanning(run, optimum, gap)


__all__ = ["ScenarioPlanning", "run_scenario_planning"]
