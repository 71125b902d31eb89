"""gridnav movingai with a robot (--robot car), in this process (--serial), on the smallest MovingAI map
(room-32-32-4, 32 x 32 cells): every path certified again by the footprint check, the headings drawn
again from their seed, the CSV's robot columns, a point sweep's files as without a robot, and the
one-line refusals."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

import gridnav
from gridnav import _core
from gridnav.cli import main
from gridnav.config import Robot
from gridnav.config.movingai_sweep import MovingAISweep
from gridnav.pipelines.movingai_runs import prepared_sweep, read_sweep_queries, query_headings, replan, run_movingai_sweep

DATA = Path(__file__).resolve().parent.parent / "data" / "movingai"
MAP, SCEN = DATA / "room-32-32-4.map", DATA / "room-32-32-4-even-1.scen"
# A small car, turning radius 0.3 cells, that the sampling planners drive through the map's one-cell
# doors and corridors.
CAR = ["--robot", "car", "--footprint", "0.5,0.3", "--turning-radius", "0.3"]
PLANNERS = ["hybrid-a-star", "rrt-connect"]
COMMON = ["--serial", "--seeds", "2", "--max-iterations", "20000"]
HEADING_SEED = 7
# The CSV of a point sweep, as it was before sweeps took a robot.
POINT_COLUMNS = ["map", "query", "bucket", "planner", "seed", "success", "path_length", "octile_optimum",
                 "any_angle_optimum", "length_over_octile", "length_over_any_angle", "time_to_first_solution_s",
                 "final_time_s", "iterations", "tree_size", "stop_reason"]
ROBOT_COLUMNS = ["robot", "motion", "heading_seed", "start_yaw", "goal_yaw"]
TIMES = {"time_to_first_solution_s", "final_time_s"}


def read_rows(out):
    with (out / "runs.csv").open() as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


@pytest.fixture(scope="module")
def car_sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("car")
    code = main(["movingai", str(MAP), str(SCEN), "--out", str(out), "--planners", ",".join(PLANNERS), *COMMON,
                 *CAR, "--heading-seed", str(HEADING_SEED)])
    assert code == 0
    return out, *read_rows(out)


def grid():
    return _core.read_movingai_map(MAP)


def checker(grid, length=0.5, width=0.3):
    return gridnav.FootprintChecker(grid, _core.Footprint.rectangle(length, width), grid.geometry.resolution / 20)


def test_every_query_planner_and_seed_is_a_row_with_the_robot_columns(car_sweep):
    out, columns, rows = car_sweep
    assert columns == POINT_COLUMNS + ROBOT_COLUMNS
    assert [(r["query"], r["planner"], r["seed"]) for r in rows] == [
        (str(q), p, str(s)) for q in (0, 1) for p in PLANNERS for s in (1, 2)]
    scen = _core.read_movingai_scenario(MAP.parent / SCEN.name)
    for r in rows:
        assert (r["robot"], r["motion"], r["heading_seed"]) == ("car", "reeds-shepp", str(HEADING_SEED))
        # The optimums are the point's, as without a robot.
        assert float(r["octile_optimum"]) == scen[int(r["query"])].octile_length
        assert -math.pi <= float(r["start_yaw"]) < math.pi and -math.pi <= float(r["goal_yaw"]) < math.pi
    manifest = json.loads((out / "sweep.json").read_text())
    assert manifest["sweep"]["robot"]["footprint"] == [0.5, 0.3] and manifest["skipped_queries"] == []


def test_every_planner_and_seed_of_a_query_has_the_same_poses(car_sweep):
    _, _, rows = car_sweep
    for q in ("0", "1"):
        mine = {(r["start_yaw"], r["goal_yaw"]) for r in rows if r["query"] == q}
        assert len(mine) == 1
    assert len({(r["start_yaw"], r["goal_yaw"]) for r in rows}) == 2


def first_free_pair(check, query, seed, draws):
    """The documented stream drawn here again: numpy's default_rng([seed, query]), pairs -pi + 2 pi u,
    the first whose two poses the footprint check finds free; (draw, start yaw, goal yaw) or None."""
    rng = np.random.default_rng([seed, query.index])
    for draw in range(draws):
        start_yaw, goal_yaw = (float(v) for v in -np.pi + 2.0 * np.pi * rng.random(2))
        if check.pose_free((*query.start, start_yaw)) and check.pose_free((*query.goal, goal_yaw)):
            return draw, start_yaw, goal_yaw
    return None


def test_the_headings_are_the_first_free_pair_of_the_seeds_stream(car_sweep):
    out, _, rows = car_sweep
    g, queries = read_sweep_queries(MAP, SCEN, None)
    draws = json.loads((out / "sweep.json").read_text())["headings"]
    for q in queries:
        draw, start_yaw, goal_yaw = first_free_pair(checker(g), q, HEADING_SEED, 20)
        row = next(r for r in rows if r["query"] == str(q.index))
        assert (float(row["start_yaw"]), float(row["goal_yaw"])) == (start_yaw, goal_yaw)  # bit for bit
        assert draws[str(q.index)]["heading_draw"] == draw


def test_a_pose_on_a_wall_is_drawn_again_then_the_query_skipped():
    """A 0.9 x 0.5 car (half-diagonal 0.515, over half a cell) does not fit every heading in the goals'
    one-cell doorways on the map's top row: the draws go on along the same stream, up to heading_draws."""
    g, queries = read_sweep_queries(MAP, SCEN, None)
    robot = Robot(footprint=[0.9, 0.5], turning_radius=1.0)
    long_car = checker(g, 0.9, 0.5)
    expected = {q.index: first_free_pair(long_car, q, HEADING_SEED, 20) for q in queries}
    assert all(e is not None for e in expected.values()) and max(e[0] for e in expected.values()) >= 1
    headings = query_headings(g, queries, MovingAISweep(robot=robot, heading_seed=HEADING_SEED))
    for q in queries:
        h = headings[q.index]
        assert (h.seed, h.draw, h.start_yaw, h.goal_yaw) == (HEADING_SEED, *expected[q.index])
    # Fewer draws than a query needs: it is skipped, the others run; its tasks are not made.
    few = max(e[0] for e in expected.values())
    sweep = MovingAISweep(robot=robot, heading_seed=HEADING_SEED, heading_draws=few, planners=("rrt",), seeds=1)
    ran, skipped, tasks = prepared_sweep(MAP, SCEN, sweep)
    assert [q.index for q in skipped] == [i for i, e in expected.items() if e[0] >= few]
    assert [q.index for q in ran] == [i for i, e in expected.items() if e[0] < few]
    assert all(t.argument.query in ran for t in tasks)


