"""The planner registry as the Python package sees it: every planner name, trait, option and default
comes from the core's one table, and no module outside the registry compares a planner's name."""

from __future__ import annotations

import ast
import json
import math
from pathlib import Path

import pytest

import gridnav
from gridnav import _core
from gridnav.cli import main
from gridnav.config import PLANNER_TITLES, PLANNERS, SAMPLING_PLANNERS, PlannerSettings, planner_info
from gridnav.config.planners import PLANNER_DEFAULTS, REGISTRY

from test_plan_cli import scenario_file

START = (70.0, 422.0)
GOAL = (658.0, 435.0)
PACKAGE = Path(gridnav.__file__).parent


def test_the_names_titles_and_kinds_are_the_cores():
    table = _core.planner_registry()
    assert PLANNERS == tuple(entry["name"] for entry in table) == _core.PLANNERS
    assert dict(PLANNER_TITLES) == {entry["name"]: entry["title"] for entry in table}
    assert {p.kind for p in REGISTRY.values()} == {"single-tree", "two-trees", "exact-search", "lattice-search"}
    assert SAMPLING_PLANNERS == tuple(p for p in PLANNERS if planner_info(p).kind in ("single-tree", "two-trees"))
    assert {p for p in PLANNERS if not planner_info(p).point} == {"hybrid-a-star"}
    assert {p for p in PLANNERS if not planner_info(p).poses} == {"any-angle"}
    for entry in table:
        info = planner_info(entry["name"])
        assert set(info.options) <= set(PlannerSettings.model_fields) - {"planner"}
        assert info.summary and info.title
        for alias in info.aliases:  # the core's parser takes them
            world = gridnav.OccupancyGrid(gridnav.GridGeometry(20, 20, 1.0, (0.0, 0.0)))
            planner = (gridnav.Planner(world, planner=alias) if info.point else
                       gridnav.PosePlanner(world, gridnav.Robot(footprint=[1.0], motion="point-turn"), planner=alias))
            assert planner.planner == info.name


def test_one_set_of_defaults_from_the_core():
    defaults = _core.planner_defaults()
    assert set(defaults) == set(PlannerSettings.model_fields)
    settings = PlannerSettings()
    for name, value in defaults.items():
        assert getattr(settings, name) == value == PLANNER_DEFAULTS[name], name
    # The values the C++ core and the old Python schema disagreed on (20,000 vs 50,000; 5 s vs 10 s).
    assert (settings.max_iterations, settings.time_limit, settings.seed) == (50_000, 10.0, 1)


def test_each_planner_resolves_keep_running_from_its_registry_entry(canonical):
    world = gridnav.planning_grid(canonical, canonical.planning)
    car = gridnav.Robot(footprint=[20.0, 10.0], turning_radius=30.0)
    for name, info in REGISTRY.items():
        if info.point:
            assert gridnav.Planner(world, planner=name).keep_running == info.anytime
        if info.poses:
            assert gridnav.PosePlanner(world, car, planner=name).keep_running == info.anytime


def test_the_cli_choices_and_help_come_from_the_registry(capsys):
    assert main(["plan", "--help"]) == 0
    text = capsys.readouterr().out
    assert "{" + ",".join(PLANNERS) + "}" in text
    assert f"(schema default: {PLANNER_DEFAULTS['max_iterations']})" in text


def _planner_name_comparisons(tree: ast.AST) -> list[str]:
    """The comparisons with a planner's name as a literal: ``x == "rrt-connect"``,
    ``p in ("rrt", "rrt-star")``."""
    found = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Compare):
            continue
        for operand in [node.left, *node.comparators]:
            literals = operand.elts if isinstance(operand, (ast.Tuple, ast.List, ast.Set)) else [operand]
            found += [lit.value for lit in literals if isinstance(lit, ast.Constant) and lit.value in PLANNERS]
    return found


def test_no_module_compares_a_planner_name():
    offenders = {}
    for source in PACKAGE.rglob("*.py"):
        names = _planner_name_comparisons(ast.parse(source.read_text()))
        if names:
            offenders[str(source.relative_to(PACKAGE))] = names
    assert offenders == {}
    # The check finds what it looks for.
    assert _planner_name_comparisons(ast.parse('planner == "rrt-connect" or p in ("rrt", "x")')) == ["rrt-connect", "rrt"]


def test_a_time_limit_alone_means_no_iteration_budget():
    assert PlannerSettings(time_limit=1.0).max_iterations is None
    assert PlannerSettings(time_limit=1.0, max_iterations=7).max_iterations == 7
    assert PlannerSettings(time_limit=math.inf).max_iterations == 50_000  # the only budget left
    assert PlannerSettings().replaced("test", time_limit=2.0).max_iterations is None
    assert PlannerSettings(max_iterations=9).replaced("test", seed=3).max_iterations == 9


def test_a_time_limit_alone_runs_until_the_time_is_up(tmp_path):
    """An enclosed goal: only the clock can end the run, which used to stop at 50,000 samples."""
    boxes = ((640, 420, 680, 420), (640, 450, 680, 450), (640, 420, 640, 450), (680, 420, 680, 450))
    walls = "".join(f"\n[[world.obstacles]]\nx_min = {a}\ny_min = {b}\nx_max = {c}\ny_max = {d}\n"
                    for a, b, c, d in boxes)
    scenario = scenario_file(tmp_path, "\n[sensor]", walls + "\n[sensor]")
    out = tmp_path / "enclosed"
    # The canonical scenario file sets max_iterations = 50000; the command line's time limit alone wins.
    assert main(["plan", "--scenario", str(scenario), "--out", str(out), "--planner", "rrt-connect",
                 "--time-limit", "1.5"]) == 1
    doc = json.loads((out / "plan.json").read_text())
    assert doc["stop_reason"] == "time_limit" and doc["max_iterations"] is None
    assert doc["elapsed_s"] >= 1.5
    with pytest.raises(ValueError, match="needs a finite time_limit"):
        gridnav.Planner(gridnav.planning_grid(gridnav.load_scenario(), gridnav.load_scenario().planning),
                           max_iterations=None, time_limit=math.inf)


def test_the_old_name_rrtplanner_plans_the_same_and_warns_that_it_is_deprecated():
    world = gridnav.build_world(gridnav.load_scenario().world)
    with pytest.warns(DeprecationWarning, match=r"gridnav\.RrtPlanner is now gridnav\.Planner"):
        old = gridnav.RrtPlanner(world, planner="rrt", seed=3)
    assert isinstance(old, gridnav.Planner)
    before, now = old.plan(START, GOAL), gridnav.Planner(world, planner="rrt", seed=3).plan(START, GOAL)
    assert before.solved and before.path.tobytes() == now.path.tobytes()
