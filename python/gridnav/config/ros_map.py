"""The schema of a ROS map_server map's YAML file: the image it describes and how its pixels read as
occupancy. Pure data: reading the image and building a grid from it is ``gridnav.formats.ros_map``'s job.

The keys are map_server's (ROS 1 ``map_server``, ROS 2 ``nav2_map_server``)::

    image: willow.pgm              # relative to the YAML's folder (or absolute)
    resolution: 0.1                # metres per cell
    origin: [x, y, yaw]            # the lower-left pixel's corner in the map frame; yaw in radians
    negate: 0                      # 1: white is occupied
    occupied_thresh: 0.65          # occupied when p > occupied_thresh
    free_thresh: 0.196             # free when p < free_thresh
    mode: trinary                  # optional: trinary (default), scale or raw
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, get_args

from pydantic import Field, ValidationInfo, field_validator

from gridnav.config.errors import ConfigError, suggestion
from gridnav.config.planner_settings import StrictModel, validated

RosMapMode = Literal["trinary", "scale", "raw"]
ROS_MAP_MODES: tuple[str, ...] = get_args(RosMapMode)

# YAML has lists, not tuples: a fixed-length list of strict numbers.
OriginValues = Annotated[tuple[float, float, float], Field(strict=False, description="[x, y, yaw]")]
Threshold = Annotated[float, Field(ge=0.0, le=1.0)]


class RosMapYaml(StrictModel):
    """One map_server YAML file. Every key map_server requires is required here (``mode`` is
    optional, as in ROS 2); an unknown key is an error with the nearest valid name."""

    image: str = Field(min_length=1, description="the image file, relative to the YAML's folder")
    resolution: float = Field(gt=0, description="metres per cell (per pixel)")
    origin: OriginValues = Field(description="the lower-left pixel's corner [x, y] (metres) and yaw (radians)")
    negate: int = Field(ge=0, le=1, description="0: black is occupied; 1: white is occupied")
    occupied_thresh: Threshold = Field(description="a pixel is occupied when its probability exceeds this")
    free_thresh: Threshold = Field(description="a pixel is free when its probability is below this")
    mode: RosMapMode = Field("trinary", description="trinary, scale or raw")

    @field_validator("free_thresh")
    @classmethod
    def _below_occupied_thresh(cls, free_thresh: float, info: ValidationInfo) -> float:
        occupied_thresh = info.data.get("occupied_thresh")  # absent when it failed its own check
        if occupied_thresh is not None and not free_thresh < occupied_thresh:
            raise ValueError(f"must be below occupied_thresh {occupied_thresh:g}, got {free_thresh:g}")
        return free_thresh

    @property
    def yaw(self) -> float:
        """The grid's rotation in the map frame (radians); planning carries the query through it."""
        return self.origin[2]


def ros_map_yaml(document: Any, source: str) -> RosMapYaml:
    """The keys of a YAML document (what ``yaml.safe_load`` returned) validated; ConfigError naming
    ``source`` and the key otherwise (a misspelt key with the nearest valid name)."""
    names = list(RosMapYaml.model_fields)
    if not isinstance(document, dict):
        raise ConfigError(f"{source}: expected the keys {', '.join(names)}, got {type(document).__name__}")
    for key in document:
        if key not in RosMapYaml.model_fields:
            raise ConfigError(f"{source}: {key} is not a known key{suggestion(str(key), names)}")
    return validated(RosMapYaml, document, source)


__all__ = ["ROS_MAP_MODES", "RosMapMode", "RosMapYaml", "ros_map_yaml"]
