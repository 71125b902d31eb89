"""Mapping ROS bags: bags written here with rosbags' writers from the Intel CARMEN log (every scan as
a LaserScan, its pose as Odometry or /tf) map to the same log-odds as the log; interpolated poses,
scans outside the poses' span, the beam rule (misses, readings below range_min), the laser's mount
from /tf_static, the files ``gridnav bag`` writes, and every error.

Why the bag's map is compared with the log's scans "as a LaserScan holds them": a LaserScan's
angle_min and angle_increment are float32, and float32(-pi/2) is 4.4e-8 rad off CARMEN's -pi/2 (a
micrometre at 25 m). Against the log's own float64 angles, 48 of the map's 3,092,316 cells differ,
each by one update, where a beam passes within that micrometre of a cell's corner. The float32
ranges change nothing here (the log's readings are whole centimetres), nor does the yaw's trip
through a quaternion.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Ros2Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

import gridnav
from gridnav.cli import main
from gridnav.config import CarmenMappingConfig, ConfigError
from gridnav.config.bag import BagMappingConfig
from gridnav.config.planner_settings import validated
from gridnav.formats.carmen import read_carmen_log
from gridnav.formats.ros_bag import BagError, BagLaserScan
from gridnav.formats.saved_map import load_map
from gridnav.pipelines.bag_mapping import map_ros_bag
from gridnav.sources.bag_scans import BagReport, bag_scans, scan_beams, survey_ros_bag
from gridnav.sources.carmen_scans import log_grid_geometry, survey_carmen_log
from gridnav.sources.laser_mount import LaserMount
from gridnav.sources.pose_track import PoseTrack
from gridnav.sources.sensor import sensor_model
from test_carmen_reader import INTEL

NS = 1_000_000_000
T0_NS = 1_000 * NS  # the first scan's stamp: 1000 s, so that a stamp before it is still positive
SCAN_PERIOD_NS = NS // 10  # the scans 0.1 s apart, in the log's line order (its own stamps are not monotonic)
ANGLE_MIN, ANGLE_INCREMENT = -math.pi / 2, math.pi / 180  # FLASER's 180 beams
RANGE_MIN, RANGE_MAX = 0.1, 30.0  # the log's readings lie in [0.23, 25.38]; 81.83 is its no-return value
CARMEN_NO_RETURN = 50.0
SCANS = list(read_carmen_log(INTEL))
LOG_POSES = np.array([s.pose for s in SCANS])
LASER_SCAN, ODOMETRY, TF = "sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage"


def scan_stamp(k: int) -> int:
    return T0_NS + k * SCAN_PERIOD_NS


def quaternion(yaw: float = 0.0, pitch: float = 0.0, roll: float = 0.0) -> tuple[float, float, float, float]:
    """(x, y, z, w) of Rz(yaw) Ry(pitch) Rx(roll)."""
    def product(a, b):
        (x1, y1, z1, w1), (x2, y2, z2, w2) = a, b
        return (w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2)
    qz = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    qy = (0.0, math.sin(pitch / 2), 0.0, math.cos(pitch / 2))
    qx = (math.sin(roll / 2), 0.0, 0.0, math.cos(roll / 2))
    return product(product(qz, qy), qx)


class BagWriter:
    """A ROS 1 bag ("ros1") or a ROS 2 bag ("sqlite3", "mcap") written with rosbags' writers, and
    the messages gridnav reads, built from numbers."""

    def __init__(self, path: Path, kind: str) -> None:
        self.ros1 = kind == "ros1"
        self.store = get_typestore(Stores.ROS1_NOETIC if self.ros1 else Stores.ROS2_HUMBLE)
        if self.ros1:  # Noetic's store lacks tf2_msgs; a ROS 1 bag carries its definition
            self.store.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms", TF))
        plugin = {"sqlite3": StoragePlugin.SQLITE3, "mcap": StoragePlugin.MCAP}
        self.writer = Ros1Writer(path) if self.ros1 else Ros2Writer(path, version=9, storage_plugin=plugin[kind])
        self.connections: dict[str, object] = {}
        self.types = self.store.types

    def __enter__(self) -> BagWriter:
        self.writer.open()
        return self

    def __exit__(self, *exc) -> None:
        self.writer.close()

    def connect(self, topic: str, msgtype: str) -> None:
        """A topic with no message yet."""
        self.connections[topic] = self.writer.add_connection(topic, msgtype, typestore=self.store)

    def write(self, topic: str, msgtype: str, stamp_ns: int, message) -> None:
        if topic not in self.connections:
            self.connect(topic, msgtype)
        data = self.store.serialize_ros1(message, msgtype) if self.ros1 else self.store.serialize_cdr(message, msgtype)
        self.writer.write(self.connections[topic], stamp_ns, data)

    def header(self, stamp_ns: int, frame: str):
        stamp = self.types["builtin_interfaces/msg/Time"](sec=stamp_ns // NS, nanosec=stamp_ns % NS)
        header = self.types["std_msgs/msg/Header"]
        return header(seq=0, stamp=stamp, frame_id=frame) if self.ros1 else header(stamp=stamp, frame_id=frame)

    def laser_scan(self, ranges, stamp_ns: int, frame: str = "laser", angle_min: float = ANGLE_MIN,
                   angle_increment: float = ANGLE_INCREMENT, range_min: float = RANGE_MIN,
                   range_max: float = RANGE_MAX):
        ranges = np.asarray(ranges, dtype=np.float32)
        return self.types[LASER_SCAN](
            header=self.header(stamp_ns, frame), angle_min=angle_min,
            angle_max=angle_min + (len(ranges) - 1) * angle_increment, angle_increment=angle_increment,
            time_increment=0.0, scan_time=SCAN_PERIOD_NS / NS, range_min=range_min, range_max=range_max,
            ranges=ranges, intensities=np.zeros(0, dtype=np.float32))

    def _quaternion(self, q):
        return self.types["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2], w=q[3])

    def odometry(self, pose, stamp_ns: int, child: str = "base_link"):
        t = self.types
        x, y, yaw = pose
        p = t["geometry_msgs/msg/Pose"](position=t["geometry_msgs/msg/Point"](x=x, y=y, z=0.0),
                                        orientation=self._quaternion(quaternion(yaw)))
        zero = t["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
        twist = t["geometry_msgs/msg/Twist"](linear=zero, angular=zero)
        return t[ODOMETRY](header=self.header(stamp_ns, "odom"), child_frame_id=child,
                           pose=t["geometry_msgs/msg/PoseWithCovariance"](pose=p, covariance=np.zeros(36)),
                           twist=t["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=np.zeros(36)))

    def transform(self, parent: str, child: str, stamp_ns: int, xyz, q):
        t = self.types
        v = t["geometry_msgs/msg/Vector3"](x=xyz[0], y=xyz[1], z=xyz[2])
        return t["geometry_msgs/msg/TransformStamped"](
            header=self.header(stamp_ns, parent), child_frame_id=child,
            transform=t["geometry_msgs/msg/Transform"](translation=v, rotation=self._quaternion(q)))

    def tf_message(self, transforms):
        return self.types[TF](transforms=transforms)


def carmen_ranges(scan, no_return: float) -> np.ndarray:
    """The scan's readings with CARMEN's no-return value (>= 50 m) written as ``no_return``."""
    return np.where(scan.ranges >= CARMEN_NO_RETURN, no_return, scan.ranges)


def robot_pose(laser_pose, mount):
    """The robot's pose that puts a laser mounted at ``mount`` (x, y, yaw) at ``laser_pose``."""
    x, y, theta = laser_pose
    mx, my, myaw = mount
    yaw = theta - myaw
    return x - (math.cos(yaw) * mx - math.sin(yaw) * my), y - (math.sin(yaw) * mx + math.cos(yaw) * my), yaw


