"""The picture of a plan for a robot with a heading (viz.pose_figures), read back from the figure's
artists on small scenes planned with _core.PosePlanner: RRT-Connect across a wall (two trees driven
in opposite directions), Hybrid A* and RRT-Connect parking in a bay that can only be entered in reverse
(forward and reverse pieces in two colours, cusps), a differential drive that turns in place, and a
query that finds nothing. The trees' drawn points are checked against the exact curves rebuilt here
edge by edge, the outlines against the footprint, the heat map against counts made here."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.colors import to_rgba
from matplotlib.image import AxesImage
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch

from gridnav import _core
from gridnav.viz.pose_figures import (
    FORWARD_COLOR,
    GOAL_TREE_COLOR,
    REVERSE_COLOR,
    START_TREE_COLOR,
    direction_polyline,
    direction_runs,
    expansion_counts,
    outline_count,
    outline_poses,
    plot_pose_arrow,
    pose_plan_figure,
    tree_curve_spacing,
)

PNG = b"\x89PNG\r\n\x1a\n"
CAR = _core.Footprint.rectangle(4, 2, 1)
RS = _core.MotionModel("reeds-shepp", turning_radius=5)
# Reverse costs twice as much, a gear change 5: the car drives forward to the bay and backs into it.
PARKING_RS = _core.MotionModel("reeds-shepp", turning_radius=5, reverse_cost=2.0, gear_change_cost=5.0)
TURN = _core.MotionModel("point-turn", rotation_cost=1.0)


def options(planner: str, **changes) -> dict:
    o = dict(planner=planner, nearest="gnat", step=8.0, goal_bias=0.05, goal_radius=6.0, max_iterations=20000,
             time_limit=float("inf"), keep_running=None, gamma=None, seed=1, shortcut=False,
             check_tolerance=0.05)
    o.update(changes)
    return o


def walled_grid() -> _core.OccupancyGrid:
    """80 x 60 cells: a wall across the middle with a gap at the bottom."""
    grid = _core.OccupancyGrid(_core.GridGeometry(80, 60, 1.0, (0.0, 0.0)))
    grid.add_rectangle(38.5, 0.0, 41.5, 45.5)
    return grid


def parking_grid() -> _core.OccupancyGrid:
    """60 x 36 cells: a row of parked cars (3 cells wide, 1 apart: too narrow for the car) along the top
    with one free bay [20, 25), an island across the lane, a kerb at the bottom."""
    grid = _core.OccupancyGrid(_core.GridGeometry(60, 36, 1.0, (0.0, 0.0)))
    for x0 in [*range(1, 20, 4), *range(25, 60, 4)]:
        grid.add_rectangle(x0, 0, min(x0 + 3, 60), 6)
    grid.add_rectangle(0, 34, 60, 36)
    grid.add_rectangle(14, 16, 44, 20)
    return grid


WALL_QUERY = ((10.0, 10.0, 0.0), (70.0, 10.0, math.pi))
# The goal faces out of the bay: the car can only arrive there in reverse.
PARKING_QUERY = ((52.0, 28.0, math.pi), (22.5, 2.0, math.pi / 2))


class Scene:
    def __init__(self, grid, motion, planner, query, **changes):
        self.grid, self.motion, self.start, self.goal = grid, motion, *query
        self.result = _core.PosePlanner(grid, CAR, motion, **options(planner, **changes)).plan(self.start, self.goal)
        self.figure = pose_plan_figure(grid.cells, grid.geometry, self.result, CAR, motion, self.start, self.goal,
                                       f"{planner} test")
        self.ax = self.figure.axes[0]


@pytest.fixture(scope="module")
def connect():
    return Scene(walled_grid(), RS, "rrt-connect", WALL_QUERY)


@pytest.fixture(scope="module")
def hybrid_parking():
    return Scene(parking_grid(), PARKING_RS, "hybrid-a-star", PARKING_QUERY, max_iterations=200000)


@pytest.fixture(scope="module")
def connect_parking():
    return Scene(parking_grid(), PARKING_RS, "rrt-connect", PARKING_QUERY)


@pytest.fixture(scope="module")
def turning():
    return Scene(walled_grid(), TURN, "rrt", WALL_QUERY)


def labelled(ax, cls, prefix):
    found = [a for a in [*ax.collections, *ax.lines] if isinstance(a, cls) and a.get_label().startswith(prefix)]
    assert len(found) <= 1, [a.get_label() for a in found]
    return found[0] if found else None


def polyline_runs(line) -> list[np.ndarray]:
    """A line's points cut at its NaN rows."""
    xy = np.column_stack(line.get_data()).astype(np.float64)
    cut = np.flatnonzero(np.isnan(xy[:, 0]))
    return [p[np.isfinite(p[:, 0])] for p in np.split(xy, cut) if np.isfinite(p[:, 0]).any()]


