"""The batch geometry of the pose pictures as Python sees it: _core.tree_curve_points (a tree's edges as
one NaN-separated polyline of the motion model's cheapest curves) against the curves rebuilt here edge by
edge with shortest_curve and Curve.sample, and Footprint.placed against the rotation written out here;
the conversions and refusals of both bindings."""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

from gridnav import _core

RS = _core.MotionModel("reeds-shepp", turning_radius=2.0)
DUBINS = _core.MotionModel("dubins", turning_radius=2.0)
TURN = _core.MotionModel("point-turn", rotation_cost=0.5)


def random_tree(seed: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(nodes (n, 3), parents (n,)): vertex 0 the root, every other's parent an earlier vertex."""
    rng = np.random.default_rng(seed)
    nodes = np.column_stack([rng.uniform(0, 30, n), rng.uniform(0, 20, n), rng.uniform(-4, 4, n)])
    parents = np.array([-1] + [int(rng.integers(0, i)) for i in range(1, n)], dtype=np.int64)
    return nodes, parents


def pieces(points: np.ndarray) -> list[np.ndarray]:
    """The polyline cut at its NaN rows."""
    cut = np.flatnonzero(np.isnan(points[:, 0]))
    assert np.isnan(points[cut, 1]).all()
    return [p for p in np.split(points, cut) if len(p)] if len(points) else []


@pytest.mark.parametrize("model", [RS, DUBINS, TURN], ids=lambda m: m.kind)
@pytest.mark.parametrize("child_to_parent", [False, True])
def test_each_edge_is_its_cheapest_curve_sampled(model, child_to_parent):
    nodes, parents = random_tree(5, 40)
    spacing = 0.4
    points = _core.tree_curve_points(model, nodes, parents, spacing, child_to_parent=child_to_parent)
    assert points.dtype == np.float64 and points.shape[1] == 2
    got = [p[~np.isnan(p[:, 0])] for p in pieces(points)]
    assert len(got) == len(nodes) - 1
    for child, piece in zip(range(1, len(nodes)), got):
        a, b = nodes[parents[child]], nodes[child]
        curve = _core.shortest_curve(model, b, a) if child_to_parent else _core.shortest_curve(model, a, b)
        want = curve.sample(spacing)[0][:, :2]
        np.testing.assert_array_equal(piece, want)  # the same core arithmetic, bit for bit
        np.testing.assert_allclose(piece[0], (b if child_to_parent else a)[:2], rtol=0, atol=1e-12)
        np.testing.assert_allclose(piece[-1], (a if child_to_parent else b)[:2], rtol=0, atol=1e-9)
    # One NaN row between two edges, none at the ends.
    assert np.isnan(points[:, 0]).sum() == len(nodes) - 2
    assert np.isfinite(points[[0, -1]]).all()


def test_no_edge_gives_no_rows_and_inputs_convert():
    assert _core.tree_curve_points(RS, np.zeros((0, 3)), np.zeros(0, dtype=np.int64), 1.0).shape == (0, 2)
    assert _core.tree_curve_points(RS, [[1.0, 2.0, 0.0]], [-1], 1.0).shape == (0, 2)
    # Lists, int32 parents and integer poses are converted.
    one = _core.tree_curve_points(RS, [[0, 0, 0], [3, 0, 0]], np.array([-1, 0], dtype=np.int32), 1)
    np.testing.assert_allclose(one, [[0, 0], [1, 0], [2, 0], [3, 0]], rtol=0, atol=1e-12)


@pytest.mark.parametrize(("nodes", "parents", "spacing", "error", "message"), [
    (np.zeros((2, 2)), [-1, 0], 1.0, ValueError, r"tree_curve_points: nodes must have shape \(N, 3\), got \(2, 2\)"),
    (np.zeros((2, 3)), [-1], 1.0, ValueError, r"tree_curve_points: parents must have shape \(2\), got \(1\)"),
    (np.zeros((2, 3)), [-1.0, 0.0], 1.0, TypeError, "tree_curve_points: parents must be an integer array"),
    ([[0, 0, 0], [1, math.nan, 0]], [-1, 0], 1.0, ValueError, r"nodes must be finite, got nodes\[1, 1\] = nan"),
    (np.zeros((2, 3)), [-1, 2], 1.0, ValueError, r"parents\[1\] must be -1 or the index of another vertex \(0..1\), got 2"),
    (np.zeros((2, 3)), [-1, 1], 1.0, ValueError, r"parents\[1\] must be -1 or the index of another vertex"),
    (np.zeros((2, 3)), [-1, 0], 0.0, ValueError, "tree_curve_points: spacing must be > 0, got 0"),
    (np.zeros((2, 3)), [-1, 0], "1", TypeError, "tree_curve_points: spacing must be a number"),
])
def test_bad_trees_are_refused_naming_the_argument(nodes, parents, spacing, error, message):
    with pytest.raises(error, match=message):
        _core.tree_curve_points(RS, nodes, parents, spacing)


def test_a_polyline_beyond_the_memory_limit_is_refused():
    _core.set_memory_limit(1_000_000)
    try:
        with pytest.raises(ValueError, match="tree_curve_points: the curves of 1 edges .* needs"):
            _core.tree_curve_points(RS, [[0, 0, 0], [3, 0, 0]], [-1, 0], 1e-6)
    finally:
        _core.set_memory_limit(None)


def test_threads_sample_trees_at_once_with_the_same_answers():
    nodes, parents = random_tree(9, 400)
    want = _core.tree_curve_points(RS, nodes, parents, 0.2)
    got = [None] * 4

    def run(i):
        got[i] = _core.tree_curve_points(RS, nodes, parents, 0.2)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in got:
        np.testing.assert_array_equal(g, want)


@pytest.mark.parametrize("footprint", [_core.Footprint.rectangle(4, 2, 1), _core.Footprint.circle(1.5, 10),
                                       _core.Footprint.polygon([[0, 0], [2, -1], [3, 1], [1, 2]])], ids=repr)
def test_placed_outlines_are_the_footprint_rotated_and_moved(footprint):
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(-50, 50, 30), rng.uniform(-50, 50, 30), rng.uniform(-7, 7, 30)])
    out = footprint.placed(poses)
    body = footprint.vertices
    assert out.shape == (30, len(body), 2) and out.dtype == np.float64
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    want = np.stack([poses[:, :1] + c * body[:, 0] - s * body[:, 1], poses[:, 1:2] + s * body[:, 0] + c * body[:, 1]], axis=-1)
    np.testing.assert_allclose(out, want, rtol=0, atol=1e-12)
    # Counter-clockwise, as the footprint: positive signed area, the body's.
    x, y = out[..., 0], out[..., 1]
    area = 0.5 * (x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y).sum(axis=1)
    bx, by = body[:, 0], body[:, 1]
    np.testing.assert_allclose(area, 0.5 * (bx * np.roll(by, -1) - np.roll(bx, -1) * by).sum(), rtol=1e-9)


def test_placed_quarter_turn_and_refusals():
    car = _core.Footprint.rectangle(4, 2, 1)
    np.testing.assert_allclose(car.placed([[10, 20, math.pi / 2]])[0], [[11, 19], [11, 23], [9, 23], [9, 19]], rtol=0, atol=1e-14)
    assert car.placed(np.zeros((0, 3))).shape == (0, 4, 2)
    with pytest.raises(ValueError, match=r"Footprint.placed: poses must have shape \(N, 3\), got \(3\)"):
        car.placed([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"Footprint.placed: poses must be finite, got poses\[1, 2\] = inf"):
        car.placed([[0, 0, 0], [1, 2, math.inf]])
    with pytest.raises(TypeError, match="Footprint.placed: poses must be a numeric array"):
        car.placed([["a", "b", "c"]])
