"""Python planners as peers of gridnav on the canonical problem (benchmarks/planning_bench.py runs
this with the interpreter that has gridnav installed and reads its JSON lines):

  - OMPL's own Python bindings (the `ompl` wheel from PyPI, a newer OMPL than Debian's libompl the C++
    bench links) with a validity checker and a motion validator written in Python, calling gridnav's
    `is_free_point` and `segment_is_free` (both ways, as the C++ adapter does): what a Python user of
    OMPL gets with gridnav's exact checks;
  - python-motion-planning's RRT, RRT-Connect and RRT* on its own `Grid`, built from the canonical
    world; it checks edges with its own line of cells between the rounded end points (not gridnav's
    exact check), so every path it returns is checked with gridnav's afterwards and the share that
    passes is reported.

Each planner's steer distance (OMPL's range, python-motion-planning's max_dist) is swept over the same
fractions of the map's diagonal as the C++ planners on a few seeds; the best is then run on more.
Seeds and budgets are small because these planners are slow (the counts are in the output).

    python benchmarks/planning_peers.py [--quick]

A missing package is reported as {"kind": "peer_missing", ...}, not an error: the peers are
benchmark-only (benchmarks/requirements-peers.txt).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import statistics
import sys
import time
from typing import Any, Callable

import numpy as np

import gridnav

START, GOAL = (70.0, 422.0), (658.0, 435.0)
DIAGONAL = math.hypot(1000.0, 1000.0)  # the canonical map's extent, 0.5 .. 1000.5 in x and y
FRACTIONS = (0.01, 0.02, 0.05, 0.1, 0.2)
FIRST_LIMIT = 2.0  # seconds: a first-solution run fails after this
BUDGETS = (0.1, 1.0)


def emit(line: dict[str, Any]) -> None:
    print(json.dumps(line), flush=True)


def canonical_world() -> gridnav.OccupancyGrid:
    world = gridnav.OccupancyGrid(gridnav.GridGeometry(1000, 1000, resolution=1.0, origin=(0.5, 0.5)))
    world.add_rectangle(250, 250, 500, 500)
    return world


WORLD = canonical_world()


def path_length(points: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def exact_valid(points: list[tuple[float, float]]) -> bool:
    """gridnav's directed exact check on every edge, from the start to the goal."""
    return len(points) >= 2 and all(gridnav.segment_is_free(WORLD, a, b) for a, b in zip(points, points[1:]))


def median_time(runs: list[dict[str, Any]]) -> float:
    return statistics.median([r["time_s"] if r["solved"] else math.inf for r in runs])


# --- OMPL's Python bindings ---------------------------------------------------------------------

def ompl_runner() -> Callable[..., dict[str, Any]]:
    import ompl.base as ob
    import ompl.geometric as og
    import ompl.util as ou

    ou.setLogLevel(ou.LogLevel.LOG_WARN) if hasattr(ou, "LogLevel") else None
    ou.RNG.setSeed(20240611)
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0.5)
    bounds.setHigh(1000.5)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: WORLD.is_free_point(s[0], s[1]))

    class ExactMotionValidator(ob.MotionValidator):
        """gridnav's exact edge check, free both ways (as cpp/ompl_adapter's)."""

        def checkMotion(self, s1: Any, s2: Any) -> bool:
            a, b = (s1[0], s1[1]), (s2[0], s2[1])
            return gridnav.segment_is_free(WORLD, a, b) and gridnav.segment_is_free(WORLD, b, a)

    validator = ExactMotionValidator(si)
    si.setMotionValidator(validator)
    si.setup()
    keep = [validator, space, bounds]  # the C++ side holds raw references to these

    def run(planner: str, fraction: float | None, limit: float) -> dict[str, Any]:
        pdef = ob.ProblemDefinition(si)
        start, goal = si.allocState(), si.allocState()
        start[0], start[1] = START
        goal[0], goal[1] = GOAL
        # The exact goal state, as an OMPL user plans to a point (the default threshold): OMPL's path
        # ends there by itself and is measured as it is.
        pdef.setStartAndGoalStates(start, goal)
        pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
        p = getattr(og, planner)(si)
        if fraction is not None:
            p.setRange(fraction * DIAGONAL)
        if hasattr(p, "setGoalBias"):
            p.setGoalBias(0.05)
        p.setProblemDefinition(pdef)
        p.setup()
        t0 = time.perf_counter()
        status = p.solve(limit)
        elapsed = time.perf_counter() - t0
        solved = pdef.hasExactSolution()
        out = {"planner": f"ompl-python-{planner.lower()}", "setting": p.getRange(), "time_s": elapsed,
               "solved": bool(solved), "status": str(status)}
        if solved:
            path = pdef.getSolutionPath()
            points = [(path.getState(i)[0], path.getState(i)[1]) for i in range(path.getStateCount())]
            if points[-1] != GOAL:
                raise RuntimeError(f"{planner}: OMPL's path ends at {points[-1]}, not at the goal state {GOAL}")
            out.update(length=path_length(points), valid=exact_valid(points))
        keep.append(pdef)
        return out

    return run


