"""The planner's settings: the one set of defaults that the Python API (``gridnav.plan``), the CLI
(``gridnav plan``) and the ``[planning]`` table of a scenario file share."""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from gridnav.config.choices import NearestNeighborsName, PlannerName
from gridnav.config.errors import ConfigError, config_error, suggestion


class StrictModel(BaseModel):
    """Unknown keys are errors, booleans and strings are never numbers, NaN and infinity are refused
    unless a field allows them, and a model never changes after validation."""

    model_config = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False, frozen=True)

    def replaced(self, source: str, name=None, **changes: Any):
        """A validated copy with the given fields replaced; raises ConfigError naming ``source``."""
        data = self.model_dump()
        data.update(changes)
        return validated(type(self), data, source, name)


def validated(model: type[BaseModel], data: Any, source: str, name=None):
    """``model`` validated from ``data``; a ConfigError of one line naming ``source`` otherwise."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise (config_error(exc, model, source) if name is None else config_error(exc, model, source, name)) from None


Seconds = Annotated[float, Field(gt=0, allow_inf_nan=True)]


def shared_settings(settings: dict[str, Any], allowed: tuple[str, ...], model: type[BaseModel],
                    what: str) -> dict[str, Any]:
    """A sweep's settings shared by every run: only ``allowed`` fields of ``model``, each value
    checked by ``model`` now, before any run (pydantic's ValueError / ValidationError)."""
    unknown = sorted(set(settings) - set(allowed))
    if unknown:
        raise ValueError(f"{unknown[0]!r} is not a setting of {what} (those are {', '.join(allowed)})")
    model.model_validate(settings)
    return settings


class PlannerSettings(StrictModel):
    """How a planner runs; distances in world units (cells on the canonical map)."""

    planner: PlannerName = Field("rrt", description="the planner")
    nearest: NearestNeighborsName = Field(
        "gnat", description="OMPL's nearest-neighbour structure (gnat and linear exact, sqrt-approx approximate; "
                "gnat scans a tree of up to 128 vertices directly and builds GNAT past that)")
    step: float = Field(25.0, gt=0, description="maximum edge length (Steer), world units")
    goal_bias: float = Field(0.05, ge=0, le=1, description="probability that a sample is the goal point")
    goal_radius: float = Field(
        10.0, ge=0, description="a vertex this close to the goal connects to it; the path ends at the goal")
    max_iterations: int = Field(50_000, ge=1, description="sample budget")
    time_limit: Seconds = Field(10.0, description="time budget in seconds (inf: none); the first budget reached ends a run")
    keep_running: bool | None = Field(
        None, description="keep sampling after the first solution (default: yes for RRT* and Informed RRT*)")
    gamma: float | None = Field(
        None, gt=0, description="RRT* radius constant (default: 1.1 x Karaman and Frazzoli's bound from the free area)")
    robot_radius: float = Field(0.0, ge=0, description="inflate the obstacles by this radius (a disc robot)")
    seed: int = Field(1, ge=0, lt=2**64, description="the generator's seed; the same seed gives the same tree")
    shortcut: bool = Field(
        False, description="shorten the path afterwards by straight segments the exact check accepts")

    def core_options(self) -> dict[str, Any]:
        """The keyword arguments of the core's RrtPlanner."""
        return {name: getattr(self, name) for name in PlannerSettings.model_fields}


def planner_settings(options: dict[str, Any], caller: str) -> PlannerSettings:
    """Settings from keyword arguments: TypeError for an unknown option (with the nearest name),
    ValueError naming the option and the value for a bad one."""
    unknown = sorted(set(options) - set(PlannerSettings.model_fields))
    if unknown:
        names = list(PlannerSettings.model_fields)
        raise TypeError(f"{caller}: unknown option {unknown[0]!r}{suggestion(unknown[0], names)}")
    try:
        return PlannerSettings.model_validate(options)
    except ValidationError as exc:
        raise ConfigError(str(config_error(exc, PlannerSettings, caller))) from None