def write_intel_bag(path: Path, kind: str, poses: str = "odometry", no_return: float = math.inf,
                    pose_delay_ns: int = 0, posed=range(len(SCANS)), mount=None) -> Path:
    """Every Intel scan as a LaserScan at scan_stamp(k), with the robot's pose ``pose_delay_ns`` later
    as Odometry on /odom or a transform odom -> base_link on /tf, for the scans ``posed``; with
    ``mount`` (x, y, yaw), a static base_link -> laser transform on /tf_static."""
    mount_xyz_yaw = mount if mount is not None else (0.0, 0.0, 0.0)
    with BagWriter(path, kind) as bag:
        if mount is not None:
            laser = bag.transform("base_link", "laser", T0_NS, (mount[0], mount[1], 0.3), quaternion(mount[2]))
            bag.write("/tf_static", TF, T0_NS, bag.tf_message([laser]))
        for k, scan in enumerate(SCANS):
            t = scan_stamp(k)
            bag.write("/scan", LASER_SCAN, t, bag.laser_scan(carmen_ranges(scan, no_return), t))
            if k not in posed:
                continue
            base, tp = robot_pose(scan.pose, mount_xyz_yaw), t + pose_delay_ns
            if poses == "odometry":
                bag.write("/odom", ODOMETRY, tp, bag.odometry(base, tp))
            else:
                moved = bag.transform("odom", "base_link", tp, (base[0], base[1], 0.0), quaternion(base[2]))
                bag.write("/tf", TF, tp, bag.tf_message([moved]))
    return path


