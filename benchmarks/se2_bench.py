"""The SE(2) peer comparison: gridnav's pose planners beside OMPL's geometric planners on a car's
scenes (`gridnav_plan_bench se2`), every run to its first solution. OMPL runs in two set-ups:
(a) "certified", gridnav's certified footprint check for its states and motions, and (b) "discrete",
what an OMPL user gets: the footprint checked at states and OMPL's default DiscreteMotionValidator.
Every returned path is checked afterwards with the certified check on each edge's curve
("colliding": curve_free fails; conservative along arcs by at most the check tolerance) and by exact
pose checks every 1/100 cell ("hit": a sampled pose collides, a collision for certain).

OMPL 1.5.2's DubinsStateSpace can abort the process (a failed assert in dubinsRSR), so the Dubins runs
of OMPL's planners run one planner and seed a process (OMPL's generator seeded from the seed, as one
process would): an abort loses that run only, counted as "aborted".

Prints a table per scene and motion model, and the ratio of gridnav's fastest planner to OMPL's
fastest in set-up (a) (median time to the first solution, a failed run counting as infinitely slow),
Reeds-Shepp, geometric mean over the scenes.

    python benchmarks/se2_bench.py [--bench-exe build/bench/gridnav_plan_bench] [--seeds 5] [--time-limit 1.5]
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_commands import run_bench  # noqa: E402

GRIDNAV = ["gridnav-rrt-connect", "gridnav-rrt", "gridnav-hybrid-a-star"]
OMPL = ["ompl-rrtconnect", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar", "ompl-kpiece1", "ompl-sst"]
# The parking gap is entered in reverse: a forward-only car cannot park.
SCENES = {"canonical-car": ["reeds-shepp", "dubins"], "parking": ["reeds-shepp"]}

Run = dict[str, Any]


def median_time(runs: list[Run]) -> float:
    """Median time to the first solution, a failed run counting as infinitely slow."""
    return statistics.median(r["time_to_first_solution_s"] if r["solved"] else math.inf for r in runs)


def fmt_time(t: float) -> str:
    return "-" if math.isinf(t) else f"{t * 1e3:.2f} ms"


def scene_runs(exe: Path, scene: str, motions: list[str], seeds: int, limit: float,
               step_fraction: float | None = None) -> tuple[Run, list[Run]]:
    """The scene's header and runs; see the module's docstring for Dubins. ``step_fraction``: gridnav's
    step as that fraction of the map's diagonal (OMPL's default range is 0.2 of it), else the scene's."""
    extra = {} if step_fraction is None else {"gridnav_step_fraction": step_fraction}
    lines = run_bench(exe, "se2", scenario=scene, planners=GRIDNAV + OMPL, motions=["reeds-shepp"], seeds=seeds,
                      time_limit=limit, **extra)
    header = next(line for line in lines if line["kind"] == "se2_scene")
    runs = [line for line in lines if line["kind"] == "se2_run"]
    if "dubins" in motions:
        runs += [line for line in run_bench(exe, "se2", scenario=scene, planners=GRIDNAV, motions=["dubins"],
                                            seeds=seeds, time_limit=limit) if line["kind"] == "se2_run"]
        for planner in OMPL:
            for seed in range(1, seeds + 1):
                try:
                    runs += [line for line in run_bench(exe, "se2", scenario=scene, planners=[planner],
                                                        motions=["dubins"], seeds=1, first_seed=seed,
                                                        time_limit=limit) if line["kind"] == "se2_run"]
                except RuntimeError:
                    for setup in ("certified", "discrete"):
                        runs.append({"planner": planner, "setup": setup, "motion": "dubins", "seed": seed,
                                     "solved": False, "aborted": True, "setting": None, "error": ""})
    return header, runs


def table(runs: list[Run]) -> list[str]:
    lines = [f"{'planner':24} {'set-up':10} {'solved':>7} {'median first':>13} {'median length':>14} "
             f"{'colliding':>10} {'hit':>5} {'setting':>8}"]
    keys = sorted({(r["planner"], r["setup"]) for r in runs},
                  key=lambda k: ((GRIDNAV + OMPL).index(k[0]), k[1]))
    for planner, setup in keys:
        group = [r for r in runs if r["planner"] == planner and r["setup"] == setup]
        solved = [r for r in group if r["solved"]]
        length = statistics.median(r["first_length"] for r in solved) if solved else math.nan
        colliding = sum(not r["certified_free"] for r in solved)
        hit = sum(not r["sampled_free"] for r in solved)
        settings = {r["setting"] for r in group if r["setting"] is not None}
        setting = f"{settings.pop():.3g}" if len(settings) == 1 else "-"
        errors = {r["error"] for r in group if r["error"]}
        aborted = sum(bool(r.get("aborted")) for r in group)
        if aborted:
            errors.add(f"{aborted} runs lost to an abort of OMPL (the process's runs of both set-ups)")
        lines.append(f"{planner:24} {setup:10} {len(solved):>3}/{len(group):<3} {fmt_time(median_time(group)):>13} "
                     f"{length:>14.2f} {f'{colliding}/{len(solved)}':>10} {hit:>5} {setting:>8}"
                     + (f"  error: {'; '.join(errors)}" if errors else ""))
    return lines


def fastest(runs: list[Run], planners: list[str], setup: str) -> tuple[str, float]:
    times = {p: median_time([r for r in runs if r["planner"] == p and r["setup"] == setup]) for p in planners
             if any(r["planner"] == p and r["setup"] == setup for r in runs)}
    best = min(times, key=lambda p: times[p])
    return best, times[best]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench-exe", type=Path, default=Path("build/bench/gridnav_plan_bench"))
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--time-limit", type=float, default=1.5, help="seconds before a run fails")
    parser.add_argument("--gridnav-step-fraction", type=float, default=None,
                        help="gridnav's step as a fraction of the map's diagonal (OMPL's default range is 0.2 of it); "
                             "default: the scene's own step")
    args = parser.parse_args()

    ratios = []
    for scene, motions in SCENES.items():
        started = time.perf_counter()
        header, runs = scene_runs(args.bench_exe, scene, motions, args.seeds, args.time_limit, args.gridnav_step_fraction)
        discrete = next((r["resolution"] for r in runs if r["setup"] == "discrete"), math.nan)
        print(f"\n== {scene}: {header['width']} x {header['height']} cells of {header['resolution']:g}, "
              f"{header['footprint']}, R {header['turning_radius']:g}, gridnav step {header['step']:g}, "
              f"goal radius {header['goal_radius']:g}; OMPL's discrete check every {discrete:.3g} world units; "
              f"{args.seeds} seeds, limit {args.time_limit:g} s ({time.perf_counter() - started:.0f} s wall)")
        for motion in motions:
            print(f"-- {motion}")
            print("\n".join(table([r for r in runs if r["motion"] == motion])))
        rs = [r for r in runs if r["motion"] == "reeds-shepp"]
        g_name, g_time = fastest(rs, GRIDNAV, "gridnav")
        o_name, o_time = fastest(rs, OMPL, "certified")
        ratio = g_time / o_time
        ratios.append(ratio)
        print(f"fastest (reeds-shepp): gridnav {g_name} {fmt_time(g_time)}, OMPL (a) {o_name} {fmt_time(o_time)}: "
              f"ratio {ratio:.3g}")
    finite = [r for r in ratios if math.isfinite(r) and r > 0]
    if len(finite) == len(ratios):
        print(f"\ngridnav fastest / OMPL fastest (a), geometric mean over {len(ratios)} scenes: "
              f"{math.exp(sum(map(math.log, finite)) / len(finite)):.3g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
