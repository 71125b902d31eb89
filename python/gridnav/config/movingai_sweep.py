"""The options of a MovingAI sweep (``gridnav movingai``): which queries of a scenario file, which
planners, how many seeds, and the planner settings shared by every run. The settings' defaults are
PlannerSettings' (the one set of defaults), except the distances (step, goal radius), which scale
with the map as on any map file (``gridnav.pipelines.map_planning.scaled_distances``).

With a ``robot`` (``gridnav.Robot``) every run plans poses with the pose planners: the headings of
each query's start and goal are drawn from ``heading_seed`` (see
``gridnav.pipelines.movingai_runs.draw_headings``), at most ``heading_draws`` pairs a query."""

from __future__ import annotations

from typing import Any

from pydantic import Field, ValidationInfo, field_validator

from gridnav.config.choices import PlannerName
from gridnav.config.planner_settings import PlannerSettings, StrictModel, shared_settings
from gridnav.config.planners import POINT_PLANNERS, POSE_PLANNERS
from gridnav.config.robot import Robot

# The planner settings a sweep lets the user set; planner and seed are the sweep's own axes.
SWEEP_SETTINGS = ("nearest", "step", "goal_bias", "goal_radius", "max_iterations", "time_limit", "gamma")
DEFAULT_PLANNERS = ("rrt", "rrt-connect", "rrt-star")


class MovingAISweep(StrictModel):
    """One MovingAI sweep: every chosen query x planner x seed is one run."""

    queries: int | None = Field(
        None, ge=1, description="how many queries, spread evenly over the scenario's buckets (None: all)")
    # Before planners, which are checked against it.
    robot: Robot | None = Field(None, description="a robot with a heading (None: a point, as the .scen file means)")
    planners: tuple[PlannerName, ...] = Field(DEFAULT_PLANNERS, min_length=1, description="the planners run")
    seeds: int = Field(10, ge=1, description="runs per planner and query, seeds first_seed, first_seed + 1, ...")
    first_seed: int = Field(1, ge=0, lt=2**63, description="the first run's seed")
    settings: dict[str, Any] = Field(
        default_factory=dict, description="PlannerSettings fields (of SWEEP_SETTINGS) shared by every run")
    heading_seed: int = Field(1, ge=0, lt=2**63, description="with a robot: the seed of the queries' headings")
    heading_draws: int = Field(
        20, ge=1, description="with a robot: how many (start, goal) heading pairs a query may draw before it is skipped")

    @field_validator("planners")
    @classmethod
    def _distinct(cls, planners: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(planners)) != len(planners):
            raise ValueError(f"each planner once, got {', '.join(planners)}")
        return planners

    @field_validator("planners")
    @classmethod
    def _planners_for_the_robot(cls, planners: tuple[str, ...], info: ValidationInfo) -> tuple[str, ...]:
        robot = info.data.get("robot")
        refused = [p for p in planners if p not in (POINT_PLANNERS if robot is None else POSE_PLANNERS)]
        if refused and robot is None:
            raise ValueError(f"{', '.join(refused)} plans for a robot with a heading only (--robot car or "
                             f"diff-drive); for a point: {', '.join(POINT_PLANNERS)}")
        if refused:
            raise ValueError(f"{', '.join(refused)} plans for a point only; with a robot: {', '.join(POSE_PLANNERS)}")
        return planners

    def as_json(self) -> dict[str, Any]:
        """The sweep as JSON values; a point sweep without the robot's fields, as before robots were swept."""
        exclude = {"robot", "heading_seed", "heading_draws"} if self.robot is None else None
        return self.model_dump(mode="json", exclude=exclude, exclude_none=False)

    @field_validator("settings")
    @classmethod
    def _known_settings(cls, settings: dict[str, Any]) -> dict[str, Any]:
        return shared_settings(settings, SWEEP_SETTINGS, PlannerSettings, "a sweep")

    def planner_settings(self, planner: str, seed: int, scaled: dict[str, float]) -> PlannerSettings:
        """The settings of one run: ``scaled`` (the map's distance defaults) under the sweep's settings."""
        return PlannerSettings.model_validate({**scaled, **self.settings, "planner": planner, "seed": seed})

    @property
    def seed_list(self) -> list[int]:
        return list(range(self.first_seed, self.first_seed + self.seeds))
