"""Planning on a ROS map_server map whose origin has a yaw (the MIT Stata basement map ships with
3.14): the query in the map's world frame, planned in the grid's frame, the path given back in the
world frame and checked there against the obstacles as the yaw places them; yaw 0 as before, bit
for bit. The maps are generated here: a YAML written as text and a PGM written byte by byte."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import gridnav
from gridnav.cli import main
from gridnav.formats.grid_pose import GridPose
from independent_geometry import path_is_collision_free

RESOLUTION = 0.5
CORNER = (3.0, -2.0)  # the origin's x, y: the grid's lower-left corner in the world frame
# Grid-frame cells, row iy growing with y: a wall at column 12 from the bottom up to row 8, so that
# a path from the left half to the right half must pass over it, through rows 9 to 11.
CELLS = np.zeros((12, 24), dtype=np.uint8)
CELLS[:9, 12] = 1
# The query in the grid's frame: both below the wall's top, on either side.
START_IN_GRID = (CORNER[0] + 1.25, CORNER[1] + 1.25)
GOAL_IN_GRID = (CORNER[0] + 10.75, CORNER[1] + 1.25)
# The map is 12 m wide: the scaled step (0.3 m) would be below a cell, so one cell it is.
FAST = dict(seed=4, time_limit=math.inf, max_iterations=20_000, step=0.5, goal_radius=0.5)
STEP = ["--step", "0.5", "--goal-radius", "0.5"]


def write_turned_map(folder: Path, yaw: float, name: str = "turned") -> Path:
    """A map_server map of CELLS (occupied black, free white) with origin [CORNER, yaw]."""
    pixels = np.where(np.flipud(CELLS) == 1, 0, 254).astype(np.uint8)  # image row 0 is the grid's top row
    (folder / f"{name}.pgm").write_bytes(f"P5\n{pixels.shape[1]} {pixels.shape[0]}\n255\n".encode() + pixels.tobytes())
    yaml_path = folder / f"{name}.yaml"
    yaml_path.write_text(f"image: {name}.pgm\nresolution: {RESOLUTION}\norigin: [{CORNER[0]}, {CORNER[1]}, {yaw!r}]\n"
                         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return yaml_path


def in_world(point, yaw: float) -> tuple[float, float]:
    """map_server's placement, written out here: the grid's point turned by yaw about the corner."""
    dx, dy = point[0] - CORNER[0], point[1] - CORNER[1]
    return (CORNER[0] + math.cos(yaw) * dx - math.sin(yaw) * dy, CORNER[1] + math.sin(yaw) * dx + math.cos(yaw) * dy)


def in_grid(points: np.ndarray, yaw: float) -> np.ndarray:
    d = np.asarray(points, dtype=np.float64) - CORNER
    c, s = math.cos(-yaw), math.sin(-yaw)
    return np.column_stack([CORNER[0] + c * d[:, 0] - s * d[:, 1], CORNER[1] + s * d[:, 0] + c * d[:, 1]])


def test_a_quarter_turned_map_gives_a_world_path_around_the_obstacles_where_the_yaw_puts_them(tmp_path):
    yaw = math.pi / 2
    loaded = gridnav.load_map(write_turned_map(tmp_path, yaw))
    start, goal = in_world(START_IN_GRID, yaw), in_world(GOAL_IN_GRID, yaw)
    run = gridnav.plan_on_map(loaded, start, goal, **FAST)
    assert run.result.solved
    path = run.path
    assert tuple(path[0]) == start and tuple(path[-1]) == goal  # the query's own points
    # A quarter turn counter-clockwise about the corner lays the grid's rows along the world's x
    # axis, right to left: the world's cells, and the corner of their array, are these.
    world_cells = CELLS[::-1, :].T
    world_corner = (CORNER[0] - CELLS.shape[0] * RESOLUTION, CORNER[1])
    assert path_is_collision_free(path, world_cells, world_corner, RESOLUTION)
    # The path crossed from one side of the wall to the other over its top: in the world frame the
    # wall runs along x at y = CORNER[1] + 6 .. 6.5, its top at x = CORNER[0] - 4.5.
    assert path[:, 0].min() < CORNER[0] - 4.5
    # The straight line would go through the wall: the planner did work in the turned grid.
    assert not path_is_collision_free(np.array([start, goal]), world_cells, world_corner, RESOLUTION)
    assert run.result.path_length == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-12)


@pytest.mark.parametrize("planner", ["rrt", "rrt-connect", "any-angle"])
def test_the_stata_basements_yaw_3_14_through_the_cli(tmp_path, planner):
    yaw = 3.14
    yaml_path = write_turned_map(tmp_path, yaw)
    start, goal = in_world(START_IN_GRID, yaw), in_world(GOAL_IN_GRID, yaw)
    out = tmp_path / "out"
    # --start=X,Y: a value that begins with a minus sign would read as an option.
    args = ["plan", "--map", str(yaml_path), f"--start={start[0]!r},{start[1]!r}", f"--goal={goal[0]!r},{goal[1]!r}",
            "--planner", planner, "--seed", "2", "--max-iterations", "20000",
            *STEP, "--out", str(out)]
    assert main(args) == 0
    doc = json.loads((out / "plan.json").read_text())
    assert doc["status"] == "solved" and doc["frame"] == "metric" and doc["origin_yaw"] == yaw
    assert doc["start"] == list(start) and doc["goal"] == list(goal)
    path = np.array(doc["path"])
    assert tuple(path[0]) == start and tuple(path[-1]) == goal
    # Back into the grid's frame by the test's own rotation: every edge clear of the grid's obstacles,
    # which is the world path clear of the obstacles turned by 3.14 rad.
    assert path_is_collision_free(in_grid(path, yaw), CELLS, CORNER, RESOLUTION)
    assert doc["path_length"] == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-9)
    assert (out / "plan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_picture_of_a_turned_map_is_drawn_in_the_grids_frame(tmp_path):
    from gridnav.io.planning_files import run_figure

    yaw = 3.14
    loaded = gridnav.load_map(write_turned_map(tmp_path, yaw))
    run = gridnav.plan_on_map(loaded, in_world(START_IN_GRID, yaw), in_world(GOAL_IN_GRID, yaw), **FAST)
    ax = run_figure(run).axes[0]
    assert ax.get_xlabel().startswith("x along the grid (m): the map frame turned 3.14 rad about the corner (3, -2)")
    start_marker = next(line for line in ax.get_lines() if line.get_label() == "start")
    np.testing.assert_allclose(start_marker.get_xydata()[0], START_IN_GRID, atol=1e-12)


def test_a_start_off_a_turned_map_is_named_as_given_and_where_it_falls_on_the_grid(tmp_path, capsys):
    yaw = math.pi / 2
    yaml_path = write_turned_map(tmp_path, yaw)
    loaded = gridnav.load_map(yaml_path)
    # Turned the wrong way (clockwise) the start falls below the grid.
    wrong = in_world(START_IN_GRID, -yaw)
    with pytest.raises(ValueError, match=rf"turned\.yaml: planning on the map \(unknown cells occupied\): start "
                                         rf"\({wrong[0]:g}, {wrong[1]:g}\), in the grid's frame \(\S+, \S+\) lies "
                                         rf"outside the 24 x 12 map"):
        gridnav.plan_on_map(loaded, wrong, in_world(GOAL_IN_GRID, yaw))
    out = tmp_path / "out"
    assert main(["plan", "--map", str(yaml_path), f"--start={wrong[0]!r},{wrong[1]!r}", "--goal", "1,1", *STEP, "--out", str(out)]) == 2
    last = capsys.readouterr().err.splitlines()[-1]
    assert last.startswith("gridnav plan: error: ") and "in the grid's frame" in last and not out.exists()


def test_yaw_0_plans_as_before_bit_for_bit(tmp_path):
    loaded = gridnav.load_map(write_turned_map(tmp_path, 0.0, "flat"))
    assert loaded.pose == GridPose(*CORNER, 0.0) and not loaded.pose.turned
    run = gridnav.plan_on_map(loaded, START_IN_GRID, GOAL_IN_GRID, **FAST)
    # What planning on a map did before it knew of yaws: the query as given, on the thresholded grid.
    before = gridnav.Planner(loaded.occupancy(unknown="occupied", occupied_above=0.65),
                                run.spec.settings()).plan(START_IN_GRID, GOAL_IN_GRID)
    assert before.solved and run.result.path.tobytes() == before.path.tobytes()
    assert run.path.tobytes() == before.path.tobytes() and run.result.tree.nodes.tobytes() == before.tree.nodes.tobytes()
    out = tmp_path / "out"
    assert main(["plan", "--map", str(tmp_path / "flat.yaml"), f"--start={START_IN_GRID[0]},{START_IN_GRID[1]}",
                 f"--goal={GOAL_IN_GRID[0]},{GOAL_IN_GRID[1]}", "--seed", "4", "--max-iterations", "20000",
                 "--time-limit", "inf", *STEP, "--out", str(out)]) == 0
    doc = json.loads((out / "plan.json").read_text())
    assert doc["path"] == before.path.tolist() and "origin_yaw" not in doc


def test_a_grid_pose_turns_points_both_ways_and_leaves_them_alone_at_yaw_0():
    points = np.array([[0.1 + 0.2, -7.3], [1e-300, 5e15]])
    flat = GridPose(1.5, -2.5, 0.0)
    assert flat.to_grid(points).tobytes() == points.tobytes() and flat.to_world(points).tobytes() == points.tobytes()
    pose = GridPose(1.5, -2.5, 3.14)
    turned = pose.to_world([[2.5, -2.5], [1.5, -1.5]])
    np.testing.assert_allclose(turned, [[1.5 + math.cos(3.14), -2.5 + math.sin(3.14)],
                                        [1.5 - math.sin(3.14), -2.5 + math.cos(3.14)]], atol=1e-15)
    np.testing.assert_allclose(pose.to_grid(turned), [[2.5, -2.5], [1.5, -1.5]], atol=1e-14)
    with pytest.raises(ValueError, match=r"GridPose: yaw must be a finite number, got nan"):
        GridPose(0.0, 0.0, math.nan)
