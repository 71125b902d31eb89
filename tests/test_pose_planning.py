"""Every path of the pose planners checked independently: RRT, RRT*, Informed RRT*, RRT-Connect and
Hybrid A* for the three motion models (Dubins, Reeds-Shepp, point-turn), on a small map with a narrow
passage, a parallel-parking scene, the canonical map and the Willow Garage ROS map.

Nothing of gridnav's geometry is used for the check. Each path's curve is rebuilt here from its start
and its segments in closed form (numpy) and sampled every 1e-3 world units of travel (1 mm on the
metric maps, a thousandth of a cell on the canonical map) and every 1e-3 rad of a turn in place. The
robot's footprint is built here from gridnav.Robot's description (a circle as the exact disc, a
rectangle about its reference point, a polygon) and tested with shapely at every sample against the
union of the occupied cells' closed squares and the map's outside (touching counts as a collision).

To keep that fast, the samples are taken a hundred at a time: the footprints of such a run lie in the
disc about its middle sample of radius (its samples' farthest distance from it) + (the footprint's
reach), and where that disc stays more than a cell from every obstacle and from the border, its samples
are free and at least that far from everything. Every other sample gets its own shapely polygon (or
disc) and its exact clearance.

Besides: the rebuilt curve ends at the goal pose (1e-9), the result's sampled poses lie on it (1e-9) in
order with every segment's end among them, Dubins never reverses, the cost is the segments' length with
the model's factors, every arc's radius is at least the robot's turning radius, runs repeat with the
same seed (Hybrid A* whatever the seed), and misuse is refused with a ValueError that says why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import shapely

import gridnav

WILLOW = Path(__file__).resolve().parents[1] / "data" / "ros_maps" / "willow_garage" / "willow-2010-02-18-0.10.yaml"

SPACING = 1e-3       # world units of travel between samples (1 mm on a metric map, 1e-3 cell on the canonical one)
TURN_SPACING = 1e-3  # radians between samples of a turn in place
RUN = 100            # samples a disc covers at once
ON_CURVE = 1e-9      # how far a pose of the result may lie from the rebuilt curve (world units; rad)

PLANNERS = ("rrt", "rrt-star", "informed-rrt-star", "rrt-connect", "hybrid-a-star")
MOTIONS = ("dubins", "reeds-shepp", "point-turn")


# --- the footprint and the world, built here -----------------------------------------------------------


@dataclass(frozen=True)
class Shape:
    """The robot's shape in its own frame: a disc of `radius` about the reference point, or a convex
    polygon `vertices` (K, 2); `reach` the farthest point's distance from the reference point."""

    radius: float | None
    vertices: np.ndarray | None
    reach: float


def robot_shape(robot: gridnav.Robot) -> Shape:
    """The footprint gridnav.Robot describes: [r], [length, width] about reference_offset (from the rear
    edge, default the middle), or the polygon's vertices as given."""
    footprint = robot.footprint
    if isinstance(footprint[0], list):
        vertices = np.asarray(footprint, dtype=np.float64)
    elif len(footprint) == 1:
        return Shape(float(footprint[0]), None, float(footprint[0]))
    else:
        length, width = footprint
        rear = length / 2 if robot.reference_offset is None else robot.reference_offset
        vertices = np.array([[-rear, -width / 2], [length - rear, -width / 2], [length - rear, width / 2],
                             [-rear, width / 2]])
    return Shape(None, vertices, float(np.max(np.hypot(vertices[:, 0], vertices[:, 1]))))


