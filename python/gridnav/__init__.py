"""gridnav: exact log-odds occupancy-grid mapping and RRT/RRT* planning with a C++17 core.

The layers, each a sub-package, with data flowing one way: ``config`` (the schema of scenarios and
planner settings) -> ``formats`` (the files the field uses, read and written) -> ``sources`` (worlds
and scans built from them) -> ``pipelines`` (whole batches to the C++ core, ``_core``) -> numpy
arrays -> ``viz`` (figures) and ``io`` (a run's files) -> ``report``; ``cli`` drives them. Each
imports only the layers below it (docs/layout.md; tests/test_import_layers.py checks it).
"""

from gridnav._core import (
    BeamFan,
    Curve,
    Footprint,
    FootprintChecker,
    GridGeometry,
    InsertStats,
    LogOddsGrid,
    MovingAIQuery,
    OccupancyGrid,
    PlannerResult,
    ScanInserter,
    SensorModel,
    any_angle_optimum,
    cast_ray,
    default_rrt_star_gamma,
    direction_from_degrees,
    distance_transform,
    inflate_obstacles,
    insert_endpoint_scans,
    insert_scan,
    insert_scan_endpoints,
    insert_scans,
    log_odds_to_probability,
    memory_limit,
    probability_to_log_odds,
    read_movingai_map,
    read_movingai_scenario,
    segment_is_free,
    set_memory_limit,
    shortest_curve,
)
from gridnav._core import MotionModel
from gridnav.config import (
    CarmenMappingConfig,
    ConfigError,
    PlannerSettings,
    PlanningConfig,
    Pose,
    Robot,
    Scenario,
    load_scenario,
    parse_scenario,
)
from gridnav.config.bag import BagMappingConfig
from gridnav.formats.carmen import read_carmen_log
from gridnav.formats.loaded_map import LoadedMap
from gridnav.formats.ros_map import read_ros_map, write_ros_map
from gridnav.formats.saved_map import load_map, save_map
from gridnav.pipelines.bag_mapping import BagMap, map_ros_bag
from gridnav.pipelines.carmen_mapping import CarmenMap, map_carmen_log
from gridnav.pipelines.map_planning import plan_on_map
from gridnav.pipelines.mapping import MappingRun, map_scans, run_mapping
from gridnav.pipelines.planning import (Planner, PlanningRun, PointlessSettingWarning, RrtPlanner, plan, planning_grid,
                                       run_planning, shortest_path)
from gridnav.pipelines.pose_planning import PosePlanner
from gridnav.pipelines.unknown_length import unknown_length
from gridnav.sources.carmen_scans import carmen_scans
from gridnav.sources.scans import ScanBatch, compass_to_angle, simulated_scans
from gridnav.sources.world import build_world, check_scenario

__version__ = "0.1.0"

__all__ = [
    "BagMap",
    "BagMappingConfig",
    "BeamFan",
    "CarmenMap",
    "CarmenMappingConfig",
    "ConfigError",
    "GridGeometry",
    "InsertStats",
    "Curve",
    "Footprint",
    "FootprintChecker",
    "MotionModel",
    "shortest_curve",
    "LoadedMap",
    "PosePlanner",
    "Robot",
    "LogOddsGrid",
    "MappingRun",
    "MovingAIQuery",
    "OccupancyGrid",
    "PlannerResult",
    "PlannerSettings",
    "PlanningConfig",
    "PlanningRun",
    "PointlessSettingWarning",
    "Pose",
    "Planner",
    "RrtPlanner",
    "ScanBatch",
    "ScanInserter",
    "Scenario",
    "SensorModel",
    "any_angle_optimum",
    "build_world",
    "carmen_scans",
    "cast_ray",
    "check_scenario",
    "compass_to_angle",
    "default_rrt_star_gamma",
    "direction_from_degrees",
    "distance_transform",
    "inflate_obstacles",
    "insert_endpoint_scans",
    "insert_scan",
    "insert_scan_endpoints",
    "insert_scans",
    "load_map",
    "load_scenario",
    "log_odds_to_probability",
    "map_carmen_log",
    "map_ros_bag",
    "map_scans",
    "memory_limit",
    "parse_scenario",
    "plan",
    "plan_on_map",
    "planning_grid",
    "probability_to_log_odds",
    "read_carmen_log",
    "read_movingai_map",
    "read_movingai_scenario",
    "read_ros_map",
    "run_mapping",
    "run_planning",
    "save_map",
    "segment_is_free",
    "set_memory_limit",
    "shortest_path",
    "simulated_scans",
    "unknown_length",
    "write_ros_map",
]
