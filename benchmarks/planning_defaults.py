"""The planners at their default settings, as a user of gridnav.plan meets them: the numbers of
docs/planning.md's section "Measured at the defaults", printed as a Markdown list after the machine's line.

    .venv/bin/python benchmarks/planning_defaults.py [--seeds N]

On the canonical problem ((70, 422) -> (658, 435), the optimum 617.49): the planner's set-up, the
first solution of RRT and RRT-Connect (median over seeds 1..N), the gap to the optimum of RRT* and
Informed RRT* after 0.1 s and 1 s (one 1 s run per seed, the best length it had by each time, seeds
1..N/2), and what --shortcut makes of RRT's first paths. On the MovingAI maps in data/movingai (every
query, step 10, goal radius 2): how many times faster RRT-Connect reaches a first solution than RRT,
the geometric mean over the queries of the ratio of their medians. Not part of `make bench`: these
are absolute times at the defaults, not the side-by-side ratios of docs/performance.md.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

import gridnav

sys.path.insert(0, str(Path(__file__).resolve().parent))
from machine import machine_description  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
MOVINGAI = ROOT / "data" / "movingai"
MOVINGAI_MAPS = (("arena.map", "arena.map.scen"), ("den312d.map", "den312d.map.scen"),
                 ("Berlin_0_256.map", "Berlin_0_256.map.scen"), ("room-32-32-4.map", "room-32-32-4-even-1.scen"))
START, GOAL = (70, 422), (658, 435)
ANYTIME_SECONDS = (0.1, 1.0)


def canonical_world() -> gridnav.OccupancyGrid:
    geometry = gridnav.GridGeometry(1000, 1000, resolution=1.0, origin=(0.5, 0.5))
    world = gridnav.OccupancyGrid(geometry)
    world.add_rectangle(250, 250, 500, 500)
    return world


def best_by(convergence: np.ndarray, seconds: float) -> float:
    """The best length a run had found by ``seconds`` (its convergence rows: iteration, time, length);
    inf without one."""
    found = convergence[convergence[:, 1] <= seconds, 2]
    return float(found.min()) if found.size else math.inf


def gcc_version() -> str:
    try:
        return "g++ " + subprocess.run(["g++", "-dumpfullversion"], capture_output=True, text=True,
                                       check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown compiler"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=20, help="seeds per measure (default 20)")
    args = parser.parse_args()
    seeds = range(1, args.seeds + 1)
    world = canonical_world()
    optimum, _ = gridnav.shortest_path(world, START, GOAL)

    first = {name: [gridnav.plan(world, START, GOAL, planner=name, seed=s) for s in seeds]
             for name in ("rrt", "rrt-connect")}
    setup_ms = 1e3 * np.median([r.setup_s for r in first["rrt-connect"]])
    shortcut = [gridnav.plan(world, START, GOAL, planner="rrt", seed=s, shortcut=True) for s in seeds]

    gaps = {}
    for name in ("rrt-star", "informed-rrt-star"):
        # A time limit alone: the run goes on until the time is up, whatever the samples.
        runs = [gridnav.plan(world, START, GOAL, planner=name, seed=s, time_limit=ANYTIME_SECONDS[-1])
                for s in range(1, args.seeds // 2 + 1)]
        gaps[name] = [100 * (np.median([best_by(r.convergence, t) for r in runs]) / optimum - 1)
                      for t in ANYTIME_SECONDS]

    ratios = []
    for map_name, scen_name in MOVINGAI_MAPS:
        grid = gridnav.read_movingai_map(str(MOVINGAI / map_name))
        for query in gridnav.read_movingai_scenario(str(MOVINGAI / scen_name)):
            median = {name: np.median([gridnav.plan(grid, query.start, query.goal, planner=name, seed=s, step=10,
                                                    goal_radius=2).time_to_first_solution_s for s in seeds])
                      for name in ("rrt", "rrt-connect")}
            ratios.append(median["rrt"] / median["rrt-connect"])

    def first_line(name: str) -> str:
        ms = 1e3 * np.median([r.time_to_first_solution_s for r in first[name]])
        samples = np.median([r.first_solution_iteration for r in first[name]])
        return f"{ms:.3g} ms ({samples:.0f} samples)"

    # The times are absolute, so the load the machine carried while they were taken goes with them.
    print(f"Machine: {machine_description(gcc_version())}; load average (1 min) {os.getloadavg()[0]:.1f} "
          f"at the end.\n")
    print(f"- **Set-up.** {setup_ms:.2g} ms on the canonical map (RRT-Connect's `setup_s`, median of {args.seeds} seeds).")
    print(f"- **First solution**, canonical problem, median of {args.seeds} seeds: RRT {first_line('rrt')}, "
          f"RRT-Connect {first_line('rrt-connect')}. On the MovingAI maps (step 10, goal radius 2, "
          f"{len(ratios)} queries x {args.seeds} seeds) RRT-Connect reaches a first solution "
          f"{math.exp(np.mean(np.log(ratios))):.2g}x faster than RRT (geometric mean).")
    star, informed = gaps["rrt-star"], gaps["informed-rrt-star"]
    print(f"- **Gap to the optimum** {optimum:.2f}, canonical problem, median of {args.seeds // 2} seeds: RRT* "
          f"{star[0]:.2f} % after 0.1 s and {star[1]:.2f} % after 1 s; Informed RRT* {informed[0]:.2f} % and "
          f"{informed[1]:.2f} %.")
    before = np.median([r.shortcut.length_before for r in shortcut])
    after = np.median([r.path_length for r in shortcut])
    print(f"- **The shortcut** takes RRT's first paths from a median {before:.1f} to {after:.1f} "
          f"({100 * (after / optimum - 1):.2f} % above the optimum) in a median "
          f"{1e3 * np.median([r.shortcut.time_s for r in shortcut]):.2g} ms.")


if __name__ == "__main__":
    main()