class World:
    """The occupied cells of an OccupancyGrid as closed boxes (each row's runs of occupied cells, whose
    union is that of the cells' closed squares) in an STRtree, and the map's extent."""

    def __init__(self, grid: gridnav.OccupancyGrid):
        g = grid.geometry
        res, (ox, oy) = g.resolution, g.origin
        cells = np.asarray(grid.cells) != 0
        edges = np.diff(np.pad(cells, ((0, 0), (1, 1))).astype(np.int8), axis=1)
        iy, x_start = np.nonzero(edges == 1)   # row-major, so the starts and ends of the runs pair up
        _, x_end = np.nonzero(edges == -1)
        self.boxes = shapely.box(ox + x_start * res, oy + iy * res, ox + x_end * res, oy + (iy + 1) * res)
        self.tree = shapely.STRtree(self.boxes)
        self.bounds = (ox, oy, ox + g.width * res, oy + g.height * res)
        self.resolution = res
        self.occupied = int(cells.sum())

    def border_gap(self, xy: np.ndarray) -> np.ndarray:
        """(N,) or (N, K): each point's distance to the map's border, <= 0 on it or outside."""
        x0, y0, x1, y1 = self.bounds
        return np.minimum(np.minimum(xy[..., 0] - x0, x1 - xy[..., 0]), np.minimum(xy[..., 1] - y0, y1 - xy[..., 1]))

    def point_clearance(self, xy: np.ndarray) -> np.ndarray:
        """(N,): each point's distance to the nearest occupied cell or the border (<= 0 outside)."""
        gap = self.border_gap(xy)
        if len(self.boxes) == 0:
            return gap
        points = shapely.points(xy)
        (which, nearest), distance = self.tree.query_nearest(points, return_distance=True, all_matches=False)
        to_cells = np.full(len(xy), np.inf)
        to_cells[which] = distance
        return np.minimum(gap, to_cells)

    def footprints(self, shape: Shape, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """bool (N,) whether the footprint at each pose (x, y, yaw) meets an occupied cell or leaves the
        map's interior (touching counts), and float (N,) its clearance (0 where it collides)."""
        if shape.radius is not None:  # the exact disc: it meets a closed set iff its centre is within r
            points = shapely.points(poses[:, :2])
            hit = np.zeros(len(poses), dtype=bool)
            hit[self.tree.query(points, predicate="dwithin", distance=shape.radius)[0]] = True
            clearance = self.point_clearance(poses[:, :2]) - shape.radius
            hit |= clearance <= 0.0
            return hit, np.maximum(clearance, 0.0)
        c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
        v = shape.vertices
        placed = np.stack([poses[:, 0:1] + c * v[None, :, 0] - s * v[None, :, 1],
                           poses[:, 1:2] + s * v[None, :, 0] + c * v[None, :, 1]], axis=2)
        polygons = shapely.polygons(placed)
        gap = np.min(self.border_gap(placed), axis=1)  # a convex polygon inside the map: its nearest vertex
        hit = gap <= 0.0
        clearance = gap.copy()
        if len(self.boxes):
            hit[self.tree.query(polygons, predicate="intersects")[0]] = True
            (which, _), distance = self.tree.query_nearest(polygons, return_distance=True, all_matches=False)
            clearance[which] = np.minimum(clearance[which], distance)
        clearance[hit] = 0.0
        return hit, np.maximum(clearance, 0.0)


# --- the curve, rebuilt here ----------------------------------------------------------------------------


def segment_poses(start: np.ndarray, kind: str, length: float, radius: float, s: np.ndarray) -> np.ndarray:
    """float64 (len(s), 3): the poses after driving s (signed; an angle for a turn in place) along the
    segment from `start`, in closed form. An arc turns about its centre, `radius` to the left (right) of
    the heading; yaw grows along a left arc driven forward and stays continuous (not wrapped)."""
    x, y, yaw = start
    if kind == "straight":
        return np.stack([x + s * math.cos(yaw), y + s * math.sin(yaw), np.full_like(s, yaw)], axis=1)
    if kind == "turn-in-place":
        return np.stack([np.full_like(s, x), np.full_like(s, y), yaw + s], axis=1)
    side = {"left": 1.0, "right": -1.0}[kind]
    cx, cy = x - side * radius * math.sin(yaw), y + side * radius * math.cos(yaw)
    heading = yaw + side * s / radius
    return np.stack([cx + side * radius * np.sin(heading), cy - side * radius * np.cos(heading), heading], axis=1)


def segment_starts(path) -> np.ndarray:
    """float64 (K + 1, 3): the pose at the start of every segment, and the curve's end last."""
    poses = [np.asarray(path.start, dtype=np.float64)]
    for kind, length, radius in zip(path.kinds, path.lengths, path.radii):
        poses.append(segment_poses(poses[-1], kind, float(length), float(radius), np.array([length]))[0])
    return np.array(poses)


def dense_poses(path) -> np.ndarray:
    """float64 (N, 3): the curve's start, then every segment cut into equal steps of at most SPACING of
    travel (TURN_SPACING of a turn in place), each step's end."""
    starts = segment_starts(path)
    out = [starts[:1]]
    for k, (kind, length, radius) in enumerate(zip(path.kinds, path.lengths, path.radii)):
        steps = max(1, math.ceil(abs(length) / (TURN_SPACING if kind == "turn-in-place" else SPACING)))
        out.append(segment_poses(starts[k], kind, float(length), float(radius), length * (np.arange(1, steps + 1) / steps)))
    return np.concatenate(out)


def same_pose(a, b, tolerance: float) -> bool:
    """Position within `tolerance` and heading within it modulo 2 pi."""
    turn = (a[2] - b[2] + math.pi) % (2 * math.pi) - math.pi
    return math.hypot(a[0] - b[0], a[1] - b[1]) <= tolerance and abs(turn) <= tolerance


def curve_fit(path, starts: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The result's poses (N, 3) against the rebuilt curve, in order: each pose lies, within ON_CURVE,
    on the previous pose's segment farther along it, or else on the first later segment it fits (its
    parameter projected onto the segment: along a straight piece by position, along an arc or a turn by
    the continuous yaw). Returns that segment's index (-1 from the first pose that fits none on), the
    share of the segment driven there, and the pose's error on it (the largest of the position's and the
    yaw's). The order matters: a path may turn in place one way and back, or drive an arc and back along
    it, so a pose can lie on two segments."""
    poses = np.asarray(path.poses)
    error = np.full((len(poses), len(path.kinds)), np.inf)
    share = np.zeros_like(error)
    for k, (kind, length, radius) in enumerate(zip(path.kinds, path.lengths, path.radii)):
        x, y, yaw = starts[k]
        if kind == "straight":
            s = (poses[:, 0] - x) * math.cos(yaw) + (poses[:, 1] - y) * math.sin(yaw)
        elif kind == "turn-in-place":
            s = poses[:, 2] - yaw
        else:
            s = (1.0 if kind == "left" else -1.0) * radius * (poses[:, 2] - yaw)
        fraction = s / length
        inside = (fraction >= -1e-12) & (fraction <= 1 + 1e-12)
        on = segment_poses(starts[k], kind, float(length), float(radius), np.clip(fraction, 0.0, 1.0) * length)
        error[:, k] = np.where(inside, np.max(np.abs(on - poses), axis=1), np.inf)
        share[:, k] = fraction
    segment = np.full(len(poses), -1)
    fits = error <= ON_CURVE
    k, last = 0, -np.inf
    for i in range(len(poses)):
        if not (fits[i, k] and share[i, k] > last):
            later = np.nonzero(fits[i, k + 1:])[0]
            if len(later) == 0:
                break
            k += 1 + int(later[0])
        segment[i], last = k, share[i, k]
    rows = np.arange(len(poses))
    fitted = segment >= 0
    return segment, np.where(fitted, share[rows, segment], np.nan), np.where(fitted, error[rows, segment], np.inf)


def model_cost(robot: gridnav.Robot, kinds, lengths) -> tuple[float, int]:
    """The cost of the segments as the motion model counts it (forward length + reverse length x
    reverse_cost + gear changes x gear_change_cost + radians turned in place x rotation_cost), and the
    number of gear changes (turns in place do not count)."""
    driven = [float(l) for k, l in zip(kinds, lengths) if k != "turn-in-place"]
    turned = sum(abs(float(l)) for k, l in zip(kinds, lengths) if k == "turn-in-place")
    signs = [math.copysign(1.0, l) for l in driven]
    changes = sum(1 for a, b in zip(signs, signs[1:]) if a != b)
    forward = sum(l for l in driven if l > 0)
    reverse = -sum(l for l in driven if l < 0)
    return (forward + reverse * robot.reverse_cost + changes * robot.gear_change_cost
            + turned * robot.rotation_cost), changes


# --- one path, checked ----------------------------------------------------------------------------------


@dataclass
class Tally:
    """What the checks of a scene saw."""

    paths: int = 0
    poses: int = 0
    polygons: int = 0
    collisions: int = 0
    clearance: float = math.inf

    def line(self, scene: str) -> str:
        return (f"{scene}: {self.paths} paths, {self.poses:,} poses every {SPACING:g} of travel, "
                f"{self.polygons:,} of them near obstacles tested one by one, "
                f"{self.collisions} collisions, least clearance {self.clearance:.4g}")


def check_footprint_along(world: World, shape: Shape, dense: np.ndarray) -> tuple[int, int, float]:
    """(collisions, samples tested one by one, least clearance) of the footprint at the dense poses."""
    n = len(dense)
    first = np.arange(0, n, RUN)
    run_of = np.repeat(np.arange(len(first)), np.diff(np.append(first, n)))
    middle = dense[np.minimum(first + RUN // 2, n - 1), :2]
    spread = np.maximum.reduceat(np.hypot(*(dense[:, :2] - middle[run_of]).T), first)
    bound = world.point_clearance(middle) - spread - shape.reach  # every footprint of the run is this clear
    near = bound <= world.resolution
    least = float(np.min(bound[~near], initial=np.inf))
    tested = np.nonzero(near[run_of])[0]
    collisions = 0
    for part in np.array_split(tested, max(1, len(tested) // 200_000)):
        if len(part):
            hit, clearance = world.footprints(shape, dense[part])
            collisions += int(hit.sum())
            least = min(least, float(clearance.min()))
    return collisions, len(tested), least


def check_path(world: World, robot: gridnav.Robot, result, start, goal, tally: Tally):
    """Every check of one solved path; adds what the footprint check saw to `tally`."""
    assert result.solved, (result.status, result.stop_reason, result.iterations)
    path = result.poses
    kinds, lengths, radii = path.kinds, np.asarray(path.lengths), np.asarray(path.radii)
    assert len(kinds) == len(lengths) == len(radii) >= 1
    assert set(kinds) <= {"left", "straight", "right", "turn-in-place"}
    assert np.all(lengths != 0.0) and np.all(np.isfinite(lengths))
    # The segments the model may drive, and their radii.
    arcs = np.isin(kinds, ["left", "right"])
    turns = np.array([k == "turn-in-place" for k in kinds])
    assert np.all(radii[~arcs] == 0.0)
    if robot.motion == "point-turn":
        assert not arcs.any() and np.all(lengths[~turns] > 0), (kinds, lengths)
    else:
        assert not turns.any()
        assert np.all(radii[arcs] >= robot.turning_radius), radii[arcs].min()
    if robot.motion == "dubins":
        assert np.all(lengths > 0), lengths.min()
        assert np.all(np.asarray(path.directions) >= 0)
    # The rebuilt curve: from the start pose exactly to the goal pose.
    assert tuple(path.start) == tuple(float(v) for v in start)
    starts = segment_starts(path)
    assert same_pose(starts[-1], goal, ON_CURVE), (starts[-1], goal)
    # The result's poses lie on it, in order, the first the start and every segment's end among them.
    poses = np.asarray(path.poses)
    segment, share, error = curve_fit(path, starts)
    assert np.all(segment >= 0), (np.argmin(segment), len(segment))
    assert error.max() <= ON_CURVE, error.max()
    np.testing.assert_array_equal(poses[0], starts[0])
    for end in starts[1:]:
        assert np.min(np.max(np.abs(poses - end), axis=1)) <= ON_CURVE
    assert np.max(np.hypot(*np.diff(poses[:, :2], axis=0).T)) <= path.spacing * (1 + 1e-9)
    np.testing.assert_array_equal(np.asarray(result.path), poses[:, :2])
    # The cost, the distance driven and the gear changes as the model counts them.
    cost, changes = model_cost(robot, kinds, lengths)
    assert result.path_length == pytest.approx(cost, rel=1e-12)
    assert path.travelled == pytest.approx(float(np.sum(np.abs(lengths[~turns]))), rel=1e-12)
    assert path.direction_changes == changes
    # Each pose's direction is that of the segment it lies on (or ends, at a cusp): +1, -1, 0 in place.
    signs = np.where(turns, 0, np.sign(lengths)).astype(np.int8)
    np.testing.assert_array_equal(np.asarray(path.directions), signs[segment])
    # The footprint at every sample of the continuous curve.
    dense = dense_poses(path)
    collisions, tested, least = check_footprint_along(world, robot_shape(robot), dense)
    tally.paths += 1
    tally.poses += len(dense)
    tally.polygons += tested
    tally.collisions += collisions
    tally.clearance = min(tally.clearance, least)
    assert collisions == 0, (collisions, least)
    assert least > 0.0
    return dense


def same_path(a, b) -> bool:
    """Bit for bit the same curve."""
    return (a.poses.kinds == b.poses.kinds and tuple(a.poses.start) == tuple(b.poses.start)
            and np.array_equal(a.poses.lengths, b.poses.lengths) and np.array_equal(a.poses.radii, b.poses.radii))


TALLIES: dict[str, Tally] = {}


@pytest.fixture(scope="module", autouse=True)
def report_tallies():
    """Prints what the checks saw, scene by scene (shown with pytest -s)."""
    yield
    total = Tally()
    for scene, tally in TALLIES.items():
        print("\n" + tally.line(scene), end="")
        total.paths += tally.paths
        total.poses += tally.poses
        total.polygons += tally.polygons
        total.collisions += tally.collisions
        total.clearance = min(total.clearance, tally.clearance)
    print("\n" + total.line("all scenes"))


def plan_and_check(scene: str, world: World, grid, robot, start, goal, planner: str, **options):
    """Plans, checks the path (solved, first solution before any time limit) and adds it to the scene's tally."""
    result = gridnav.plan(grid, start, goal, robot=robot, planner=planner, **options)
    assert result.solved, (scene, robot.motion, planner, result.status, result.stop_reason, result.iterations)
    check_path(world, robot, result, start, goal, TALLIES.setdefault(scene, Tally()))
    return result


# --- the check itself -----------------------------------------------------------------------------------


def curve(start, *segments):
    """A curve as PosePath gives one: start, kinds, lengths, radii."""
    return SimpleNamespace(start=start, kinds=tuple(k for k, _, _ in segments),
                           lengths=np.array([l for _, l, _ in segments]), radii=np.array([r for _, _, r in segments]))


def test_the_check_finds_collisions_and_touching_and_its_runs_lose_none():
    """On a wall of cells [5.0, 5.5] x [2.0, 4.0] of a 10 x 6 map of 0.1 cells: a square robot 0.4 wide
    (about its centre) driving into it, stopping exactly against it (touching), and stopping 1 mm short;
    a disc turning past a corner; a car reversing round an arc out of the map. The runs' discs agree with
    every sample tested one by one: the same collisions, and a least clearance no larger."""
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(100, 60, 0.1, (0.0, 0.0)))
    grid.add_rectangle(5.0, 2.0, 5.5, 4.0)
    world = World(grid)
    assert world.occupied == 5 * 20 and len(world.boxes) == 20
    square = Shape(None, np.array([[-0.2, -0.2], [0.2, -0.2], [0.2, 0.2], [-0.2, 0.2]]), math.hypot(0.2, 0.2))
    disc = Shape(0.3, None, 0.3)
    car = robot_shape(gridnav.Robot(footprint=[0.6, 0.4], reference_offset=0.1, motion="reeds-shepp", turning_radius=0.8))
    cases = [  # shape, curve, whether some sample collides
        (square, curve((1.0, 3.0, 0.0), ("straight", 5.0, 0.0)), True),
        (square, curve((1.0, 3.0, 0.0), ("straight", 3.8, 0.0)), True),            # its nose at x = 5.0: touching
        (square, curve((1.0, 3.0, 0.0), ("straight", 3.799, 0.0)), False),
        (disc, curve((4.0, 1.0, 0.0), ("left", 2.0, 1.5)), True),                   # round the corner (5.0, 2.0)
        (disc, curve((4.0, 1.0, 0.0), ("right", 0.8, 1.5)), False),
        (disc, curve((5.2, 4.0 + 0.3 + 1e-3, 0.0), ("turn-in-place", 2 * math.pi, 0.0)), False),
        (disc, curve((5.2, 4.3, 0.0), ("turn-in-place", 1.0, 0.0)), True),          # touching the wall's top
        (car, curve((1.0, 0.5, 0.0), ("right", -1.0, 0.8)), True),                  # out of the map, reversing
        (car, curve((1.0, 3.0, 0.5), ("left", 1.0, 0.8), ("straight", -0.5, 0.0), ("turn-in-place", -1.0, 0.0)), False),
    ]
    cleared = tested_in_all = 0
    for shape, c, collides in cases:
        dense = dense_poses(c)
        collisions, tested, least = check_footprint_along(world, shape, dense)
        hit, clearance = world.footprints(shape, dense)
        assert (collisions > 0) is collides and collisions == int(hit.sum()), (c.kinds, c.lengths, collisions)
        assert least <= clearance.min() + 1e-12 and (collides or least > 0.0)
        cleared += len(dense) - tested
        tested_in_all += tested
    assert cleared > 10_000 and tested_in_all > 10_000  # both ways of the check were used
    # A footprint exactly against a cell's side, or a disc exactly a radius from it, collides.
    assert world.footprints(square, np.array([[4.8, 3.0, 0.0], [4.799, 3.0, 0.0]]))[0].tolist() == [True, False]
    assert world.footprints(disc, np.array([[4.7, 3.0, 0.0], [4.699, 3.0, 0.0]]))[0].tolist() == [True, False]
    # The rebuilt curve: a quarter circle to the left forward and back, a turn in place, a quarter circle
    # of radius 2 to the right.
    quarter = segment_starts(curve((0.0, 0.0, 0.0), ("left", math.pi / 2, 1.0), ("left", -math.pi / 2, 1.0),
                                   ("turn-in-place", -1.0, 0.0), ("right", math.pi, 2.0)))
    np.testing.assert_allclose(quarter, [[0, 0, 0], [1, 1, math.pi / 2], [0, 0, 0], [0, 0, -1],
                                         [2 * (math.cos(1) - math.sin(1)), -2 * (math.sin(1) + math.cos(1)), -1 - math.pi / 2]],
                               atol=1e-15)


