"""`gridnav plan`, the planning part of `gridnav run`, and the [planning] table of scenario files."""

import json
import math
import re
from importlib import resources

import numpy as np
import pytest

import gridnav
from gridnav.cli import main
from gridnav.config import PLANNERS as ALL_PLANNERS
from gridnav.config import POINT_PLANNERS as PLANNERS
from independent_geometry import path_is_collision_free

PNG = b"\x89PNG\r\n\x1a\n"
KEYS = {"status", "planner", "seed", "path", "path_length", "iterations", "tree_size", "time_to_first_solution_s"}
# The keys of the canonical outputs, plan_rrt.json and plan_rrt_star.json, in order, as `gridnav run`
# wrote them before RRT-Connect, Informed RRT*, the any-angle planner, the shortcut and the set-up time.
CANONICAL_KEYS = ["status", "planner", "seed", "path", "path_length", "iterations", "tree_size",
                  "time_to_first_solution_s", "first_solution_iteration", "elapsed_s", "stop_reason", "improvements",
                  "start", "goal", "goal_radius", "step", "goal_bias", "max_iterations", "time_limit_s",
                  "keep_running", "nearest", "gamma", "robot_radius", "on"]
SHORTCUT_KEYS = {"length_before_shortcut", "path_before_shortcut", "shortcut_time_s", "shortcut"}
ANYTIME = ("rrt-star", "informed-rrt-star")


def canonical_text() -> str:
    return resources.files("gridnav").joinpath("data", "canonical.toml").read_text()


def scenario_file(tmp_path, old: str, new: str, name: str = "s.toml"):
    text = canonical_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new))
    return path


def strict_json(text: str):
    """JSON as the standard has it: NaN and Infinity are refused."""
    def refuse(name):
        raise ValueError(f"not JSON: {name}")

    return json.loads(text, parse_constant=refuse)


def read_plan(out, stem="plan"):
    assert (out / f"{stem}.png").read_bytes()[:8] == PNG
    assert not list(out.glob(".*.tmp"))
    return strict_json((out / f"{stem}.json").read_text())


def check_doc_path(doc, cells, key="path"):
    """A path of plan.json from the start to exactly the goal, free by the independent check, and its
    length recomputed."""
    path = np.array(doc[key])
    assert path.shape[1] == 2 and tuple(path[0]) == tuple(doc["start"]) and tuple(path[-1]) == tuple(doc["goal"])
    assert path_is_collision_free(path, cells, (0.5, 0.5), 1.0)
    return float(np.hypot(*np.diff(path, axis=0).T).sum())


def test_canonical_planning_table(canonical):
    p = canonical.planning
    assert (p.start, p.goal, p.goal_radius, p.planner, p.on) == ((70.0, 422.0), (658.0, 435.0), 10.0, "rrt", "world")
    assert p.keep_running is None and p.robot_radius == 0.0 and p.unknown == "free"


def test_plan_writes_picture_and_json(tmp_path, canonical):
    out = tmp_path / "plan"
    assert main(["plan", "--out", str(out), "--seed", "7"]) == 0
    doc = read_plan(out)
    assert KEYS <= set(doc)
    assert doc["status"] == "solved" and doc["planner"] == "rrt" and doc["seed"] == 7
    path = np.array(doc["path"])
    assert path.shape[1] == 2 and tuple(path[0]) == (70, 422) and tuple(path[-1]) == (658, 435)
    assert path_is_collision_free(path, gridnav.build_world(canonical.world).cells, (0.5, 0.5), 1.0)
    assert doc["path_length"] == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-12)
    assert doc["path_length"] >= math.dist((70, 422), (658, 435))
    assert doc["tree_size"] >= 2 and doc["iterations"] >= 1 and doc["time_to_first_solution_s"] >= 0
    assert not (out / "plan_convergence.png").exists()
    # The same seed again: the same path, bit for bit (JSON keeps doubles exactly).
    again = tmp_path / "again"
    assert main(["plan", "--out", str(again), "--seed", "7"]) == 0
    assert read_plan(again)["path"] == doc["path"]


