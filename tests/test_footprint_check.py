"""The footprint check against shapely, an independent geometry library.

Poses: gridnav's exact pose_free equals shapely's answer (the footprint polygon meets the union of the
occupied cells' closed squares, or is not inside the map's interior) on thousands of random poses of random
convex footprints on random grids; straight motions likewise against the hull of the two copies.
Curves (arcs of several radii, straight pieces, turns in place, forward and reverse): their poses are
rebuilt here from the segments' closed form, every 1 mm of travel (every 1e-3 rad of a turn in place),
and checked with shapely; whenever that finds a collision, curve_free must be False. How conservative
curve_free is, is measured: the share of the curves it refuses that the dense check finds free, and
their clearance, which must stay within the stated bound.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from shapely.geometry import MultiPoint, Point, box

from gridnav import _core

RESOLUTION = 0.1  # metres per cell
WIDTH, HEIGHT = 80, 70
ORIGIN = (-2.0, 1.0)
TOLERANCE = 0.01  # metres


# --- the world, the footprints and the curves, built here ---------------------------------------------


def random_cells(rng: np.random.Generator, blocks: int, scatter: float) -> np.ndarray:
    """uint8 (HEIGHT, WIDTH): a few rectangular blocks and scattered single cells."""
    cells = (rng.random((HEIGHT, WIDTH)) < scatter).astype(np.uint8)
    for _ in range(blocks):
        x0, y0 = rng.integers(0, WIDTH - 4), rng.integers(0, HEIGHT - 4)
        cells[y0 : y0 + rng.integers(1, 8), x0 : x0 + rng.integers(1, 8)] = 1
    return cells


class World:
    """The grid for gridnav and the same cells as shapely boxes, plus the map's extent."""

    def __init__(self, cells: np.ndarray):
        self.cells = cells
        self.grid = _core.OccupancyGrid.from_array(cells, RESOLUTION, ORIGIN)
        iy, ix = np.nonzero(cells)
        x0 = ORIGIN[0] + ix * RESOLUTION
        y0 = ORIGIN[1] + iy * RESOLUTION
        self.boxes = shapely.box(x0, y0, x0 + RESOLUTION, y0 + RESOLUTION)
        self.tree = shapely.STRtree(self.boxes)
        self.extent = box(ORIGIN[0], ORIGIN[1], ORIGIN[0] + WIDTH * RESOLUTION, ORIGIN[1] + HEIGHT * RESOLUTION)
        self.obstacles = shapely.union_all(self.boxes)

    def collides(self, polygons: np.ndarray) -> np.ndarray:
        """bool (N,): each polygon meets an occupied cell (touching counts) or leaves the map's interior."""
        out = ~shapely.contains_properly(self.extent, polygons)
        hits = self.tree.query(polygons, predicate="intersects")
        out[hits[0]] = True
        return out

    def clearance(self, polygons: np.ndarray) -> float:
        """The least distance of the polygons to an occupied cell or to the map's border."""
        to_cells = shapely.distance(polygons, self.obstacles) if len(self.boxes) else np.inf
        to_border = shapely.distance(polygons, self.extent.exterior)
        return float(np.min(np.minimum(to_cells, to_border)))


def random_footprint(rng: np.random.Generator) -> _core.Footprint:
    kind = rng.integers(0, 4)
    if kind == 0:
        length = rng.uniform(0.3, 1.0)
        return _core.Footprint.rectangle(length, rng.uniform(0.2, 0.6), rng.uniform(0.0, length))
    if kind == 1:
        return _core.Footprint.circle(rng.uniform(0.1, 0.4), int(rng.integers(6, 40)))
    points = rng.uniform([-0.3, -0.3], [0.6, 0.3], size=(int(rng.integers(3, 12)), 2))
    hull = MultiPoint(points).convex_hull
    if hull.geom_type != "Polygon":
        return _core.Footprint.rectangle(0.5, 0.3)
    vertices = np.asarray(hull.exterior.coords)[:-1]
    return _core.Footprint.polygon(vertices[::-1] if rng.random() < 0.5 else vertices)


