"""The motion models' exact steering as Python sees it (gridnav._core: MotionModel, Curve, shortest_curve,
candidate_curves, curve_costs), cross-validated against two independent pure-Python packages on seeded
random pose pairs:

- rsplan (Reeds-Shepp). Conventions: poses (x, y, yaw), yaw in radians counter-clockwise, as gridnav's;
  `turn_radius` and every length in world units, an arc's length its arc length (angle x radius);
  `Segment.length` is signed, negative in reverse, and `Segment.direction` is -1 there. Its
  `planner.path(start, end, turn_radius, runway_length, step_size, length_tolerance)` picks, among the
  curves within `length_tolerance` (default 2) of the shortest, one with fewer segments: the tests pass
  0, which gives the shortest. Its waypoints cut each segment into int(|length| / step) + 1 equal pieces,
  sharing the joints, with continuous yaw, each waypoint with its segment's direction; gridnav's
  `Curve.sample(step)` cuts a segment into ceil(|length| / step) pieces, the same number unless
  |length| / step is a whole number, so both lists are the same poses of the same curve.
- easydubins (Dubins; the `dubins` package's sdist does not build on CPython >= 3.11, see
  third_party_notes.md). Conventions: `dubins_path(start, end, radius)` takes poses in radians
  counter-clockwise and returns the word (upper-case letters, forward) with its segments' lengths in
  world units; `get_curve` takes the headings in degrees and samples points every `step` of length along
  each segment (arcs counted from their start for L, from their end for R), rounding the coordinates to
  7 decimals (`DECIMAL_ROUND`): its points are compared to 1e-6, its headings (compass-like degrees) not.

Lengths agree to 1e-9 (relative), end poses and rsplan's sampled poses to 1e-9 of the scale.
"""

from __future__ import annotations

import math
import threading

import easydubins.dubin_path as easydubins
import numpy as np
import pytest
from rsplan import planner as rsplan

from gridnav import _core, compass_to_angle

TOL = 1e-9
PAIRS = 2000


