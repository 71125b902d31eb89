"""Every planner name through the Python API (RRT-Connect, Informed RRT*, the exact optimum), the shortcut
and the set-up; every path checked by the independent geometry of the tests."""

import gc
import math
import weakref

import numpy as np
import pytest

import gridnav
from gridnav import _core
from gridnav.config import POINT_PLANNERS as PLANNERS  # the pose planners: tests/test_pose_planning.py
from independent_geometry import occupied_boxes, path_is_collision_free, segments_enter_boxes

START = (70.0, 422.0)
GOAL = (658.0, 435.0)
ORIGIN = (0.5, 0.5)
OPTIMUM = math.dist(START, (249.5, 500.5)) + (500.5 - 249.5) + math.dist((500.5, 500.5), GOAL)
FAST = dict(time_limit=math.inf)  # the iteration budget decides, so results are reproducible
SAMPLING = tuple(p for p in PLANNERS if p != "any-angle")


@pytest.fixture(scope="module")
def world(canonical):
    return gridnav.build_world(canonical.world)


def enclosed(world, kind):
    """The world with the goal inside a box of walls, or inside a diamond of cells that touch only at
    their corners (no straight segment passes between two of them)."""
    grid = gridnav.OccupancyGrid.from_array(world.cells, 1.0, ORIGIN)
    if kind == "box":
        for box in ((640, 420, 680, 420), (640, 450, 680, 450), (640, 420, 640, 450), (680, 420, 680, 450)):
            grid.add_rectangle(*box)
        return grid
    cells = grid.cells.copy()
    gx, gy = int(GOAL[0]) - 1, int(GOAL[1]) - 1
    for t in range(12):
        for ix, iy in ((gx - 12 + t, gy + t), (gx + t, gy + 12 - t), (gx + 12 - t, gy - t), (gx - t, gy - 12 + t)):
            cells[iy, ix] = 1
    return gridnav.OccupancyGrid.from_array(cells, 1.0, ORIGIN)


def check_path(result, cells, start=START, goal=GOAL):
    assert result.status == "solved" and result.solved
    path = result.path
    assert path.shape[1] == 2 and len(path) >= 2
    assert tuple(path[0]) == start and tuple(path[-1]) == goal  # exactly
    assert path_is_collision_free(path, cells, ORIGIN, 1.0)
    assert result.path_length == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-12)
    assert result.path_length >= (OPTIMUM - 1e-6 if (start, goal) == (START, GOAL) else math.dist(start, goal) - 1e-9)


@pytest.mark.parametrize("planner", PLANNERS)
def test_every_planner_is_reproducible_and_its_paths_are_free(world, planner):
    for seed in (1, 2, 3):
        a = gridnav.plan(world, START, GOAL, planner=planner, seed=seed, max_iterations=2000, **FAST)
        b = gridnav.plan(world, START, GOAL, planner=planner, seed=seed, max_iterations=2000, **FAST)
        check_path(a, world.cells)
        np.testing.assert_array_equal(a.path, b.path)
        for tree in ("tree", "goal_tree"):
            ta, tb = getattr(a, tree), getattr(b, tree)
            assert (ta is None) == (tb is None)
            for name in ("nodes", "parents", "costs"):
                if ta is not None:
                    np.testing.assert_array_equal(getattr(ta, name), getattr(tb, name))
        assert a.iterations == b.iterations and a.path_length == b.path_length
        if a.convergence is not None:
            np.testing.assert_array_equal(a.convergence[:, [0, 2]], b.convergence[:, [0, 2]])


@pytest.mark.parametrize("kind", ["box", "diamond"])
@pytest.mark.parametrize("planner", PLANNERS)
def test_an_enclosed_goal_gives_no_path_within_the_budget(world, planner, kind):
    grid = enclosed(world, kind)
    r = gridnav.plan(grid, START, GOAL, planner=planner, seed=1, max_iterations=1500, shortcut=True, **FAST)
    assert r.status == "no_path" and not r.solved
    assert r.path.shape == (0, 2) and math.isnan(r.path_length)
    assert r.convergence is None if planner == "any-angle" else r.convergence.shape == (0, 3)
    assert r.shortcut is None  # nothing to shortcut
    if planner == "any-angle":
        assert r.stop_reason == "search_complete" and r.iterations == 0
    else:
        assert r.stop_reason == "iteration_budget" and r.iterations == 1500


