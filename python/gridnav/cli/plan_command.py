"""``gridnav plan``: plan the scenario's query, or a query on a map file (``--map``), with any of the
core's planners; the tree-and-path picture, plan.json and, for RRT* and Informed RRT*, the
convergence plot.

With ``--map`` (a ROS map_server YAML or a map.npz of ``gridnav.save_map``) the map replaces the
scenario's world, and no scenario is read: ``--start`` and ``--goal`` are required and in the map's
world frame and units (metres for a ROS map; a map whose origin has a yaw is planned in its grid's
frame and the path given back in the world frame), options left out take the schema's defaults
except ``--step`` and ``--goal-radius``, which scale with the map's size (see
``gridnav.pipelines.map_planning``),
``--unknown``, which is "occupied" (a real map's unobserved space is not known to be free), and
``--occupied-above``, which is a ROS map's own occupied_thresh.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gridnav.cli.robot_options import add_robot_options, robot_from
from gridnav.config.robot import Robot
from gridnav.cli.common import add_common, add_schema_options, changes, option_name, say, scenario_from
from gridnav.cli.scenario_steps import budget_text, plan_scenario, report_planning
from gridnav.config import PLANNER_TITLES, PlanningConfig
from gridnav.formats.loaded_map import LoadedMap
from gridnav.formats.saved_map import load_map
from gridnav.io.planning_files import write_planning_files
from gridnav.pipelines.map_planning import map_planning_spec, run_map_planning
from gridnav.pipelines.planning import PlanningRun
from gridnav.sources.world import check_scenario


def check_query_form(start, goal, robot: Robot | None, unit: str) -> None:
    """A pose where a robot needs one, a point where a point robot plans: one line that says which."""
    for name, value in (("start", start), ("goal", goal)):
        if value is None:
            continue
        if robot is not None and len(value) != 3:
            raise ValueError(f"command line: {option_name((name,))} {','.join(f'{v:g}' for v in value)} has no "
                             f"heading: a robot with a heading plans between poses X,Y,YAW (YAW {unit})")
        if robot is None and len(value) == 3:
            raise ValueError(f"command line: {option_name((name,))} has a heading, but the robot is a point: "
                             f"give --robot car or diff-drive with a --footprint, or X,Y")

PLANNING_OPTIONS = tuple(PlanningConfig.model_fields)
# What --map decides itself: the query must be given, and the grid planned on is the map.
MAP_QUERY = ("start", "goal")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plan", help="plan the scenario's query, or a query on a map file: plan.png and plan.json",
                       description="Plan from the scenario's start to its goal with RRT, RRT*, RRT-Connect, "
                                   "Informed RRT* or the exact any-angle optimum (options override the "
                                   "scenario's [planning] table), or with --map on a map file. Writes "
                                   "DIR/plan.png, DIR/plan.json and, for RRT* and Informed RRT*, "
                                   "DIR/plan_convergence.png. Exit code 1 when no path was found within the "
                                   "budget.")
    add_common(p)
    p.add_argument("--map", type=Path, default=None, metavar="FILE",
                   help="plan on this map instead of the scenario's world: a ROS map_server YAML or a map.npz "
                        "of gridnav.save_map. --start and --goal are then required, in the map's units (metres "
                        "for a ROS map); --step and --goal-radius default to the schema's values scaled to the "
                        "map's larger side over 1000, --unknown to occupied, --occupied-above to a ROS map's "
                        "occupied_thresh")
    add_schema_options(p, PlanningConfig, PLANNING_OPTIONS)
    add_robot_options(p)
    p.set_defaults(func=run)


def plan_map_file(loaded: LoadedMap, spec: PlanningConfig, out: Path, stem: str = "plan",
                  robot: Robot | None = None) -> PlanningRun:
    """Plan ``spec``'s query on a map read from a file and write {stem}.png / .json (and the
    convergence plot for RRT* and Informed RRT*)."""
    name = PLANNER_TITLES[spec.planner]
    g = loaded.geometry
    unit = " m" if loaded.frame == "metric" else ""
    say(f"plan: {name} on {loaded.source} ({g.width} x {g.height} cells of {g.resolution:g}{unit}, unknown cells "
        f"{spec.unknown}) from {spec.start} to {spec.goal}, step {spec.step:g}{unit}, goal radius "
        f"{spec.goal_radius:g}{unit}, robot radius {spec.robot_radius:g}{unit}, seed {spec.seed}, "
        f"{budget_text(spec)}")
    result = run_map_planning(loaded, spec, robot)
    report_planning(name, result)
    write_planning_files(result, out, stem, progress=lambda m: say(f"plan: {m}"))
    return result


def run_on_map(args: argparse.Namespace) -> int:
    """``gridnav plan --map FILE``: the checks of the command line, then plan_map_file."""
    if args.scenario is not None:
        raise ValueError("command line: --scenario cannot be given with --map (the map replaces the scenario)")
    if args.on is not None:
        raise ValueError("command line: --on cannot be given with --map (the map file is planned on)")
    for name in MAP_QUERY:
        if getattr(args, name) is None:
            raise ValueError(f"command line: {option_name((name,))} is required with --map")
    robot = robot_from(args, None)
    check_query_form(args.start, args.goal, robot, "radians counter-clockwise")
    loaded = load_map(args.map)
    options = {k: v for k, v in changes(args, PLANNING_OPTIONS).items() if k not in MAP_QUERY}
    spec = map_planning_spec(loaded.geometry, args.start, args.goal, loaded.default_occupied_above,
                             "command line", option_name, **options)
    result = plan_map_file(loaded, spec, args.out, robot=robot)
    return 0 if result.result.solved else 1


def run(args: argparse.Namespace) -> int:
    if args.map is not None:
        return run_on_map(args)
    scenario = scenario_from(args)
    robot = robot_from(args, scenario.robot)
    planning = changes(args, PLANNING_OPTIONS)
    if robot is not scenario.robot:
        # The scenario's own query has no headings for a robot it did not have: give them.
        for name in MAP_QUERY:
            if getattr(args, name) is None and robot is not None and scenario.robot is None:
                raise ValueError(f"command line: {option_name((name,))} X,Y,YAW is required with --robot (the "
                                 f"scenario's query has no headings)")
    check_query_form(planning.get("start"), planning.get("goal"), robot, "a compass heading in degrees")
    scenario = scenario.with_robot(robot, "command line")
    scenario = scenario.replaced_in("planning", "command line", option_name, **planning)
    scenario.check_query()
    check_scenario(scenario)
    result = plan_scenario(scenario, args.out, "plan")
    return 0 if result.result.solved else 1