def expected_tree_segments(motion, tree, spacing, child_to_parent):
    """Every edge's cheapest curve rebuilt here (shortest_curve, Curve.sample), cut into its pieces."""
    nodes, parents = tree.nodes, tree.parents
    pieces = []
    for child in np.flatnonzero(parents >= 0):
        a, b = nodes[parents[child]], nodes[child]
        curve = _core.shortest_curve(motion, b, a) if child_to_parent else _core.shortest_curve(motion, a, b)
        xy = curve.sample(spacing)[0][:, :2]
        pieces.append(np.stack([xy[:-1], xy[1:]], axis=1))
    return np.concatenate(pieces)


def check_tree(scene, prefix, tree, color, child_to_parent=False):
    lines = labelled(scene.ax, LineCollection, prefix)
    assert lines is not None, prefix
    assert to_rgba(lines.get_edgecolor()[0])[:3] == to_rgba(color)[:3]
    spacing = tree_curve_spacing(scene.grid.geometry, scene.motion)
    got = np.asarray(lines.get_segments())
    want = expected_tree_segments(scene.motion, tree, spacing, child_to_parent)
    # The same pieces in the same order: curves, not straight parent-child lines.
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9)
    straight = len(tree.nodes) - 1
    assert len(got) > straight  # some edge is cut into several pieces
    return lines


def test_rrt_connect_draws_both_trees_as_the_curves_they_drive(connect):
    r = connect.result
    assert r.solved and r.goal_tree is not None
    start_tree = check_tree(connect, "start tree", r.tree, START_TREE_COLOR)
    goal_tree = check_tree(connect, "goal tree", r.goal_tree, GOAL_TREE_COLOR, child_to_parent=True)
    assert start_tree.zorder < labelled(connect.ax, Line2D, "forward").zorder
    assert goal_tree.get_label() == f"goal tree ({r.goal_tree.size} vertices)"
    # A goal tree's edges run child -> parent: drawn the other way, a Reeds-Shepp curve is the same set
    # of points only when the word is its own reverse; the first piece of each edge starts at the child.
    firsts = np.asarray(goal_tree.get_segments())[0][0]
    child = np.flatnonzero(r.goal_tree.parents >= 0)[0]
    np.testing.assert_allclose(firsts, r.goal_tree.nodes[child, :2], rtol=0, atol=1e-12)
    assert not connect.ax.get_images()[1:]  # no heat map without Hybrid A*
    assert f"{r.poses.direction_changes} direction change" in connect.ax.get_title()


def test_the_path_is_forward_in_one_colour_and_reverse_in_another(hybrid_parking, connect_parking):
    for scene in (hybrid_parking, connect_parking):
        path = scene.result.poses
        assert scene.result.solved and path.direction_changes >= 1
        assert (path.directions == -1).any() and path.directions[-1] == -1  # it backs into the bay
        forward = labelled(scene.ax, Line2D, "forward")
        reverse = labelled(scene.ax, Line2D, "reverse")
        assert to_rgba(forward.get_color()) == to_rgba(FORWARD_COLOR)
        assert to_rgba(reverse.get_color()) == to_rgba(REVERSE_COLOR)
        assert to_rgba(FORWARD_COLOR) != to_rgba(REVERSE_COLOR)
        assert forward.get_linestyle() == "-" and reverse.get_linestyle() != "-"  # reverse is dashed
        # Each run of a line is a run of the path's samples driven in that direction, exactly.
        poses, d = path.poses[:, :2], path.directions
        for line, sign in ((forward, 1), (reverse, -1)):
            runs = polyline_runs(line)
            piece = d[1:] == sign
            starts = np.flatnonzero(piece & ~np.concatenate([[False], piece[:-1]]))
            ends = np.flatnonzero(piece & ~np.concatenate([piece[1:], [False]]))
            assert len(runs) == len(starts)
            for run, a, b in zip(runs, starts, ends):
                np.testing.assert_array_equal(run, poses[a:b + 2])
        # The labels carry the exact lengths of the segments.
        lengths, kinds = path.lengths, np.asarray(path.kinds)
        assert f"({np.abs(lengths[(lengths < 0) & (kinds != 'turn-in-place')]).sum():.2f})" in reverse.get_label()
        cusps = labelled(scene.ax, Line2D, "change of direction")
        assert len(cusps.get_xdata()) == path.direction_changes
        assert f"{path.direction_changes} direction change" in scene.ax.get_title()


