"""A ROS bag's laser scans as scans for the mapping pipeline, in metres, posed from its odometry or tf.

The bag is read twice, each time message by message (``gridnav.formats.ros_bag``):

1. ``survey_ros_bag`` reads the robot's poses into a ``PoseTrack`` (56 bytes a pose while they are
   read, 32 after: the stream of stamped poses is the one thing kept whole, since a scan needs the
   poses on both sides of it, and their stamps need not come in order), the static transforms (the
   laser's mount) and the scans' stamps; it finds which scans lie within the poses' time span and
   the bounding box of the laser's positions, so that a grid can be sized before any scan is
   inserted.
2. ``bag_scans`` yields the scans within the span as ``ScanBatch`` es of at most ``batch_size`` scans,
   each posed at its stamp (``PoseTrack.at``) and moved to the laser (``LaserMount``).

Memory is the pose track, one batch, and 8 bytes a scan (its stamp) in the first pass.

A scan's beams (``scan_beams``): beam ``i`` points at ``angle_min + i * angle_increment`` from the
laser's heading, so in the map at ``heading + angle_min + i * angle_increment`` (mirrored for a laser
upside down). A reading above the message's ``range_max`` or the mapping's ``max_range``, ``+inf`` or
NaN is a miss (+inf in the batch: free space up to the max range, no hit); a reading below
``range_min`` (and ``-inf``) carries no information and its beam is left out of the batch (see
``gridnav.config.bag`` for why). A batch holds scans of one beam count (it ends early where the count
changes), so a scan with beams left out may travel in a batch of its own; the result is the same as
inserting the scan without those beams.

The frame is the poses' (``odom`` or ``map``): x, y in metres, angles counter-clockwise from +x (REP
103). A batch's ``poses`` are the laser's x, y and heading in radians, as a CARMEN log's are.
"""

from __future__ import annotations

import math
import os
from array import array
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gridnav.config.bag import BagMappingConfig
from gridnav.formats.ros_bag import LASER_SCAN, NANOSECONDS, ODOMETRY, TRANSFORM_TYPES, BagError, BagLaserScan, RosBag
from gridnav.sources.laser_mount import LaserMount, StaticTransform, laser_mount
from gridnav.sources.pose_track import PoseTrack, quaternion_yaw
from gridnav.sources.scans import ScanBatch


@dataclass(frozen=True)
class BagSurvey:
    """What the first pass over a bag found.

    source:      the bag as given.
    scan_topic, pose_topic: the topics read; pose_type: the poses' message type.
    pose_frames: (parent, child) of the poses, e.g. ("odom", "base_link"): the map's frame and the robot's.
    laser_frame: the scans' ``header.frame_id``.
    mount:       the laser in the robot's frame (identity without static transforms; see its description).
    track:       the robot's poses.
    scans_read:  LaserScan messages on the scan topic.
    scans:       those within the poses' time span: the scans mapped.
    skipped_before, skipped_after: those before the first pose and after the last, skipped.
    pose_min, pose_max: (x, y) corners of the bounding box of the laser's positions, metres.
    beam_counts: the distinct beam counts of the messages, in order of first appearance.
    """

    source: Path
    scan_topic: str
    pose_topic: str
    pose_type: str
    pose_frames: tuple[str, str]
    laser_frame: str
    mount: LaserMount
    track: PoseTrack
    scans_read: int
    scans: int
    skipped_before: int
    skipped_after: int
    pose_min: tuple[float, float]
    pose_max: tuple[float, float]
    beam_counts: tuple[int, ...]

    def summary(self) -> str:
        """One line: the scans, the poses and their span, what was skipped, the mount."""
        parent, child = self.pose_frames
        counts = "/".join(str(n) for n in self.beam_counts)
        return (f"{self.scans_read} LaserScan messages on {self.scan_topic} (frame {self.laser_frame}, {counts} "
                f"beams); {len(self.track)} poses of {child} in {parent} from {self.pose_type} on {self.pose_topic}, "
                f"{_seconds(self.track.first_ns)} to {_seconds(self.track.last_ns)} s; {self.scans} scans within "
                f"that span, {self.skipped_before} skipped before the first pose and {self.skipped_after} after the "
                f"last; laser mount: {self.mount.description}")