# --- (a) a small map with a narrow passage --------------------------------------------------------------

PASSAGE_ROBOTS = {
    # A car-like rectangle, its reference point (rear axle) 0.1 m from its rear edge.
    "dubins": gridnav.Robot(footprint=[0.6, 0.4], reference_offset=0.1, motion="dubins", turning_radius=0.8),
    # A pointed polygon, reversing at a cost.
    "reeds-shepp": gridnav.Robot(footprint=[[-0.1, -0.2], [0.35, -0.2], [0.5, 0.0], [0.35, 0.2], [-0.1, 0.2]],
                                 motion="reeds-shepp", turning_radius=0.8, reverse_cost=1.5, gear_change_cost=0.3),
    # A round differential drive (the exact disc), its turns costed.
    "point-turn": gridnav.Robot(footprint=[0.25], motion="point-turn", rotation_cost=0.2),
}
PASSAGE_START, PASSAGE_GOAL = (1.5, 1.5, math.pi / 2), (10.5, 2.0, -math.pi / 2)
PASSAGE_OPTIONS = dict(step=1.5, goal_radius=0.5, keep_running=False, max_iterations=200_000, time_limit=30.0)


@pytest.fixture(scope="module")
def passage():
    """12 m x 8 m of 5 cm cells; a wall 0.4 m thick across it at x = 6 m, open only for 0.7 m at
    y in [5.0, 5.7] (the robots are 0.4 m and 0.5 m wide). Start and goal lie on either side, low down."""
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(240, 160, 0.05, (0.0, 0.0)))
    grid.add_rectangle(5.8, 0.0, 6.2, 5.0)
    grid.add_rectangle(5.8, 5.7, 6.2, 8.0)
    return grid, World(grid)