def laserscan_reference(geometry: gridnav.GridGeometry, poses: np.ndarray, scans) -> np.ndarray:
    """The log's scans mapped at ``poses`` (S, 3) into a grid of ``geometry`` with CARMEN's settings,
    with the beam angles a LaserScan holds (float32 angle_min and angle_increment) and float32 ranges;
    independent of the bag code."""
    config = CarmenMappingConfig()
    m = config.sensor_model
    grid = gridnav.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
    relative = float(np.float32(ANGLE_MIN)) + float(np.float32(ANGLE_INCREMENT)) * np.arange(180)
    ranges = np.array([np.where(s.ranges >= CARMEN_NO_RETURN, np.inf, s.ranges.astype(np.float32)) for s in scans])
    gridnav.ScanInserter(sensor_model(m), config.mode).insert_scans(
        grid, np.ascontiguousarray(poses[:, :2]), np.degrees(poses[:, 2:3] + relative), ranges, config.max_range)
    return grid.log_odds.copy()


def wrapped(angles: np.ndarray) -> np.ndarray:
    return np.remainder(angles + math.pi, 2 * math.pi) - math.pi


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    """The Intel log as bags: ROS 1 with odometry (no-returns as inf), ROS 2 sqlite3 and mcap with
    odometry (no-returns as range_max + 1), ROS 2 mcap with /tf and a mounted laser instead."""
    folder = tmp_path_factory.mktemp("bags")
    return {
        "ros1": write_intel_bag(folder / "intel.bag", "ros1"),
        "sqlite3": write_intel_bag(folder / "intel_sqlite3", "sqlite3", no_return=RANGE_MAX + 1.0),
        "mcap": write_intel_bag(folder / "intel_mcap", "mcap", no_return=RANGE_MAX + 1.0),
        "tf": write_intel_bag(folder / "intel_tf", "mcap", poses="tf", mount=(0.25, 0.1, 0.3)),
    }


@pytest.fixture(scope="module")
def ros1_map(bags):
    return map_ros_bag(bags["ros1"])


@pytest.fixture(scope="module")
def carmen_map():
    return gridnav.map_carmen_log(INTEL)


def test_a_ros1_bag_maps_to_the_logs_log_odds_cell_for_cell(ros1_map, carmen_map):
    run = ros1_map
    assert run.geometry == carmen_map.geometry  # the same grid, sized from the same laser positions
    np.testing.assert_array_equal(run.poses[:, :2], LOG_POSES[:, :2])
    np.testing.assert_allclose(wrapped(run.poses[:, 2] - LOG_POSES[:, 2]), 0.0, atol=1e-12)  # yaw in [-pi, pi]
    np.testing.assert_array_equal(run.grid.log_odds, laserscan_reference(run.geometry, LOG_POSES, SCANS))
    assert (run.report.scans_read, run.report.scans_mapped, run.report.skipped_before, run.report.skipped_after) == (
        910, 910, 0, 0)
    assert (run.report.beams, run.report.misses, run.report.below_range_min) == (910 * 180, 4172, 0)
    assert run.survey.mount.is_identity
    assert "no /tf_static transforms from base_link to laser" in run.survey.mount.description


def test_against_the_logs_own_float64_angles_48_cells_differ_by_one_update(ros1_map, carmen_map):
    a, b = ros1_map.grid.log_odds, carmen_map.grid.log_odds
    differ = a != b
    assert 0 < differ.sum() <= 100  # 48 of 3,092,316 measured
    l_occ, l_free = carmen_map.model.l_occ, carmen_map.model.l_free
    assert np.abs(a - b).max() <= l_occ - l_free + 1e-6  # at most one beam's update moved
    assert ((a > 0) != (b > 0)).sum() <= 5  # 1 measured


@pytest.mark.parametrize("kind", ["sqlite3", "mcap"])
def test_a_ros2_bag_maps_as_the_ros1_bag(bags, ros1_map, kind):
    run = map_ros_bag(bags[kind])  # no-returns as range_max + 1 here, inf in the ROS 1 bag
    assert run.geometry == ros1_map.geometry
    np.testing.assert_array_equal(run.grid.log_odds, ros1_map.grid.log_odds)
    assert run.report.misses == 4172