@dataclass
class BagReport:
    """What the mapping pass did, filled in while the bag is read.

    scans_read:     LaserScan messages read.
    scans_mapped:   scans yielded in batches (within the poses' span).
    skipped_before, skipped_after: scans outside the poses' span, skipped.
    beams:          beams of the scans mapped, all of them.
    misses:         of those, the readings taken as misses (above range_max or max_range, inf, NaN).
    below_range_min: of those, the readings below range_min, left out.
    """

    scans_read: int = 0
    scans_mapped: int = 0
    skipped_before: int = 0
    skipped_after: int = 0
    beams: int = 0
    misses: int = 0
    below_range_min: int = 0

    def summary(self) -> str:
        """One line: 'mapped 910 of 910 scans (0 skipped before ..., 0 after ...); 163800 beams: ...'."""
        return (f"mapped {self.scans_mapped} of {self.scans_read} scans ({self.skipped_before} skipped before the "
                f"first pose, {self.skipped_after} after the last); {self.beams} beams: {self.misses} misses "
                f"(above range_max or max range, inf or NaN), {self.below_range_min} below range_min left out")


def _seconds(stamp_ns: int) -> str:
    return f"{stamp_ns / NANOSECONDS:.3f}"


def scan_beams(scan: BagLaserScan, max_range: float) -> tuple[np.ndarray, np.ndarray, int, int]:
    """The scan's beams as the mapping takes them: (relative, ranges, misses, below_range_min).

    relative: float64 (K,) radians from the laser's heading, ``angle_min + i * angle_increment`` for
              each beam kept; ranges: float64 (K,) metres, +inf for a miss; K = B less the readings
              below ``range_min``, which are left out. misses and below_range_min count the beams.
    """
    r = scan.ranges.astype(np.float64)
    relative = scan.angle_min + scan.angle_increment * np.arange(len(r), dtype=np.float64)
    keep = ~(r < scan.range_min)  # NaN compares false: kept, as a miss below
    miss = ~(r <= min(scan.range_max, max_range))  # above either limit, +inf, NaN
    ranges = np.where(miss, np.inf, r)
    below = len(r) - int(np.count_nonzero(keep))
    return relative[keep], ranges[keep], int(np.count_nonzero(miss & keep)), below


def survey_ros_bag(path: str | os.PathLike[str], config: BagMappingConfig | None = None) -> BagSurvey:
    """One streaming pass over the bag for its poses, its mount and its size.

    Raises BagError (one line: the file, the topic, what was expected) for a missing scan topic or
    one of another type, a scan topic without messages or whose scans change frame, no poses (no
    odometry topic and no tf transforms of the robot's frame, or an empty one), a laser tilted out
    of the map's plane, or no scan within the poses' time span; FileNotFoundError for a missing path.
    """
    config = config if config is not None else BagMappingConfig()
    with RosBag(path) as bag:
        bag.require(config.scan_topic, (LASER_SCAN,), "the laser scans")
        if bag.message_count(config.scan_topic) == 0:
            raise BagError(f"{bag.source}: {config.scan_topic}: no {LASER_SCAN} message: the topic is empty")
        pose_topic, pose_type, frames, track = _read_poses(bag, config)
        static = _read_static_transforms(bag, config.tf_static_topic)
        stamps, laser_frame, beam_counts = _read_scan_stamps(bag, config.scan_topic)
    try:
        mount = laser_mount(static, frames[1], laser_frame, config.tf_static_topic)
    except ValueError as exc:
        raise BagError(f"{path}: {exc}") from None
    inside = track.covers(stamps)
    before = int(np.count_nonzero(stamps < track.first_ns))
    after = len(stamps) - before - int(np.count_nonzero(inside))
    if not np.any(inside):
        raise BagError(f"{path}: no scan on {config.scan_topic} lies within the poses' time span ({pose_topic}, "
                       f"{_seconds(track.first_ns)} to {_seconds(track.last_ns)} s): {before} scans are before it "
                       f"and {after} after it")
    xy = mount.laser_poses(track.at(stamps[inside]))[:, :2]
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    return BagSurvey(Path(path), config.scan_topic, pose_topic, pose_type, frames, laser_frame, mount, track,
                     len(stamps), int(np.count_nonzero(inside)), before, after, (float(lo[0]), float(lo[1])),
                     (float(hi[0]), float(hi[1])), beam_counts)