def test_footprint_outlines_evenly_along_the_path_and_at_start_and_goal(hybrid_parking):
    scene = hybrid_parking
    path = scene.result.poses
    outlines = labelled(scene.ax, PolyCollection, "footprint along the path")
    n = outline_count(path.travelled, CAR)
    assert 10 <= n <= 25 and outlines.get_label() == f"footprint along the path ({n})"
    drawn = np.array([p.vertices[:4] for p in outlines.get_paths()])
    assert len(drawn) == n
    chosen = outline_poses(path.poses, n)
    np.testing.assert_allclose(drawn, CAR.placed(chosen), rtol=0, atol=1e-12)
    # Evenly by length travelled: each within a sample spacing of its share of the length.
    travelled = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path.poses[:, :2], axis=0).T))])
    at = travelled[[int(np.flatnonzero((path.poses == pose).all(axis=1))[0]) for pose in chosen]]
    share = np.linspace(0, travelled[-1], n + 2)[1:-1]
    assert np.abs(at - share).max() <= path.spacing + 1e-9
    # Start and goal: the footprint filled, with an arrow along the heading.
    others = [c for c in scene.ax.collections if isinstance(c, PolyCollection) and c is not outlines
              and len(c.get_paths()) == 1]
    placed = {tuple(np.round(c.get_paths()[0].vertices[:4].ravel(), 9)) for c in others}
    for pose in (scene.start, scene.goal):
        assert tuple(np.round(CAR.placed([pose])[0].ravel(), 9)) in placed
    arrows = [p for p in scene.ax.patches if isinstance(p, FancyArrowPatch)]
    assert len(arrows) == 2
    texts = [t.get_text() for t in scene.figure.legends[0].get_texts()]
    assert "start (52, 28, 180°), footprint" in texts and "goal (22.5, 2, 90°), footprint" in texts


def test_an_arrow_points_along_the_heading(hybrid_parking):
    ax = hybrid_parking.figure.add_axes((0, 0, 0.1, 0.1))
    ax.set_xlim(0, 20)
    ax.set_ylim(0, 20)
    for yaw in (0.0, 1.0, 2.5, -2.0):
        arrow = plot_pose_arrow(ax, (10.0, 10.0, yaw), 4.0, "gold")
        tips = arrow.get_path().vertices
        far = tips[np.argmax(np.hypot(tips[:, 0] - 10, tips[:, 1] - 10))]
        assert math.isclose(math.hypot(far[0] - 10, far[1] - 10), 4.0, rel_tol=1e-6)
        assert math.isclose(math.atan2(far[1] - 10, far[0] - 10), yaw, abs_tol=1e-6)


def test_hybrid_a_star_expansions_are_a_heat_map_under_its_search_tree(hybrid_parking):
    scene = hybrid_parking
    r = scene.result
    images = scene.ax.get_images()
    assert len(images) == 2  # the map, then the heat map
    heat = images[1]
    assert isinstance(heat, AxesImage) and heat.zorder < labelled(scene.ax, LineCollection, "search tree").zorder
    g = scene.grid.geometry
    counts = np.zeros((g.height, g.width), dtype=np.int64)
    np.add.at(counts, (np.floor(r.expanded[:, 1]).astype(int), np.floor(r.expanded[:, 0]).astype(int)), 1)
    shown = heat.get_array()
    np.testing.assert_array_equal(np.ma.getmaskarray(shown), counts == 0)  # never expanded: transparent
    np.testing.assert_array_equal(shown.filled(0), counts)
    np.testing.assert_array_equal(expansion_counts(r.expanded, g), counts)
    assert counts.sum() == len(r.expanded) > 0
    check_tree(scene, "search tree", r.tree, START_TREE_COLOR)
    texts = [t.get_text() for t in scene.figure.legends[0].get_texts()]
    assert f"expanded poses ({len(r.expanded)}): heat map per cell" in texts


