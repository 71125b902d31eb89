"""The Python steps of the planning benchmarks (benchmarks/planning_bench.py runs them with the
interpreter that has gridnav installed, and reads their JSON lines):

    python benchmarks/planning_python.py export-willow DIR
        The Willow Garage ROS map as a planning problem for gridnav_plan_bench, which reads no YAML or
        PGM: the grid gridnav plans on (unknown cells occupied, obstacles inflated by the robot's
        radius of 0.2 m, as the README's command) written as a MovingAI-style DIR/willow.map, and the
        README's query converted from metres to the map's cells.

    python benchmarks/planning_python.py end-to-end [--calls N]
        A whole gridnav.plan(world, (70, 422), (658, 435), planner="rrt-connect") call on the
        canonical world, set-up included, timed N times.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import gridnav

ROOT = Path(__file__).resolve().parent.parent
WILLOW_YAML = ROOT / "data" / "ros_maps" / "willow_garage" / "willow-2010-02-18-0.10.yaml"
WILLOW_START_M = (41.8, 39.8)  # the README's query, metres in the map frame
WILLOW_GOAL_M = (30.0, 8.8)
WILLOW_ROBOT_RADIUS_M = 0.2
CANONICAL_START, CANONICAL_GOAL = (70, 422), (658, 435)


def emit(line: dict) -> None:
    print(json.dumps(line), flush=True)


def export_willow(out_dir: Path) -> None:
    """Array cell (ix, iy) of the grid becomes map column ix, row iy: the MovingAI reader puts the
    centre of that cell at the point (ix, iy), so a point (x, y) in metres is the point
    ((x - origin_x) / resolution - 0.5, (y - origin_y) / resolution - 0.5) in cells, and every length
    is the length in metres over the resolution. (The file's rows run in the array's order, so the map
    frame's y-up reads as the file's rows downward; the geometry is the same, only named in cells.)"""
    loaded = gridnav.load_map(WILLOW_YAML)
    grid = gridnav.inflate_obstacles(loaded.occupancy(unknown="occupied"), WILLOW_ROBOT_RADIUS_M)
    g = grid.geometry
    cells = np.asarray(grid.cells) != 0  # [iy, ix], True where occupied
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "willow.map"
    rows = ["".join("@" if c else "." for c in row) for row in cells]
    path.write_text(f"type octile\nheight {g.height}\nwidth {g.width}\nmap\n" + "\n".join(rows) + "\n")

    def to_cells(p: tuple[float, float]) -> tuple[float, float]:
        ox, oy = g.origin
        return ((p[0] - ox) / g.resolution - 0.5, (p[1] - oy) / g.resolution - 0.5)

    # The optimum in metres on the grid in metres, to check the export: the bench's optimum in cells
    # times the resolution must equal it.
    optimum_m = gridnav.any_angle_optimum(grid, WILLOW_START_M, WILLOW_GOAL_M).length
    emit({"kind": "willow", "map": str(path), "width": g.width, "height": g.height, "resolution": g.resolution,
          "start": to_cells(WILLOW_START_M), "goal": to_cells(WILLOW_GOAL_M), "start_m": WILLOW_START_M,
          "goal_m": WILLOW_GOAL_M, "robot_radius_m": WILLOW_ROBOT_RADIUS_M, "optimum_m": optimum_m,
          "occupied_cells": int(cells.sum())})


def canonical_world() -> gridnav.OccupancyGrid:
    world = gridnav.OccupancyGrid(gridnav.GridGeometry(1000, 1000, resolution=1.0, origin=(0.5, 0.5)))
    world.add_rectangle(250, 250, 500, 500)
    return world


def end_to_end(calls: int) -> None:
    """The call exactly as a user writes it (its default seed, so every call plans the same tree),
    then the same with seeds 1..N, so that the time is not that of one lucky tree."""
    world = canonical_world()
    for _ in range(3):  # warm the caches and the import's lazy parts, as a session's first calls would
        gridnav.plan(world, CANONICAL_START, CANONICAL_GOAL, planner="rrt-connect")
    for label, seeds in (("default_seed", [None] * calls), ("seeds", list(range(1, calls + 1)))):
        times, setup, planning = [], [], []
        for seed in seeds:
            options = {} if seed is None else {"seed": seed}
            t0 = time.perf_counter()
            r = gridnav.plan(world, CANONICAL_START, CANONICAL_GOAL, planner="rrt-connect", **options)
            times.append(time.perf_counter() - t0)
            if r.status != "solved":
                raise RuntimeError(f"gridnav.plan rrt-connect: {r.status} (seed {seed})")
            setup.append(r.setup_s)
            planning.append(r.elapsed_s)
        emit({"kind": "end_to_end", "variant": label, "times_s": times, "setup_s": setup, "plan_s": planning})
    # The exact optimum from Python, for the same call's cost in C++ (gridnav_plan_bench optimum).
    times = []
    for _ in range(calls // 10 or 1):
        t0 = time.perf_counter()
        length = gridnav.any_angle_optimum(world, CANONICAL_START, CANONICAL_GOAL).length
        times.append(time.perf_counter() - t0)
    emit({"kind": "any_angle_python", "times_s": times, "length": length})


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    export = sub.add_parser("export-willow")
    export.add_argument("out_dir", type=Path)
    e2e = sub.add_parser("end-to-end")
    e2e.add_argument("--calls", type=int, default=300)
    args = parser.parse_args()
    if args.command == "export-willow":
        export_willow(args.out_dir)
    else:
        end_to_end(args.calls)
    return 0


if __name__ == "__main__":
    sys.exit(main())