def random_pairs(seed: int, n: int, radius: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Pose pairs within a few turning radii of each other (where every family of words wins), anywhere
    in a 100 x 100 square, headings in [-pi, pi)."""
    rng = np.random.default_rng(seed)
    pairs = []
    for i in range(n):
        extent = (0.5, 2.0, 4.0, 12.0)[i % 4] * radius
        a = np.array([*rng.uniform(-50.0, 50.0, 2), rng.uniform(-math.pi, math.pi)])
        b = np.array([*(a[:2] + rng.uniform(-extent, extent, 2)), rng.uniform(-math.pi, math.pi)])
        pairs.append((a, b))
    return pairs


def scale(a, b, radius: float) -> float:
    return max(radius, *np.abs(a[:2]), *np.abs(b[:2]))


def poses_agree(p, q, size: float, tol: float = TOL) -> bool:
    dyaw = math.remainder(p[2] - q[2], 2.0 * math.pi)
    return math.hypot(p[0] - q[0], p[1] - q[1]) <= tol * size and abs(dyaw) <= tol


@pytest.mark.parametrize("radius", [0.5, 1.0, 3.0])
def test_reeds_shepp_matches_rsplan(radius):
    model = _core.MotionModel("reeds-shepp", turning_radius=radius)
    step = 0.37 * radius
    compared_samples = ties = 0
    for a, b in random_pairs(int(radius * 1000), PAIRS, radius):
        size = scale(a, b, radius)
        curve = _core.shortest_curve(model, a, b)
        theirs = rsplan.path(tuple(a), tuple(b), radius, 0.0, step, 0.0)
        assert abs(curve.length - theirs.total_length) <= TOL * max(radius, curve.length)
        assert poses_agree(curve.end, b, size)
        assert poses_agree(theirs.end.pose_2d_tuple, b, size, 1e-8)
        # The same curve (not only the same length): segment by segment, unless the optimum is tied
        # (Reeds-Shepp's C|C|C words come in pairs of equal length) and rsplan chose the other.
        their_segments = [(s.type, s.direction * abs(s.length)) for s in theirs.segments if abs(s.length) > 1e-12 * radius]
        ours = [(str(k), float(n)) for k, n, _ in curve.segments]
        same = len(ours) == len(their_segments) and all(
            k == tk and abs(n - tn) <= TOL * size for (k, n), (tk, tn) in zip(ours, their_segments)
        )
        if not same:
            ties += 1
            others = [c for c in _core.candidate_curves(model, a, b) if c.length <= curve.length + TOL * size]
            assert len(others) > 1
            continue
        poses, directions = curve.sample(step)
        waypoints = theirs.waypoints()
        if len(waypoints) != len(poses):  # a segment whose length is a whole number of steps
            continue
        compared_samples += 1
        for p, d, w in zip(poses, directions, waypoints):
            assert poses_agree(p, w.pose_2d_tuple, size)
            assert d == w.driving_direction
    assert ties < PAIRS // 2
    assert compared_samples > 0.95 * (PAIRS - ties)


def easydubins_points(curve, model, step: float) -> list[tuple]:
    """The points easydubins' get_curve samples along `curve`, computed on gridnav's curve: every `step`
    of length along a straight or a left arc from its start, along a right arc from its end, and each
    segment's end (its own stepping, in degrees for the arcs, reproduced)."""
    points, done = [], 0.0
    for kind, length, radius in curve.segments:
        length = abs(float(length))
        along: list[float] = []
        if kind == "straight":
            if int(length / step) == 0:
                along = [length]
            else:
                increment = step / length
                while increment < 1:
                    along.append(increment * length)
                    increment += step / length
                along.append(length)
        else:
            step_degrees = step * 360.0 / (2.0 * math.pi * radius)
            end_degrees = length / radius * 180.0 / math.pi
            angles, angle = [], 0.0
            while angle < end_degrees:
                angles.append(angle)
                angle += step_degrees
            angles.append(end_degrees)
            if kind == "left":
                along = [math.radians(t) * radius for t in angles[1:]]
            else:
                along = [length - math.radians(t) * radius for t in reversed(angles[:-1])]
        points += [curve.truncated(model, done + s).end for s in along]
        done += length
    return points


@pytest.mark.parametrize("radius", [0.5, 1.0, 3.0])
def test_dubins_matches_easydubins(radius):
    model = _core.MotionModel("dubins", turning_radius=radius)
    step = 0.41 * radius
    sampled = 0
    for i, (a, b) in enumerate(random_pairs(int(radius * 100) + 7, PAIRS, radius)):
        size = scale(a, b, radius)
        curve = _core.shortest_curve(model, a, b)
        word, lengths, _ = easydubins.dubins_path(tuple(a), tuple(b), radius)
        assert abs(curve.length - sum(lengths)) <= TOL * max(radius, curve.length)
        assert poses_agree(curve.end, b, size)
        # Its word, segment by segment (a segment it has of length zero, gridnav drops).
        theirs = [({"L": "left", "S": "straight", "R": "right"}[w], n) for w, n in zip(word, lengths) if n > 1e-12 * radius]
        assert [(str(k), pytest.approx(float(n), abs=TOL * size)) for k, n, _ in curve.segments] == theirs
        if i % 10 == 0:  # its sampling is slow: every tenth pair
            points = easydubins.get_curve(a[0], a[1], math.degrees(a[2]), b[0], b[1], math.degrees(b[2]), radius, step)
            expected = easydubins_points(curve, model, step)
            if len(points) == len(expected):
                sampled += 1
                for p, e in zip(points, expected):
                    assert math.hypot(p[0] - e[0], p[1] - e[1]) <= 1e-6
    assert sampled > 0.95 * PAIRS / 10


@pytest.mark.parametrize(
    "model",
    [
        _core.MotionModel("dubins", turning_radius=2.0),
        _core.MotionModel("reeds-shepp", turning_radius=2.0, reverse_cost=1.5, gear_change_cost=0.5),
        _core.MotionModel("point-turn", rotation_cost=0.3),
    ],
    ids=["dubins", "reeds-shepp", "point-turn"],
)
def test_curves_reach_the_goal_and_round_trip(model):
    for a, b in random_pairs(5, 300, 2.0):
        curve = _core.shortest_curve(model, a, b)
        assert poses_agree(curve.end, b, scale(a, b, 2.0))
        assert curve.start == tuple(a)
        segments = curve.segments
        assert segments.dtype.names == ("kind", "length", "radius") and segments.shape == (len(curve),)
        assert set(segments["kind"]) <= {"left", "straight", "right", "turn-in-place"}
        rebuilt = _core.Curve(curve.start, segments)
        assert rebuilt.end == curve.end and rebuilt.length == curve.length
        assert rebuilt.cost(model) == curve.cost(model)
        poses, directions = curve.sample(0.25)
        assert poses.dtype == np.float64 and poses.shape[1] == 3 and directions.dtype == np.int8
        assert tuple(poses[0]) == curve.start and tuple(poses[-1]) == curve.end
        assert set(directions.tolist()) <= {-1, 0, 1}
        half = curve.truncated(model, 0.5 * curve.cost(model))
        assert half.cost(model) <= 0.5 * curve.cost(model) * (1 + 1e-12)


def test_curve_costs_is_the_cost_of_each_shortest_curve():
    model = _core.MotionModel("reeds-shepp", turning_radius=1.5, reverse_cost=2.0, gear_change_cost=0.25)
    pairs = random_pairs(9, 500, 1.5)
    starts = np.array([a for a, _ in pairs])
    goals = np.array([b for _, b in pairs])
    costs = _core.curve_costs(model, starts, goals)
    assert costs.shape == (500,) and costs.dtype == np.float64
    expected = [_core.shortest_curve(model, a, b).cost(model) for a, b in pairs]
    assert costs.tolist() == expected
    # From several threads at once (the call releases the GIL): the same numbers.
    results: list[np.ndarray] = [np.empty(0)] * 4

    def run(k: int) -> None:
        results[k] = _core.curve_costs(model, starts, goals)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert r.tolist() == expected
    assert _core.curve_costs(model, np.zeros((0, 3)), np.zeros((0, 3))).shape == (0,)


def test_symmetric_and_costs():
    rs = _core.MotionModel("reeds-shepp", turning_radius=1.0)
    assert rs.symmetric and not _core.MotionModel("dubins", turning_radius=1.0).symmetric
    assert not _core.MotionModel("reeds-shepp", turning_radius=1.0, reverse_cost=2.0).symmetric
    assert _core.MotionModel("point-turn").symmetric and not _core.MotionModel("point-turn", rotation_cost=1.0).symmetric
    for a, b in random_pairs(13, 200, 1.0):
        forward, backward = _core.shortest_curve(rs, a, b), _core.shortest_curve(rs, b, a)
        assert forward.cost(rs) == pytest.approx(backward.cost(rs), rel=1e-12)
    turn = _core.MotionModel("point-turn", rotation_cost=2.0)
    curve = _core.shortest_curve(turn, (0.0, 0.0, 0.0), (0.0, 3.0, 0.0))  # a quarter turn each way
    assert curve.cost(turn) == pytest.approx(3.0 + 2.0 * math.pi)
    assert curve.length == pytest.approx(3.0)


def test_coincident_poses_give_the_empty_curve():
    for model in (
        _core.MotionModel("dubins", turning_radius=1.0),
        _core.MotionModel("reeds-shepp", turning_radius=1.0),
        _core.MotionModel("point-turn"),
    ):
        curve = _core.shortest_curve(model, (3.0, 4.0, 1.0), (3.0, 4.0, 1.0 + 2.0 * math.pi))
        assert len(curve) == 0 and curve.length == 0.0 and curve.cost(model) == 0.0
        poses, directions = curve.sample(1.0)
        assert poses.tolist() == [[3.0, 4.0, 1.0]] and directions.tolist() == [0]


def test_canonical_compass_headings_convert_to_yaw():
    """The canonical scene's headings are compass degrees (0 north, toward smaller y, clockwise):
    yaw = radians(compass_to_angle(heading)). Facing east from (210, 300) the goal 90 cells east is
    straight ahead; facing south (180), the goal 90 cells further down is too."""
    dubins = _core.MotionModel("dubins", turning_radius=10.0)
    east = math.radians(compass_to_angle(90.0))
    curve = _core.shortest_curve(dubins, (210.0, 300.0, east), (300.0, 300.0, east))
    assert [str(k) for k in curve.segments["kind"]] == ["straight"] and curve.length == pytest.approx(90.0)
    south = math.radians(compass_to_angle(180.0))
    curve = _core.shortest_curve(dubins, (300.0, 210.0, south), (300.0, 300.0, south))
    assert [str(k) for k in curve.segments["kind"]] == ["straight"] and curve.length == pytest.approx(90.0)


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        (dict(kind="dubins"), ValueError, "turning_radius is required for dubins"),
        (dict(kind="dubins", turning_radius=0.0), ValueError, "turning_radius must be finite and > 0 for dubins, got 0"),
        (dict(kind="reeds-shepp", turning_radius=math.inf), ValueError, "turning_radius must be finite"),
        (dict(kind="reeds-shepp", turning_radius=1.0, reverse_cost=0.5), ValueError, "reverse_cost must be finite and >= 1"),
        (dict(kind="reeds-shepp", turning_radius=1.0, gear_change_cost=-1.0), ValueError, "gear_change_cost must be"),
        (dict(kind="point-turn", rotation_cost=math.nan), ValueError, "rotation_cost must be finite and >= 0"),
        (dict(kind="point-turn", turning_radius=1.0), ValueError, "turning_radius is not read by point-turn"),
        (dict(kind="dubins", turning_radius=1.0, reverse_cost=2.0), ValueError, "reverse_cost is not read by dubins"),
        (dict(kind="dubins", turning_radius=1.0, rotation_cost=1.0), ValueError, "rotation_cost is not read by dubins"),
        (dict(kind="car", turning_radius=1.0), ValueError, "'dubins', 'reeds-shepp' or 'point-turn', got 'car'"),
        (dict(kind="dubins", turning_radius="1"), TypeError, "turning_radius must be a number"),
        (dict(kind="dubins", turning_radius=True), TypeError, "turning_radius must be a number"),
    ],
)
def test_bad_models_raise_naming_the_argument(kwargs, error, message):
    with pytest.raises(error, match="MotionModel: .*" + message.replace("(", r"\(").replace(")", r"\)")):
        _core.MotionModel(**kwargs)