def test_every_path_is_certified_by_the_footprint_check(car_sweep):
    out, _, rows = car_sweep
    g = grid()
    check = checker(g)
    paths = json.loads((out / "paths.json").read_text())
    solved = 0
    for p, r in zip(paths, rows):
        if r["success"] != "True":
            assert p["segments"] is None
            continue
        solved += 1
        seg = p["segments"]
        assert seg["start"] == p["start"]
        assert check.curve_free(seg["start"], seg["kinds"], seg["lengths"], seg["radii"])
        assert p["path"][-1][:2] == pytest.approx(p["goal"][:2], abs=1e-9)
    # RRT-Connect solves every run (seeded, so always the same); Hybrid A*'s lattice of cell-sized moves may not.
    assert all(r["success"] == "True" for r in rows if r["planner"] == "rrt-connect") and solved >= 4


def test_the_replanned_runs_poses_are_certified_and_the_same_path(car_sweep, tmp_path):
    """The Python API: the same sweep again, each run planned again for its result.poses."""
    _, _, rows = car_sweep
    robot = Robot(footprint=[0.5, 0.3], turning_radius=0.3)
    sweep = MovingAISweep(planners=tuple(PLANNERS), seeds=2, settings={"max_iterations": 20000}, robot=robot,
                          heading_seed=HEADING_SEED)
    result = run_movingai_sweep(MAP, SCEN, sweep, tmp_path / "journal", serial=True)
    assert [(r["start_yaw"], r["goal_yaw"]) for r in result.runs] == [
        (float(r["start_yaw"]), float(r["goal_yaw"])) for r in rows]
    check = checker(grid())
    for record in result.runs:
        again = replan(MAP, record)
        assert bool(again.solved) == record["success"]
        if not again.solved:
            continue
        np.testing.assert_array_equal(again.path, np.asarray(record["path"]))
        curve = again.poses
        assert check.curve_free(curve.start, curve.kinds, curve.lengths, curve.radii)
        for pose, end in ((curve.poses[0], record["start"]), (curve.poses[-1], record["goal"])):
            # The poses' yaw accumulates the turns: equal to the end's modulo 2 pi.
            np.testing.assert_allclose(pose[:2], end[:2], atol=1e-9)
            assert abs(math.remainder(pose[2] - end[2], 2 * math.pi)) < 1e-9
        assert check.pose_free(tuple(record["start"])) and check.pose_free(tuple(record["goal"]))