@pytest.mark.parametrize("motion", MOTIONS)
@pytest.mark.parametrize("planner", PLANNERS)
def test_narrow_passage(passage, motion, planner):
    grid, world = passage
    robot = PASSAGE_ROBOTS[motion]
    result = plan_and_check("narrow passage", world, grid, robot, PASSAGE_START, PASSAGE_GOAL, planner, seed=7,
                            **PASSAGE_OPTIONS)
    assert result.stop_reason == "first_solution"
    # Through the passage: some pose at the wall lies in it.
    poses = np.asarray(result.poses.poses)
    at_wall = np.abs(poses[:, 0] - 6.0) < 0.2
    assert at_wall.any() and np.all((poses[at_wall, 1] > 5.0) & (poses[at_wall, 1] < 5.7))
    # The same seed, the same path; Hybrid A* draws nothing, so any seed gives it.
    again = gridnav.plan(grid, PASSAGE_START, PASSAGE_GOAL, robot=robot, planner=planner,
                         seed=8 if planner == "hybrid-a-star" else 7, **PASSAGE_OPTIONS)
    assert same_path(again, result)


@pytest.mark.parametrize("motion", MOTIONS)
@pytest.mark.parametrize("planner", ["rrt-star", "informed-rrt-star"])
def test_narrow_passage_after_rewiring(passage, motion, planner):
    """The anytime planners' path after 1000 samples of rewiring, checked the same way."""
    grid, world = passage
    options = dict(PASSAGE_OPTIONS, keep_running=True, max_iterations=1000)
    result = plan_and_check("narrow passage", world, grid, PASSAGE_ROBOTS[motion], PASSAGE_START, PASSAGE_GOAL,
                            planner, seed=7, **options)
    assert result.stop_reason == "iteration_budget"
    assert result.path_length == pytest.approx(result.convergence[-1, 2], rel=1e-12)


