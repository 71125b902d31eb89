"""One MovingAI sweep of the benchmark (movingai_sweep_section.py), in a process of its own: every
query of the MovingAI maps in data/movingai with the planners and seeds given, serially or on a
local dask cluster, through gridnav's sweep engine. Prints one JSON line: the wall time (the
cluster's start included), the task count, and a digest of the results without their timings (two
runs of the same seeds give the same digest wherever they ran).

Usage: movingai_sweep_run.py --journal DIR (--serial | --workers N) --planners A,B --seeds K
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from pathlib import Path

from gridnav.config.movingai_sweep import MovingAISweep
from gridnav.pipelines.movingai_runs import prepare_movingai_sweep
from gridnav.pipelines.sweep_engine import run_sweep

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data" / "movingai"
# (map, scenario): the maps of data/movingai and their scenario files.
MAPS = [("arena.map", "arena.map.scen"), ("den312d.map", "den312d.map.scen"),
        ("Berlin_0_256.map", "Berlin_0_256.map.scen"), ("room-32-32-4.map", "room-32-32-4-even-1.scen")]
TIMINGS = ("time_to_first_solution_s", "final_time_s", "improvements")


def untimed(result):
    """A task's result without what the clock decides."""
    if isinstance(result, dict):
        return {k: v for k, v in result.items() if k not in TIMINGS}
    return result


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--journal", type=Path, required=True)
    parser.add_argument("--serial", action="store_true")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--planners", required=True)
    parser.add_argument("--seeds", type=int, required=True)
    args = parser.parse_args()
    sweep = MovingAISweep(planners=tuple(args.planners.split(",")), seeds=args.seeds)
    tasks, queries = [], 0
    for map_name, scen in MAPS:
        chosen, mine = prepare_movingai_sweep(DATA / map_name, DATA / scen, sweep)
        tasks += mine
        queries += len(chosen)
    start = time.perf_counter()
    outcome = run_sweep(tasks, args.journal, serial=args.serial, workers=args.workers)
    wall = time.perf_counter() - start
    if outcome.failed or len(outcome.results) != len(tasks):
        raise SystemExit(f"movingai_sweep_run.py: failed tasks: {outcome.failed}")
    ordered = [untimed(outcome.results[t.key]) for t in tasks]
    digest = hashlib.sha256(json.dumps(ordered, sort_keys=True).encode()).hexdigest()
    runs = [outcome.results[t.key] for t in tasks if t.key.startswith("run_")]
    print(json.dumps({"seconds": wall, "tasks": len(tasks), "runs": len(runs), "queries": queries,
                      "maps": len(MAPS), "where": outcome.where, "workers": outcome.workers,
                      "retried": len(outcome.retried), "digest": digest,
                      "planning_seconds": sum(r["final_time_s"] for r in runs)}))


if __name__ == "__main__":
    main()
