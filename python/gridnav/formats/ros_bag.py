"""ROS bags: a streaming reader of the laser scans and the transforms gridnav maps from.

Both formats are read with rosbags' ``AnyReader`` (pure Python; no ROS install): a ROS 1 bag (a
``.bag`` file) and a ROS 2 bag (a folder with its ``metadata.yaml`` and its sqlite3 ``.db3`` or
``.mcap`` files; the path of one of those files stands for its folder). The message types come from
the bag's own definitions (every ROS 1 bag and recent ROS 2 bags carry them), else from ROS 2
Humble's, which older ROS 2 bags need and whose LaserScan, Odometry and TFMessage are those of every
ROS 2 release.

What is read, one message at a time and in the bag's order (a bag of any length costs one message
of memory here):

``sensor_msgs/LaserScan``
    as a ``BagLaserScan``: the stamp, the frame, the angles and the range limits as the message
    holds them (float32 values widened to float64), the ranges as float32.
``nav_msgs/Odometry``
    as a ``StampedTransform`` from ``header.frame_id`` (``odom``) to ``child_frame_id``
    (``base_link``): the pose, without its covariance and twist.
``tf2_msgs/TFMessage`` (and ROS 1's older ``tf/tfMessage``; or a topic of bare
``geometry_msgs/TransformStamped``)
    as one ``StampedTransform`` per transform.

What the values mean (which readings are misses, how poses are interpolated) is the sources'
business. Every problem is one ``BagError`` line naming the file, the topic and what was expected: a
missing topic (with the topics the bag has), a topic of another type, a message that cannot be
decoded. A path that does not exist is ``FileNotFoundError``.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType

import numpy as np

LASER_SCAN = "sensor_msgs/msg/LaserScan"
ODOMETRY = "nav_msgs/msg/Odometry"
TRANSFORM_STAMPED = "geometry_msgs/msg/TransformStamped"
# The types of a tf topic: tf2's message, ROS 1's message of the older tf package (the same fields), and
# a topic of single transforms.
TF_MESSAGES = ("tf2_msgs/msg/TFMessage", "tf/msg/tfMessage")
TRANSFORM_TYPES = (*TF_MESSAGES, TRANSFORM_STAMPED)
# The parts of a ROS 2 bag that may be named instead of its folder.
ROS2_STORAGE_SUFFIXES = (".db3", ".mcap")
NANOSECONDS = 1_000_000_000


class BagError(ValueError):
    """A bag, a topic or a message that cannot be read as expected; the message is one line."""


@dataclass(frozen=True)
class BagLaserScan:
    """One ``sensor_msgs/LaserScan`` message.

    index:           0-based position among the topic's messages, in the bag's order.
    stamp_ns:        ``header.stamp`` in nanoseconds: the time of the first beam.
    frame_id:        the laser's frame.
    angle_min:       radians from the laser's x axis to beam 0, counter-clockwise about its z axis.
    angle_increment: radians from one beam to the next.
    range_min, range_max: metres; the laser's limits, as the message states them.
    ranges:          float32 (B,) metres as in the message, including inf and NaN.
    """

    index: int
    stamp_ns: int
    frame_id: str
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    ranges: np.ndarray

    @property
    def beam_count(self) -> int:
        return len(self.ranges)


@dataclass(frozen=True)
class StampedTransform:
    """The pose of frame ``child`` in frame ``parent`` at ``stamp_ns`` (nanoseconds).

    translation: (x, y, z) metres; rotation: the unit quaternion (x, y, z, w).
    """

    stamp_ns: int
    parent: str
    child: str
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]


def ros_bag_path(path: str | os.PathLike[str]) -> Path:
    """The path AnyReader opens: a ``.bag`` file, a ROS 2 bag folder, or the folder of a ``.db3`` /
    ``.mcap`` file given in its place. Raises FileNotFoundError when the path does not exist and
    BagError when it is neither kind of bag."""
    source = Path(path)
    if not source.exists():
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), str(source))
    if source.is_dir():
        if not (source / "metadata.yaml").is_file():
            raise BagError(f"{source}: a ROS 2 bag folder holds a metadata.yaml, this one does not")
        return source
    if source.suffix == ".bag":
        return source
    if source.suffix in ROS2_STORAGE_SUFFIXES:
        if not (source.parent / "metadata.yaml").is_file():
            raise BagError(f"{source}: a ROS 2 {source.suffix} file is read with the metadata.yaml of its folder, "
                           f"and {source.parent} has none")
        return source.parent
    raise BagError(f"{source}: expected a ROS 1 bag (a .bag file) or a ROS 2 bag (a folder with metadata.yaml, "
                   f"or one of its .db3 or .mcap files)")


class RosBag:
    """An open bag: its topics, and the messages of one topic at a time. Use it in a ``with``.

    source: the path as given (named in every message).
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        # rosbags is imported here, when a bag is opened, so that ``import gridnav`` and the commands
        # that read no bag do not pay its import (about 0.1 s)
        from rosbags.highlevel import AnyReader, AnyReaderError
        from rosbags.rosbag1 import ReaderError as Ros1ReaderError
        from rosbags.rosbag2 import ReaderError as Ros2ReaderError
        from rosbags.typesys import Stores, get_typestore

        # what rosbags raises for a bag it cannot read: AnyReader wraps the format readers' errors
        # when it opens a bag, not while it reads one
        self._read_errors = (AnyReaderError, Ros1ReaderError, Ros2ReaderError)
        self._decode_error = AnyReaderError
        self.source = Path(path)
        bag = ros_bag_path(path)
        try:
            self._reader = AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
        except self._read_errors as exc:
            raise BagError(f"{self.source}: cannot be read as a ROS bag: {_reason(exc)}") from None
        self._open = False

    def __enter__(self) -> RosBag:
        try:
            self._reader.open()
        except self._read_errors as exc:
            raise BagError(f"{self.source}: cannot be read as a ROS bag: {_reason(exc)}") from None
        self._open = True
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 traceback: TracebackType | None) -> None:
        if self._open:
            self._open = False
            self._reader.close()

    @property
    def topics(self) -> dict[str, str]:
        """Topic -> message type ("several types" when connections disagree), in name order."""
        return {name: info.msgtype or "several types" for name, info in self._reader.topics.items()}

    def topic_type(self, topic: str) -> str | None:
        """The topic's message type, or None when the bag has no such topic."""
        return self.topics.get(topic)

    def message_count(self, topic: str) -> int:
        """How many messages the topic holds (0 for a topic the bag does not have)."""
        return sum(c.msgcount for c in self._connections(topic))

    def require(self, topic: str, expected: tuple[str, ...], role: str) -> str:
        """The topic's type when it is one of ``expected``; BagError naming the file, the topic, the
        expected types and ``role`` (what the topic is for) otherwise."""
        wanted = " or ".join(expected)
        found = self.topic_type(topic)
        if found is None:
            raise BagError(f"{self.source}: no topic {topic} ({wanted}, {role}); {self.describe_topics()}")
        if found not in expected:
            raise BagError(f"{self.source}: {topic} is {found}, expected {wanted} ({role})")
        return found

    def describe_topics(self) -> str:
        """'the bag has /odom (nav_msgs/msg/Odometry), /tf (...)' or 'the bag has no topics'."""
        topics = self.topics
        if not topics:
            return "the bag has no topics"
        return "the bag has " + ", ".join(f"{name} ({kind})" for name, kind in topics.items())

    def laser_scans(self, topic: str) -> Iterator[BagLaserScan]:
        """The topic's LaserScan messages in the bag's order. Raises BagError for a message whose
        angles are not finite (no beam could be placed)."""
        self.require(topic, (LASER_SCAN,), "the laser scans")
        for index, msg in enumerate(self._messages(topic)):
            angle_min, increment = float(msg.angle_min), float(msg.angle_increment)
            if not (np.isfinite(angle_min) and np.isfinite(increment)):
                raise BagError(f"{self.source}: {topic}: message {index}: angle_min and angle_increment must be "
                               f"finite, got {angle_min!r} and {increment!r}")
            yield BagLaserScan(index, _stamp_ns(msg.header.stamp), msg.header.frame_id, angle_min, increment,
                               float(msg.range_min), float(msg.range_max), np.asarray(msg.ranges, dtype=np.float32))

    def odometry(self, topic: str) -> Iterator[StampedTransform]:
        """The topic's Odometry poses (frame_id -> child_frame_id) in the bag's order."""
        self.require(topic, (ODOMETRY,), "the robot's poses")
        for msg in self._messages(topic):
            p, q = msg.pose.pose.position, msg.pose.pose.orientation
            yield StampedTransform(_stamp_ns(msg.header.stamp), msg.header.frame_id, msg.child_frame_id,
                                   (float(p.x), float(p.y), float(p.z)),
                                   (float(q.x), float(q.y), float(q.z), float(q.w)))

    def transforms(self, topic: str, role: str) -> Iterator[StampedTransform]:
        """Every transform on a tf topic (TFMessage, tfMessage or TransformStamped) in the bag's
        order; ``role`` says what the topic is for, in the message of a wrong type."""
        kind = self.require(topic, TRANSFORM_TYPES, role)
        for msg in self._messages(topic):
            for t in (msg,) if kind == TRANSFORM_STAMPED else msg.transforms:
                v, q = t.transform.translation, t.transform.rotation
                yield StampedTransform(_stamp_ns(t.header.stamp), t.header.frame_id, t.child_frame_id,
                                       (float(v.x), float(v.y), float(v.z)),
                                       (float(q.x), float(q.y), float(q.z), float(q.w)))

    def _connections(self, topic: str) -> list:
        return [c for c in self._reader.connections if c.topic == topic]

    def _messages(self, topic: str) -> Iterator:
        """The topic's messages, decoded one at a time."""
        index = 0
        try:
            for connection, _, raw in self._reader.messages(connections=self._connections(topic)):
                try:
                    message = self._reader.deserialize(raw, connection.msgtype)
                except self._decode_error as exc:
                    raise BagError(f"{self.source}: {topic}: message {index} cannot be decoded as "
                                   f"{connection.msgtype}: {_reason(exc)}") from None
                yield message
                index += 1
        except self._read_errors as exc:  # a damaged chunk or index, found while reading
            raise BagError(f"{self.source}: {topic}: after message {index}: the bag is damaged: "
                           f"{_reason(exc)}") from None


def _stamp_ns(stamp) -> int:
    """A builtin_interfaces/Time (ROS 1's time has the same two fields here) in nanoseconds."""
    return int(stamp.sec) * NANOSECONDS + int(stamp.nanosec)


def _reason(exc: Exception) -> str:
    """rosbags' message on one line."""
    return " ".join(" ".join(str(a) for a in exc.args).split()) or type(exc).__name__


__all__ = ["BagError", "BagLaserScan", "LASER_SCAN", "ODOMETRY", "RosBag", "StampedTransform", "TF_MESSAGES",
           "TRANSFORM_STAMPED", "TRANSFORM_TYPES", "ros_bag_path"]