def placed(vertices: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """float64 (N, K, 2): the footprint's vertices at each pose (x, y, yaw), rotated then translated."""
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    x = poses[:, 0:1] + c * vertices[None, :, 0] - s * vertices[None, :, 1]
    y = poses[:, 1:2] + s * vertices[None, :, 0] + c * vertices[None, :, 1]
    return np.stack([x, y], axis=2)


def segment_poses(start: np.ndarray, kind: str, length: float, radius: float, s: np.ndarray) -> np.ndarray:
    """float64 (len(s), 3): the poses after travelling s (signed; an angle for 'turn-in-place') of the
    segment, in closed form: an arc turns about its centre, `radius` to the left or right of the heading."""
    x, y, yaw = start
    if kind == "straight":
        return np.stack([x + s * math.cos(yaw), y + s * math.sin(yaw), np.full_like(s, yaw)], axis=1)
    if kind == "turn-in-place":
        return np.stack([np.full_like(s, x), np.full_like(s, y), yaw + s], axis=1)
    side = 1.0 if kind == "left" else -1.0
    cx, cy = x - side * radius * math.sin(yaw), y + side * radius * math.cos(yaw)
    heading = yaw + side * s / radius
    return np.stack([cx + side * radius * np.sin(heading), cy - side * radius * np.cos(heading), heading], axis=1)


def random_curve(rng: np.random.Generator):
    start = np.array([rng.uniform(ORIGIN[0] + 1.0, ORIGIN[0] + WIDTH * RESOLUTION - 1.0),
                      rng.uniform(ORIGIN[1] + 1.0, ORIGIN[1] + HEIGHT * RESOLUTION - 1.0), rng.uniform(-math.pi, math.pi)])
    kinds, lengths, radii = [], [], []
    for _ in range(int(rng.integers(1, 4))):
        kind = str(rng.choice(["left", "right", "straight", "turn-in-place"]))
        sign = rng.choice([-1.0, 1.0])  # forward and reverse; either way round in place
        if kind == "turn-in-place":
            lengths.append(sign * rng.uniform(0.2, 3.5))
            radii.append(0.0)
        elif kind == "straight":
            lengths.append(sign * rng.uniform(0.1, 1.5))
            radii.append(0.0)
        else:
            lengths.append(sign * rng.uniform(0.1, 2.0))
            radii.append(float(rng.choice([0.3, 0.6, 1.2, 3.0])))
        kinds.append(kind)
    return start, kinds, np.array(lengths), np.array(radii)


def dense_curve_poses(start, kinds, lengths, radii) -> np.ndarray:
    """The curve's poses every 1 mm of travel (1e-3 rad of a turn in place), every segment's end included."""
    poses = [start[None, :]]
    pose = start
    for kind, length, radius in zip(kinds, lengths, radii):
        steps = max(1, math.ceil(abs(length) / 1e-3))
        here = segment_poses(pose, kind, length, radius, length * np.arange(1, steps + 1) / steps)
        poses.append(here)
        pose = here[-1]
    return np.concatenate(poses)


# --- the tests -----------------------------------------------------------------------------------------


def test_pose_free_equals_shapely_on_random_grids_footprints_and_poses():
    rng = np.random.default_rng(2026)
    counts = np.zeros(2, dtype=int)
    for _ in range(8):
        world = World(random_cells(rng, blocks=12, scatter=0.02))
        footprint = random_footprint(rng)
        checker = _core.FootprintChecker(world.grid, footprint, TOLERANCE)
        poses = np.column_stack([rng.uniform(ORIGIN[0] - 0.3, ORIGIN[0] + WIDTH * RESOLUTION + 0.3, 1500),
                                 rng.uniform(ORIGIN[1] - 0.3, ORIGIN[1] + HEIGHT * RESOLUTION + 0.3, 1500),
                                 rng.uniform(-4.0, 4.0, 1500)])
        want = world.collides(shapely.polygons(placed(footprint.vertices, poses)))
        got = checker.poses_free(poses)
        assert got.dtype == np.bool_ and got.shape == (1500,)
        np.testing.assert_array_equal(got, ~want)
        assert [checker.pose_free(p) for p in poses[:100]] == list(got[:100])
        counts += np.bincount(want.astype(int), minlength=2)
    assert counts.min() > 2000, counts  # both answers common enough for the comparison to mean something


def test_touching_a_cell_collides_as_in_shapely():
    cells = np.zeros((HEIGHT, WIDTH), dtype=np.uint8)
    cells[20, 30] = 1  # [1.0, 1.1] x [3.0, 3.1]
    world = World(cells)
    checker = _core.FootprintChecker(world.grid, _core.Footprint.rectangle(0.4, 0.2), TOLERANCE)
    cell_x0 = ORIGIN[0] + 30 * RESOLUTION
    for gap, free in [(0.0, False), (1e-6, True)]:
        pose = (cell_x0 - 0.2 - gap, ORIGIN[1] + 20.5 * RESOLUTION, 0.0)
        assert checker.pose_free(pose) is free
        assert not world.collides(shapely.polygons(placed(checker.footprint.vertices, np.array([pose]))))[0] is free


def test_straight_motions_equal_shapely_on_the_hull_of_both_copies():
    rng = np.random.default_rng(7)
    counts = np.zeros(2, dtype=int)
    for _ in range(6):
        world = World(random_cells(rng, blocks=10, scatter=0.01))
        footprint = random_footprint(rng)
        checker = _core.FootprintChecker(world.grid, footprint, TOLERANCE)
        for _ in range(150):
            start = np.array([rng.uniform(ORIGIN[0], ORIGIN[0] + WIDTH * RESOLUTION),
                              rng.uniform(ORIGIN[1], ORIGIN[1] + HEIGHT * RESOLUTION), rng.uniform(-4, 4)])
            length = rng.uniform(-2.0, 2.0)
            ends = segment_poses(start, "straight", length, 0.0, np.array([0.0, length]))
            hull = MultiPoint(placed(footprint.vertices, ends).reshape(-1, 2)).convex_hull
            want = bool(world.collides(np.array([hull]))[0])
            assert checker.segment_free(start, "straight", length) is not want
            counts[int(want)] += 1
    assert counts.min() > 150, counts


def test_curves_never_optimistic_against_a_dense_shapely_check_and_how_conservative():
    rng = np.random.default_rng(11)
    refused_free_clearances, bound_shares, blocked, free_both, polygons_tested = [], [], 0, 0, []
    for trial in range(120):
        world = World(random_cells(rng, blocks=8, scatter=0.002))
        footprint = random_footprint(rng)
        checker = _core.FootprintChecker(world.grid, footprint, TOLERANCE)
        for _ in range(8):
            start, kinds, lengths, radii = random_curve(rng)
            dense = shapely.polygons(placed(footprint.vertices, dense_curve_poses(start, kinds, lengths, radii)))
            dense_blocked = bool(world.collides(dense).any())
            report = checker.curve_check(start, kinds, lengths, radii)
            assert report["free"] == checker.curve_free(start, kinds, lengths, radii)
            if dense_blocked:
                assert report["free"] is False, (start, kinds, lengths, radii)
                blocked += 1
                continue
            if report["free"]:
                free_both += 1
                polygons_tested.append(report["polygons"])
                continue
            # Refused, though the dense check found it free: the curve passes within the bound of an
            # obstacle. The bound of a piece: the grown hull reaches sqrt(2) growth beyond the hull of its
            # two end copies, and that hull at most 2 R sin(turn / 4) beyond what the piece sweeps (R the
            # farthest vertex from the centre of the turn); plus the dense check's own spacing, a vertex
            # moving at most (1 + R / radius) mm between samples (1e-3 R along a turn in place).
            bound = 0.0
            for kind, length, radius in zip(kinds, lengths, radii):
                p = checker.pieces(kind, length, radius)
                centre = np.array([0.0, radius if kind == "left" else -radius if kind == "right" else 0.0])
                far = float(np.max(np.linalg.norm(footprint.vertices - centre, axis=1)))
                spacing = 1e-3 * (far if kind == "turn-in-place" else 1.0 + (far / radius if radius > 0 else 0.0))
                bound = max(bound, math.sqrt(2) * p["growth"] + 2 * far * math.sin(p["piece_turn"] / 4) + spacing)
            clearance = world.clearance(dense)
            refused_free_clearances.append(clearance)
            bound_shares.append(clearance / bound)
            assert clearance <= bound, (clearance, bound, kinds, lengths, radii)
    refused = blocked + len(refused_free_clearances)
    assert blocked > 60 and free_both > 60, (blocked, free_both)
    share = len(refused_free_clearances) / refused
    clear = np.array(refused_free_clearances) if refused_free_clearances else np.zeros(1)
    print(f"\ncurves: {blocked + free_both + len(refused_free_clearances)}; blocked by the dense check {blocked}, "
          f"free for both {free_both}; refused though densely free: {len(refused_free_clearances)} "
          f"({100 * share:.1f} % of the refused), their clearance median {1000 * np.median(clear):.1f} mm, "
          f"max {1000 * clear.max():.1f} mm (tolerance {1000 * TOLERANCE:.0f} mm), at most "
          f"{100 * max(bound_shares, default=0):.0f} % of their bound; "
          f"polygons tested per free curve: median {np.median(polygons_tested):.0f}, max {max(polygons_tested)}")
    assert share < 0.5  # conservative near obstacles only, not a refusal of most free curves


def test_the_circle_polygon_contains_its_circle_within_the_stated_margin():
    for radius, sides in [(0.3, 32), (1.0, 6), (2.5, 100)]:
        f = _core.Footprint.circle(radius, sides)
        polygon = shapely.Polygon(f.vertices)
        centre_to_edge = polygon.exterior.distance(Point(0.0, 0.0))
        assert radius <= centre_to_edge <= radius * (1 + 1e-9)
        # The margin stated, up to the one part in 10^12 by which the polygon is made larger against rounding.
        assert f.circle_margin == pytest.approx(radius * (1 / math.cos(math.pi / sides) - 1), rel=1e-9, abs=2e-12 * radius)
        assert f.reach == pytest.approx(radius + f.circle_margin, rel=1e-12)
        assert shapely.Polygon(f.vertices).exterior.is_ccw
    assert _core.Footprint.circle(1.0).vertices.shape == (32, 2)


def test_footprints_as_python_sees_them():
    r = _core.Footprint.rectangle(2.0, 1.0, 0.5)
    np.testing.assert_array_equal(r.vertices, [[-0.5, -0.5], [1.5, -0.5], [1.5, 0.5], [-0.5, 0.5]])
    assert r.reach == pytest.approx(math.hypot(1.5, 0.5))
    np.testing.assert_array_equal(_core.Footprint.rectangle(2.0, 1.0).vertices[0], [-1.0, -0.5])
    clockwise = _core.Footprint.polygon([(0, 0), (0, 1), (1, 1), (1, 0)])
    assert shapely.Polygon(clockwise.vertices).exterior.is_ccw
    assert "rectangle(length=2" in repr(r)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda: _core.Footprint.circle(-1.0), ValueError, "radius must be finite and > 0, got -1"),
        (lambda: _core.Footprint.circle("1"), TypeError, "radius must be a number"),
        (lambda: _core.Footprint.circle(1.0, 2), ValueError, "sides must be between 3 and 1024"),
        (lambda: _core.Footprint.circle(1.0, 3.5), TypeError, "sides must be an integer"),
        (lambda: _core.Footprint.rectangle(1.0, 0.0), ValueError, "width must be finite and > 0"),
        (lambda: _core.Footprint.rectangle(1.0, 1.0, 2.0), ValueError, "rear_overhang must lie between 0 and length"),
        (lambda: _core.Footprint.polygon([(0, 0), (1, 0)]), ValueError, "at least 3 vertices"),
        (lambda: _core.Footprint.polygon([(0, 0), (1, 0), (1, 1), (0.9, 0.2), (0, 1)]), ValueError, "not convex"),
        (lambda: _core.Footprint.polygon([(0, 0), (1, 0), (2, 0), (0, 1)]), ValueError, "collinear"),
        (lambda: _core.Footprint.polygon([(0, 0), (1, 0), (math.nan, 1)]), ValueError, "not finite"),
        (lambda: _core.Footprint.polygon([(0, 0, 0)] * 3), ValueError, "vertices must have shape (N, 2)"),
        (lambda: _core.Footprint.polygon(["a", "b", "c"]), TypeError, "vertices must be a numeric array"),
    ],
)
def test_footprint_refusals(call, error, message):
    with pytest.raises(error, match=message.replace("(", r"\(").replace(")", r"\)")):
        call()


