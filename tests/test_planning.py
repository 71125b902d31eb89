"""RRT and RRT* through the Python API, every path checked by the independent geometry of the tests."""

import math

import numpy as np
import pytest

import gridnav
from independent_geometry import occupied_boxes, path_clearance, path_is_collision_free, segments_enter_boxes

START = (70.0, 422.0)
GOAL = (658.0, 435.0)
ORIGIN = (0.5, 0.5)
SQUARE = np.array([249.5, 249.5, 500.5, 500.5])  # the obstacle's cells 250..500, as a region
STRAIGHT = math.dist(START, GOAL)
# The shortest path passes the square's two lower corners (y grows downward): worked out here from
# the geometry, not taken from gridnav.
OPTIMUM = math.dist(START, (249.5, 500.5)) + (500.5 - 249.5) + math.dist((500.5, 500.5), GOAL)
FAST = dict(time_limit=math.inf)  # the iteration budget decides, so results are reproducible


@pytest.fixture(scope="module")
def world(canonical):
    return gridnav.build_world(canonical.world)


def check_path(result, cells, start=START, goal=GOAL, step=25.0, goal_radius=10.0):
    """The path's ends, its independent collision check against cells (height, width), its length."""
    assert result.status == "solved" and result.solved
    path = result.path
    assert path.dtype == np.float64 and path.ndim == 2 and path.shape[1] == 2 and len(path) >= 2
    assert tuple(path[0]) == start and tuple(path[-1]) == goal  # exactly
    assert path_is_collision_free(path, cells, ORIGIN, 1.0)
    lengths = np.hypot(*np.diff(path, axis=0).T)
    assert result.path_length == pytest.approx(lengths.sum(), rel=1e-12)
    assert result.path_length >= math.dist(start, goal) - 1e-9
    # Tree edges are at most one step; the last edge reaches the goal from within the goal radius.
    assert np.all(lengths[:-1] <= step * (1 + 1e-12))
    assert lengths[-1] <= max(goal_radius, step) * (1 + 1e-12)


def check_tree(result):
    nodes, parents = result.tree.nodes, result.tree.parents
    n = len(nodes)
    assert nodes.shape == (n, 2) and nodes.dtype == np.float64
    assert parents.shape == (n,) and parents.dtype == np.int64 and result.tree.size == n
    assert tuple(nodes[0]) == START and parents[0] == -1
    assert np.all((parents[1:] >= 0) & (parents[1:] < n))
    # Every vertex reaches the root: pointer doubling, log2(n) vectorised steps, no cycles possible.
    up = np.where(parents < 0, 0, parents)
    for _ in range(int(np.ceil(np.log2(max(n, 2)))) + 1):
        up = up[up]
    assert np.all(up == 0)
    # Costs are the tree distances from the start.
    edge = np.hypot(*(nodes[1:] - nodes[parents[1:]]).T)
    np.testing.assert_allclose(result.tree.costs[1:], result.tree.costs[parents[1:]] + edge, rtol=1e-12)


def test_the_optimum_is_617_49():
    assert round(OPTIMUM, 2) == 617.49 and round(STRAIGHT, 2) == 588.14
    length, vertices = gridnav.shortest_path(gridnav.build_world(gridnav.load_scenario().world), START, GOAL)
    # The core's search nudges each corner 1e-6 cells into the free side, so that the exact check
    # accepts the grazing segments: at most that much longer per bend.
    assert OPTIMUM <= length <= OPTIMUM + 2 * 1e-6 * 2
    np.testing.assert_allclose(vertices, [START, (249.5, 500.5), (500.5, 500.5), GOAL], atol=1e-5)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4])