def test_bad_arguments_raise_naming_the_argument():
    model = _core.MotionModel("reeds-shepp", turning_radius=1.0)
    with pytest.raises(ValueError, match=r"shortest_curve: start must have shape \(3\)"):
        _core.shortest_curve(model, (0.0, 0.0), (1.0, 1.0, 1.0))
    with pytest.raises(ValueError, match=r"shortest_curve: goal must be finite, got goal\[2\] = nan"):
        _core.shortest_curve(model, (0.0, 0.0, 0.0), (1.0, 1.0, math.nan))
    with pytest.raises(TypeError, match="shortest_curve: start must be a numeric array"):
        _core.shortest_curve(model, ("a", "b", "c"), (1.0, 1.0, 1.0))
    with pytest.raises(ValueError, match=r"curve_costs: goals must have shape \(N, 3\)"):
        _core.curve_costs(model, np.zeros((2, 3)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="curve_costs: starts and goals must have the same length, got 2 and 3"):
        _core.curve_costs(model, np.zeros((2, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"curve_costs: starts must be finite, got starts\[1, 0\] = inf"):
        _core.curve_costs(model, np.array([[0, 0, 0], [math.inf, 0, 0]]), np.zeros((2, 3)))
    curve = _core.shortest_curve(model, (0.0, 0.0, 0.0), (2.0, 1.0, 1.0))
    with pytest.raises(ValueError, match="sample_curve: spacing must be > 0, got 0"):
        curve.sample(0.0)
    with pytest.raises(ValueError, match="sample_curve: spacing 1e-09 would give .* poses .* more than 10000000"):
        curve.sample(1e-9)
    with pytest.raises(ValueError, match="truncate_by_cost: cost must be >= 0, got -1"):
        curve.truncated(model, -1.0)
    with pytest.raises(TypeError, match="Curve.truncated: cost must be a number"):
        curve.truncated(model, "1")
    with pytest.raises(ValueError, match="curve_cost: dubins cannot drive a reverse segment"):
        _core.Curve((0, 0, 0), [("straight", -1.0, 0.0)]).cost(_core.MotionModel("dubins", turning_radius=1.0))
    with pytest.raises(ValueError, match=r"Curve: segments\[0\] radius must be finite and > 0 for an arc, got 0"):
        _core.Curve((0, 0, 0), [("left", 1.0, 0.0)])
    with pytest.raises(ValueError, match=r"Curve: segments\[1\] radius must be 0 for a straight"):
        _core.Curve((0, 0, 0), [("left", 1.0, 1.0), ("straight", 1.0, 2.0)])
    with pytest.raises(ValueError, match="Curve: a segment's kind must be .* got 'up'"):
        _core.Curve((0, 0, 0), [("up", 1.0, 0.0)])
    with pytest.raises(TypeError, match=r"Curve: segments\[0\] must be \(kind, length, radius\)"):
        _core.Curve((0, 0, 0), [("left", 1.0)])
    with pytest.raises(ValueError, match=r"Curve: segments\[0\] length must be finite"):
        _core.Curve((0, 0, 0), [("straight", math.nan, 0.0)])
