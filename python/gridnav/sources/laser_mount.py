"""Where a laser sits on the robot: its planar offset from the robot's frame, from static transforms.

A ROS robot states its laser's mounting as static transforms (``/tf_static``): a chain from the
robot's frame (``base_link``) through any intermediate frames to the laser's (the scans'
``header.frame_id``). Composed, the chain is a 3-D rigid transform; a 2-D map needs its planar part:
the laser's (x, y) in the robot's frame and the heading of its x axis. A laser mounted upside down
(its z axis pointing down, as on robots that hang it under a plate) sweeps clockwise as seen from
above, so its beam angles are mirrored. A laser tilted further than ``MAX_TILT_DEG`` from level or
inverted would sweep a cone, not the plane of the map, and is refused.

Without a chain (no static transforms, or none reaching the laser's frame) the mount is the
identity: the scans are taken from the robot's own pose, and ``LaserMount.description`` says so.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

# How far the laser's z axis may lean from the robot's (or from its opposite, for an inverted laser):
# a scanning plane tilted by t meets the floor at h / tan(t) from a laser h above it, 2.3 m for a laser
# 20 cm up at 5 degrees, and its ranges shrink by cos(t) < 0.4 % in the plane; beyond that the map
# would hold the floor.
MAX_TILT_DEG = 5.0


@dataclass(frozen=True)
class LaserMount:
    """The laser's planar pose in the robot's frame.

    x, y:        metres in the robot's frame.
    yaw:         radians from the robot's x axis to the laser's, counter-clockwise.
    mirrored:    True for a laser upside down: its angles run clockwise in the robot's frame.
    description: one line for reports: the frames and the offset, or why it is the identity.
    """

    x: float
    y: float
    yaw: float
    mirrored: bool
    description: str

    @classmethod
    def identity(cls, description: str) -> LaserMount:
        return cls(0.0, 0.0, 0.0, False, description)

    @property
    def is_identity(self) -> bool:
        return self.x == 0.0 and self.y == 0.0 and self.yaw == 0.0 and not self.mirrored

    def laser_poses(self, robot_poses: np.ndarray) -> np.ndarray:
        """float64 (S, 3): the laser's x, y, heading in the map from the robot's float64 (S, 3)
        x, y, yaw. The identity returns the robot's poses unchanged, bit for bit."""
        robot = np.asarray(robot_poses, dtype=np.float64).reshape(-1, 3)
        if self.is_identity:
            return robot.copy()
        c, s = np.cos(robot[:, 2]), np.sin(robot[:, 2])
        x = robot[:, 0] + c * self.x - s * self.y
        y = robot[:, 1] + s * self.x + c * self.y
        return np.column_stack([x, y, robot[:, 2] + self.yaw])

    def beam_angles(self, laser_headings: np.ndarray, relative: np.ndarray) -> np.ndarray:
        """float64 (S, B): each beam's angle in the map, radians counter-clockwise, from the laser's
        headings (S,) and the beams' angles in the laser's frame (S, B)."""
        heading = np.asarray(laser_headings, dtype=np.float64)[:, None]
        return heading - relative if self.mirrored else heading + relative


def rotation_matrix(quaternion: tuple[float, float, float, float]) -> np.ndarray:
    """float64 (3, 3) of a quaternion (x, y, z, w), normalised first (tf's quaternions are unit
    only to their float precision). Raises ValueError for a zero or non-finite one."""
    q = np.asarray(quaternion, dtype=np.float64)
    norm = float(np.linalg.norm(q))
    if not (math.isfinite(norm) and norm > 0.0):
        raise ValueError(f"the rotation {tuple(q.tolist())} is not a quaternion")
    x, y, z, w = q / norm
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


# A static transform: parent frame, translation (x, y, z) metres, rotation (x, y, z, w).
StaticTransform = tuple[str, tuple[float, float, float], tuple[float, float, float, float]]


def laser_mount(static: Mapping[str, StaticTransform], robot_frame: str, laser_frame: str,
                source: str = "/tf_static") -> LaserMount:
    """The laser's mount from static transforms keyed by child frame (each child has one parent in
    tf): the chain from ``laser_frame`` up to ``robot_frame``, composed. ``source`` names where the
    transforms came from, in the description and in errors.

    Raises ValueError for a laser tilted more than MAX_TILT_DEG from level (or from upside down),
    a cycle in the transforms, or a rotation that is not a quaternion.
    """
    if laser_frame == robot_frame:
        return LaserMount.identity(f"identity (the scans are in {robot_frame}, the robot's frame)")
    rotation, translation = np.eye(3), np.zeros(3)  # the laser in the frame reached so far
    frame, chain = laser_frame, [laser_frame]
    while frame != robot_frame:
        if frame not in static:
            return LaserMount.identity(f"identity (no {source} transforms from {robot_frame} to {laser_frame}: the "
                                       f"laser is taken to sit at {robot_frame}'s pose)")
        parent, t, q = static[frame]
        if parent in chain:
            raise ValueError(f"{source}: the transforms from {laser_frame} loop back to {parent}")
        try:
            r = rotation_matrix(q)
        except ValueError as exc:
            raise ValueError(f"{source}: {parent} -> {frame}: {exc}") from None
        rotation, translation = r @ rotation, r @ translation + np.asarray(t, dtype=np.float64)
        frame = parent
        chain.append(frame)
    up = float(rotation[2, 2])  # the laser's z axis against the robot's
    tilt = math.degrees(math.acos(min(1.0, abs(up))))
    path = " -> ".join(reversed(chain))
    if tilt > MAX_TILT_DEG:
        raise ValueError(f"{source}: the laser {laser_frame} is tilted {tilt:.1f} degrees from {robot_frame}'s plane "
                         f"({path}); a 2-D map needs it level or upside down within {MAX_TILT_DEG:g} degrees")
    yaw = math.atan2(float(rotation[1, 0]), float(rotation[0, 0]))
    mirrored = up < 0.0
    x, y = float(translation[0]), float(translation[1])
    text = (f"{path} ({source}): x {x:.3f} m, y {y:.3f} m, yaw {math.degrees(yaw):.1f} degrees"
            f"{', upside down' if mirrored else ''}")
    return LaserMount(x, y, yaw, mirrored, text)


__all__ = ["LaserMount", "MAX_TILT_DEG", "StaticTransform", "laser_mount", "rotation_matrix"]