def test_rrt_paths_are_collision_free(world, seed):
    r = gridnav.plan(world, START, GOAL, seed=seed, **FAST)
    check_path(r, world.cells)
    check_tree(r)
    assert r.stop_reason == "first_solution" and r.iterations == r.first_solution_iteration
    # Every edge of the tree is collision-free too, by the independent check.
    edges_a, edges_b = r.tree.nodes[r.tree.parents[1:]], r.tree.nodes[1:]
    assert not segments_enter_boxes(edges_a, edges_b, occupied_boxes(world.cells, ORIGIN, 1.0)).any()


def test_same_seed_same_result_different_seed_different_tree(world):
    for planner in ("rrt", "rrt-star"):
        a = gridnav.plan(world, START, GOAL, planner=planner, seed=11, max_iterations=3000, **FAST)
        b = gridnav.plan(world, START, GOAL, planner=planner, seed=11, max_iterations=3000, **FAST)
        c = gridnav.plan(world, START, GOAL, planner=planner, seed=12, max_iterations=3000, **FAST)
        np.testing.assert_array_equal(a.path, b.path)
        for name in ("nodes", "parents", "costs"):
            np.testing.assert_array_equal(getattr(a.tree, name), getattr(b.tree, name))
        # Improvements: the same iterations and lengths (the times are the clock's).
        np.testing.assert_array_equal(a.convergence[:, [0, 2]], b.convergence[:, [0, 2]])
        assert a.path_length == b.path_length and a.iterations == b.iterations
        assert a.tree.size != c.tree.size or not np.array_equal(a.tree.nodes, c.tree.nodes)
        check_path(c, world.cells)


def test_gnat_equals_the_linear_oracle(world):
    kw = dict(planner="rrt-star", seed=5, max_iterations=2000, **FAST)
    gnat = gridnav.plan(world, START, GOAL, nearest="gnat", **kw)
    linear = gridnav.plan(world, START, GOAL, nearest="linear", **kw)
    np.testing.assert_array_equal(gnat.tree.nodes, linear.tree.nodes)
    np.testing.assert_array_equal(gnat.tree.parents, linear.tree.parents)
    approx = gridnav.plan(world, START, GOAL, nearest="sqrt-approx", **kw)
    check_path(approx, world.cells)


@pytest.fixture(scope="module")
def rrt_star_runs(world):
    """Two generous RRT* runs (30000 samples each, about 0.4 s)."""
    return [gridnav.plan(world, START, GOAL, planner="rrt-star", seed=s, max_iterations=30_000, **FAST) for s in (1, 2)]


def test_rrt_star_converges_to_the_optimum(world, rrt_star_runs):
    for r in rrt_star_runs:
        check_path(r, world.cells)
        check_tree(r)
        assert r.stop_reason == "iteration_budget" and r.iterations == 30_000
        imp = r.convergence
        assert imp.shape[1] == 3 and len(imp) >= 10
        assert np.all(np.diff(imp[:, 2]) < 0)  # the best length only ever falls
        assert np.all(np.diff(imp[:, 0]) > 0) and np.all(np.diff(imp[:, 1]) >= 0)
        assert imp[0, 0] == r.first_solution_iteration and imp[0, 1] == r.time_to_first_solution_s
        assert imp[-1, 2] == pytest.approx(r.path_length, rel=1e-12)
        assert OPTIMUM - 1e-6 <= r.path_length <= 1.02 * OPTIMUM
        assert math.isfinite(r.gamma) and r.gamma > 0


def test_rrt_star_beats_rrt_from_the_same_samples(world, rrt_star_runs):
    rrt = gridnav.plan(world, START, GOAL, planner="rrt", seed=1, **FAST)
    assert rrt_star_runs[0].path_length < rrt.path_length
    assert rrt.gamma is None  # RRT has no neighbourhood radius


def test_rrt_keep_running_only_shortens(world):
    first = gridnav.plan(world, START, GOAL, seed=3, **FAST)
    more = gridnav.plan(world, START, GOAL, seed=3, keep_running=True, max_iterations=4000, **FAST)
    check_path(more, world.cells)
    assert more.iterations == 4000 and more.path_length <= first.path_length
    assert more.convergence[0, 2] == first.path_length