# --- python-motion-planning ---------------------------------------------------------------------

def pmp_runner() -> Callable[..., dict[str, Any]]:
    from python_motion_planning.common import TYPES, Grid
    from python_motion_planning.path_planner import RRT, RRTConnect, RRTStar

    # Its map coordinates are array indices with cell centres at integers (0 .. 999); gridnav's
    # canonical cells are centred at 1 .. 1000: a point moves by one cell between the two.
    occupied = np.asarray(WORLD.cells) != 0  # [iy, ix]
    type_map = np.where(occupied.T, TYPES.OBSTACLE, TYPES.FREE).astype(np.int8)  # [x, y]
    classes = {"rrt": RRT, "rrt-connect": RRTConnect, "rrt-star": RRTStar}

    def run(planner: str, fraction: float, limit: float) -> dict[str, Any]:
        grid = Grid(bounds=[[0, 1000], [0, 1000]], resolution=1.0, type_map=type_map.copy())
        start = (START[0] - 1, START[1] - 1)
        goal = (GOAL[0] - 1, GOAL[1] - 1)
        deadline = [math.inf]
        options: dict[str, Any] = {"max_dist": fraction * DIAGONAL, "max_sample_step": 10**9}
        if planner == "rrt-star":
            options["stop_func"] = lambda step, first, most: time.perf_counter() >= deadline[0]
        p = classes[planner](map_=grid, start=start, goal=goal, **options)
        improvements: list[tuple[float, float]] = []
        extract = p.extract_path

        def recording_extract(*args: Any, **kwargs: Any) -> Any:
            path, length, cost = extract(*args, **kwargs)
            improvements.append((time.perf_counter() - t0, length))
            return path, length, cost

        p.extract_path = recording_extract
        t0 = time.perf_counter()
        deadline[0] = t0 + limit
        path, info = p.plan()
        elapsed = time.perf_counter() - t0
        out = {"planner": f"pmp-{planner}", "setting": fraction * DIAGONAL, "time_s": elapsed,
               "solved": bool(info["success"])}
        if info["success"]:
            points = [(x + 1.0, y + 1.0) for x, y in path]
            out.update(length=path_length(points), valid=exact_valid(points), improvements=improvements,
                       first_time_s=improvements[0][0] if improvements else elapsed)
            if planner != "rrt-star":
                out["time_s"] = elapsed
        return out

    return run


def sweep_then_best(label: str, run: Callable[[float | None], dict[str, Any]], settings: list[float | None],
                    sweep_seeds: int, seeds: int) -> None:
    """First-solution planners: each setting on sweep_seeds runs, then the fastest (median time,
    failures as infinite) on `seeds` runs."""
    medians = {}
    for s in settings:
        runs = [run(s) for _ in range(sweep_seeds)]
        for r in runs:
            emit({"kind": "peer_run", "stage": "sweep", "fraction": s, **r})
        medians[s] = median_time(runs)
    best = min(settings, key=lambda s: medians[s])
    for _ in range(seeds):
        emit({"kind": "peer_run", "stage": "best", "fraction": best, **run(best)})
    emit({"kind": "peer_best", "planner": label, "fraction": best, "sweep_medians": {str(k): v for k, v in medians.items()}})