# --- (b) parallel parking ---------------------------------------------------------------------------------

PARKING_CAR = dict(footprint=[4.0, 1.8], reference_offset=0.9, turning_radius=4.5)
PARKING_GOAL = (10.4, 1.4, 0.0)    # the rear axle in the gap, the car 1.5 m from either parked car, facing east
PARKING_WEST = (1.5, 4.8, 0.0)     # the street's west end, facing east
PARKING_ALONGSIDE = (17.0, 4.5, 0.0)  # pulled up past the gap, as a driver reverses in
PARKING_OPTIONS = dict(step=3.0, goal_radius=2.0, goal_bias=0.2, keep_running=False, time_limit=30.0)


@pytest.fixture(scope="module")
def parking():
    """24 m x 7 m of 10 cm cells, the map's top edge the far side of the street: a kerb 0.3 m deep along
    the bottom, two parked cars 4.5 x 1.8 m on it (x in [3.5, 8] and [15, 19.5]), a gap of 7 m between
    them (1.75 car lengths), and a street 4.7 m wide: a car of turning radius 4.5 m cannot turn round in it."""
    grid = gridnav.OccupancyGrid(gridnav.GridGeometry(240, 70, 0.1, (0.0, 0.0)))
    grid.add_rectangle(0.0, 0.0, 24.0, 0.3)
    grid.add_rectangle(3.5, 0.5, 8.0, 2.3)
    grid.add_rectangle(15.0, 0.5, 19.5, 2.3)
    return grid, World(grid)