def test_enclosed_goal_gives_no_path(world):
    enclosed = gridnav.OccupancyGrid.from_array(world.cells, 1.0, ORIGIN)
    for box in ((640, 420, 680, 420), (640, 450, 680, 450), (640, 420, 640, 450), (680, 420, 680, 450)):
        enclosed.add_rectangle(*box)
    for planner in ("rrt", "rrt-star"):
        r = gridnav.plan(enclosed, START, GOAL, planner=planner, seed=1, max_iterations=1500, **FAST)
        assert r.status == "no_path" and not r.solved and r.stop_reason == "iteration_budget"
        assert r.iterations == 1500 and r.path.shape == (0, 2) and math.isnan(r.path_length)
        assert math.isnan(r.time_to_first_solution_s) and r.convergence.shape == (0, 3)
        check_tree(r)
    # The clock also ends a run: an iteration budget that could never be used up.
    r = gridnav.plan(enclosed, START, GOAL, seed=1, max_iterations=10**15, time_limit=0.05)
    assert r.status == "no_path" and r.stop_reason == "time_limit"


@pytest.mark.parametrize("start, goal, message", [
    ((1200, 5), GOAL, "start .* outside"),
    ((-1, 422), GOAL, "start .* outside"),
    ((300, 300), GOAL, "start .* occupied"),
    ((math.nan, 5), GOAL, "start must be finite"),
    (START, (400, 400), "goal .* occupied"),
    (START, (658, 1000.5), "goal .* outside"),
    (START, (math.inf, 435), "goal must be finite"),
    (START, (1, 2, 3), "goal must have shape"),
])
def test_invalid_start_or_goal_raises(world, start, goal, message):
    with pytest.raises(ValueError, match=message):
        gridnav.plan(world, start, goal)


@pytest.mark.parametrize("kwargs, name", [
    (dict(step=0.0), "step"),
    (dict(step=-3.0), "step"),
    (dict(step=math.nan), "step"),
    (dict(goal_bias=1.5), "goal_bias"),
    (dict(goal_bias=-0.01), "goal_bias"),
    (dict(goal_radius=-1.0), "goal_radius"),
    (dict(max_iterations=0), "max_iterations"),
    (dict(time_limit=0.0), "time_limit"),
    (dict(robot_radius=-1.0), "robot_radius"),
    (dict(gamma=0.0), "gamma"),
    (dict(seed=-1), "seed"),
    (dict(planner="prm"), "planner"),
    (dict(nearest="kd-tree"), "nearest"),
])
def test_bad_parameters_raise_naming_the_argument(world, kwargs, name):
    with pytest.raises(ValueError, match=name):
        gridnav.plan(world, START, GOAL, **kwargs)
    with pytest.raises(ValueError, match=name):
        gridnav.Planner(world, **kwargs)


def test_robot_radius_keeps_the_disc_clear(world):
    for planner, iterations in (("rrt", 20_000), ("rrt-star", 4000)):
        r = gridnav.plan(world, START, GOAL, planner=planner, robot_radius=6.0, seed=2, max_iterations=iterations,
                         **FAST)
        check_path(r, world.cells)
        assert path_clearance(r.path, SQUARE) >= 6.0
    with pytest.raises(ValueError, match="robot_radius"):
        gridnav.plan(world, (245, 300), GOAL, robot_radius=6.0)