def main() -> int:
    parser = argparse.ArgumentParser(description="Python planners beside gridnav on the canonical problem.")
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    sweep_seeds, seeds = (2, 3) if args.quick else (5, 30)
    anytime_sweep_seeds, anytime_seeds = (1, 2) if args.quick else (3, 10)
    random.seed(1)  # python-motion-planning draws from the random module
    np.random.seed(1)

    try:
        import ompl  # noqa: F401
        ompl_run = ompl_runner()
    except ImportError as e:
        emit({"kind": "peer_missing", "package": "ompl", "error": str(e)})
        ompl_run = None
    if ompl_run is not None:
        from importlib.metadata import version
        emit({"kind": "peer_version", "package": "ompl", "version": version("ompl")})
        sweep_then_best("ompl-python-rrtconnect", lambda f: ompl_run("RRTConnect", f, FIRST_LIMIT),
                        [*FRACTIONS], sweep_seeds, seeds)
        # RRTstar: the range with the smallest median length after the first budget, then both budgets.
        medians = {}
        for f in FRACTIONS:
            runs = [ompl_run("RRTstar", f, BUDGETS[0]) for _ in range(anytime_sweep_seeds)]
            for r in runs:
                emit({"kind": "peer_run", "stage": "sweep", "fraction": f, "budget": BUDGETS[0], **r})
            medians[f] = statistics.median([r.get("length", math.inf) for r in runs])
        best = min(FRACTIONS, key=lambda f: medians[f])
        for b in BUDGETS:
            for _ in range(anytime_seeds if b == BUDGETS[0] else max(2, anytime_seeds // 2)):
                emit({"kind": "peer_run", "stage": "best", "fraction": best, "budget": b, **ompl_run("RRTstar", best, b)})
        emit({"kind": "peer_best", "planner": "ompl-python-rrtstar", "fraction": best,
              "sweep_medians": {str(k): v for k, v in medians.items()}})

    try:
        import python_motion_planning  # noqa: F401
        pmp_run = pmp_runner()
    except ImportError as e:
        emit({"kind": "peer_missing", "package": "python-motion-planning", "error": str(e)})
        pmp_run = None
    if pmp_run is not None:
        from importlib.metadata import version
        emit({"kind": "peer_version", "package": "python-motion-planning", "version": version("python-motion-planning")})
        pmp_sweep, pmp_seeds = (1, 2) if args.quick else (3, 10)
        # Its collision checks are numba functions compiled on their first call (seconds): once
        # untimed, as a session's first call would pay it.
        for planner in ("rrt", "rrt-connect", "rrt-star"):
            pmp_run(planner, 0.1, 0.05)
        for planner in ("rrt", "rrt-connect"):
            sweep_then_best(f"pmp-{planner}", lambda f, planner=planner: pmp_run(planner, f, FIRST_LIMIT),
                            [*FRACTIONS], pmp_sweep, pmp_seeds)
        medians = {}
        for f in FRACTIONS:
            runs = [pmp_run("rrt-star", f, BUDGETS[0]) for _ in range(pmp_sweep)]
            for r in runs:
                emit({"kind": "peer_run", "stage": "sweep", "fraction": f, "budget": BUDGETS[0], **r})
            medians[f] = statistics.median([r.get("length", math.inf) for r in runs])
        best = min(FRACTIONS, key=lambda f: medians[f])
        for _ in range(pmp_seeds // 2 or 1):
            emit({"kind": "peer_run", "stage": "best", "fraction": best, "budget": BUDGETS[-1],
                  **pmp_run("rrt-star", best, BUDGETS[-1])})
        emit({"kind": "peer_best", "planner": "pmp-rrt-star", "fraction": best,
              "sweep_medians": {str(k): v for k, v in medians.items()}})
    return 0


if __name__ == "__main__":
    sys.exit(main())
