"""Planning over generated maps, queries and options. A solved path starts at the start, ends at the
goal, is collision-free by the independent checks of tests/independent_geometry.py and is no shorter
than the exact any-angle optimum; bad options, starts and goals raise ValueError/TypeError."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import gridnav
from counting import INPUT_ERRORS, tried
from independent_geometry import path_is_collision_free
from strategies import any_float, free_point, not_a_number, occupancy_grids

PLANNERS = ("rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle")
# Relative slack of "no longer than": the optimum's corners are nudged 1e-6 cells into free space.
SLACK = 1e-6


@st.composite
def problems(draw):
    grid = draw(occupancy_grids(max_side=20))
    start = free_point(draw, grid)
    goal = free_point(draw, grid)
    assume(start is not None and goal is not None)
    return grid, start, goal


@settings(max_examples=120)
@given(problem=problems(), planner=st.sampled_from(PLANNERS), seed=st.integers(0, 2**64 - 1),
       nearest=st.sampled_from(["gnat", "sqrt-approx", "linear"]), shortcut=st.booleans(),
       robot_radius=st.sampled_from([0.0, 0.0, 0.3]))
def test_solved_paths_are_free_and_no_shorter_than_the_optimum(problem, planner, seed, nearest, shortcut,
                                                               robot_radius):
    tried()
    grid, start, goal = problem
    g = grid.geometry
    try:
        planner_obj = gridnav.Planner(grid, planner=planner, seed=seed, nearest=nearest, shortcut=shortcut,
                                         robot_radius=robot_radius * g.resolution, step=3 * g.resolution,
                                         goal_radius=g.resolution, max_iterations=1500, time_limit=math.inf)
        result = planner_obj.plan(start, goal)
    except ValueError as exc:  # the start or goal is on an inflated cell
        assert robot_radius > 0 and ("start" in str(exc) or "goal" in str(exc)), str(exc)
        return
    inflated = planner_obj.planning_grid
    optimum, _ = gridnav.shortest_path(inflated, start, goal)
    if not result.solved:
        assert result.path.shape == (0, 2) and math.isnan(result.path_length)
        return
    path = result.path
    assert tuple(path[0]) == tuple(start) and tuple(path[-1]) == tuple(goal)
    assert result.path_length == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum(), rel=1e-12, abs=1e-12)
    assert path_is_collision_free(path, inflated.cells, g.origin, g.resolution)
    assert optimum <= result.path_length * (1 + SLACK) + 1e-9


@settings(max_examples=400)
@given(option=st.sampled_from(["planner", "nearest", "step", "goal_bias", "goal_radius", "max_iterations",
                               "time_limit", "keep_running", "gamma", "robot_radius", "seed", "shortcut", "bogus"]),
       value=st.one_of(any_float, st.integers(-(2**70), 2**70), not_a_number, st.booleans(),
                       st.sampled_from(["rrt", "rrt*", "gnat", "RRT-STAR", "linear"])))
def test_every_option_is_accepted_or_refused_by_name(option, value):
    tried()
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(10, 10))
    try:
        planner = gridnav.Planner(grid, **{option: value})
    except INPUT_ERRORS as exc:
        assert option in str(exc) or option.replace("_", " ") in str(exc), str(exc)
        return
    assert option != "bogus"
    result = planner.plan((1.5, 1.5), (8.5, 8.5))
    assert result.status in ("solved", "no_path")


@settings(max_examples=300)
@given(grid=occupancy_grids(max_side=12),
       start=st.one_of(st.tuples(any_float, any_float), st.tuples(st.floats(-5, 30), st.floats(-5, 30)), not_a_number),
       goal=st.one_of(st.tuples(st.floats(-5, 30), st.floats(-5, 30)), st.tuples(any_float, any_float)),
       planner=st.sampled_from(PLANNERS))
def test_starts_and_goals_off_the_free_cells_are_refused(grid, start, goal, planner):
    tried()
    try:
        result = gridnav.plan(grid, start, goal, planner=planner, max_iterations=300, seed=1)
    except INPUT_ERRORS as exc:
        assert "start" in str(exc) or "goal" in str(exc), str(exc)
        return
    assert grid.is_free_point(*start) and grid.is_free_point(*goal)
    assert result.status in ("solved", "no_path")


@settings(max_examples=120)
@given(problem=problems())
def test_the_optimum_is_free_and_no_longer_than_the_straight_line_when_that_is_free(problem):
    tried()
    grid, start, goal = problem
    g = grid.geometry
    length, path = gridnav.shortest_path(grid, start, goal)
    straight = math.dist(start, goal)
    if gridnav.segment_is_free(grid, start, goal):
        assert length == pytest.approx(straight, rel=1e-12, abs=1e-12)
    if math.isinf(length):
        assert path.shape == (0, 2)
        return
    assert length >= straight * (1 - 1e-12)
    assert path_is_collision_free(path, grid.cells, g.origin, g.resolution)


@settings(max_examples=150)
@given(grid=occupancy_grids(max_side=16), radius=st.one_of(st.floats(0, 5), any_float))
def test_distance_transform_and_inflation_agree_with_brute_force(grid, radius):
    tried()
    g = grid.geometry
    d = gridnav.distance_transform(grid)
    occ = np.argwhere(grid.cells != 0)
    cells = np.argwhere(np.ones(g.shape, dtype=bool))
    if len(occ) == 0:
        assert np.all(np.isinf(d))
    else:
        brute = np.sqrt(((cells[:, None, :] - occ[None, :, :]) ** 2).sum(axis=2).min(axis=1)) * g.resolution
        np.testing.assert_allclose(d.reshape(-1), brute, rtol=1e-12)
    try:
        inflated = gridnav.inflate_obstacles(grid, radius)
    except INPUT_ERRORS as exc:
        assert "radius" in str(exc) and not (math.isfinite(radius) and radius >= 0)
        return
    assert np.all(inflated.cells >= grid.cells)
    if len(occ):
        # A cell is inflated when its square comes closer than radius to an occupied square.
        gap = np.maximum(np.abs(cells[:, None, :] - occ[None, :, :]) - 1, 0)
        near = (np.sqrt((gap ** 2).sum(axis=2)).min(axis=1) * g.resolution) < radius
        np.testing.assert_array_equal(inflated.cells.reshape(-1), (near | (grid.cells.reshape(-1) != 0)).astype(np.uint8))


@settings(max_examples=60)
@given(iterations=st.integers(1, 2**62), limit=st.integers(10**5, 10**9), planner=st.sampled_from(PLANNERS))
def test_trees_beyond_the_memory_limit_are_refused_before_the_run(iterations, limit, planner):
    tried()
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(10, 10))
    gridnav.set_memory_limit(limit)
    trees = 2 if planner == "rrt-connect" else 0 if planner == "any-angle" else 1
    need = trees * (iterations + 1) * 176  # bytes a vertex at most (the core's kVertexBytes)
    try:
        planner_obj = gridnav.Planner(grid, planner=planner, max_iterations=iterations, time_limit=math.inf)
    except ValueError as exc:
        assert need > limit
        assert "Planner: a tree of max_iterations + 1" in str(exc) and "the limit is" in str(exc)
        return
    assert need <= limit and planner_obj.max_iterations == iterations
    # With a time limit the budget is no reason to refuse: the clock may end the run first.
    assert gridnav.Planner(grid, planner=planner, max_iterations=iterations, time_limit=0.05).seed == 1


@settings(max_examples=300)
@given(grid=occupancy_grids(max_side=12),
       a=st.one_of(st.tuples(st.floats(-5, 30), st.floats(-5, 30)), st.tuples(any_float, any_float), not_a_number),
       b=st.one_of(st.tuples(st.floats(-5, 30), st.floats(-5, 30)), st.tuples(any_float, any_float)))
def test_segment_checks_agree_with_the_independent_check(grid, a, b):
    tried()
    g = grid.geometry
    try:
        free = gridnav.segment_is_free(grid, a, b)
    except INPUT_ERRORS as exc:
        assert "segment_is_free" in str(exc), str(exc)
        return
    inside = all(math.isfinite(v) for v in (*a, *b)) and g.contains_point(*a) and g.contains_point(*b)
    if not inside:
        assert not free
        return
    independent = path_is_collision_free(np.array([a, b]), grid.cells, g.origin, g.resolution)
    if free:
        assert independent, "the exact check let a segment through an occupied cell"
    try:
        optimum = gridnav.any_angle_optimum(grid, a, b)
    except INPUT_ERRORS as exc:
        assert "any_angle_optimum" in str(exc) and not (grid.is_free_point(*a) and grid.is_free_point(*b))
        return
    if free:
        assert optimum.length == pytest.approx(math.dist(a, b), rel=1e-12, abs=1e-12)