def _read_poses(bag: RosBag, config: BagMappingConfig) -> tuple[str, str, tuple[str, str], PoseTrack]:
    """(topic, type, (parent, child) frames, track) of the robot's poses, from the odometry topic or tf
    as ``config.poses`` says."""
    use_odometry = config.poses == "odometry" or (
        config.poses == "auto" and bag.topic_type(config.odom_topic) is not None)
    if not use_odometry and config.poses == "auto" and bag.topic_type(config.tf_topic) is None:
        raise BagError(f"{bag.source}: no poses: no topic {config.odom_topic} ({ODOMETRY}) and no topic "
                       f"{config.tf_topic} (tf2_msgs/msg/TFMessage) to read the robot's poses from; "
                       f"{bag.describe_topics()}")
    stamps, values = array("q"), array("d")  # compact while the stream is read: 8 bytes a number
    frames: tuple[str, str] | None = None
    if use_odometry:
        topic = config.odom_topic
        kind = bag.require(topic, (ODOMETRY,), "the robot's poses")
        for t in bag.odometry(topic):
            frames = frames or (t.parent, t.child or config.base_frame)
            stamps.append(t.stamp_ns)
            values.extend((*t.translation[:2], *t.rotation))
        what = f"no {ODOMETRY} message"
    else:
        topic = config.tf_topic
        kind = bag.require(topic, TRANSFORM_TYPES, "the robot's poses")
        children: set[str] = set()
        for t in bag.transforms(topic, "the robot's poses"):
            if t.child != config.base_frame:
                children.add(t.child)
                continue
            if frames is not None and t.parent != frames[0]:
                raise BagError(f"{bag.source}: {topic}: {config.base_frame} has two parents, {frames[0]} and "
                               f"{t.parent}: expected one stream of the robot's poses")
            frames = frames or (t.parent, t.child)
            stamps.append(t.stamp_ns)
            values.extend((*t.translation[:2], *t.rotation))
        seen = ", ".join(sorted(children)) or "none"
        what = f"no transform to {config.base_frame} (its child_frame_id; the child frames it has: {seen})"
    if frames is None:
        raise BagError(f"{bag.source}: no poses: {topic} holds {what}")
    numbers = np.frombuffer(values, dtype=np.float64).reshape(-1, 6)  # x, y, qx, qy, qz, qw
    poses = np.column_stack([numbers[:, :2], quaternion_yaw(numbers[:, 2:])])
    try:
        track = PoseTrack.from_samples(np.frombuffer(stamps, dtype=np.int64), poses)
    except ValueError as exc:
        raise BagError(f"{bag.source}: {topic}: {exc}") from None
    return topic, kind, frames, track


def _read_static_transforms(bag: RosBag, topic: str) -> dict[str, StaticTransform]:
    """child frame -> (parent, translation, rotation) of every static transform (the last one given
    for a child); none when the bag has no such topic."""
    static: dict[str, StaticTransform] = {}
    if bag.topic_type(topic) is None:
        return static
    for t in bag.transforms(topic, "the static transforms"):
        static[t.child] = (t.parent, t.translation, t.rotation)
    return static