def test_a_ros2_storage_file_stands_for_its_folder(bags, ros1_map):
    (db3,) = bags["sqlite3"].glob("*.db3")
    np.testing.assert_array_equal(map_ros_bag(db3).grid.log_odds, ros1_map.grid.log_odds)


def test_tf_poses_and_a_mounted_laser_map_as_odometry(bags, ros1_map):
    # /tf: odom -> base_link; /tf_static: base_link -> laser at (0.25, 0.1) m, turned 0.3 rad. The
    # robot's poses put the laser where the log's were: the laser's poses are the log's to 1e-14.
    run = map_ros_bag(bags["tf"])
    s = run.survey
    assert (s.pose_topic, s.pose_type, s.pose_frames) == ("/tf", TF, ("odom", "base_link"))
    assert (s.mount.x, s.mount.y, s.mount.yaw, s.mount.mirrored) == pytest.approx((0.25, 0.1, 0.3, False))
    assert s.mount.description.startswith("base_link -> laser (/tf_static): x 0.250 m, y 0.100 m, yaw 17.2 degrees")
    np.testing.assert_allclose(run.poses[:, :2], LOG_POSES[:, :2], atol=1e-13)
    assert run.geometry == ros1_map.geometry
    np.testing.assert_array_equal(run.grid.log_odds, ros1_map.grid.log_odds)  # 0 cells differ, measured


def test_odometry_2_ms_late_is_interpolated_at_each_scan(tmp_path):
    # The odometry comes 2 ms after each scan: scan 0 precedes the first pose and is skipped; scan k
    # gets the pose 98 % of the way from pose k-1 to pose k (linear in x, y; the shorter arc in yaw).
    bag = write_intel_bag(tmp_path / "late.bag", "ros1", pose_delay_ns=2_000_000)
    run = map_ros_bag(bag)
    assert (run.report.scans_mapped, run.report.skipped_before, run.report.skipped_after) == (909, 1, 0)
    before, after = LOG_POSES[:-1], LOG_POSES[1:]
    turn = wrapped(after[:, 2] - before[:, 2])
    expected = np.column_stack([after[:, :2] + 0.02 * (before[:, :2] - after[:, :2]), after[:, 2] - 0.02 * turn])
    np.testing.assert_allclose(run.poses[:, :2], expected[:, :2], rtol=0, atol=1e-12)
    np.testing.assert_allclose(wrapped(run.poses[:, 2] - expected[:, 2]), 0.0, atol=1e-12)
    # the map is the scans' at those poses, cell for cell
    np.testing.assert_array_equal(run.grid.log_odds, laserscan_reference(run.geometry, run.poses, SCANS[1:]))
    # The bound: the poses are 2 % of a step off the log's (at most 2.3 cm, under half a cell) and 2 %
    # of a turn. Of the walls seen most at the log's own poses (log-odds at the clamp), 97.5 % are
    # occupied in the bag's map too and 99.9 % within one cell of an occupied cell; every such wall of
    # the bag's map lies within one cell of an occupied cell of the log's.
    assert np.hypot(*(run.poses[:, :2] - LOG_POSES[1:, :2]).T).max() < 0.025
    truth = laserscan_reference(run.geometry, LOG_POSES[1:], SCANS[1:])
    clamp = np.float32(run.grid.clamp_max)
    g = run.geometry

    def cells_to_occupied(log_odds):
        occupied = gridnav.OccupancyGrid.from_array((log_odds > 0).astype(np.uint8), g.resolution, g.origin)
        return gridnav.distance_transform(occupied) / g.resolution

    to_bag = cells_to_occupied(run.grid.log_odds)[truth >= clamp]
    to_truth = cells_to_occupied(truth)[run.grid.log_odds >= clamp]
    assert len(to_bag) > 3000 and len(to_truth) > 2500
    assert np.mean(to_bag == 0) > 0.96 and np.mean(to_bag <= 1) > 0.995
    assert np.all(to_truth <= 1)