@pytest.mark.parametrize("planner", PLANNERS)
def test_parallel_parking_reverses_in(parking, planner):
    """Reeds-Shepp from alongside the gap: it must reverse."""
    grid, world = parking
    robot = gridnav.Robot(**PARKING_CAR, motion="reeds-shepp")
    result = plan_and_check("parallel parking", world, grid, robot, PARKING_ALONGSIDE, PARKING_GOAL, planner, seed=1,
                            max_iterations=50_000, **PARKING_OPTIONS)
    assert result.poses.direction_changes >= 1
    assert np.any(np.asarray(result.poses.lengths) < 0)


@pytest.mark.parametrize("planner", ["rrt-connect", "hybrid-a-star"])
def test_parallel_parking_from_the_street_end(parking, planner):
    grid, world = parking
    robot = gridnav.Robot(**PARKING_CAR, motion="reeds-shepp")
    result = plan_and_check("parallel parking", world, grid, robot, PARKING_WEST, PARKING_GOAL, planner, seed=1,
                            max_iterations=200_000, **PARKING_OPTIONS)
    assert result.poses.direction_changes >= 1


@pytest.mark.parametrize("motion", ["dubins", "point-turn"])
@pytest.mark.parametrize("planner", PLANNERS)
def test_parallel_parking_is_out_of_reach_forward_only(parking, motion, planner):
    """The same car driving forward only (Dubins), or turning in place instead (point-turn, reaching 3.2 m
    about its rear axle), cannot park: Hybrid A* exhausts its lattice, and the sampling planners find
    nothing in 3000 samples."""
    grid, _ = parking
    car = dict(PARKING_CAR)
    if motion == "point-turn":
        del car["turning_radius"]
    robot = gridnav.Robot(**car, motion=motion)
    result = gridnav.plan(grid, PARKING_WEST, PARKING_GOAL, robot=robot, planner=planner, seed=1,
                          max_iterations=3000 if planner != "hybrid-a-star" else 2_000_000, **PARKING_OPTIONS)
    assert not result.solved and result.poses is None
    assert result.stop_reason == ("search_complete" if planner == "hybrid-a-star" else "iteration_budget")