def test_inflation_and_distance_transform_against_brute_force():
    rng = np.random.default_rng(4)
    cells = (rng.random((23, 31)) < 0.02).astype(np.uint8)
    grid = gridnav.OccupancyGrid.from_array(cells, 0.5, (1.0, -2.0))
    iy, ix = np.nonzero(cells)
    yy, xx = np.mgrid[0:23, 0:31]
    dx = np.abs(xx[..., None] - ix)  # (23, 31, M): every cell against every obstacle cell
    dy = np.abs(yy[..., None] - iy)
    np.testing.assert_array_equal(gridnav.distance_transform(grid), 0.5 * np.sqrt((dx**2 + dy**2).min(-1)))
    gap = 0.5 * np.hypot(np.maximum(dx - 1, 0), np.maximum(dy - 1, 0)).min(-1)
    for radius in (0.0, 0.3, 0.5, 1.2, 2.0):
        want = (cells != 0) | (gap < radius)
        np.testing.assert_array_equal(gridnav.inflate_obstacles(grid, radius).cells != 0, want)
    with pytest.raises(ValueError, match="radius"):
        gridnav.inflate_obstacles(grid, -0.5)


def test_segment_is_free_agrees_with_the_independent_check(world):
    rng = np.random.default_rng(8)
    a = rng.uniform(150, 600, size=(400, 2))
    b = a + rng.uniform(-120, 120, size=(400, 2))
    ok = np.array([world.is_free_point(*p) for p in a])  # a few hundred test segments
    a, b = a[ok], b[ok]
    got = np.array([gridnav.segment_is_free(world, p, q) for p, q in zip(a, b)])
    want = ~segments_enter_boxes(a, b, SQUARE[None])
    np.testing.assert_array_equal(got, want)
    assert 50 < got.sum() < len(got) - 50


def test_planner_object_and_its_grid(world):
    p = gridnav.Planner(world, planner="rrt-star", robot_radius=2.0, seed=9, max_iterations=500)
    assert p.planner == "rrt-star" and p.keep_running and p.seed == 9 and p.max_iterations == 500
    assert p.planning_grid.occupied_count == 255 * 255  # two cells around the square, corners included
    assert p.free_area == 1e6 - p.planning_grid.occupied_count
    assert p.gamma == pytest.approx(gridnav.default_rrt_star_gamma(p.free_area))
    assert p.gamma == pytest.approx(1.1 * math.sqrt(6 * p.free_area / math.pi))
    assert p.near_radius(1) == 0.0 and p.near_radius(1000) == 25.0
    assert p.near_radius(10**6) == pytest.approx(p.gamma * math.sqrt(math.log(1e6) / 1e6), rel=1e-13)
    r1, r2 = p.plan(START, GOAL), p.plan(START, GOAL)
    np.testing.assert_array_equal(r1.tree.nodes, r2.tree.nodes)
    assert not gridnav.Planner(world).keep_running


def test_planning_on_the_map(canonical, canonical_run):
    spec = canonical.with_planning(on="map", planner="rrt", seed=4).planning
    run = gridnav.run_planning(canonical, spec, canonical_run.log_odds[-1])
    check_path(run.result, run.inflated)
    # What the planner saw: the mapped hits, nothing else (unknown cells count as free).
    np.testing.assert_array_equal(run.occupied, (canonical_run.log_odds[-1] > 0).astype(np.uint8))
    with pytest.raises(ValueError, match="unknown cells occupied.*start"):
        gridnav.run_planning(canonical, canonical.with_planning(on="map", unknown="occupied").planning,
                             canonical_run.log_odds[-1])


def test_a_planning_run_reports_gamma_for_the_rrt_star_family(canonical):
    gammas = {}
    for planner in ("rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle"):
        spec = canonical.with_planning(planner=planner, max_iterations=3000, **FAST).planning
        run = gridnav.run_planning(canonical, spec)
        gammas[planner] = run.gamma
        if run.gamma is not None:
            assert run.gamma == run.result.gamma  # the constant the run ended with
    assert gammas["rrt"] is gammas["rrt-connect"] is gammas["any-angle"] is None
    planner = gridnav.Planner(gridnav.build_world(canonical.world), planner="rrt-star")
    assert gammas["rrt-star"] == planner.gamma  # RRT*'s is the free area's throughout
    # Informed RRT* ends with the informed set's, smaller than the free area's once it has pruned.
    assert 0 < gammas["informed-rrt-star"] < gammas["rrt-star"]
