"""The schema of a scenario: the world, the sensor, the sensor model, the robot poses and the
planning query. Pure data: building the core's objects from it is the sources' job.

A scenario uses the assignment's conventions: positions in world coordinates (for the canonical
grid, the assignment's cell indices) and headings in compass degrees (0 = toward smaller y,
clockwise).
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import AfterValidator, Field, PrivateAttr, model_validator

from gridnav.config.choices import InsertModeName, PlanOn, UnknownPolicy
from gridnav.config.planner_settings import PlannerSettings, StrictModel
from gridnav.config.robot import Robot

# TOML has lists, not tuples: a fixed-length list of strict numbers.
Point = Annotated[tuple[float, float], Field(strict=False, description="[x, y]")]
PoseValues = Annotated[tuple[float, float, float], Field(strict=False, description="[x, y, heading]")]


def _point_or_pose(value: tuple[float, ...]) -> tuple[float, ...]:
    if len(value) not in (2, 3):
        raise ValueError(f"must be [x, y] or, with a [robot], a pose [x, y, heading], got {list(value)}")
    return value


# A point, or with a [robot] a pose: two or three numbers (the scenario checks which).
PointOrPose = Annotated[tuple[float, ...], Field(strict=False), AfterValidator(_point_or_pose)]

# Dense grids beyond this many cells per side are refused by the schema (the core checks memory).
MAX_SIDE_CELLS = 2**31 - 1


class Rectangle(StrictModel):
    """Occupies every cell whose centre lies in the closed box [x_min, x_max] x [y_min, y_max]."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    @model_validator(mode="after")
    def _ordered(self) -> "Rectangle":
        if self.x_min > self.x_max or self.y_min > self.y_max:
            raise ValueError(f"needs x_min <= x_max and y_min <= y_max, got [{self.x_min:g}, {self.x_max:g}] x "
                             f"[{self.y_min:g}, {self.y_max:g}]")
        return self


class WorldConfig(StrictModel):
    """A grid of width x height cells of side ``resolution``; ``origin`` is the corner of cell (0, 0)."""

    width: int = Field(ge=1, le=MAX_SIDE_CELLS)
    height: int = Field(ge=1, le=MAX_SIDE_CELLS)
    resolution: float = Field(1.0, gt=0)
    origin: Point = (0.0, 0.0)
    obstacles: Annotated[tuple[Rectangle, ...], Field(strict=False)] = ()


class SensorConfig(StrictModel):
    """A fan of ``beams`` beams ``step_deg`` apart centred on the heading, each up to ``max_range``."""

    beams: int = Field(ge=1)
    step_deg: float
    max_range: float = Field(gt=0)


class SensorModelConfig(StrictModel):
    """The inverse sensor model in log-odds: either ``l_occ`` and ``l_free`` (the constant model) or
    ``p_hit_given_occupied`` and ``p_hit_given_free``, from which the core derives them."""

    l_occ: float | None = Field(None, gt=0)
    l_free: float | None = Field(None, lt=0)
    p_hit_given_occupied: float | None = Field(None, gt=0, lt=1)
    p_hit_given_free: float | None = Field(None, gt=0, lt=1)
    prior_log_odds: float = 0.0
    clamp_min: float = -20.0
    clamp_max: float = 20.0

    @model_validator(mode="after")
    def _one_model(self) -> "SensorModelConfig":
        constant = (self.l_occ is not None, self.l_free is not None)
        derived = (self.p_hit_given_occupied is not None, self.p_hit_given_free is not None)
        if not ((all(constant) and not any(derived)) or (all(derived) and not any(constant))):
            raise ValueError("give either l_occ and l_free, or p_hit_given_occupied and p_hit_given_free")
        if all(derived) and not self.p_hit_given_occupied > self.p_hit_given_free:
            raise ValueError(f"p_hit_given_occupied must exceed p_hit_given_free, got {self.p_hit_given_occupied:g} "
                             f"and {self.p_hit_given_free:g}")
        if not self.clamp_min <= self.prior_log_odds <= self.clamp_max:
            raise ValueError(f"needs clamp_min <= prior_log_odds <= clamp_max, got {self.clamp_min:g}, "
                             f"{self.prior_log_odds:g}, {self.clamp_max:g}")
        return self