def test_scans_outside_the_poses_span_are_skipped_and_counted(tmp_path):
    bag = write_intel_bag(tmp_path / "short.bag", "ros1", posed=range(5, 903))  # poses for scans 5 .. 902
    run = map_ros_bag(bag)
    assert (run.survey.scans_read, run.survey.scans, run.survey.skipped_before, run.survey.skipped_after) == (
        910, 898, 5, 7)
    assert (run.report.scans_mapped, run.report.skipped_before, run.report.skipped_after) == (898, 5, 7)
    np.testing.assert_array_equal(run.grid.log_odds, laserscan_reference(run.geometry, LOG_POSES[5:903], SCANS[5:903]))
    assert "898 scans within that span, 5 skipped before the first pose and 7 after the last" in run.survey.summary()
    assert run.report.summary().startswith(
        "mapped 898 of 910 scans (5 skipped before the first pose, 7 after the last)")


def test_batches_are_bounded_and_streamed(bags):
    survey = survey_ros_bag(bags["ros1"])
    report = BagReport()
    batches = bag_scans(bags["ros1"], survey, 30.0, batch_size=1, report=report)
    first = next(batches)
    assert len(first) == 1 and report.scans_read == 1  # one message read, not the bag
    batches.close()
    sizes = [(b.first, len(b)) for b in bag_scans(bags["ros1"], survey, 30.0, batch_size=256)]
    assert sizes == [(0, 256), (256, 256), (512, 256), (768, 142)]


def _scan(ranges, range_min=0.1, range_max=30.0) -> BagLaserScan:
    return BagLaserScan(0, T0_NS, "laser", -0.5, 0.25, range_min, range_max, np.asarray(ranges, dtype=np.float32))


def test_the_beam_rule():
    # beams 0..9: a hit, NaN, +inf, above range_max, above max_range only, below range_min, -inf,
    # exactly range_min and exactly range_max (both hits), zero
    scan = _scan([2.0, np.nan, np.inf, 31.0, 25.0, 0.05, -np.inf, 0.1, 30.0, 0.0])
    relative, ranges, misses, below = scan_beams(scan, max_range=20.0)
    kept = [0, 1, 2, 3, 4, 7, 8]
    np.testing.assert_array_equal(relative, -0.5 + 0.25 * np.array(kept, dtype=np.float64))
    np.testing.assert_array_equal(ranges, [2.0, np.inf, np.inf, np.inf, np.inf, np.float32(0.1), np.inf])
    assert (misses, below) == (5, 3)  # range_max 30 but max_range 20: beam 8 is a miss too
    _, ranges, misses, _ = scan_beams(scan, max_range=40.0)
    np.testing.assert_array_equal(ranges, [2.0, np.inf, np.inf, np.inf, 25.0, np.float32(0.1), 30.0])
    assert misses == 3


def _one_scan_bag(path: Path, ranges, robot=(1.0, 2.0, 0.0), static=(), kind="ros1", angle_min=-math.pi / 2,
                  angle_increment=math.pi / 2) -> Path:
    """One scan of a few beams and one odometry pose at its stamp, with static transforms
    (parent, child, xyz, quaternion)."""
    with BagWriter(path, kind) as bag:
        if static:
            bag.write("/tf_static", TF, T0_NS, bag.tf_message([bag.transform(p, c, T0_NS, xyz, q)
                                                              for p, c, xyz, q in static]))
        bag.write("/odom", ODOMETRY, T0_NS, bag.odometry(robot, T0_NS))
        bag.write("/scan", LASER_SCAN, T0_NS, bag.laser_scan(ranges, T0_NS, angle_min=angle_min,
                                                             angle_increment=angle_increment))
    return path


# 0.1 m cells; the margin puts the laser (which lies a whole number of cells from the grid's corner
# with a margin of whole cells) at a cell's centre, so that beams along the axes run through centres.
SMALL = BagMappingConfig(resolution=0.1, max_range=5.0, margin=0.55)


def _probability(run, x, y):
    ix, iy = run.geometry.world_to_cell(x, y)
    return run.grid.probability(ix, iy)


def test_a_reading_below_range_min_leaves_its_cells_unknown(tmp_path):
    # the robot at (1, 2) facing +x; beams to the right (-y), ahead (+x) and to the left (+y)
    run = map_ros_bag(_one_scan_bag(tmp_path / "b.bag", [2.0, np.nan, 0.05]), SMALL)
    assert _probability(run, 1.0, 0.0) > 0.5  # the hit, 2 m to the right
    assert _probability(run, 1.0, 1.0) < 0.5
    assert _probability(run, 5.9, 2.0) < 0.5 and _probability(run, 2.0, 2.0) < 0.5  # NaN: a miss, free to 5 m
    assert _probability(run, 1.0, 3.0) == 0.5 and _probability(run, 1.0, 2.5) == 0.5  # below range_min: unknown
    assert int((run.grid.log_odds > 0).sum()) == 1
    assert (run.report.misses, run.report.below_range_min) == (1, 1)


