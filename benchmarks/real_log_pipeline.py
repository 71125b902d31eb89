"""The parts of `gridnav carmen`, timed one by one in one process, for benchmarks/real_log_section.py:
the imports (the command's modules), the survey pass, parsing the log into batches, inserting the pre-parsed batches (the
same batch calls as map_carmen_log: map_scans through one ScanInserter into a grid of the same
geometry and sensor model), and writing each file (write_carmen_map_files). Prints one JSON line.

Usage: real_log_pipeline.py --log LOG --out DIR [--resolution 0.05] [--max-range 30] [--mode per-scan]
                            [--insert-repeat 5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--resolution", type=float, default=0.05)
    parser.add_argument("--max-range", type=float, default=30.0)
    parser.add_argument("--mode", default="per-scan")
    parser.add_argument("--insert-repeat", type=int, default=5, help="insertions on fresh grids (median)")
    args = parser.parse_args()

    t = time.perf_counter()
    import gridnav.cli  # noqa: F401  (what `gridnav carmen` imports before it starts: the same import time)
    from gridnav import _core
    from gridnav.config import CarmenMappingConfig
    from gridnav.formats.carmen import CarmenReport
    from gridnav.io.carmen_map_files import write_carmen_map_files
    from gridnav.pipelines.carmen_mapping import CarmenMap
    from gridnav.pipelines.mapping import map_scans
    from gridnav.sources.carmen_scans import carmen_scans, log_grid_geometry, survey_carmen_log
    from gridnav.sources.sensor import sensor_model
    import_s = time.perf_counter() - t

    config = CarmenMappingConfig(resolution=args.resolution, max_range=args.max_range, mode=args.mode)
    t = time.perf_counter()
    survey = survey_carmen_log(args.log, config.skip_bad_lines)
    survey_s = time.perf_counter() - t

    report = CarmenReport()
    t = time.perf_counter()
    batches = list(carmen_scans(args.log, config.max_range, config.no_return, config.batch_size,
                                config.skip_bad_lines, report))
    parse_s = time.perf_counter() - t

    geometry = log_grid_geometry(survey, config.resolution, config.max_range, config.margin)
    m = config.sensor_model
    model = sensor_model(m)
    insert_times = []
    for _ in range(args.insert_repeat):
        grid = _core.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
        inserter = _core.ScanInserter(model, config.mode)
        t = time.perf_counter()
        _, _, poses, _, _ = map_scans(grid, inserter, batches, config.max_range, snapshot_every=0, total=survey.scans)
        insert_times.append(time.perf_counter() - t)

    run = CarmenMap(grid, model, poses, survey, report, config, statistics.median(insert_times))
    marks = [("start", time.perf_counter())]
    write_carmen_map_files(run, args.out, progress=lambda message: marks.append((message, time.perf_counter())))
    # One entry per file written, in order: "wrote map.png" -> "map.png".
    write_s = {message.removeprefix("wrote "): t1 - t0 for (_, t0), (message, t1) in zip(marks, marks[1:])}

    rays = sum(b.ranges.size for b in batches)
    print(json.dumps({
        "scans": survey.scans,
        "rays": rays,
        "cells": geometry.width * geometry.height,
        "import_seconds": import_s,
        "survey_seconds": survey_s,
        "parse_seconds": parse_s,
        "insert_seconds": statistics.median(insert_times),
        "insert_seconds_all": insert_times,
        "write_seconds": write_s,
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