# --- (c) the canonical map --------------------------------------------------------------------------------

CANONICAL_START, CANONICAL_GOAL = (70.0, 422.0, 0.0), (658.0, 435.0, 0.0)


@pytest.fixture(scope="module")
def canonical_world():
    grid = gridnav.build_world(gridnav.load_scenario().world)
    return grid, World(grid)


@pytest.mark.parametrize("motion", MOTIONS)
@pytest.mark.parametrize("planner", PLANNERS)
def test_canonical_map_with_a_car(canonical_world, motion, planner):
    """A 20 x 10 car about its centre, turning radius 30 (cells), past the square obstacle, facing east at
    both ends; the planners' defaults but a first solution."""
    grid, world = canonical_world
    robot = gridnav.Robot(footprint=[20.0, 10.0], motion=motion,
                          **({} if motion == "point-turn" else {"turning_radius": 30.0}))
    options = dict(keep_running=False, time_limit=30.0)
    result = plan_and_check("canonical map", world, grid, robot, CANONICAL_START, CANONICAL_GOAL, planner, seed=1,
                            **options)
    assert result.stop_reason == "first_solution"
    again = gridnav.plan(grid, CANONICAL_START, CANONICAL_GOAL, robot=robot, planner=planner,
                         seed=2 if planner == "hybrid-a-star" else 1, **options)
    assert same_path(again, result)


# --- (d) the Willow Garage ROS map ------------------------------------------------------------------------

WILLOW_START, WILLOW_GOAL = (41.8, 39.8, 0.0), (30.0, 8.8, math.pi)  # the open lab, upper right, to the long room


