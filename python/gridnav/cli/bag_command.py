"""``gridnav bag BAG --out DIR``: map a ROS bag's laser scans in metres; map.png, map.npz, map.yaml + map.pgm.

The bag is read twice, message by message: once for the poses, the laser's mount and the scans'
stamps (to size the grid), once for the scans. The progress bar is the CARMEN command's (scans
inserted, on stderr when it is a terminal).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gridnav.cli.carmen_command import grid_summary, mapped_with_progress
from gridnav.cli.common import add_schema_options, changes, option_name, say
from gridnav.config.bag import BAG_OPTIONS, BagMappingConfig
from gridnav.config.planner_settings import validated
from gridnav.io.carmen_map_files import write_map_files
from gridnav.pipelines.bag_mapping import map_ros_bag


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bag", help="map a ROS bag's laser scans in metres: map.png, map.npz, map.yaml + map.pgm",
                       description="Map the sensor_msgs/LaserScan messages of a ROS 1 bag (.bag) or a ROS 2 bag "
                                   "(a folder with metadata.yaml, sqlite3 or mcap), each posed at its stamp from "
                                   "nav_msgs/Odometry (or /tf where the bag has no odometry) and moved to the laser "
                                   "by the static /tf, into a grid sized from the laser's positions. Writes the same "
                                   "files as gridnav carmen: DIR/map.png, DIR/map.npz, DIR/map.yaml + DIR/map.pgm.")
    p.add_argument("bag", type=Path, metavar="BAG",
                   help="a ROS 1 bag (.bag), or a ROS 2 bag folder (or its .db3 or .mcap file)")
    p.add_argument("--out", type=Path, required=True, help="folder for the map files")
    add_schema_options(p, BagMappingConfig, BAG_OPTIONS)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    config = validated(BagMappingConfig, changes(args, BAG_OPTIONS), "command line", option_name)
    result = mapped_with_progress(map_ros_bag, args.bag, config, "bag")
    say(f"bag: {args.bag}: {result.survey.summary()}")
    say(f"bag: {result.report.summary()}")
    say(f"bag: {result.report.scans_mapped} scans mapped in {result.elapsed_s:.2f} s ({config.mode}, max range "
        f"{config.max_range:g} m) into {grid_summary(result.grid, result.survey.pose_frames[0])}")
    write_map_files(result, args.out, result.title(), progress=lambda m: say(f"bag: {m}"))
    return 0
