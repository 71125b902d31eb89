"""Where a map's grid lies in the map's world frame: a map_server YAML's origin (x, y, yaw), the pose
of the grid's lower-left corner. gridnav maps and plans in the grid's own frame, whose axes are the
grid's rows and columns; a point given in the world frame is carried into it and back through this
pose. With yaw 0 the two frames are one."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class GridPose:
    """The grid's corner (the corner of cell (0, 0)) at (x, y) in the world frame, the grid's x axis
    turned ``yaw`` radians counter-clockwise from the world's. The grid's frame keeps the corner's
    coordinates: a point at ``g`` in the grid's frame lies at ``o + R(yaw) (g - o)`` in the world
    frame, ``o = (x, y)``, as map_server places its image."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    def __post_init__(self) -> None:
        for name in ("x", "y", "yaw"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"GridPose: {name} must be a finite number, got {value!r}")

    @property
    def turned(self) -> bool:
        """Whether the grid's axes differ from the world's (a nonzero yaw)."""
        return self.yaw != 0.0

    def to_grid(self, points) -> np.ndarray:
        """World-frame points ((2,) or (N, 2)) in the grid's frame, float64; the same values with
        yaw 0, bit for bit."""
        return self._turned(points, -self.yaw)

    def to_world(self, points) -> np.ndarray:
        """Grid-frame points ((2,) or (N, 2)) in the world frame, float64; the same values with yaw
        0, bit for bit."""
        return self._turned(points, self.yaw)

    def _turned(self, points, angle: float) -> np.ndarray:
        p = np.array(points, dtype=np.float64)
        if angle == 0.0 or p.size == 0:  # no arithmetic at all, so that an unturned map's points stay exact
            return p
        c, s = math.cos(angle), math.sin(angle)
        d = p - (self.x, self.y)
        return np.stack([self.x + c * d[..., 0] - s * d[..., 1], self.y + s * d[..., 0] + c * d[..., 1]], axis=-1)


__all__ = ["GridPose"]
