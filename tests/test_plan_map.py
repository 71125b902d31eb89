"""Planning on map files: `gridnav plan --map` on the Willow Garage map in metres, the same from
Python, what a path assumes (its length through unknown cells), the unknown-cell policy, the
picture of a mapped grid, and the canonical plan.json left as it was."""

import json
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import gridnav
from gridnav.cli import main
from gridnav.pipelines.map_planning import scaled_distances
from gridnav.pipelines.unknown_length import unknown_length
from gridnav.viz.plan_figures import plan_figure
from independent_geometry import path_is_collision_free

WILLOW = Path(__file__).resolve().parent.parent / "data" / "ros_maps" / "willow_garage" / "willow-2010-02-18-0.10.yaml"
START, GOAL = (41.8, 39.8), (30.0, 8.8)  # the open lab of the upper right, the long room at the bottom
PNG = b"\x89PNG\r\n\x1a\n"
# plan.json's keys when planning on the world, in order: the canonical outputs' (no map keys).
WORLD_KEYS = ["status", "planner", "seed", "path", "path_length", "iterations", "tree_size",
              "time_to_first_solution_s", "first_solution_iteration", "elapsed_s", "stop_reason", "improvements",
              "start", "goal", "goal_radius", "step", "goal_bias", "max_iterations", "time_limit_s", "keep_running",
              "nearest", "gamma", "robot_radius", "on"]


def test_plan_on_willow_garage_in_metres(tmp_path):
    out = tmp_path / "willow"
    args = ["plan", "--map", str(WILLOW), "--start", "41.8,39.8", "--goal", "30.0,8.8", "--robot-radius", "0.2",
            "--out", str(out)]
    assert main(args) == 0
    assert (out / "plan.png").read_bytes()[:8] == PNG
    doc = json.loads((out / "plan.json").read_text())
    assert doc["status"] == "solved" and doc["on"] == "map" and doc["frame"] == "metric"
    assert doc["map"] == str(WILLOW) and doc["unknown"] == "occupied" and doc["occupied_above"] == 0.65
    path = np.array(doc["path"])
    assert tuple(path[0]) == START and tuple(path[-1]) == GOAL
    # The distances scale with the map: 60.8 m on its larger side -> step 1.52 m, goal radius 0.608 m.
    assert doc["step"] == pytest.approx(1.52) and doc["goal_radius"] == pytest.approx(0.608)
    assert doc["robot_radius"] == 0.2
    # Every edge is free on the grid the robot's centre must avoid: occupied or unknown, inflated 0.2 m.
    loaded = gridnav.load_map(WILLOW)
    inflated = gridnav.inflate_obstacles(loaded.occupancy(unknown="occupied"), 0.2)
    assert all(gridnav.segment_is_free(inflated, a, b) for a, b in zip(path[:-1], path[1:]))
    assert path_is_collision_free(path, inflated.cells, (0.0, 0.0), 0.1)
    assert doc["path_length"] == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-12)
    assert doc["path_length"] >= gridnav.shortest_path(loaded.occupancy(), START, GOAL)[0]
    assert doc["unknown_length"] == 0.0  # unknown cells were obstacles: the path never crosses one
    # The Python API, same seed: the same path.
    run = gridnav.plan_on_map(loaded, START, GOAL, robot_radius=0.2)
    assert run.result.path.tolist() == doc["path"] and run.unknown_length == 0.0 and run.frame == "metric"


def test_plain_plan_on_a_loaded_map():
    loaded = gridnav.load_map(WILLOW)
    distances = scaled_distances(loaded.geometry)
    result = gridnav.plan(loaded.occupancy(unknown="occupied"), START, GOAL, seed=3, **distances)
    assert result.solved and tuple(result.path[-1]) == GOAL
    assert unknown_length(loaded.grid, result.path) == 0.0
    canonical = gridnav.GridGeometry(1000, 1000, 1.0, (0.5, 0.5))
    assert scaled_distances(canonical) == {"step": 25.0, "goal_radius": 10.0}  # the schema's own defaults


def corridor_map() -> gridnav.LogOddsGrid:
    """10 x 3 cells of 1 m: rows 0 and 2 walls, row 1 a corridor, known free but for cells 3, 4 and 5
    (never observed) and cell 9 (the goal's, never observed either)."""
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(10, 3, 1.0, (0.0, 0.0)))
    grid.log_odds[[0, 2], :] = 2.0
    grid.log_odds[1, :] = -1.5
    grid.log_odds[1, [3, 4, 5, 9]] = 0.0
    return grid


def test_unknown_length_by_hand():
    grid = corridor_map()
    # Along the corridor's centre: cells 3, 4, 5 whole (1 m each), and half of cell 9.
    assert unknown_length(grid, [(0.5, 1.5), (9.5, 1.5)]) == 3.5
    # Two segments meeting inside an unknown cell: 0.25 + 0.5 of cell 3, then 4 and 5 whole, half of 9.
    assert unknown_length(grid, [(3.25, 1.5), (3.5, 1.5), (9.5, 1.5)]) == 3.25
    # From a known cell: only the part beyond x = 3 counts.
    assert unknown_length(grid, [(2.75, 1.5), (3.5, 1.5)]) == 0.5
    # A diagonal through the corner (1, 1) of unknown cells: (0, 1) and (1, 0) are only touched there.
    grid.log_odds[1, 0] = 0.0
    grid.log_odds[0, 1] = 0.0
    assert unknown_length(grid, [(0.5, 0.5), (1.5, 1.5)]) == 0.0
    grid.log_odds[1, 1] = 0.0  # ... while the cell it runs into counts for half the diagonal
    assert unknown_length(grid, [(0.5, 0.5), (1.5, 1.5)]) == pytest.approx(np.sqrt(2) / 2, rel=1e-12)
    assert unknown_length(grid, np.zeros((0, 2))) == 0.0


