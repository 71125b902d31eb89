"""The options of a mapping sweep (``gridnav sweep``): CARMEN logs x resolutions x update modes, every
other setting CarmenMappingConfig's (the one set of defaults of ``gridnav carmen``)."""

from __future__ import annotations

from typing import Any

from pydantic import Field, field_validator

from gridnav.config.carmen import CarmenMappingConfig
from gridnav.config.choices import InsertModeName
from gridnav.config.planner_settings import StrictModel, shared_settings

# CarmenMappingConfig's fields a sweep lets the user set for every run; resolution and mode are its axes.
SWEEP_MAPPING_SETTINGS = ("max_range", "no_return", "margin", "batch_size", "skip_bad_lines")


class MappingSweep(StrictModel):
    """One mapping sweep: every log x resolution x mode is one run."""

    resolutions: tuple[float, ...] = Field((0.05,), min_length=1, description="cell sides in metres")
    modes: tuple[InsertModeName, ...] = Field(("per-scan",), min_length=1, description="update modes")
    settings: dict[str, Any] = Field(
        default_factory=dict, description="CarmenMappingConfig fields (of SWEEP_MAPPING_SETTINGS) of every run")

    @field_validator("resolutions")
    @classmethod
    def _positive_and_distinct(cls, values: tuple[float, ...]) -> tuple[float, ...]:
        if any(not v > 0 for v in values) or len(set(values)) != len(values):
            raise ValueError(f"distinct cell sides > 0 in metres, got {', '.join(f'{v:g}' for v in values)}")
        return values

    @field_validator("modes")
    @classmethod
    def _distinct(cls, values: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(values)) != len(values):
            raise ValueError(f"each mode once, got {', '.join(values)}")
        return values

    @field_validator("settings")
    @classmethod
    def _known_settings(cls, settings: dict[str, Any]) -> dict[str, Any]:
        return shared_settings(settings, SWEEP_MAPPING_SETTINGS, CarmenMappingConfig, "a mapping sweep")

    def config(self, resolution: float, mode: str) -> CarmenMappingConfig:
        return CarmenMappingConfig.model_validate({**self.settings, "resolution": resolution, "mode": mode})