@pytest.fixture(scope="module")
def small_checker() -> _core.FootprintChecker:
    world = World(np.zeros((HEIGHT, WIDTH), dtype=np.uint8))
    return _core.FootprintChecker(world.grid, _core.Footprint.rectangle(0.5, 0.3), TOLERANCE)


@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda c: c.pose_free((1.0, 2.0)), ValueError, "pose must have shape (3)"),
        (lambda c: c.pose_free((1.0, math.nan, 0.0)), ValueError, "pose must be finite"),
        (lambda c: c.poses_free(np.zeros((4, 2))), ValueError, "poses must have shape (N, 3)"),
        (lambda c: c.poses_free([[0, 0, math.inf]]), ValueError, r"poses\[0, 2\] = inf"),
        (lambda c: c.segment_free((1, 2, 0), "forward", 1.0), ValueError, "kind must be 'left', 'straight'"),
        (lambda c: c.segment_free((1, 2, 0), "left", 1.0, 0.0), ValueError, "radius must be finite and > 0"),
        (lambda c: c.segment_free((1, 2, 0), "straight", math.nan), ValueError, "length must be finite"),
        (lambda c: c.curve_free((1, 2, 0), "left", [1.0], [1.0]), TypeError, "kinds must be a sequence of strings"),
        (lambda c: c.curve_free((1, 2, 0), [1], [1.0], [1.0]), TypeError, r"kinds\[0\] must be a string"),
        (lambda c: c.curve_free((1, 2, 0), ["left", "right"], [1.0], [1.0]), ValueError, "lengths must have shape (2)"),
        (lambda c: c.curve_free((1, 2, 0), ["left", "right"], [1.0, 1.0], [1.0, -1.0]), ValueError,
         r"radii\[1\] must be finite and > 0 for a 'right' segment, got -1"),
        (lambda c: _core.FootprintChecker(c.geometry and _core.OccupancyGrid(c.geometry), c.footprint, 0.0), ValueError,
         "tolerance must be finite and > 0"),
    ],
)
def test_checker_refusals(small_checker, call, error, message):
    with pytest.raises(error, match=message.replace("(", r"\(").replace(")", r"\)") if "\\" not in message else message):
        call(small_checker)


def test_checker_reports_its_pieces_polygons_and_cost(small_checker):
    start = (2.0, 4.0, 0.3)
    assert small_checker.pieces("straight", 2.0) == {"pieces": 1, "piece_turn": 0.0, "growth": 0.0}
    turn = small_checker.pieces("turn-in-place", math.pi)
    assert turn["pieces"] > 1 and 0 < turn["growth"] <= TOLERANCE
    polygons = small_checker.segment_polygons(start, "turn-in-place", math.pi)
    assert len(polygons) == turn["pieces"] and all(p.ndim == 2 and p.shape[1] == 2 for p in polygons)
    report = small_checker.curve_check(start, ["left", "turn-in-place", "straight"], [1.0, math.pi, -0.5], [1.0, 0.0, 0.0])
    left = small_checker.pieces("left", 1.0, 1.0)
    assert report["free"] is True
    assert report["polygons"] == left["pieces"] + turn["pieces"] + 1
    assert report["rows"] >= report["polygons"]
    assert small_checker.curve_free(start, [], np.zeros(0), np.zeros(0)) is small_checker.pose_free(start)