@pytest.fixture(scope="module")
def willow():
    grid = gridnav.load_map(WILLOW).occupancy(unknown="occupied")
    return grid, World(grid)


@pytest.mark.parametrize("motion", MOTIONS)
@pytest.mark.parametrize("planner", ["rrt-connect", "hybrid-a-star"])
def test_willow_garage_with_a_small_car(willow, motion, planner):
    """A 0.6 x 0.4 m car, its rear axle 0.1 m from its rear edge, turning radius 0.8 m, across the offices
    (about 40 m): walls are mostly unknown cells, planned as occupied."""
    grid, world = willow
    robot = gridnav.Robot(footprint=[0.6, 0.4], reference_offset=0.1, motion=motion,
                          **({} if motion == "point-turn" else {"turning_radius": 0.8}))
    result = plan_and_check("Willow Garage", world, grid, robot, WILLOW_START, WILLOW_GOAL, planner, seed=1, step=1.5,
                            keep_running=False, max_iterations=2_000_000, time_limit=20.0)
    assert result.poses.travelled > 35.0


# --- refusals ---------------------------------------------------------------------------------------------

REFUSAL_CAR = gridnav.Robot(footprint=[0.6, 0.4], reference_offset=0.1, motion="reeds-shepp", turning_radius=0.8)


def test_a_goal_where_the_footprint_overlaps_an_obstacle_is_refused(passage):
    grid, world = passage
    # The reference point is free, 0.15 m before the wall; the car's nose, 0.5 m ahead of it, is in it.
    near_wall = (5.65, 2.0, 0.0)
    assert grid.is_free_point(5.65, 2.0)
    assert world.footprints(robot_shape(REFUSAL_CAR), np.array([near_wall]))[0][0]
    with pytest.raises(ValueError, match="goal .*footprint"):
        gridnav.plan(grid, PASSAGE_START, near_wall, robot=REFUSAL_CAR, planner="rrt")
    with pytest.raises(ValueError, match="start .*footprint"):
        gridnav.plan(grid, near_wall, PASSAGE_GOAL, robot=REFUSAL_CAR, planner="hybrid-a-star")
    # Turned round, the same reference point is free for it.
    turned = gridnav.plan(grid, PASSAGE_START, (5.65, 2.0, math.pi), robot=REFUSAL_CAR, planner="hybrid-a-star")
    assert turned.solved


@pytest.mark.parametrize("which", ["start", "goal"])
def test_a_pose_without_a_heading_is_refused(passage, which):
    grid, _ = passage
    poses = {"start": PASSAGE_START, "goal": PASSAGE_GOAL}
    poses[which] = poses[which][:2]
    with pytest.raises(ValueError, match=f"{which} .*no heading: a robot with a heading plans between poses"):
        gridnav.plan(grid, poses["start"], poses["goal"], robot=REFUSAL_CAR)


def test_the_robot_radius_is_refused_with_a_robot(passage):
    grid, _ = passage
    with pytest.raises(ValueError, match="robot_radius does not apply to a robot with a footprint"):
        gridnav.plan(grid, PASSAGE_START, PASSAGE_GOAL, robot=REFUSAL_CAR, robot_radius=0.2)


@pytest.mark.parametrize("planner", ["rrt", "rrt-connect", "hybrid-a-star"])
def test_the_shortcut_never_costs_more_and_stays_certified(passage, planner):
    """The shortcut joins waypoints anew by the model's cheapest curve: checked like every path."""
    grid, world = passage
    plain = gridnav.plan(grid, PASSAGE_START, PASSAGE_GOAL, robot=REFUSAL_CAR, planner=planner, seed=3)
    short = plan_and_check("narrow passage", world, grid, REFUSAL_CAR, PASSAGE_START, PASSAGE_GOAL, planner, seed=3,
                           shortcut=True)
    assert short.shortcut is not None and short.shortcut.length_before == plain.path_length
    assert short.path_length <= plain.path_length + 1e-9


def test_planners_of_the_other_kind_are_refused(passage):
    grid, _ = passage
    with pytest.raises(ValueError, match="any-angle.* point robot only"):
        gridnav.plan(grid, PASSAGE_START, PASSAGE_GOAL, robot=REFUSAL_CAR, planner="any-angle")
    with pytest.raises(ValueError, match="hybrid-a-star.* plans for a robot with a heading: give it a robot"):
        gridnav.plan(grid, PASSAGE_START[:2], PASSAGE_GOAL[:2], planner="hybrid-a-star")
