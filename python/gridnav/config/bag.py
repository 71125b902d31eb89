"""The schema of mapping a ROS bag (``gridnav bag``, ``gridnav.map_ros_bag``): which topics hold the
scans and the robot's poses, the grid's resolution and margin, the update rule and the sensor model.

Distances are metres, angles radians counter-clockwise (REP 103: x forward, y left, z up). Times are
each message's ``header.stamp``, the time the measurement was taken, not the time it was recorded.

Where the poses come from
-------------------------
``poses = "auto"`` (the default) reads ``nav_msgs/Odometry`` on ``odom_topic`` when the bag has that
topic, otherwise ``tf_topic`` (``/tf``): the ``geometry_msgs/TransformStamped`` whose
``child_frame_id`` is ``base_frame``, whatever its parent (``odom`` or ``map``). ``"odometry"`` and
``"tf"`` ask for one of the two and fail when it is missing. A scan's pose is interpolated at its
stamp (linear in x and y, the shorter arc in yaw); a scan before the first pose or after the last is
skipped and counted. The laser's mounting on the robot is the chain of ``tf_static_topic``
transforms from the robot's frame (the odometry's ``child_frame_id``, or ``base_frame``) to the
scan's ``header.frame_id``; a bag without one maps the scans from the robot's own pose, and says so.

Which readings are misses
-------------------------
A reading above the message's ``range_max`` or above ``max_range``, ``+inf`` or NaN is a miss: the
beam frees the cells up to ``max_range`` and marks none occupied (REP 117 keeps NaN for an
erroneous reading, but drivers older than it write NaN for "no return"). A reading below the
message's ``range_min`` (``-inf`` too, REP 117's "too close") carries no information and its beam is
left out: such a reading is usually the robot's own body, dust on the window or an object nearer
than the laser can measure, and taking it as a miss would free the cells right in front of the
laser, which may be occupied. A reading of exactly ``range_min`` or ``range_max`` is a hit; a
driver that writes ``range_max`` itself for "no return" (some simulators do) wants ``max_range`` set
just below its ``range_max``, which makes those readings misses. The sensor model is OctoMap's, as
for CARMEN logs (``gridnav.config.carmen``).
"""

from __future__ import annotations

from typing import Literal, get_args

from pydantic import Field

from gridnav.config.carmen import LaserMappingConfig

PoseSourceName = Literal["auto", "odometry", "tf"]
POSE_SOURCES: tuple[str, ...] = get_args(PoseSourceName)

# Fields with a command-line option of the same name (``--scan-topic``); the sensor model has none.
BAG_OPTIONS = ("scan_topic", "odom_topic", "tf_topic", "tf_static_topic", "poses", "base_frame", "resolution",
               "max_range", "mode", "margin", "batch_size")


class BagMappingConfig(LaserMappingConfig):
    """How a ROS bag is mapped; see the module's docstring for the poses, misses and skipped beams."""

    scan_topic: str = Field("/scan", min_length=1, description="the sensor_msgs/LaserScan topic")
    odom_topic: str = Field("/odom", min_length=1, description="the nav_msgs/Odometry topic of the robot's poses")
    tf_topic: str = Field(
        "/tf", min_length=1, description="the tf2_msgs/TFMessage topic read for the poses when there is no odometry")
    tf_static_topic: str = Field(
        "/tf_static", min_length=1, description="the static transforms: the laser's mounting on the robot")
    poses: PoseSourceName = Field(
        "auto", description="auto: the odometry topic when the bag has it, else tf; odometry or tf: only that one")
    base_frame: str = Field(
        "base_link", min_length=1,
        description="the robot's frame: the child_frame_id of the poses read from tf (and of odometry that leaves "
                    "its child_frame_id empty)")


__all__ = ["BAG_OPTIONS", "BagMappingConfig", "POSE_SOURCES", "PoseSourceName"]
