"""The scenario's query planned as `gridnav plan` and `gridnav run` plan it (pipelines/scenario_planning):
the exact optimum beside the run on the ground truth, and the gap of the anytime planners to it."""

import math

import pytest

from gridnav.pipelines.scenario_planning import run_scenario_planning

START, GOAL = (70.0, 422.0), (658.0, 435.0)
# The shortest path passes the square's two lower corners (y grows downward), worked out from the
# geometry; the core's search bends 1e-6 cells off each corner (see test_planning), hence the tolerance.
OPTIMUM = math.dist(START, (249.5, 500.5)) + (500.5 - 249.5) + math.dist((500.5, 500.5), GOAL)
BENDS = 2 * 2 * 1e-6
FAST = dict(time_limit=math.inf)


def test_an_anytime_planner_on_the_world_gets_the_optimum_and_its_gap(canonical):
    scenario = canonical.with_planning(planner="rrt-star", max_iterations=3000, **FAST)
    planned = run_scenario_planning(scenario)
    r = planned.run.result
    assert r.solved and OPTIMUM <= planned.optimum <= OPTIMUM + BENDS
    assert planned.gap == pytest.approx(r.path_length / planned.optimum - 1, rel=1e-12) and planned.gap > 0


def test_a_planner_that_stops_at_its_first_path_has_the_optimum_but_no_gap(canonical):
    planned = run_scenario_planning(canonical.with_planning(seed=1, **FAST))
    assert planned.run.result.solved and OPTIMUM <= planned.optimum <= OPTIMUM + BENDS
    assert planned.gap is None


@pytest.mark.parametrize("changes", [{"robot_radius": 5.0}, {"on": "map"}])
def test_no_optimum_where_it_is_not_the_paths_reference(canonical, canonical_run, changes):
    scenario = canonical.with_planning(planner="rrt-star", max_iterations=500, **FAST, **changes)
    planned = run_scenario_planning(scenario, canonical_run.log_odds[-1] if changes.get("on") == "map" else None)
    assert planned.run.spec.planner == "rrt-star" and planned.optimum is None and planned.gap is None
