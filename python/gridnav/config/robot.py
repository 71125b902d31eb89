"""A robot with a heading: its footprint and how it moves, as ``gridnav.Robot``, the ``[robot]`` table
of a scenario file and the CLI's ``--robot`` options describe it. Without one, gridnav plans for a
point (``--robot-radius`` inflates the obstacles for a round robot).

The footprint is given in the robot's frame, x forward and y to the left, around its reference point
(the point the poses place: for a car, usually the middle of its rear axle):

- ``[r]``: a circle of radius r about the reference point;
- ``[length, width]``: a rectangle along x, the reference point on its long axis ``reference_offset``
  from its rear edge (default: the middle);
- ``[[x, y], ...]``: any convex polygon, in either orientation.

The motion model: ``dubins`` (forward only, turning radius at least ``turning_radius``),
``reeds-shepp`` (forward and reverse; a reverse metre costs ``reverse_cost``, each change of direction
``gear_change_cost``) or ``point-turn`` (a differential drive: straight pieces and turns in place, a
radian of turn costing ``rotation_cost``). Lengths are in world units (cells on the canonical map,
metres on a metric map).
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, model_validator

from gridnav.config.planner_settings import StrictModel

MotionName = Literal["dubins", "reeds-shepp", "point-turn"]
MOTIONS: tuple[str, ...] = ("dubins", "reeds-shepp", "point-turn")

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]


class Robot(StrictModel):
    """A robot with a heading (see the module's docstring). ``check_tolerance`` bounds how far beyond
    the footprint's true sweep the certified check of an arc may look (world units, > 0; default a
    twentieth of a cell of the map planned on)."""

    footprint: list[float] | list[list[float]]
    reference_offset: NonNegative | None = None
    motion: MotionName = "reeds-shepp"
    turning_radius: Positive | None = None
    reverse_cost: Annotated[float, Field(ge=1)] = 1.0
    gear_change_cost: NonNegative = 0.0
    rotation_cost: NonNegative = 0.0
    check_tolerance: Positive | None = None

    @model_validator(mode="after")
    def _consistent(self) -> "Robot":
        shape = self.shape
        if shape == "polygon":
            if len(self.footprint) < 3 or any(len(v) != 2 for v in self.footprint):
                raise ValueError("footprint: a polygon needs at least 3 vertices [x, y]")
            if not all(math.isfinite(c) for v in self.footprint for c in v):
                raise ValueError("footprint: a polygon's vertices must be finite numbers")
        elif not all(math.isfinite(c) and c > 0 for c in self.footprint):
            raise ValueError(f"footprint: a radius or a length and a width must be finite and > 0, got {self.footprint}")
        if self.reference_offset is not None:
            if shape != "rectangle":
                raise ValueError("reference_offset applies to a rectangle footprint [length, width] only")
            if self.reference_offset > self.footprint[0]:
                raise ValueError(f"reference_offset {self.reference_offset:g} lies beyond the rectangle's length "
                                 f"{self.footprint[0]:g}: the reference point must lie on the robot")
        if self.motion in ("dubins", "reeds-shepp") and self.turning_radius is None:
            raise ValueError(f"turning_radius is needed for motion {self.motion!r}")
        if self.motion == "point-turn" and self.turning_radius is not None:
            raise ValueError("turning_radius does not apply to motion 'point-turn' (it turns in place)")
        if self.motion != "reeds-shepp" and (self.reverse_cost != 1.0 or self.gear_change_cost != 0.0):
            raise ValueError(f"reverse_cost and gear_change_cost apply to motion 'reeds-shepp' only, not {self.motion!r}")
        if self.motion != "point-turn" and self.rotation_cost != 0.0:
            raise ValueError(f"rotation_cost applies to motion 'point-turn' only, not {self.motion!r}")
        return self

    @property
    def kind(self) -> str:
        """"car" (an arc-driving model) or "diff-drive" (point-turn), as the CLI's ``--robot`` names them."""
        return "diff-drive" if self.motion == "point-turn" else "car"

    @property
    def shape(self) -> str:
        """"circle", "rectangle" or "polygon", from the footprint's form."""
        if self.footprint and isinstance(self.footprint[0], list):
            return "polygon"
        if len(self.footprint) == 1:
            return "circle"
        if len(self.footprint) == 2:
            return "rectangle"
        raise ValueError(f"footprint: [r], [length, width] or a polygon [[x, y], ...], got {self.footprint}")


__all__ = ["MOTIONS", "MotionName", "Robot"]
