"""``gridnav map``: map the scenario's scans; a picture per kept step, the montage and map.npz."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from gridnav.cli.common import add_common, add_schema_options, say, scenario_from
from gridnav.config import MappingConfig, Scenario
from gridnav.io.mapping_files import write_mapping_files
from gridnav.pipelines.mapping import MappingRun, run_mapping
from gridnav.sources.world import check_scenario

MAPPING_OPTIONS = ("extra_pose", "mode", "snapshot_every")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("map", help="map the scenario: a picture per step, map.npz",
                       description="Map the scenario's scans into a log-odds grid. Writes DIR/map_step_NN.png "
                                   "for each map kept, DIR/steps.png and DIR/map.npz.")
    add_common(p)
    add_schema_options(p, MappingConfig, MAPPING_OPTIONS)
    p.set_defaults(func=run)


def map_scenario(scenario: Scenario, out: Path) -> MappingRun:
    t0 = time.perf_counter()
    total = len(scenario.mapping.all_poses())
    result = run_mapping(scenario, progress=lambda done, n: say(f"map: scan {done}/{n} inserted"))
    say(f"map: {total} scans in {time.perf_counter() - t0:.2f} s ({scenario.mapping.mode})")
    write_mapping_files(result, out, progress=lambda m: say(f"map: {m}"))
    return result


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from(args, MAPPING_OPTIONS)
    check_scenario(scenario)
    map_scenario(scenario, args.out)
    return 0
