"""Whether a change kept every planner's speed: the same planners, seeds and budgets run by two builds
of gridnav side by side (two Python interpreters, each with its own gridnav installed), interleaved
run by run so that machine noise hits both alike. Prints, per planner, the median time per iteration
of each build, the ratio new / old with the spread of the per-run ratios, and whether the two builds
found the same paths (the same seed must give the same path where the algorithm did not change).

    python benchmarks/planner_speed_ab.py --old OLD_VENV/bin/python --new .venv/bin/python [--seeds 15]

Each run plans the canonical problem (70, 422) -> (658, 435) for a fixed number of iterations with no
time limit, the anytime planners to the end of the budget, the others to their first solution; the
any-angle search is timed whole. A ratio near 1 within the spread is "within noise".
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys

PLANNERS = ("rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle")

# Run inside each interpreter: reads "planner seed iterations" lines, answers one JSON line each. It uses
# only the API both builds share (gridnav.plan and its result's status, iterations, elapsed time, path).
WORKER = r"""
import json, math, sys, time
import gridnav
world = gridnav.build_world(gridnav.load_scenario().world)
for line in sys.stdin:
    planner, seed, iterations = line.split()
    options = dict(planner=planner)
    if planner != "any-angle":
        options.update(seed=int(seed), max_iterations=int(iterations), time_limit=math.inf)
    if planner in ("rrt-star", "informed-rrt-star"):
        options["keep_running"] = True
    t0 = time.perf_counter()
    r = gridnav.plan(world, (70.0, 422.0), (658.0, 435.0), **options)
    wall = time.perf_counter() - t0
    print(json.dumps({"solved": r.status == "solved", "iterations": int(r.iterations), "elapsed_s": float(r.elapsed_s),
                      "wall_s": wall, "length": float(r.path_length), "path": r.path.tolist()}), flush=True)
"""


class Worker:
    def __init__(self, python: str) -> None:
        self.process = subprocess.Popen([python, "-c", WORKER], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def run(self, planner: str, seed: int, iterations: int) -> dict:
        assert self.process.stdin and self.process.stdout
        self.process.stdin.write(f"{planner} {seed} {iterations}\n")
        self.process.stdin.flush()
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"the worker {self.process.args[0]} ended")
        return json.loads(line)

    def close(self) -> None:
        assert self.process.stdin
        self.process.stdin.close()
        self.process.wait()


def per_iteration(run: dict) -> float:
    return run["elapsed_s"] / max(run["iterations"], 1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--old", required=True, help="the Python interpreter of the old build")
    parser.add_argument("--new", required=True, help="the Python interpreter of the new build")
    parser.add_argument("--seeds", type=int, default=15)
    parser.add_argument("--iterations", type=int, default=20_000, help="the iteration budget of each run")
    args = parser.parse_args()
    old, new = Worker(args.old), Worker(args.new)
    rows = []
    try:
        for planner in PLANNERS:
            for worker in (old, new):  # a first call pays for imports and caches: not measured
                worker.run(planner, args.seeds + 1, args.iterations)
            pairs = []
            for seed in range(1, args.seeds + 1):
                # The order alternates, so that neither build always runs on a cache the other warmed.
                first, second = (old, new) if seed % 2 else (new, old)
                a = first.run(planner, seed, args.iterations)
                b = second.run(planner, seed, args.iterations)
                pairs.append((a, b) if first is old else (b, a))
            old_t = [per_iteration(o) for o, _ in pairs]
            new_t = [per_iteration(n) for _, n in pairs]
            ratios = sorted(n / o for o, n in zip(old_t, new_t))
            q1, q3 = ratios[len(ratios) // 4], ratios[(3 * len(ratios)) // 4]
            same = sum(o["path"] == n["path"] for o, n in pairs)
            rows.append((planner, statistics.median(old_t), statistics.median(new_t), statistics.median(ratios), q1, q3,
                         same, len(pairs)))
    finally:
        old.close()
        new.close()
    print(f"{args.seeds} seeds, {args.iterations} iterations a run, canonical problem; time per iteration "
          f"(any-angle: the whole search)")
    print("| planner | old | new | new / old (median, quartiles of the per-run ratios) | same path |")
    print("|---|---|---|---|---|")
    for planner, o, n, ratio, q1, q3, same, total in rows:
        scale, suffix = (1e6, "us") if planner != "any-angle" else (1e3, "ms")
        print(f"| {planner} | {o * scale:.3g} {suffix} | {n * scale:.3g} {suffix} | {ratio:.3f} ({q1:.3f} - {q3:.3f}) | "
              f"{same} of {total} |")


if __name__ == "__main__":
    sys.exit(main())
