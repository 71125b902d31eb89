"""Configuration: the schema of scenarios and planner settings, with one set of defaults shared by
the Python API, the CLI and scenario files. Pure data; of the core it reads only the planner registry
and the planner defaults (planners.py)."""

from gridnav.config.carmen import CarmenMappingConfig
from gridnav.config.choices import (
    INSERT_MODES,
    NEAREST_NEIGHBORS,
    PLAN_ON,
    PLANNER_TITLES,
    PLANNERS,
    UNKNOWN_POLICIES,
)
from gridnav.config.errors import ConfigError
from gridnav.config.planner_settings import PlannerSettings, planner_settings
from gridnav.config.planners import POINT_PLANNERS, POSE_PLANNERS, SAMPLING_PLANNERS, PlannerInfo, planner_info
from gridnav.config.robot import MOTIONS, Robot
from gridnav.config.scenario import (
    MappingConfig,
    PlanningConfig,
    Pose,
    Rectangle,
    Scenario,
    SensorConfig,
    SensorModelConfig,
    WorldConfig,
)
from gridnav.config.scenario_file import load_scenario, parse_scenario

__all__ = [
    "CarmenMappingConfig",
    "ConfigError",
    "INSERT_MODES",
    "MappingConfig",
    "NEAREST_NEIGHBORS",
    "PLANNERS",
    "PLANNER_TITLES",
    "PLAN_ON",
    "POINT_PLANNERS",
    "POSE_PLANNERS",
    "MOTIONS",
    "Robot",
    "PlannerInfo",
    "PlannerSettings",
    "PlanningConfig",
    "Pose",
    "Rectangle",
    "SAMPLING_PLANNERS",
    "Scenario",
    "SensorConfig",
    "SensorModelConfig",
    "UNKNOWN_POLICIES",
    "WorldConfig",
    "load_scenario",
    "parse_scenario",
    "planner_info",
    "planner_settings",
]