def test_another_heading_seed_draws_other_headings(car_sweep, tmp_path):
    _, _, rows = car_sweep
    out = tmp_path / "out"
    assert main(["movingai", str(MAP), str(SCEN), "--out", str(out), "--planners", "rrt-connect", "--serial",
                 "--seeds", "1", "--max-iterations", "2000", *CAR, "--heading-seed", str(HEADING_SEED + 1)]) == 0
    _, other = read_rows(out)
    assert {(r["start_yaw"], r["goal_yaw"]) for r in other}.isdisjoint({(r["start_yaw"], r["goal_yaw"]) for r in rows})


def test_a_query_without_free_headings_is_skipped_and_said(tmp_path, capfd):
    """A 1.6 x 0.8 car does not fit the goals' doorways on the map's top row at any heading."""
    out = tmp_path / "out"
    code = main(["movingai", str(MAP), str(SCEN), "--out", str(out), "--planners", "rrt", "--serial", "--seeds", "1",
                 "--robot", "car", "--footprint", "1.6,0.8", "--turning-radius", "2", "--heading-draws", "5"])
    err = capfd.readouterr().err
    assert code == 0
    assert "queries skipped, as no heading pair of 5 drawn put the footprint on free cells at both ends: 2 (0, 1)" in err
    g, scen = grid(), _core.read_movingai_scenario(SCEN)
    big = checker(g, 1.6, 0.8)
    for q in scen:  # at no heading, 1 degree apart
        assert not any(big.pose_free((*map(float, q.goal), math.radians(a))) for a in range(360))
    columns, rows = read_rows(out)
    assert columns == POINT_COLUMNS + ROBOT_COLUMNS and rows == []
    assert json.loads((out / "sweep.json").read_text())["skipped_queries"] == [0, 1]


def test_a_point_sweep_is_as_without_a_robot(tmp_path):
    """The same command without the robot: the CSV has the point's columns only, and every value but
    the times is what the point planner gives, bit for bit."""
    out = tmp_path / "point"
    assert main(["movingai", str(MAP), str(SCEN), "--out", str(out), "--planners", "rrt,rrt-connect", *COMMON]) == 0
    columns, rows = read_rows(out)
    assert columns == POINT_COLUMNS
    manifest = json.loads((out / "sweep.json").read_text())
    assert "robot" not in manifest["sweep"] and "skipped_queries" not in manifest
    paths = json.loads((out / "paths.json").read_text())
    assert all(set(p) == {"map", "query", "planner", "seed", "start", "goal", "path"} for p in paths)
    g, scen = grid(), _core.read_movingai_scenario(SCEN)
    for r, p in zip(rows, paths):
        q = scen[int(r["query"])]
        settings = {"planner": r["planner"], "seed": int(r["seed"]), "max_iterations": 20000, "step": 1.0,
                    "goal_radius": 10 * 32 / 1000}
        result = gridnav.Planner(g, **settings).plan(tuple(map(float, q.start)), tuple(map(float, q.goal)))
        assert r["success"] == str(bool(result.solved))
        assert r["path_length"] == (repr(float(result.path_length)) if result.solved else "")
        np.testing.assert_array_equal(np.asarray(p["path"]), result.path)
        assert p["start"] == list(map(float, q.start))


@pytest.mark.parametrize("args, message", [
    (["--planners", "any-angle", *CAR], "any-angle plans for a point only"),
    (["--planners", "rrt,any-angle", *CAR], "any-angle plans for a point only"),
    (["--footprint", "1,0.5"], "--footprint needs --robot car or diff-drive"),
    (["--turning-radius", "1"], "--turning-radius needs --robot car or diff-drive"),
    (["--heading-seed", "3"], "--heading-seed needs a robot with a heading"),
    (["--planners", "hybrid-a-star"], "hybrid-a-star plans for a robot with a heading only"),
    (["--robot", "car", "--turning-radius", "1"], "--footprint is required with --robot"),
    (["--robot", "point", "--footprint", "1"], "needs a robot with a heading"),
])
def test_bad_combinations_are_one_line_and_exit_2_before_any_work(tmp_path, capfd, args, message):
    out = tmp_path / "out"
    code = main(["movingai", str(MAP), str(SCEN), "--out", str(out), "--serial", *args])
    err = capfd.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("gridnav movingai: error: ") and message in err, err
    assert not out.exists()
