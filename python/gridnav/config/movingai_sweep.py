"""The options of a MovingAI sweep (``gridnav movingai``): which queries of a scenario file, which
planners, how many seeds, and the planner settings shared by every run. The settings' defaults are
PlannerSettings' (the one set of defaults), except the distances (step, goal radius), which scale
with the map as on any map file (``gridnav.pipelines.map_planning.scaled_distances``)."""

from __future__ import annotations

from typing import Any

from pydantic import Field, field_validator

from gridnav.config.choices import PlannerName
from gridnav.config.planner_settings import PlannerSettings, StrictModel, shared_settings

# The planner settings a sweep lets the user set; planner and seed are the sweep's own axes.
SWEEP_SETTINGS = ("nearest", "step", "goal_bias", "goal_radius", "max_iterations", "time_limit", "gamma")
DEFAULT_PLANNERS = ("rrt", "rrt-connect", "rrt-star")


class MovingAISweep(StrictModel):
    """One MovingAI sweep: every chosen query x planner x seed is one run."""

    queries: int | None = Field(
        None, ge=1, description="how many queries, spread evenly over the scenario's buckets (None: all)")
    planners: tuple[PlannerName, ...] = Field(DEFAULT_PLANNERS, min_length=1, description="the planners run")
    seeds: int = Field(10, ge=1, description="runs per planner and query, seeds first_seed, first_seed + 1, ...")
    first_seed: int = Field(1, ge=0, lt=2**63, description="the first run's seed")
    settings: dict[str, Any] = Field(
        default_factory=dict, description="PlannerSettings fields (of SWEEP_SETTINGS) shared by every run")

    @field_validator("planners")
    @classmethod
    def _distinct(cls, planners: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(planners)) != len(planners):
            raise ValueError(f"each planner once, got {', '.join(planners)}")
        return planners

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