def test_plan_json_reports_the_unknown_length_and_follows_the_policy(tmp_path, capsys):
    grid = corridor_map()
    grid.log_odds[1, 9] = -1.5  # the goal's cell known free
    saved = gridnav.save_map(tmp_path / "corridor.npz", grid, None, "metric")
    common = ["plan", "--map", str(saved), "--start", "0.5,1.5", "--goal", "9.5,1.5", "--goal-bias", "1",
              "--step", "20"]
    out = tmp_path / "free"
    assert main([*common, "--unknown", "free", "--out", str(out)]) == 0
    doc = json.loads((out / "plan.json").read_text())
    # Goal bias 1: the first sample is the goal, reached in one edge along the corridor's centre.
    assert doc["path"] == [[0.5, 1.5], [9.5, 1.5]] and doc["unknown"] == "free"
    assert doc["unknown_length"] == 3.0 and doc["frame"] == "metric" and doc["occupied_above"] == 0.5
    assert "path 9.00 m long, 3.00 m through unknown cells" in capsys.readouterr().err
    # Unknown cells occupied (the default on a map): the corridor is blocked, exit code 1, no path.
    out = tmp_path / "occupied"
    assert main([*common, "--max-iterations", "200", "--out", str(out)]) == 1
    doc = json.loads((out / "plan.json").read_text())
    assert doc["status"] == "no_path" and doc["unknown"] == "occupied" and doc["unknown_length"] == 0.0
    assert "through unknown cells" not in capsys.readouterr().err


@pytest.mark.parametrize("args, message", [
    (["--start", "41.8,39.8"], r"command line: --goal is required with --map"),
    (["--start", "41.8,39.8", "--goal", "30,8.8", "--scenario", "x.toml"], r"--scenario cannot be given with --map"),
    (["--start", "41.8,39.8", "--goal", "30,8.8", "--on", "map"], r"--on cannot be given with --map"),
    (["--start", "41.8,39.8", "--goal", "30,8.8", "--step", "0"], r"command line: --step must be > 0, got 0"),
    (["--start", "41.8,39.8", "--goal", "300,8.8"], r"goal \(300, 8\.8\) lies outside the 566 x 608 map"),
    (["--start", "1,1", "--goal", "30,8.8"], r"start \(1, 1\) stands on an unknown cell, which counts as occupied"),
    (["--start", "26.95,13.15", "--goal", "30,8.8", "--unknown", "free"], r"start \(26\.95, 13\.15\) stands on an "
                                                                             r"occupied cell"),
    (["--start", "41.8,39.8", "--goal", "30,8.8", "--robot-radius", "3"], r"start \(41\.8, 39\.8\) lies on an occupied cell or within robot_radius 3 of one"),
])
def test_bad_map_plans_exit_2(tmp_path, capsys, args, message):
    out = tmp_path / "out"
    assert main(["plan", "--map", str(WILLOW), *args, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("gridnav plan: error: ") and len([e for e in err if "error" in e]) == 1
    assert __import__("re").search(message, err[-1]), err[-1]
    assert not out.exists()


def test_a_missing_map_file_exits_2(tmp_path, capsys):
    assert main(["plan", "--map", str(tmp_path / "none.yaml"), "--start", "1,1", "--goal", "2,2",
                 "--out", str(tmp_path / "o")]) == 2
    assert "none.yaml: no such map YAML file" in capsys.readouterr().err


def test_world_plan_json_has_no_map_keys(tmp_path):
    out = tmp_path / "world"
    assert main(["plan", "--out", str(out), "--seed", "7"]) == 0
    assert list(json.loads((out / "plan.json").read_text())) == WORLD_KEYS


def test_mapped_canonical_plan_reports_its_unknown_length(tmp_path, canonical_run, canonical):
    spec = canonical.planning.model_copy(update={"on": "map"})
    run = gridnav.run_planning(canonical, spec, canonical_run.log_odds[-1])
    assert run.log_odds is not None and run.log_odds.shape == (1000, 1000)
    grid = gridnav.LogOddsGrid(canonical_run.geometry)
    grid.log_odds[...] = canonical_run.log_odds[-1]
    assert run.unknown_length == unknown_length(grid, run.result.path)
    # The canonical map is mostly unobserved: with unknown = free most of the path crosses unknown cells.
    assert 0.5 * run.result.path_length < run.unknown_length <= run.result.path_length
    world = gridnav.run_planning(canonical)
    assert world.log_odds is None and world.unknown_length is None


def test_the_picture_of_a_metric_map_is_its_probabilities_with_y_up():
    loaded = gridnav.load_map(WILLOW)
    run = gridnav.plan_on_map(loaded, START, GOAL, robot_radius=0.2)
    r = run.result
    fig = plan_figure(run.occupied, run.geometry, r.tree.nodes, r.tree.parents, r.path, START, GOAL, 0.6, "t",
                      inflated=run.inflated, log_odds=run.log_odds, y_up=True, unit="m")
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    background = ax.get_images()[0]
    assert background.origin == "lower" and tuple(background.get_extent()) == (0.0, 56.6, 0.0, 60.800000000000004)
    drawn = np.asarray(background.get_array())
    assert np.allclose(drawn, 1.0 - loaded.grid.probabilities())  # grey levels, not the binary world
    assert len(np.unique(drawn)) == 3  # free, unknown and occupied of a trinary map
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert any("m long" in t.get_text() for t in ax.get_legend().get_texts())
