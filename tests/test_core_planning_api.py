"""The C++ core's planning API as Python sees it: any_angle_optimum, the MovingAI reader and Planner's
options. Only gridnav._core and numpy are used, so that these tests describe the bindings themselves."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from gridnav import _core

DATA = Path(__file__).resolve().parent.parent / "data" / "movingai"

START = (70.0, 422.0)
GOAL = (658.0, 435.0)

# Every option of Planner: none has a default in the core.
OPTIONS = dict(
    planner="rrt",
    nearest="gnat",
    step=25.0,
    goal_bias=0.05,
    goal_radius=10.0,
    max_iterations=3000,
    time_limit=math.inf,
    keep_running=None,
    gamma=None,
    robot_radius=0.0,
    seed=1,
    shortcut=False,
)


@pytest.fixture(scope="module")
def world() -> _core.OccupancyGrid:
    """The canonical world: 1000 x 1000 cells of size 1, the square 250..500 occupied."""
    w = _core.OccupancyGrid(_core.GridGeometry(1000, 1000, 1.0, (0.5, 0.5)))
    w.add_rectangle(250, 250, 500, 500)
    return w


def wall_with_gap() -> _core.OccupancyGrid:
    """10 x 5 cells from the origin; column 5 is a wall except for a gap in row 2 (y in [2, 3))."""
    g = _core.OccupancyGrid(_core.GridGeometry(10, 5, 1.0, (0.0, 0.0)))
    for iy in (0, 1, 3, 4):
        g.set_occupied(5, iy, True)
    return g


def assert_path_free(grid: _core.OccupancyGrid, path: np.ndarray) -> None:
    for a, b in zip(path[:-1], path[1:]):
        assert _core.segment_is_free(grid, a, b)


# --- any_angle_optimum -----------------------------------------------------------------------------


def test_the_optimum_bends_at_the_two_upper_corners_of_the_gap():
    grid = wall_with_gap()
    a = _core.any_angle_optimum(grid, (1.5, 0.5), (8.5, 0.5))
    # (1.5, 0.5) -> (5, 2) -> (6, 2) -> (8.5, 0.5), each corner nudged 1e-6 cells into the free cell.
    by_hand = math.hypot(3.5, 1.5) + 1.0 + math.hypot(2.5, 1.5)
    assert a.length == pytest.approx(by_hand, abs=1e-5)
    assert a.length >= by_hand
    assert isinstance(a.path, np.ndarray) and a.path.dtype == np.float64 and a.path.shape == (4, 2)
    np.testing.assert_array_equal(a.path[0], (1.5, 0.5))
    np.testing.assert_array_equal(a.path[-1], (8.5, 0.5))
    np.testing.assert_allclose(a.path[1:3], [(5.0, 2.0), (6.0, 2.0)], atol=1e-5)
    assert np.hypot(*np.diff(a.path, axis=0).T).sum() == pytest.approx(a.length, rel=1e-14)
    assert_path_free(grid, a.path)
    assert a.corners == 4  # the gap's four corners; the wall meets the border without a convex corner
    assert a.segment_checks > 0


def test_an_enclosed_goal_has_no_optimum():
    grid = wall_with_gap()
    grid.set_occupied(5, 2, True)
    a = _core.any_angle_optimum(grid, (1.5, 0.5), (8.5, 0.5))
    assert a.length == math.inf
    assert a.path.shape == (0, 2)


def test_the_canonical_optimum_is_617_49(world):
    a = _core.any_angle_optimum(world, START, GOAL)
    # Past the square's two corners at y = 500.5 (the square covers 249.5 .. 500.5).
    by_hand = math.hypot(179.5, 78.5) + 251.0 + math.hypot(157.5, 65.5)
    assert abs(a.length - by_hand) < 1e-4
    assert round(a.length, 2) == 617.49
    np.testing.assert_allclose(a.path, [START, (249.5, 500.5), (500.5, 500.5), GOAL], atol=1e-5)
    assert_path_free(world, a.path)


def test_the_optimum_is_read_only():
    a = _core.any_angle_optimum(wall_with_gap(), (0.5, 0.5), (4.5, 4.5))
    assert a.length == pytest.approx(math.sqrt(32.0), rel=1e-15)
    for name in ("length", "path", "corners", "segment_checks"):
        with pytest.raises(AttributeError):
            setattr(a, name, 0)


@pytest.mark.parametrize(
    ("start", "goal", "message"),
    [
        ((math.nan, 0.5), (8.5, 0.5), "any_angle_optimum: start must be finite"),
        ((1.5, 0.5), (8.5, math.inf), "any_angle_optimum: goal must be finite"),
        ((1.5, 0.5), (10.5, 0.5), "any_angle_optimum: goal (10.5, 0.5) lies outside the map"),
        ((5.5, 0.5), (8.5, 0.5), "any_angle_optimum: start (5.5, 0.5) lies on an occupied cell"),
    ],
)
def test_bad_ends_of_the_optimum_raise_value_error(start, goal, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        _core.any_angle_optimum(wall_with_gap(), start, goal)


# --- the MovingAI reader ---------------------------------------------------------------------------


def test_a_movingai_map_is_an_occupancy_grid_in_the_maps_frame():
    arena = _core.read_movingai_map(DATA / "arena.map")  # os.PathLike
    g = arena.geometry
    assert (g.width, g.height, g.resolution, g.origin) == (49, 49, 1.0, (-0.5, -0.5))
    assert arena.cells.shape == (49, 49)
    # Row 0 is all trees; row 1 starts "TTT.": map column x, row y is cell (x, y), centred on (x, y).
    assert arena.cells[0].all()
    assert arena.occupied(2, 1) and not arena.occupied(3, 1)
    assert arena.is_free_point(3.0, 1.0)
    den = _core.read_movingai_map(str(DATA / "den312d.map"))  # str
    assert den.cells.shape == (81, 65)
    berlin = _core.read_movingai_map(DATA / "Berlin_0_256.map")  # "\r\n" line ends
    assert berlin.cells.shape == (256, 256)


def test_a_movingai_scenario_is_a_list_of_queries():
    queries = _core.read_movingai_scenario(DATA / "arena.map.scen")
    assert isinstance(queries, list) and len(queries) == 2
    q = queries[0]
    assert isinstance(q, _core.MovingAIQuery)
    assert (q.bucket, q.map, q.map_width, q.map_height) == (15, "maps/dao/arena.map", 49, 49)
    assert q.start == (1, 7) and q.goal == (47, 44)
    assert q.octile_length == 61.3259
    with pytest.raises(AttributeError):
        q.bucket = 3
    for scen in ("den312d.map.scen", "Berlin_0_256.map.scen", "room-32-32-4-even-1.scen"):
        assert len(_core.read_movingai_scenario(DATA / scen)) == 2
    # The any-angle optimum undercuts the 8-connected one, as it may.
    a = _core.any_angle_optimum(_core.read_movingai_map(DATA / "arena.map"), q.start, q.goal)
    assert a.length <= q.octile_length


def test_a_file_that_cannot_be_opened_raises_os_error(tmp_path):
    missing = tmp_path / "missing.map"
    with pytest.raises(FileNotFoundError, match=re.escape(str(missing))) as info:
        _core.read_movingai_map(missing)
    assert isinstance(info.value, OSError) and info.value.filename == str(missing)
    with pytest.raises(FileNotFoundError):
        _core.read_movingai_scenario(tmp_path / "missing.scen")
    with pytest.raises(IsADirectoryError):
        _core.read_movingai_map(tmp_path)


HEADER = "type octile\nheight 2\nwidth 3\nmap\n"
QUERY = "0\tm.map\t3\t2\t0\t0\t2\t1\t2.41421356\n"


@pytest.mark.parametrize(
    ("text", "line", "expected"),
    [
        ("", 1, "expected 'type octile', 'height H', 'width W' or 'map', got the end of the file"),
        ("..@\n...\n", 1, "expected 'type octile', 'height H', 'width W' or 'map', got '..@'"),
        ("type octile\nheight 2\nmap\n", 3, "before 'map', got no 'width W'"),
        ("type grid\n", 1, "expected 'type octile', got 'type grid'"),
        ("type octile\nheight -2\n", 2, "expected a whole number >= 1 after 'height', got '-2'"),
        (HEADER + "...\n..\n", 6, "expected a map row of 3 cells, got 2 cells"),
        (HEADER + "...\n", 6, "expected 2 map rows, got the end of the file"),
        (HEADER + "...\n...\n@@@\n", 7, "expected nothing after the 2 map rows, got '@@@'"),
    ],
)
def test_a_malformed_map_raises_value_error_naming_the_line(tmp_path, text, line, expected):
    path = tmp_path / "broken.map"
    path.write_text(text)
    with pytest.raises(ValueError, match=f"^{re.escape(f'{path}:{line}: ')}.*{re.escape(expected)}"):
        _core.read_movingai_map(path)


def test_unknown_map_characters_are_blocked(tmp_path):
    path = tmp_path / "tiny.map"
    path.write_text(HEADER + ".GS\n@TW\n")
    np.testing.assert_array_equal(_core.read_movingai_map(path).cells, [[0, 0, 0], [1, 1, 1]])


@pytest.mark.parametrize(
    ("text", "line", "expected"),
    [
        ("version 1\n0\tm.map\t3\t2\t0\t0\t2\t1\n", 2, "expected 9 fields"),
        (QUERY + "0\tm.map\t3\t2\tone\t0\t2\t1\t2.4\n", 2, "expected an integer start x, got 'one'"),
        ("0\tm.map\t3\t2\t0\t0\t2\t1\tfar\n", 1, "expected a finite optimal length >= 0, got 'far'"),
        ("0\tm.map\t3\t2\t0\t0\t3\t1\t2\n", 1, "expected a goal inside the 3 x 2 map, got (3, 1)"),
        ("0\tm.map\t3\t2\t0\t-1\t2\t1\t2\n", 1, "expected a start inside the 3 x 2 map, got (0, -1)"),
    ],
)
def test_a_malformed_scenario_raises_value_error_naming_the_line(tmp_path, text, line, expected):
    path = tmp_path / "broken.scen"
    path.write_text(text)
    with pytest.raises(ValueError, match=f"^{re.escape(f'{path}:{line}: ')}.*{re.escape(expected)}"):
        _core.read_movingai_scenario(path)


# --- Planner's options --------------------------------------------------------------------------


def test_the_module_level_plan_function_is_gone():
    assert not hasattr(_core, "plan")


def test_the_canonical_names_come_from_the_core():
    assert _core.PLANNERS == ("rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle", "hybrid-a-star")
    assert _core.NEAREST_NEIGHBORS == ("gnat", "sqrt-approx", "linear")


@pytest.mark.parametrize("option", list(OPTIONS))
def test_every_option_is_required(world, option):
    kwargs = {k: v for k, v in OPTIONS.items() if k != option}
    with pytest.raises(TypeError):
        _core.Planner(world, **kwargs)


def test_options_are_keyword_only(world):
    with pytest.raises(TypeError):
        _core.Planner(world, *OPTIONS.values())


def test_every_canonical_name_is_accepted_and_reported(world):
    for planner in _core.PLANNERS:
        if planner == "hybrid-a-star":  # for a robot with a heading only
            with pytest.raises(ValueError, match="plans for a robot with a heading"):
                _core.Planner(world, **{**OPTIONS, "planner": planner})
            continue
        for nearest in _core.NEAREST_NEIGHBORS:
            p = _core.Planner(world, **{**OPTIONS, "planner": planner, "nearest": nearest})
            assert (p.planner, p.nearest) == (planner, nearest)


def test_none_means_the_planners_own_choice(world):
    assert not _core.Planner(world, **OPTIONS).keep_running
    star = _core.Planner(world, **{**OPTIONS, "planner": "rrt-star"})
    assert star.keep_running
    assert _core.Planner(world, **{**OPTIONS, "planner": "informed-rrt-star"}).keep_running
    for planner in ("rrt-connect", "any-angle"):
        assert not _core.Planner(world, **{**OPTIONS, "planner": planner}).keep_running
    assert star.gamma == pytest.approx(_core.default_rrt_star_gamma(star.free_area))
    assert _core.Planner(world, **{**OPTIONS, "planner": "rrt-star", "gamma": 500.0}).gamma == 500.0
    assert _core.Planner(world, **{**OPTIONS, "keep_running": True}).keep_running


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("step", -1.0, "Planner: step must be > 0, got -1"),
        ("step", 0, "Planner: step must be > 0, got 0"),
        ("step", math.nan, "Planner: step must be finite, got nan"),
        ("goal_bias", 1.5, "Planner: goal_bias must lie in [0, 1], got 1.5"),
        ("goal_radius", -0.5, "Planner: goal_radius must be >= 0, got -0.5"),
        ("max_iterations", 0, "Planner: max_iterations must be >= 1, got 0"),
        ("time_limit", 0.0, "Planner: time_limit must be > 0"),
        ("gamma", 0.0, "Planner: gamma must be > 0 when given, got 0"),
        ("gamma", -3.0, "Planner: gamma must be > 0 when given, got -3"),
        ("robot_radius", -1.0, "Planner: robot_radius must be >= 0, got -1"),
        ("planner", "prm", "Planner: planner must be 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star', "
                           "'any-angle' or 'hybrid-a-star', got 'prm'"),
        ("nearest", "kd-tree", "Planner: nearest must be 'gnat', 'sqrt-approx' or 'linear', got 'kd-tree'"),
        ("seed", -1, "Planner: seed must be an integer in [0, 2^64), got -1"),
    ],
)
def test_bad_option_values_raise_value_error_naming_the_option(world, option, value, message):
    with pytest.raises(ValueError, match="^" + re.escape(message)):
        _core.Planner(world, **{**OPTIONS, option: value})


def test_the_planner_plans_and_the_same_seed_gives_the_same_path(world):
    a = _core.Planner(world, **OPTIONS).plan(START, GOAL)
    b = _core.Planner(world, **OPTIONS).plan(START, GOAL)
    assert a.status == "solved"
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.path[[0, -1]], [START, GOAL])
    assert_path_free(world, a.path)
    with pytest.raises(ValueError, match=re.escape("Planner.plan: start (300, 300) lies on an occupied cell")):
        _core.Planner(world, **OPTIONS).plan((300, 300), GOAL)


def test_rrt_planner_can_be_subclassed_from_python(world):
    class TunedPlanner(_core.Planner):
        """A planner with the project's options filled in, as the Python package may define one."""

        def __init__(self, grid, **overrides):
            super().__init__(grid, **{**OPTIONS, **overrides})
            self.label = f"seed {self.seed}"

        def plan_canonical(self):
            return self.plan(START, GOAL)

    p = TunedPlanner(world, seed=5, planner="rrt-star", max_iterations=500)
    assert isinstance(p, _core.Planner)
    assert (p.seed, p.planner, p.max_iterations, p.label) == (5, "rrt-star", 500, "seed 5")
    r = p.plan_canonical()
    assert r.iterations == 500
    same = _core.Planner(world, **{**OPTIONS, "seed": 5, "planner": "rrt-star", "max_iterations": 500})
    np.testing.assert_array_equal(r.tree.nodes, same.plan(START, GOAL).tree.nodes)


def test_the_result_reports_the_goal_tree_the_shortcut_and_the_set_up(world):
    p = _core.Planner(world, **{**OPTIONS, "planner": "rrt-connect", "shortcut": True})
    assert p.shortcut and p.setup_s > 0
    r = p.plan(START, GOAL)
    assert r.goal_tree.nodes.dtype == np.float64 and r.goal_tree.nodes.shape == (len(r.goal_tree.parents), 2)
    assert r.goal_tree.parents.dtype == np.int64 and r.goal_tree.costs.dtype == np.float64
    assert r.shortcut.path_before.dtype == np.float64 and r.shortcut.path_before.shape[1] == 2
    assert r.path_length <= r.shortcut.length_before and r.shortcut.time_s > 0 and r.setup_s == p.setup_s
    for name in ("goal_nodes", "goal_parents", "goal_costs", "path_before_shortcut", "length_before_shortcut",
                 "shortcut_time_s", "setup_s"):
        with pytest.raises(AttributeError):
            setattr(r, name, 0)
    exact = _core.Planner(world, **{**OPTIONS, "planner": "any-angle"}).plan(START, GOAL)
    assert exact.stop_reason == "search_complete" and exact.tree is None and exact.convergence is None