def test_plan_rrt_star_with_options(tmp_path):
    out = tmp_path / "star"
    args = ["plan", "--out", str(out), "--planner", "rrt-star", "--max-iterations", "3000", "--seed", "3",
            "--step", "30", "--goal-radius", "15", "--goal-bias", "0.1", "--time-limit", "60", "--nearest", "linear"]
    assert main(args) == 0
    doc = read_plan(out)
    assert (out / "plan_convergence.png").read_bytes()[:8] == PNG
    settings = (doc["planner"], doc["iterations"], doc["step"], doc["goal_radius"], doc["goal_bias"])
    assert settings == ("rrt-star", 3000, 30, 15, 0.1)
    assert doc["keep_running"] is True and doc["nearest"] == "linear" and doc["gamma"] > 0
    lengths = [i["length"] for i in doc["improvements"]]
    assert lengths == sorted(lengths, reverse=True) and lengths[-1] == pytest.approx(doc["path_length"])


def test_plan_robot_radius_and_map(tmp_path):
    out = tmp_path / "wide"
    assert main(["plan", "--out", str(out), "--robot-radius", "4", "--seed", "2"]) == 0
    assert read_plan(out)["robot_radius"] == 4
    out = tmp_path / "map"
    assert main(["plan", "--out", str(out), "--on", "map", "--seed", "2"]) == 0
    doc = read_plan(out)
    assert doc["on"] == "map" and doc["unknown"] == "free" and doc["status"] == "solved"


def test_enclosed_goal_exits_1_with_no_path(tmp_path):
    boxes = ((640, 420, 680, 420), (640, 450, 680, 450), (640, 420, 640, 450), (680, 420, 680, 450))
    walls = "".join(f"\n[[world.obstacles]]\nx_min = {a}\ny_min = {b}\nx_max = {c}\ny_max = {d}\n"
                    for a, b, c, d in boxes)
    scenario = scenario_file(tmp_path, "\n[sensor]", walls + "\n[sensor]")
    out = tmp_path / "enclosed"
    assert main(["plan", "--scenario", str(scenario), "--out", str(out), "--max-iterations", "1000"]) == 1
    doc = read_plan(out)
    assert doc["status"] == "no_path" and doc["path"] == [] and doc["path_length"] is None
    assert doc["iterations"] == 1000 and doc["time_to_first_solution_s"] is None


