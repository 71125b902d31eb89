"""The sensor of a scenario: its beam fan, its inverse sensor model and the grid it maps into."""

from __future__ import annotations

from gridnav import _core
from gridnav.config import Scenario, SensorConfig, SensorModelConfig
from gridnav.sources.world import grid_geometry


def beam_fan(sensor: SensorConfig) -> _core.BeamFan:
    return _core.BeamFan(sensor.beams, sensor.step_deg, sensor.max_range)


def sensor_model(model: SensorModelConfig) -> _core.SensorModel:
    """The constant model, or the one the core derives from the sensor's probabilities."""
    if model.l_occ is not None:
        return _core.SensorModel(model.l_occ, model.l_free)
    return _core.SensorModel.from_probabilities(model.p_hit_given_occupied, model.p_hit_given_free)


def new_log_odds_grid(scenario: Scenario) -> _core.LogOddsGrid:
    """A fresh map of the scenario's world: every cell at the prior, the model's clamping."""
    m = scenario.sensor_model
    return _core.LogOddsGrid(grid_geometry(scenario.world), m.prior_log_odds, m.clamp_min, m.clamp_max)
