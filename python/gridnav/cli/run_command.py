"""``gridnav run``: everything on the scenario: mapping, then planning with RRT, RRT*, RRT-Connect and
Informed RRT*; on the canonical scenario, also the canonical map with a car (Hybrid A*, the shipped
``canonical-car`` scenario) into plan_car.png/.json. A scenario with a [robot] is planned for it with
each of the pose planners."""

from __future__ import annotations

import argparse

from gridnav.cli.common import add_common, add_schema_options, option_name, say, scenario_from
from gridnav.cli.scenario_steps import map_scenario, plan_scenario
from gridnav.config import POSE_PLANNERS, SAMPLING_PLANNERS, MappingConfig, load_scenario
from gridnav.sources.world import check_scenario

RUN_OPTIONS = ("extra_pose",)
# Every sampling planner of the registry, in its order: the assignment's first, RRT as in its
# pseudo-code and RRT* continuing to improve (their files are the canonical outputs and stay as they
# were), then RRT-Connect and Informed RRT*. The exact any-angle optimum is not a planner here: it is
# the reference line of the convergence plots, and its length is printed.
RUN_PLANNERS = SAMPLING_PLANNERS


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="everything on the scenario: mapping, then planning with RRT, RRT*, "
                                   "RRT-Connect and Informed RRT*",
                       description="Map the scenario (see `gridnav map`), then plan its query with each planner: "
                                   "plan_rrt.png/.json, plan_rrt_star.png/.json, plan_rrt_star_convergence.png, "
                                   "plan_rrt_connect.png/.json, plan_informed_rrt_star.png/.json and "
                                   "plan_informed_rrt_star_convergence.png; on the canonical scenario also "
                                   "plan_car.png/.json (the canonical map with a 20 x 10 car, Hybrid A*). A "
                                   "scenario with a [robot] is planned for it with every pose planner.")
    add_common(p)
    add_schema_options(p, MappingConfig, RUN_OPTIONS)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from(args, RUN_OPTIONS)
    check_scenario(scenario)
    mapping = map_scenario(scenario, args.out)
    if scenario.planning is None:
        say("plan: the scenario has no [planning] table: no planning")
        return 0
    code = 0
    planners = RUN_PLANNERS if scenario.robot is None else POSE_PLANNERS
    for planner in planners:
        stem = "plan_" + planner.replace("-", "_")
        with_planner = scenario.replaced_in("planning", "command line", option_name, planner=planner)
        result = plan_scenario(with_planner, args.out, stem, mapping.grid.log_odds)
        code = code or (0 if result.result.solved else 1)
    if args.scenario is None:
        result = plan_scenario(load_scenario("canonical-car"), args.out, "plan_car")
        code = code or (0 if result.result.solved else 1)
    return code