@pytest.mark.parametrize("planner", SAMPLING)
def test_the_clock_ends_every_sampling_planner(world, planner):
    r = gridnav.plan(enclosed(world, "box"), START, GOAL, planner=planner, seed=1, max_iterations=10**15,
                     time_limit=0.05)
    assert r.status == "no_path" and r.stop_reason == "time_limit"
    assert 0.05 <= r.elapsed_s < 0.05 + 0.1


def test_rrt_connect_grows_a_start_tree_and_a_goal_tree(world):
    boxes = occupied_boxes(world.cells, ORIGIN, 1.0)
    for seed in range(1, 6):
        r = gridnav.plan(world, START, GOAL, planner="rrt-connect", seed=seed, **FAST)
        check_path(r, world.cells)
        assert r.stop_reason == "first_solution" and r.iterations == r.first_solution_iteration
        assert r.gamma is None
        for nodes, parents, costs, root in ((r.tree.nodes, r.tree.parents, r.tree.costs, START),
                                            (r.goal_tree.nodes, r.goal_tree.parents, r.goal_tree.costs, GOAL)):
            n = len(nodes)
            assert nodes.shape == (n, 2) and parents.shape == (n,) and costs.shape == (n,)
            assert tuple(nodes[0]) == root and parents[0] == -1 and np.all(parents[1:] >= 0)
            assert np.all(parents[1:] < np.arange(1, n))  # no rewiring: parents are older
            edge = np.hypot(*(nodes[1:] - nodes[parents[1:]]).T)
            np.testing.assert_allclose(costs[1:], costs[parents[1:]] + edge, rtol=1e-12)
            assert np.all(edge <= 25.0 * (1 + 1e-12))
            assert not segments_enter_boxes(nodes[parents[1:]], nodes[1:], boxes).any()
        assert r.tree.size == len(r.tree.nodes)
        # The path: the start tree to the junction, then the goal tree to the goal.
        assert len(r.path) <= len(r.tree.nodes) + len(r.goal_tree.nodes) - 1


def test_the_other_planners_have_no_goal_tree(world):
    for planner in ("rrt", "rrt-star", "informed-rrt-star", "any-angle"):
        r = gridnav.plan(world, START, GOAL, planner=planner, seed=1, max_iterations=500, **FAST)
        assert r.goal_tree is None
        assert (r.tree is None) == (planner == "any-angle")


def test_rrt_connect_is_faster_to_a_first_solution_than_rrt_in_iterations(world):
    # Not a timing: samples drawn, over ten seeds (RRT-Connect draws no goal-biased samples).
    rrt = [gridnav.plan(world, START, GOAL, seed=s, **FAST).iterations for s in range(10)]
    connect = [gridnav.plan(world, START, GOAL, planner="rrt-connect", seed=s, **FAST).iterations for s in range(10)]
    assert np.median(connect) < np.median(rrt)


def test_informed_rrt_star_starts_as_rrt_star_then_converges_faster(world):
    kw = dict(seed=2, max_iterations=15_000, **FAST)
    star = gridnav.plan(world, START, GOAL, planner="rrt-star", **kw)
    informed = gridnav.plan(world, START, GOAL, planner="informed-rrt-star", **kw)
    check_path(informed, world.cells)
    assert informed.first_solution_iteration == star.first_solution_iteration
    assert informed.convergence[0, 2] == star.convergence[0, 2]
    assert np.all(np.diff(informed.convergence[:, 2]) < 0)
    assert informed.stop_reason == "iteration_budget" and informed.iterations == 15_000
    assert informed.path_length < 1.01 * OPTIMUM
    assert informed.tree.size < star.tree.size  # pruned
    assert gridnav.Planner(world, planner="informed-rrt-star").keep_running