class Pose(StrictModel):
    """A robot pose: position in world coordinates, heading in compass degrees."""

    x: float
    y: float
    heading: float

    @classmethod
    def of(cls, values: Any) -> "Pose":
        x, y, heading = values
        return cls(x=x, y=y, heading=heading)


class MappingConfig(StrictModel):
    """The poses scanned from, in order, the update rule and which maps to keep.

    snapshot_every: keep the map after every k-th scan (and after the last); 0 keeps only the final map.
    """

    mode: InsertModeName = "per-scan"
    poses: Annotated[tuple[PoseValues, ...], Field(strict=False, min_length=1)]
    extra_pose: PoseValues | None = None
    snapshot_every: int = Field(0, ge=0)

    def all_poses(self) -> tuple[Pose, ...]:
        """The poses followed by the extra pose, if any."""
        extra = (self.extra_pose,) if self.extra_pose is not None else ()
        return tuple(Pose.of(p) for p in self.poses + extra)


class PlanningConfig(PlannerSettings):
    """The planning query, the planner's settings, and the grid planned on: the ground truth
    ("world") or the mapped grid ("map"), where a cell is occupied when its probability exceeds
    ``occupied_above`` and a cell never observed counts as ``unknown``."""

    start: PointOrPose = Field(description="start [x, y], or with a [robot] the pose [x, y, heading]; world units, "
                                           "headings in compass degrees")
    goal: PointOrPose = Field(description="goal [x, y], or with a [robot] the pose [x, y, heading]")
    on: PlanOn = Field("world", description="plan on the ground truth or on the mapped grid")
    occupied_above: float = Field(0.5, gt=0, lt=1, description="on the map: occupied when p exceeds this")
    unknown: UnknownPolicy = Field("free", description="on the map: what cells never observed count as")

    def settings(self) -> PlannerSettings:
        return PlannerSettings.model_validate({k: getattr(self, k) for k in PlannerSettings.model_fields})


class Scenario(StrictModel):
    """A whole scenario file. ``source`` names where it came from, for messages."""

    world: WorldConfig
    sensor: SensorConfig
    sensor_model: SensorModelConfig
    mapping: MappingConfig
    planning: PlanningConfig | None = None
    robot: Robot | None = None
    _source: str = PrivateAttr("<memory>")

    @model_validator(mode="after")
    def _poses_for_a_robot(self) -> "Scenario":
        self.check_query()
        return self

    def check_query(self) -> None:
        """Raise ValueError unless the query is poses with a [robot] and points without one."""
        if self.planning is None:
            return
        for name in ("start", "goal"):
            value = getattr(self.planning, name)
            if self.robot is not None and len(value) != 3:
                raise ValueError(f"planning.{name} {list(value)} has no heading: with a [robot] table the query is "
                                 f"two poses [x, y, heading] (heading in compass degrees)")
            if self.robot is None and len(value) == 3:
                raise ValueError(f"planning.{name} {list(value)} has a heading, but the scenario has no [robot] "
                                 f"table: a point robot plans between points [x, y]")

    def with_robot(self, robot: "Robot | None", source: str) -> "Scenario":
        """The same scenario with ``robot`` as its [robot] (None: a point); the query is checked by the
        caller once it is replaced too (check_query)."""
        copy = self.model_copy(update={"robot": robot})
        copy._source = self._source
        return copy

    @property
    def source(self) -> str:
        return self._source

    def from_source(self, source: str) -> "Scenario":
        """The same scenario, named after where it was read."""
        copy = self.model_copy()
        copy._source = source
        return copy

    def replaced_in(self, table: str, source: str, name=None, **changes: Any) -> "Scenario":
        """A validated copy whose ``table`` has the given keys replaced (None values are ignored)."""
        current = getattr(self, table)
        if current is None:
            raise ValueError(f"{self.source}: the scenario has no [{table}] table")
        updated = current.replaced(source, name, **{k: v for k, v in changes.items() if v is not None})
        return self.model_copy(update={table: updated})

    def with_mapping(self, **changes: Any) -> "Scenario":
        """A validated copy whose [mapping] keys are replaced, e.g. ``with_mapping(mode="per-beam")``."""
        return self.replaced_in("mapping", "Scenario.with_mapping", **changes)

    def with_planning(self, **changes: Any) -> "Scenario":
        """A validated copy whose [planning] keys are replaced, e.g. ``with_planning(on="map")``."""
        return self.replaced_in("planning", "Scenario.with_planning", **changes)