def _read_scan_stamps(bag: RosBag, topic: str) -> tuple[np.ndarray, str, tuple[int, ...]]:
    """int64 (N,) stamps of the topic's scans, their one frame, their distinct beam counts."""
    stamps = array("q")
    frame: str | None = None
    counts: dict[int, None] = {}
    for scan in bag.laser_scans(topic):
        if frame is None:
            frame = scan.frame_id
        elif scan.frame_id != frame:
            raise BagError(f"{bag.source}: {topic}: message {scan.index} is in frame {scan.frame_id!r}, the ones "
                           f"before it in {frame!r}: expected one laser frame per topic")
        stamps.append(scan.stamp_ns)
        counts.setdefault(scan.beam_count)
    if frame is None:
        raise BagError(f"{bag.source}: {topic}: no {LASER_SCAN} message: the topic is empty")
    return np.frombuffer(stamps, dtype=np.int64), frame, tuple(counts)


@dataclass
class _PendingScans:
    """Scans waiting for their batch: stamps, beam angles in the laser's frame and ranges, one beam count."""

    stamps: list[int] = field(default_factory=list)
    relative: list[np.ndarray] = field(default_factory=list)
    ranges: list[np.ndarray] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.stamps)

    @property
    def width(self) -> int:
        return len(self.ranges[0])


def bag_scans(path: str | os.PathLike[str], survey: BagSurvey, max_range: float, batch_size: int = 256,
              report: BagReport | None = None) -> Iterator[ScanBatch]:
    """The bag's scans within the poses' span, in the bag's order, as ScanBatch es of at most
    ``batch_size`` scans of one beam count (see the module's docstring for the beams).

    Each batch: origins (S, 2) metres (the laser's positions); angles_deg (S, B), degrees
    counter-clockwise from +x; ranges (S, B) metres, +inf for a miss; poses (S, 3): the laser's x, y
    (metres) and heading (radians). ``report`` is filled in as the bag is read.
    """
    if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
        raise ValueError(f"bag_scans: batch_size must be an integer >= 1, got {batch_size!r}")
    if not (isinstance(max_range, (int, float)) and math.isfinite(max_range) and max_range > 0):
        raise ValueError(f"bag_scans: max_range must be a finite number > 0, got {max_range!r}")
    report = report if report is not None else BagReport()
    track, mount = survey.track, survey.mount
    pending = _PendingScans()
    first = 0
    with RosBag(path) as bag:
        for scan in bag.laser_scans(survey.scan_topic):
            report.scans_read += 1
            if scan.stamp_ns < track.first_ns:
                report.skipped_before += 1
                continue
            if scan.stamp_ns > track.last_ns:
                report.skipped_after += 1
                continue
            relative, ranges, misses, below = scan_beams(scan, max_range)
            report.beams += scan.beam_count
            report.misses += misses
            report.below_range_min += below
            if len(pending) and len(ranges) != pending.width:
                yield _batch(first, pending, track, mount)
                first += len(pending)
                pending = _PendingScans()
            pending.stamps.append(scan.stamp_ns)
            pending.relative.append(relative)
            pending.ranges.append(ranges)
            report.scans_mapped += 1
            if len(pending) == batch_size:  # sent now, not when the next scan arrives
                yield _batch(first, pending, track, mount)
                first += len(pending)
                pending = _PendingScans()
    if len(pending):
        yield _batch(first, pending, track, mount)


def _batch(first: int, pending: _PendingScans, track: PoseTrack, mount: LaserMount) -> ScanBatch:
    """The pending scans as one ScanBatch, posed at their stamps."""
    laser = mount.laser_poses(track.at(np.array(pending.stamps, dtype=np.int64)))
    angles_deg = np.degrees(mount.beam_angles(laser[:, 2], np.stack(pending.relative)))
    return ScanBatch(first, laser[:, :2].copy(), angles_deg, np.stack(pending.ranges), laser)


__all__ = ["BagReport", "BagSurvey", "bag_scans", "scan_beams", "survey_ros_bag"]
