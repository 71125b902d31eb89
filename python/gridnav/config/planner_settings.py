"""The planner's settings: the one set of defaults that the C++ API, the Python API (``gridnav.plan``),
the CLI (``gridnav plan``) and the ``[planning]`` table of a scenario file share; the defaults are the
core's (``_core.planner_defaults()``, planners.py)."""

from __future__ import annotations

import math
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from gridnav.config.choices import NearestNeighborsName, PlannerName
from gridnav.config.errors import ConfigError, config_error, suggestion
from gridnav.config.planners import PLANNER_ALIASES
from gridnav.config.planners import PLANNER_DEFAULTS as DEFAULTS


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
    """How a planner runs; distances in world units (cells on the canonical map). Which planner reads
    which setting: ``gridnav.config.planner_info(name).options``.

    A finite time limit given without an iteration budget means: run until the time is up
    (max_iterations None; the memory limit still holds), in the constructor, a scenario's table and
    ``replaced``. An infinite one keeps the default iteration budget, the only budget left."""

    planner: PlannerName = Field(DEFAULTS["planner"], description="the planner")
    nearest: NearestNeighborsName = Field(
        DEFAULTS["nearest"], description="OMPL's nearest-neighbour structure (gnat and linear exact, sqrt-approx "
        "approximate; gnat scans a tree of up to 128 vertices directly and builds GNAT past that)")
    step: float = Field(DEFAULTS["step"], gt=0, description="maximum edge length (Steer), world units")
    goal_bias: float = Field(DEFAULTS["goal_bias"], ge=0, le=1, description="probability that a sample is the goal point")
    goal_radius: float = Field(
        DEFAULTS["goal_radius"], ge=0, description="a vertex this close to the goal connects to it; the path ends at the goal")
    max_iterations: int | None = Field(
        DEFAULTS["max_iterations"], ge=1,
        description="sample budget (none: no iteration budget, the time limit ends the run; a time limit given "
                    "alone means that)")
    time_limit: Seconds = Field(DEFAULTS["time_limit"],
                                description="time budget in seconds (inf: none); the first budget reached ends a run")
    keep_running: bool | None = Field(
        DEFAULTS["keep_running"], description="keep sampling after the first solution (default: yes for the anytime "
        "planners, RRT* and Informed RRT*)")
    gamma: float | None = Field(
        DEFAULTS["gamma"], gt=0,
        description="RRT* radius constant (default: 1.1 x Karaman and Frazzoli's bound from the free area)")
    robot_radius: float = Field(DEFAULTS["robot_radius"], ge=0, description="inflate the obstacles by this radius (a disc robot)")
    seed: int = Field(DEFAULTS["seed"], ge=0, lt=2**64, description="the generator's seed; the same seed gives the same tree")
    shortcut: bool = Field(
        DEFAULTS["shortcut"], description="shorten the path afterwards by straight segments the exact check accepts")

    @field_validator("planner", mode="before")
    @classmethod
    def _canonical_name(cls, value: Any) -> Any:
        # The core's other spellings ("rrt*", "rrtconnect", ...) name the same planner.
        return PLANNER_ALIASES.get(value, value) if isinstance(value, str) else value

    @model_validator(mode="before")
    @classmethod
    def _time_limit_alone(cls, data: Any) -> Any:
        if isinstance(data, dict) and "max_iterations" not in data and _finite_number(data.get("time_limit")):
            return {**data, "max_iterations": None}
        return data

    def replaced(self, source: str, name=None, **changes: Any):
        if "max_iterations" not in changes and _finite_number(changes.get("time_limit")):
            changes["max_iterations"] = None
        return super().replaced(source, name, **changes)

    def core_options(self) -> dict[str, Any]:
        """The keyword arguments of the core's Planner."""
        return {name: getattr(self, name) for name in PlannerSettings.model_fields}


def _finite_number(value: Any) -> bool:
    """A finite time limit as given (the schema checks its type and range later)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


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
