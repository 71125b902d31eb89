"""The schema of mapping a CARMEN laser log (``gridnav carmen``, ``gridnav.map_carmen_log``): the
grid's resolution and margin, which readings are misses, the update rule and the sensor model.

Distances are metres; the frame is the log's (x forward, y left, angles counter-clockwise: REP 103).

Which readings are misses
-------------------------
A reading above ``max_range`` is a miss: the beam frees the cells up to ``max_range`` and marks none
occupied (gridnav's rule for any beam). A laser that sees nothing logs a fixed "no return" value
instead of a range; such a reading is a miss whatever ``max_range`` is. A reading is taken as that
value when it is ``>= no_return`` (default 50 m), or, on a ROBOTLASER1 line, ``>=`` the line's own
``maximum_range``. The default was chosen from the readings of the three public logs:

==========================  ================================  =============================
log                         its no-return readings            its largest other reading
==========================  ================================  =============================
intel-corrected             81.83 (4,172 of 163,800)          25.38
aces-corrected              50.0 (620 of 79,200)              49.91
freiburg-101-corrected      81.91 (12,550), 81.83 (5)         73.98 (18 readings in [50, 80))
==========================  ================================  =============================

50 m catches all three (SICK's error codes 81.83..81.91, and the 50.0 the ACES log was cut at); it
also counts Freiburg's 18 readings between 50 and 80 m as misses, which changes nothing unless
``max_range`` exceeds 50 m (then set ``no_return`` to 80 for that log).

The sensor model
----------------
OctoMap's defaults: a hit makes a cell 0.7 likely occupied and a miss 0.4, i.e. l_occ = logit(0.7) =
+0.847 and l_free = logit(0.4) = -0.405 (gridnav's constant model; the same numbers as
``p_hit_given_occupied`` = 7/15 and ``p_hit_given_free`` = 1/5 in the forward form of
docs/conventions.md), clamped to [logit(0.12), logit(0.97)] = [-1.992, +3.476], so that a cell stays
able to change when the world does (a door opens, a person walks by).
"""

from __future__ import annotations

import math

from pydantic import Field

from gridnav.config.choices import InsertModeName
from gridnav.config.planner_settings import StrictModel
from gridnav.config.scenario import SensorModelConfig


def logit(p: float) -> float:
    """log(p / (1 - p)): the log-odds of a probability."""
    return math.log(p / (1.0 - p))


# OctoMap's OccupancyOcTreeBase defaults: prob_hit 0.7, prob_miss 0.4, clamping 0.12 .. 0.97.
OCTOMAP_SENSOR_MODEL = SensorModelConfig(l_occ=logit(0.7), l_free=logit(0.4), clamp_min=logit(0.12),
                                         clamp_max=logit(0.97))

# Fields with a command-line option of the same name (``--max-range``); the sensor model has none.
CARMEN_OPTIONS = ("resolution", "max_range", "no_return", "mode", "margin", "batch_size", "skip_bad_lines")


class LaserMappingConfig(StrictModel):
    """What every laser log or bag is mapped with: the grid, the misses, the update rule, the batches
    and the sensor model. CarmenMappingConfig and BagMappingConfig add what their format needs."""

    resolution: float = Field(0.05, gt=0, description="cell side in metres")
    max_range: float = Field(
        30.0, gt=0, description="readings above this many metres are misses: free space up to it, no hit")
    mode: InsertModeName = Field(
        "per-scan", description="per-scan: each cell once per scan, occupied wins (OctoMap's insertPointCloud); "
                                "per-beam: each beam in turn (insertRay)")
    margin: float = Field(
        1.0, ge=0, description="metres of grid beyond max_range around the poses' bounding box")
    batch_size: int = Field(256, ge=1, description="scans per call to the core (memory: one batch)")
    sensor_model: SensorModelConfig = Field(
        OCTOMAP_SENSOR_MODEL, description="the inverse sensor model and clamping (default: OctoMap's)")


class CarmenMappingConfig(LaserMappingConfig):
    """How a CARMEN log is mapped; see the module's docstring for misses and the sensor model."""

    no_return: float = Field(
        50.0, gt=0, description="readings at or above this many metres are the laser's no-return value: misses")
    skip_bad_lines: bool = Field(
        False, description="skip the laser lines that cannot be read and count them, instead of stopping at the first")


__all__ = ["CARMEN_OPTIONS", "CarmenMappingConfig", "LaserMappingConfig", "OCTOMAP_SENSOR_MODEL", "logit"]