def test_turns_in_place_are_marked_once_each(turning):
    path = turning.result.poses
    kinds = np.asarray(path.kinds)
    turning_runs = int(np.sum((kinds == "turn-in-place") & np.concatenate([[True], kinds[:-1] != "turn-in-place"])))
    assert turning_runs >= 2
    turns = labelled(turning.ax, Line2D, "turn in place")
    assert turns.get_label() == f"turn in place ({turning_runs})"
    # Each mark stands where a turn is: the positions of the samples turning on the spot.
    marks = np.column_stack(turns.get_data())
    on_spot = path.poses[path.directions == 0, :2]
    assert all((np.abs(on_spot - m).max(axis=1) < 1e-9).any() for m in marks)
    assert labelled(turning.ax, Line2D, "reverse") is None  # a differential drive here never reverses
    check_tree(turning, "tree", turning.result.tree, START_TREE_COLOR)


def test_a_query_without_a_path_still_draws_its_tree_and_poses():
    grid = walled_grid()
    result = _core.PosePlanner(grid, CAR, RS, **options("rrt", max_iterations=5)).plan(*WALL_QUERY)
    assert not result.solved
    fig = pose_plan_figure(grid.cells, grid.geometry, result, CAR, RS, *WALL_QUERY, "nothing found")
    ax = fig.axes[0]
    assert "no path (no_path, iteration_budget)" in ax.get_title()
    assert labelled(ax, Line2D, "forward") is None
    assert len([p for p in ax.patches if isinstance(p, FancyArrowPatch)]) == 2


def test_a_metric_map_is_drawn_y_up_from_its_log_odds():
    grid = _core.OccupancyGrid(_core.GridGeometry(60, 40, 0.25, (-5.0, 2.0)))
    grid.add_rectangle(2.0, 2.0, 3.0, 9.0)
    log_odds = np.where(grid.cells != 0, 2.0, -1.0).astype(np.float32)
    car = _core.Footprint.rectangle(1.0, 0.5, 0.25)
    model = _core.MotionModel("reeds-shepp", turning_radius=1.0)
    start, goal = (-3.0, 5.0, 0.0), (7.0, 5.0, math.pi / 2)
    result = _core.PosePlanner(grid, car, model, **options("rrt-connect", step=2.0, goal_radius=1.0)).plan(start, goal)
    assert result.solved
    fig = pose_plan_figure(grid.cells, grid.geometry, result, car, model, start, goal, "metric", y_up=True, unit="m",
                           log_odds=log_odds)
    ax = fig.axes[0]
    assert ax.get_images()[0].origin == "lower" and ax.get_ylim() == (2.0, 12.0) and ax.get_xlabel() == "x (m)"
    assert " m (" in ax.get_title()  # "driven 12.34 m (...)"
    assert labelled(ax, Line2D, "forward").get_label().endswith(" m)")


def test_the_figure_writes_a_png(connect, hybrid_parking):
    for scene in (connect, hybrid_parking):
        buffer = io.BytesIO()
        scene.figure.savefig(buffer, format="png")
        assert buffer.getvalue().startswith(PNG) and len(buffer.getvalue()) > 20_000


def test_direction_polyline_never_bridges_two_runs():
    points = np.column_stack([np.arange(8.0), np.zeros(8)])
    # Pieces 0-1, 1-2 | gap of one piece (2-3) | 3-4 | gap | 5-6, 6-7.
    line = direction_polyline(points, np.array([1, 1, 0, 1, 0, 1, 1], dtype=bool))
    runs = [r for r in np.split(line, np.flatnonzero(np.isnan(line[:, 0]))) if len(r)]
    runs = [r[np.isfinite(r[:, 0])] for r in runs]
    assert [r[:, 0].tolist() for r in runs] == [[0, 1, 2], [3, 4], [5, 6, 7]]
    assert direction_polyline(points, np.zeros(7, dtype=bool)).shape == (0, 2)


def test_direction_runs_find_turns_and_cusps():
    d = np.array([1, 1, 0, 0, 1, -1, -1, 0, -1, 1], dtype=np.int8)
    turns, cusps = direction_runs(d)
    assert turns.tolist() == [2, 7]
    assert cusps.tolist() == [4, 8]  # the last sample driven forward, then the last driven in reverse