@pytest.mark.parametrize("roll, hit", [(0.0, (-0.5, 2.0)), (math.pi, (3.5, 2.0))])
def test_the_mount_is_the_chain_of_static_transforms(tmp_path, roll, hit):
    # base_link -> plate: 0.5 m ahead, turned a quarter left; plate -> laser: upright or upside down.
    # The laser sits at (1.5, 2) facing +y; its beam at +90 degrees points along its y axis: -x when
    # upright, +x when upside down (its angles run clockwise then).
    static = [("base_link", "plate", (0.5, 0.0, 0.2), quaternion(math.pi / 2)),
              ("plate", "laser", (0.0, 0.0, 0.05), quaternion(roll=roll))]
    run = map_ros_bag(_one_scan_bag(tmp_path / "m.bag", [2.0], static=static, angle_min=math.pi / 2), SMALL)
    assert _probability(run, *hit) > 0.5
    assert int((run.grid.log_odds > 0).sum()) == 1
    np.testing.assert_allclose(run.poses[0], [1.5, 2.0, math.pi / 2], atol=1e-12)
    assert run.survey.mount.mirrored == (roll != 0.0)
    assert run.survey.mount.description.startswith("base_link -> plate -> laser (/tf_static)")


def test_a_laser_tilted_out_of_the_plane_is_refused(tmp_path):
    static = [("base_link", "laser", (0.2, 0.0, 0.3), quaternion(pitch=math.radians(30)))]
    with pytest.raises(BagError, match=r"m\.bag: /tf_static: the laser laser is tilted 30\.0 degrees from "
                                       r"base_link's plane \(base_link -> laser\)"):
        map_ros_bag(_one_scan_bag(tmp_path / "m.bag", [2.0], static=static), SMALL)


def test_the_scans_in_the_robots_frame_need_no_mount(tmp_path):
    with BagWriter(tmp_path / "b.bag", "ros1") as bag:
        bag.write("/odom", ODOMETRY, T0_NS, bag.odometry((1.0, 2.0, 0.0), T0_NS))
        bag.write("/scan", LASER_SCAN, T0_NS, bag.laser_scan([2.0], T0_NS, frame="base_link"))
    run = map_ros_bag(tmp_path / "b.bag", SMALL)
    assert run.survey.mount.description == "identity (the scans are in base_link, the robot's frame)"


def test_a_pose_track_interpolates_linearly_and_along_the_shorter_arc():
    track = PoseTrack.from_samples(np.array([20, 0, 10]), np.array([[4.0, 0.0, -3.0], [0.0, 0.0, 3.0],
                                                                       [2.0, 4.0, -3.0]]))
    np.testing.assert_array_equal(track.stamps_ns, [0, 10, 20])
    at = track.at(np.array([0, 5, 10, 15, 20]))
    np.testing.assert_array_equal(at[[0, 2, 4]], track.poses)  # at a pose's stamp: that pose, bit for bit
    np.testing.assert_allclose(at[1, :2], [1.0, 2.0])
    # from 3 rad to -3 rad the shorter way is through pi (0.28 rad), not through 0 (6 rad)
    assert at[1, 2] == pytest.approx(3.0 + (2 * math.pi - 6.0) / 2)
    assert at[3, 2] == pytest.approx(-3.0)
    assert track.covers(np.array([-1, 0, 20, 21])).tolist() == [False, True, True, False]
    with pytest.raises(ValueError, match="outside the poses' span"):
        track.at(np.array([21]))


def test_a_pose_track_keeps_the_last_of_two_poses_at_one_stamp():
    track = PoseTrack.from_samples(np.array([0, 5, 5]), np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]]))
    np.testing.assert_array_equal(track.poses[:, 0], [0.0, 2.0])
    one = PoseTrack.from_samples(np.array([7]), np.array([[1.0, 2.0, 3.0]]))
    np.testing.assert_array_equal(one.at(np.array([7, 7])), [[1.0, 2.0, 3.0]] * 2)


def test_the_identity_mount_leaves_poses_bit_for_bit():
    poses = np.array([[0.1, 0.2, 0.3], [1e6 + 0.1, -7.7, -3.1]])
    mount = LaserMount.identity("identity")
    np.testing.assert_array_equal(mount.laser_poses(poses), poses)
    np.testing.assert_array_equal(mount.beam_angles(poses[:, 2], np.zeros((2, 1))), poses[:, 2:3])