@pytest.mark.parametrize("planner", PLANNERS)
def test_the_shortcut_never_lengthens_and_never_clips(world, planner):
    for seed in (1, 2, 3):
        kw = dict(planner=planner, seed=seed, max_iterations=1500, **FAST)
        plain = gridnav.plan(world, START, GOAL, **kw)
        cut = gridnav.plan(world, START, GOAL, shortcut=True, **kw)
        check_path(cut, world.cells)
        np.testing.assert_array_equal(cut.shortcut.path_before, plain.path)
        assert cut.shortcut.length_before == plain.path_length
        assert cut.path_length <= plain.path_length
        assert cut.shortcut.time_s > 0 and plain.shortcut is None
        if plain.tree is not None:  # the planner's own result is unchanged
            np.testing.assert_array_equal(cut.tree.nodes, plain.tree.nodes)
        again = gridnav.plan(world, START, GOAL, shortcut=True, **kw)
        np.testing.assert_array_equal(again.path, cut.path)
        if planner != "any-angle":
            assert cut.path_length < plain.path_length
    assert not gridnav.Planner(world).shortcut and gridnav.Planner(world, shortcut=True).shortcut


def test_any_angle_is_the_exact_shortest_path(world):
    r = gridnav.plan(world, START, GOAL, planner="any-angle")
    length, vertices = gridnav.shortest_path(world, START, GOAL)
    assert r.status == "solved" and r.stop_reason == "search_complete"
    assert r.path_length == pytest.approx(length, rel=1e-15)
    np.testing.assert_array_equal(r.path, vertices)
    assert OPTIMUM <= r.path_length <= OPTIMUM + 1e-5
    assert r.tree is None and r.goal_tree is None and r.convergence is None and r.iterations == 0
    assert r.first_solution_iteration == 0 and r.time_to_first_solution_s <= r.elapsed_s
    check_path(r, world.cells)
    # With a robot radius it plans on the inflated grid, like every planner.
    wide = gridnav.plan(world, START, GOAL, planner="any-angle", robot_radius=6.0)
    assert wide.path_length > r.path_length
    with pytest.raises(ValueError, match="start .* occupied"):
        gridnav.plan(world, (300, 300), GOAL, planner="any-angle")


def test_rrt_and_rrt_star_keep_their_canonical_results(world):
    # As the planner grew them before RRT-Connect and the others joined it (`gridnav run`'s RRT among them).
    rrt = gridnav.plan(world, START, GOAL, seed=1, **FAST)
    assert rrt.path_length == pytest.approx(936.6628306490289, rel=1e-13)
    assert (rrt.tree.size, rrt.iterations, len(rrt.path)) == (306, 340, 39)
    star = gridnav.plan(world, START, GOAL, planner="rrt-star", seed=7, max_iterations=2000, **FAST)
    assert star.path_length == pytest.approx(744.55608532839335, rel=1e-13) and star.tree.size == 1906


def test_the_set_up_is_reported_and_one_planner_answers_many_queries(world):
    p = gridnav.Planner(world, planner="rrt-connect", seed=4)
    assert p.setup_s > 0
    for goal in (GOAL, (900.0, 100.0), (400.0, 700.0)):
        r = p.plan(START, goal)
        check_path(r, world.cells, goal=goal)
        assert r.setup_s == p.setup_s
    assert gridnav.Planner(world, robot_radius=3.0).setup_s > 0


def test_the_planner_keeps_the_grid_it_reads_alive():
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(200, 200, 1.0, (0.0, 0.0)))
    grid.add_rectangle(80, 20, 120, 180)
    alive = weakref.ref(grid)
    p = gridnav.Planner(grid, planner="rrt-connect", seed=1)
    cells = grid.cells.copy()
    del grid
    gc.collect()
    assert alive() is not None  # the planner holds it
    r = p.plan((10.5, 100.5), (190.5, 100.5))
    assert r.solved and path_is_collision_free(r.path, cells, (0.0, 0.0), 1.0)
    np.testing.assert_array_equal(p.planning_grid.cells, cells)
    del p
    gc.collect()
    assert alive() is None


def test_a_scenario_plans_with_every_planner_and_the_shortcut(canonical):
    for planner in PLANNERS:
        spec = canonical.with_planning(planner=planner, max_iterations=2000, shortcut=True).planning
        run = gridnav.run_planning(canonical, spec)
        check_path(run.result, run.occupied)
        assert run.result.path_length <= run.result.shortcut.length_before