@pytest.mark.parametrize("args, message", [
    (["--step", "0"], "--step must be > 0, got 0"),
    (["--goal-bias", "2"], "--goal-bias must be <= 1, got 2"),
    (["--goal-radius", "-1"], "--goal-radius must be >= 0"),
    (["--max-iterations", "0"], "--max-iterations must be >= 1, got 0"),
    (["--time-limit", "0"], "--time-limit must be > 0"),
    (["--robot-radius", "-2"], "--robot-radius must be >= 0"),
    (["--seed", "-4"], "--seed must be >= 0, got -4"),
    (["--start", "300,300"], "start .*occupied"),
    (["--goal", "5000,1"], "goal .*outside"),
    (["--start", "nan,3"], "--start must be a finite number, got nan"),
    (["--start", "1,2,3"], "X,Y"),
    (["--robot-radius", "170"], "goal .*robot_radius"),
    (["--on", "map", "--unknown", "occupied"], "unknown cells occupied"),
])
def test_bad_plan_arguments_exit_2(tmp_path, capsys, args, message):
    out = tmp_path / "out"
    assert main(["plan", "--out", str(out), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    errors = [line for line in err if line.startswith("gridnav plan: error:")]
    assert len(errors) == 1 and errors[0] == err[-1]
    assert re.search(message, errors[0]), errors[0]
    assert not out.exists()


@pytest.mark.parametrize("old, new, message", [
    ("step = 25.0", "step = 0", r"planning\.step"),
    ('planner = "rrt" ', 'planner = "prm" ', r"planning\.planner"),
    ("start = [70, 422]", "start = [300, 300]", r"planning\.start.*occupied"),
    ("start = [70, 422]", "start = [70]",
     r"planning\.start: must be \[x, y\] or, with a \[robot\], a pose \[x, y, heading\], got \[70\.0\]"),
    ("start = [70, 422]", "start = [70, 422, 90]", r"planning\.start \[70\.0, 422\.0, 90\.0\] has a heading, but the scenario has no \[robot\]"),
    ("seed = 1", "seed = 1.5", r"planning\.seed"),
    ("seed = 1", "seed = 1\ncolour = 3", r"planning\.colour is not a known key"),
    ('unknown = "free"', 'unknown = "maybe"', r"planning\.unknown"),
])
def test_bad_planning_tables(tmp_path, old, new, message):
    with pytest.raises(ValueError, match=message):
        gridnav.check_scenario(gridnav.load_scenario(scenario_file(tmp_path, old, new)))


def test_scenario_without_planning(tmp_path, capsys):
    text = canonical_text()
    path = tmp_path / "noplan.toml"
    path.write_text(text[: text.index("[planning]")])
    assert gridnav.load_scenario(path).planning is None
    assert main(["plan", "--scenario", str(path), "--out", str(tmp_path / "o")]) == 2
    assert "no [planning] table" in capsys.readouterr().err


@pytest.mark.parametrize("planner", PLANNERS)
def test_every_planner_through_the_cli(tmp_path, canonical, planner):
    out = tmp_path / planner
    assert main(["plan", "--out", str(out), "--planner", planner, "--max-iterations", "2000", "--seed", "2"]) == 0
    doc = read_plan(out)
    assert KEYS <= set(doc) and doc["planner"] == planner and doc["status"] == "solved"
    length = check_doc_path(doc, gridnav.build_world(canonical.world).cells)
    assert doc["path_length"] == pytest.approx(length, rel=1e-12) and doc["path_length"] >= 617.49
    assert (out / "plan_convergence.png").exists() == (planner in ANYTIME)
    # The set-up time is new for every planner but the canonical outputs' two (see plan_summary).
    assert ("setup_s" in doc) == (planner not in ("rrt", "rrt-star"))
    assert doc.get("setup_s", 1) > 0 and not SHORTCUT_KEYS & set(doc)
    assert ("goal_tree_size" in doc) == (planner == "rrt-connect")
    assert (doc["gamma"] is not None) == (planner in ANYTIME)
    if planner == "rrt-connect":
        assert doc["goal_tree_size"] >= 2 and doc["stop_reason"] == "first_solution"
    if planner == "any-angle":
        assert doc["tree_size"] == 0 and doc["iterations"] == 0 and doc["stop_reason"] == "search_complete"
        assert doc["path_length"] == pytest.approx(gridnav.shortest_path(
            gridnav.build_world(canonical.world), (70, 422), (658, 435))[0], rel=1e-15)


def test_informed_rrt_star_reports_the_informed_sets_gamma(tmp_path):
    docs = {}
    for planner in ANYTIME:
        out = tmp_path / planner
        assert main(["plan", "--out", str(out), "--planner", planner, "--max-iterations", "4000"]) == 0
        docs[planner] = read_plan(out)
    # The same free area, so the same gamma to begin with; the informed set is smaller.
    assert 0 < docs["informed-rrt-star"]["gamma"] < docs["rrt-star"]["gamma"]


def test_plan_lists_every_planner_and_the_shortcut(capsys):
    assert main(["plan", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "{" + ",".join(ALL_PLANNERS) + "}" in text and "--shortcut, --no-shortcut" in text
    assert main(["plan", "--out", "never", "--planner", "prm"]) == 2
    assert "invalid choice: 'prm'" in capsys.readouterr().err


@pytest.mark.parametrize("planner", ["rrt", "rrt-connect"])
def test_plan_with_the_shortcut(tmp_path, canonical, planner):
    out = tmp_path / "cut"
    args = ["plan", "--out", str(out), "--planner", planner, "--seed", "3"]
    assert main([*args, "--shortcut"]) == 0
    doc = read_plan(out)
    cells = gridnav.build_world(canonical.world).cells
    assert SHORTCUT_KEYS | {"setup_s"} <= set(doc) and doc["shortcut"] is True
    after, before = check_doc_path(doc, cells), check_doc_path(doc, cells, "path_before_shortcut")
    assert doc["path_length"] == pytest.approx(after, rel=1e-12)
    assert doc["length_before_shortcut"] == pytest.approx(before, rel=1e-12)
    assert doc["path_length"] <= doc["length_before_shortcut"]
    assert 0 < doc["shortcut_time_s"] <= doc["elapsed_s"] and doc["setup_s"] > 0
    # The path before the shortcut is the planner's own: the same as without the shortcut.
    plain = tmp_path / "plain"
    assert main([*args, "--no-shortcut", "--out", str(plain)]) == 0
    plain_doc = read_plan(plain)
    assert plain_doc["path"] == doc["path_before_shortcut"] and not SHORTCUT_KEYS & set(plain_doc)


def test_plan_any_angle_has_no_tree(tmp_path, capsys):
    out = tmp_path / "exact"
    assert main(["plan", "--out", str(out), "--planner", "any-angle"]) == 0
    doc = read_plan(out)
    assert doc["tree_size"] == 0 and len(doc["path"]) == 4 and doc["path_length"] == pytest.approx(617.49, abs=5e-3)
    assert not (out / "plan_convergence.png").exists()
    assert "2 corners" in capsys.readouterr().err


def test_run_maps_then_plans_with_four_planners(tmp_path, capsys):
    scenario = scenario_file(tmp_path, "max_iterations = 50000", "max_iterations = 3000")
    out = tmp_path / "run"
    assert main(["run", "--scenario", str(scenario), "--out", str(out)]) == 0
    for name in ("map_step_10.png", "plan_rrt.png", "plan_rrt_star.png", "plan_rrt_star_convergence.png",
                 "plan_rrt_connect.png", "plan_informed_rrt_star.png", "plan_informed_rrt_star_convergence.png"):
        assert (out / name).read_bytes()[:8] == PNG, name
    docs = {p: strict_json((out / f"plan_{p.replace('-', '_')}.json").read_text())
            for p in ("rrt", "rrt-star", "rrt-connect", "informed-rrt-star")}
    assert all(doc["planner"] == p and doc["status"] == "solved" for p, doc in docs.items())
    # The canonical outputs keep their keys, in their order; the new planners add what applies to them.
    assert list(docs["rrt"]) == list(docs["rrt-star"]) == CANONICAL_KEYS
    assert set(docs["rrt-connect"]) == set(CANONICAL_KEYS) | {"goal_tree_size", "setup_s"}
    assert set(docs["informed-rrt-star"]) == set(CANONICAL_KEYS) | {"setup_s"}
    # And their values: RRT's seed-1 path as the planner always grew it (see test_planners).
    assert docs["rrt"]["path_length"] == pytest.approx(936.6628306490289, rel=1e-13)
    assert (docs["rrt"]["tree_size"], docs["rrt"]["iterations"]) == (306, 340)
    assert docs["rrt-star"]["iterations"] == docs["informed-rrt-star"]["iterations"] == 3000
    err = capsys.readouterr().err
    for name in ("RRT", "RRT*", "RRT-Connect", "Informed RRT*"):
        assert f"plan: {name} solved" in err
    assert "wrote plan_rrt_star.png" in err and "longer than the optimum 617.49" in err
