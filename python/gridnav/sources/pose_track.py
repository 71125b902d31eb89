"""A robot's poses over time, and its pose at any instant between the first and the last.

A stream of stamped poses (odometry, tf) gives the robot's pose only at its own stamps; a scan taken
between two of them gets the pose interpolated at its stamp: linear in x and y, and along the shorter
arc in yaw (from 179 to -179 degrees through 180, not through 0). Nothing is extrapolated: an instant
before the first pose or after the last has no pose, and the caller decides what to do with it.

Stamps are integer nanoseconds, so that two stamps a nanosecond apart stay apart at any epoch (a
float64 of seconds since 1970 resolves only about 0.2 microseconds). At a pose's own stamp the pose
is returned unchanged, bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def quaternion_yaw(rotations: np.ndarray) -> np.ndarray:
    """float64 (N,): the yaw (radians counter-clockwise about z, in [-pi, pi]) of unit quaternions
    float64 (N, 4) given as x, y, z, w: the heading of the rotated x axis."""
    x, y, z, w = np.asarray(rotations, dtype=np.float64).reshape(-1, 4).T
    return np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


@dataclass(frozen=True)
class PoseTrack:
    """Poses at strictly increasing stamps.

    stamps_ns: int64 (N,), nanoseconds, strictly increasing, N >= 1.
    poses:     float64 (N, 3): x, y (metres), yaw (radians counter-clockwise).
    """

    stamps_ns: np.ndarray
    poses: np.ndarray

    @classmethod
    def from_samples(cls, stamps_ns: np.ndarray, poses: np.ndarray) -> PoseTrack:
        """A track from samples in any order: sorted by stamp; of samples sharing a stamp the last
        given is kept (a later message corrects an earlier one). Raises ValueError for no sample, a
        non-finite pose or mismatched shapes."""
        stamps = np.asarray(stamps_ns, dtype=np.int64).reshape(-1)
        values = np.asarray(poses, dtype=np.float64)
        if values.shape != (len(stamps), 3):
            raise ValueError(f"PoseTrack: poses must be ({len(stamps)}, 3) for {len(stamps)} stamps, got "
                             f"{values.shape}")
        if len(stamps) == 0:
            raise ValueError("PoseTrack: there are no poses")
        if not np.all(np.isfinite(values)):
            k = int(np.flatnonzero(~np.all(np.isfinite(values), axis=1))[0])
            raise ValueError(f"PoseTrack: pose {k} is not finite: {values[k].tolist()}")
        order = np.argsort(stamps, kind="stable")
        stamps, values = stamps[order], values[order]
        last_of_its_stamp = np.append(stamps[1:] != stamps[:-1], True)
        return cls(stamps[last_of_its_stamp], values[last_of_its_stamp])

    def __len__(self) -> int:
        return len(self.stamps_ns)

    @property
    def first_ns(self) -> int:
        return int(self.stamps_ns[0])

    @property
    def last_ns(self) -> int:
        return int(self.stamps_ns[-1])

    def covers(self, stamps_ns: np.ndarray) -> np.ndarray:
        """bool (M,): which stamps lie within [first, last], where a pose can be interpolated."""
        t = np.asarray(stamps_ns, dtype=np.int64)
        return (t >= self.stamps_ns[0]) & (t <= self.stamps_ns[-1])

    def at(self, stamps_ns: np.ndarray) -> np.ndarray:
        """float64 (M, 3): x, y, yaw at each stamp (int64 (M,) nanoseconds), interpolated between
        the poses either side. Raises ValueError for a stamp outside [first, last]."""
        t = np.asarray(stamps_ns, dtype=np.int64).reshape(-1)
        outside = ~self.covers(t)
        if np.any(outside):
            k = int(np.flatnonzero(outside)[0])
            raise ValueError(f"PoseTrack.at: stamp {t[k]} ns lies outside the poses' span [{self.first_ns}, "
                             f"{self.last_ns}] ns")
        if len(self) == 1:
            return np.repeat(self.poses, len(t), axis=0)
        # the pose at or before each stamp; the last pose's stamp falls in the last interval, at f = 1
        i = np.minimum(np.searchsorted(self.stamps_ns, t, side="right") - 1, len(self) - 2)
        t0, t1 = self.stamps_ns[i], self.stamps_ns[i + 1]
        f = ((t - t0) / (t1 - t0))[:, None]  # integer differences, then one division: exact 0 and 1
        a, b = self.poses[i], self.poses[i + 1]
        xy = (1.0 - f) * a[:, :2] + f * b[:, :2]  # exactly a at f = 0 and b at f = 1
        turn = np.remainder(b[:, 2] - a[:, 2] + math.pi, 2.0 * math.pi) - math.pi  # the shorter arc
        yaw = np.where(f[:, 0] == 1.0, b[:, 2], a[:, 2] + f[:, 0] * turn)
        return np.column_stack([xy, yaw])


__all__ = ["PoseTrack", "quaternion_yaw"]
