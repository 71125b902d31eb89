"""``gridnav carmen LOG --out DIR``: map a CARMEN laser log in metres; map.png, map.npz, map.yaml + map.pgm.

The log is read twice, streaming: once for the poses (to size the grid), once for the scans. A
progress bar (tqdm) counts the scans inserted on stderr when stderr is a terminal, and is left out
otherwise (a pipe or a log file gets only the one-line messages).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tqdm import tqdm

from gridnav.cli.common import add_schema_options, changes, option_name, say
from gridnav.config import CarmenMappingConfig
from gridnav.config.carmen import CARMEN_OPTIONS
from gridnav.config.planner_settings import validated
from gridnav.io.carmen_map_files import write_carmen_map_files
from gridnav.pipelines.carmen_mapping import map_carmen_log


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("carmen", help="map a CARMEN laser log in metres: map.png, map.npz, map.yaml + map.pgm",
                       description="Map the FLASER and ROBOTLASER1 scans of a CARMEN log (plain or gzipped) into "
                                   "a grid sized from its poses (their bounding box plus max range plus margin). "
                                   "Writes DIR/map.png (probabilities, y up, metres), DIR/map.npz (the grid, "
                                   "for gridnav.load_map) and DIR/map.yaml + DIR/map.pgm (a ROS map_server map).")
    p.add_argument("log", type=Path, metavar="LOG", help="the CARMEN log (.log or .log.gz)")
    p.add_argument("--out", type=Path, required=True, help="folder for the map files")
    add_schema_options(p, CarmenMappingConfig, CARMEN_OPTIONS)
    p.set_defaults(func=run)


class ScanProgress:
    """tqdm's bar of scans inserted, on stderr; disabled when stderr is not a terminal."""

    def __init__(self) -> None:
        self.bar = tqdm(unit="scan", desc="gridnav: carmen", file=sys.stderr, disable=None, leave=False,
                        dynamic_ncols=True)

    def __call__(self, done: int, total: int | None) -> None:
        if total is not None and self.bar.total != total:
            self.bar.total = total
        self.bar.update(done - self.bar.n)

    def close(self) -> None:
        self.bar.close()


def mapped_with_progress(map_source, source, config, label: str):
    """``map_source(source, config, progress)`` with a progress bar named ``label``, closed however it ends."""
    progress = ScanProgress()
    progress.bar.set_description(f"gridnav: {label}", refresh=False)
    try:
        return map_source(source, config, progress)
    finally:
        progress.close()


def grid_summary(grid, frame: str | None = None) -> str:
    """'W x H cells of R m [in frame F] (X x Y m from (ox, oy), M MB)': where a mapped grid lies and
    what it costs."""
    g = grid.geometry
    ox, oy = g.origin
    where = f" in frame {frame}" if frame else ""
    return (f"{g.width} x {g.height} cells of {g.resolution:g} m{where} ({g.width * g.resolution:.1f} x "
            f"{g.height * g.resolution:.1f} m from ({ox:.2f}, {oy:.2f}), {grid.memory_bytes / 1e6:.1f} MB)")


def run(args: argparse.Namespace) -> int:
    config = validated(CarmenMappingConfig, changes(args, CARMEN_OPTIONS), "command line", option_name)
    result = mapped_with_progress(map_carmen_log, args.log, config, "carmen")
    say(f"carmen: {args.log}: {result.report.summary()}")
    say(f"carmen: {result.survey.scans} scans mapped in {result.elapsed_s:.2f} s ({config.mode}, max range "
        f"{config.max_range:g} m, readings >= {config.no_return:g} m no-return misses) into "
        f"{grid_summary(result.grid)}")
    write_carmen_map_files(result, args.out, progress=lambda m: say(f"carmen: {m}"))
    return 0