@pytest.fixture(scope="module")
def bag_files(bags, tmp_path_factory):
    out = tmp_path_factory.mktemp("bag_out")
    assert main(["bag", str(bags["ros1"]), "--out", str(out)]) == 0
    return out


def test_gridnav_bag_writes_the_carmen_commands_files(bag_files, ros1_map):
    assert sorted(p.name for p in bag_files.iterdir()) == ["gridnav-run.json", "map.npz", "map.pgm", "map.png", "map.yaml"]
    assert (bag_files / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    saved = load_map(bag_files / "map.npz")
    assert saved.frame == "metric" and saved.geometry == ros1_map.geometry
    np.testing.assert_array_equal(saved.grid.log_odds, ros1_map.grid.log_odds)
    assert gridnav.read_ros_map(bag_files / "map.yaml").geometry.shape == ros1_map.geometry.shape


def test_gridnav_bag_says_what_it_read(bags, tmp_path, capsys):
    assert main(["bag", str(bags["tf"]), "--out", str(tmp_path), "--resolution", "0.2", "--max-range", "20",
                 "--mode", "per-beam"]) == 0
    err = capsys.readouterr().err
    assert "910 LaserScan messages on /scan (frame laser, 180 beams); 910 poses of base_link in odom from " \
           "tf2_msgs/msg/TFMessage on /tf, 1000.000 to 1090.900 s" in err
    assert "laser mount: base_link -> laser (/tf_static): x 0.250 m" in err
    assert "mapped 910 of 910 scans (0 skipped before the first pose, 0 after the last); 163800 beams" in err
    assert "cells of 0.2 m in frame odom" in err and "per-beam, max range 20 m" in err
    with np.load(tmp_path / "map.npz") as data:
        assert float(data["resolution"]) == 0.2


def test_the_grid_is_sized_as_a_carmen_logs(bags):
    survey = survey_ros_bag(bags["ros1"])
    carmen = survey_carmen_log(INTEL)
    assert (survey.pose_min, survey.pose_max) == (carmen.pose_min, carmen.pose_max)
    assert log_grid_geometry(survey, 0.05, 30.0, 1.0) == log_grid_geometry(carmen, 0.05, 30.0, 1.0)


def _topics_bag(path: Path, topics, kind="ros1") -> Path:
    """A bag with one message on each of ``topics`` (topic -> "scan", "odom" or "tf"), or an empty
    topic for "empty-scan"."""
    with BagWriter(path, kind) as bag:
        for topic, what in topics.items():
            if what == "scan":
                bag.write(topic, LASER_SCAN, T0_NS, bag.laser_scan([1.0], T0_NS))
            elif what == "odom":
                bag.write(topic, ODOMETRY, T0_NS + NS, bag.odometry((0.0, 0.0, 0.0), T0_NS + NS))
            elif what == "tf":
                moved = bag.transform("odom", "base_footprint", T0_NS, (0.0, 0.0, 0.0), quaternion())
                bag.write(topic, TF, T0_NS, bag.tf_message([moved]))
            elif what == "empty-scan":
                bag.connect(topic, LASER_SCAN)
    return path


@pytest.mark.parametrize("topics, args, message", [
    ({"/scan": "scan", "/odom": "odom"}, ["--scan-topic", "/laser"],
     "b.bag: no topic /laser (sensor_msgs/msg/LaserScan, the laser scans); the bag has /odom (nav_msgs/msg/Odometry), "
     "/scan (sensor_msgs/msg/LaserScan)"),
    ({"/scan": "scan", "/odom": "odom"}, ["--scan-topic", "/odom"],
     "b.bag: /odom is nav_msgs/msg/Odometry, expected sensor_msgs/msg/LaserScan (the laser scans)"),
    ({"/scan": "scan", "/odom": "odom"}, ["--odom-topic", "/scan"],
     "b.bag: /scan is sensor_msgs/msg/LaserScan, expected nav_msgs/msg/Odometry (the robot's poses)"),
    ({}, [], "b.bag: no topic /scan (sensor_msgs/msg/LaserScan, the laser scans); the bag has no topics"),
    ({"/scan": "empty-scan", "/odom": "odom"}, [],
     "b.bag: /scan: no sensor_msgs/msg/LaserScan message: the topic is empty"),
    ({"/scan": "scan"}, [], "b.bag: no poses: no topic /odom (nav_msgs/msg/Odometry) and no topic /tf "
                            "(tf2_msgs/msg/TFMessage) to read the robot's poses from; the bag has /scan"),
    ({"/scan": "scan", "/tf": "tf"}, [], "b.bag: no poses: /tf holds no transform to base_link (its child_frame_id; "
                                         "the child frames it has: base_footprint)"),
    ({"/scan": "scan", "/odom": "odom"}, ["--poses", "tf"],
     "b.bag: no topic /tf (tf2_msgs/msg/TFMessage or tf/msg/tfMessage or geometry_msgs/msg/TransformStamped, the "
     "robot's poses)"),
    ({"/scan": "scan", "/odom": "odom"}, [], "b.bag: no scan on /scan lies within the poses' time span (/odom, "
                                             "1001.000 to 1001.000 s): 1 scans are before it and 0 after it"),
])
def test_gridnav_bag_errors_name_the_file_the_topic_and_what_was_expected(tmp_path, capsys, topics, args, message):
    bag = _topics_bag(tmp_path / "b.bag", topics)
    assert main(["bag", str(bag), "--out", str(tmp_path / "out"), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("gridnav bag: error: ") and message in err[0], err
    assert not (tmp_path / "out").exists()


def test_an_empty_ros2_bag_is_an_error(tmp_path, capsys):
    with BagWriter(tmp_path / "empty", "sqlite3"):
        pass
    assert main(["bag", str(tmp_path / "empty"), "--out", str(tmp_path / "out")]) == 2
    assert "empty: no topic /scan (sensor_msgs/msg/LaserScan, the laser scans); the bag has no topics" in \
        capsys.readouterr().err


@pytest.mark.parametrize("name, content, message", [
    ("junk.bag", "not a bag", "junk.bag: cannot be read as a ROS bag: "),
    ("notes.txt", "text", "notes.txt: expected a ROS 1 bag (a .bag file) or a ROS 2 bag"),
    ("lone.db3", "", "lone.db3: a ROS 2 .db3 file is read with the metadata.yaml of its folder"),
    ("folder", None, "folder: a ROS 2 bag folder holds a metadata.yaml, this one does not"),
])
def test_gridnav_bag_refuses_what_is_not_a_bag(tmp_path, capsys, name, content, message):
    path = tmp_path / name
    path.mkdir() if content is None else path.write_text(content)
    assert main(["bag", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_gridnav_bag_missing_bag(tmp_path, capsys):
    assert main(["bag", str(tmp_path / "none.bag"), "--out", str(tmp_path)]) == 2
    assert "No such file or directory" in capsys.readouterr().err


@pytest.mark.parametrize("args, message", [
    (["--resolution", "0"], "command line: --resolution must be > 0, got 0.0"),
    (["--poses", "gps"], "invalid choice: 'gps'"),
    (["--scan-topic", ""], "command line: --scan-topic"),
    (["--resolution", "0.00001"], "cells at 1e-05 m"),
])
def test_gridnav_bag_bad_options(bags, tmp_path, capsys, args, message):
    assert main(["bag", str(bags["ros1"]), "--out", str(tmp_path), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_map_ros_bag_wants_its_config(bags):
    with pytest.raises(TypeError, match="BagMappingConfig"):
        map_ros_bag(bags["ros1"], {"resolution": 0.1})


@pytest.mark.parametrize("changes, message", [
    ({"poses": "gps"}, "poses must be one of"),
    ({"scan_topic": ""}, "scan_topic"),
    ({"max_rnage": 3.0}, "did you mean max_range"),
])
def test_the_schema_is_strict(changes, message):
    with pytest.raises(ConfigError, match=message):
        validated(BagMappingConfig, changes, "test")


def test_the_defaults_are_the_carmen_commands():
    bag, carmen = BagMappingConfig(), CarmenMappingConfig()
    assert (bag.resolution, bag.max_range, bag.mode, bag.margin, bag.batch_size) == (
        carmen.resolution, carmen.max_range, carmen.mode, carmen.margin, carmen.batch_size)
    assert bag.sensor_model == carmen.sensor_model
    assert (bag.scan_topic, bag.odom_topic, bag.tf_topic, bag.tf_static_topic, bag.poses, bag.base_frame) == (
        "/scan", "/odom", "/tf", "/tf_static", "auto", "base_link")


def test_import_gridnav_does_not_import_rosbags():
    # rosbags costs about 0.1 s to import: only opening a bag pays it
    code = "import sys, gridnav, gridnav.cli; print('rosbags' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout == "False\n"
