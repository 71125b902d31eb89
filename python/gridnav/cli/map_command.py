"""``gridnav map``: map the scenario's scans; a picture per kept step, the montage and map.npz."""

from __future__ import annotations

import argparse

from gridnav.cli.common import add_common, add_schema_options, scenario_from
from gridnav.cli.scenario_steps import map_scenario
from gridnav.config import MappingConfig
from gridnav.sources.world import check_scenario

MAPPING_OPTIONS = ("extra_pose", "mode", "snapshot_every")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("map", help="map the scenario: a picture per step, map.npz",
                       description="Map the scenario's scans into a log-odds grid. Writes DIR/map_step_NN.png "
                                   "for each map kept, DIR/steps.png and DIR/map.npz.")
    add_common(p)
    add_schema_options(p, MappingConfig, MAPPING_OPTIONS)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from(args, MAPPING_OPTIONS)
    check_scenario(scenario)
    map_scenario(scenario, args.out)
    return 0
