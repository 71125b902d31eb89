"""The planning benchmarks: every planner at its own best setting, gridnav's against OMPL's, on the
canonical problem, the MovingAI maps and a real ROS map; Python peers; the exact optimum's time and a
whole Python planning call; OMPL's nearest-neighbour structures and the planners' scaling.

`planning(ctx)` is a section of the report (section_protocol.py): it runs gridnav_plan_bench
(benchmarks/planning/*.cpp), benchmarks/planning_python.py and benchmarks/planning_peers.py, and
returns the markdown (tables, links to the PNG figures it saves in ctx.out_dir), the headline figures
nested under {"planning": {...}} and the planning targets. Run as a script it prints them:

    python benchmarks/planning_bench.py [--bench-exe build/bench/gridnav_plan_bench] [--docs-dir docs] [--quick]

Why a sweep: a steer distance (OMPL's range) that suits one planner handicaps another (OMPL's default
range is 0.2 of the map's diagonal, gridnav's 25 cells on the 1000-cell canonical map), so each planner
runs at each of a few settings on a few seeds, and is then compared at the setting that is best for the
measure at hand, on more seeds. Every planner gets the same goal bias (0.05), goal region and
gridnav's exact validity checks (gridnav/ompl_exact_checks.hpp); the planners of one problem run
interleaved, seed by seed, in one process, so that machine noise hits all of them alike. Read the
ratios; absolute times are context only.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_commands import run_bench, run_json_lines  # noqa: E402
from bench_statistics import geometric_mean, median, power_law_fit  # noqa: E402
from planning_plots import plot_convergence, plot_first_solutions, plot_nearest, plot_scaling  # noqa: E402
from report_format import format_number, format_percent, markdown_table  # noqa: E402
from section_protocol import Context, Section, TargetCheck  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BENCH_DIR = Path(__file__).resolve().parent
MOVINGAI_DIR = ROOT / "data" / "movingai"

# (map, scenario): each scenario file holds the map's two longest queries (data/movingai).
MOVINGAI = [
    ("arena.map", "arena.map.scen"),
    ("den312d.map", "den312d.map.scen"),
    ("Berlin_0_256.map", "Berlin_0_256.map.scen"),
    ("room-32-32-4.map", "room-32-32-4-even-1.scen"),
]
MOVINGAI_QUERIES = (0, 1)
MOVINGAI_ANYTIME_QUERY = 1  # the longest query of each map (query 0 is nearly the same): the anytime planners run on it
MOVINGAI_GOAL_RADIUS = 2.0  # cells, every planner alike (the canonical problem keeps its 10)
# gridnav's defaults on a map from a file (gridnav plan --map): the canonical step 25 and goal radius
# 10 times the map's larger side over 1000 (python/gridnav/pipelines/map_planning.py).
CANONICAL_STEP, CANONICAL_GOAL_RADIUS, CANONICAL_SIDE = 25.0, 10.0, 1000.0
# The canonical square obstacle's extent, in x and in y alike: cells 250..500 (docs/conventions.md).
CANONICAL_SQUARE = (249.5, 500.5)

# The settings swept: steer distances (OMPL's range) as fractions of the map's diagonal, OMPL's
# default range being 0.2 of it (OMPL's SelfConfig: 0.2 of the space's maximum extent, which for a
# rectangle of the plane is its diagonal); the BIT* family has no range, so its samples per batch
# (OMPL's default 100).
FRACTIONS = (0.01, 0.02, 0.05, 0.1, 0.2)
OMPL_DEFAULT_FRACTION = 0.2
BATCHES = (25, 100, 400)
OMPL_DEFAULT_BATCH = 100

FIRST_PLANNERS = ["gridnav-rrt", "gridnav-rrt-connect", "ompl-rrt", "ompl-rrtconnect"]
GRIDNAV_FIRST = ["gridnav-rrt", "gridnav-rrt-connect"]
GRIDNAV_ANYTIME = ["gridnav-rrt-star", "gridnav-informed-rrt-star"]
OMPL_ANYTIME = ["ompl-rrtstar", "ompl-informed-rrtstar", "ompl-sorrtstar", "ompl-bitstar", "ompl-abitstar",
                "ompl-aitstar"]
ANYTIME_PLANNERS = GRIDNAV_ANYTIME + OMPL_ANYTIME
BATCH_PLANNERS = {"ompl-bitstar", "ompl-abitstar", "ompl-aitstar"}
LABELS = {
    "gridnav-rrt": "gridnav RRT",
    "gridnav-rrt-connect": "gridnav RRT-Connect",
    "gridnav-rrt-star": "gridnav RRT*",
    "gridnav-informed-rrt-star": "gridnav Informed RRT*",
    "ompl-rrt": "OMPL RRT",
    "ompl-rrtconnect": "OMPL RRTConnect",
    "ompl-rrtstar": "OMPL RRTstar",
    "ompl-informed-rrtstar": "OMPL InformedRRTstar",
    "ompl-sorrtstar": "OMPL SORRTstar",
    "ompl-bitstar": "OMPL BITstar",
    "ompl-abitstar": "OMPL ABITstar",
    "ompl-aitstar": "OMPL AITstar",
}

SEEDS = 30  # at the best settings
SWEEP_SEEDS = 10  # to choose them
BUDGETS = (0.1, 1.0)  # seconds: the anytime planners' gap after each
FIRST_SOLUTION_LIMIT = 1.0  # seconds: a planner that stops at its first solution fails after this
# At 1 s on the MovingAI queries only gridnav's better anytime planner and OMPL's two best at 0.1 s run
# (30 runs of 1 s per planner and query are what the run's time allows); on the canonical problem all.
MOVINGAI_LONG_OMPL = 2
OPTIMUM_REPEAT = 30
END_TO_END_CALLS = 300
TARGET_FIRST_RATIO = 2.0
TARGET_GAP_RATIO = 0.5
TARGET_ANY_ANGLE_MS = 10.0
TARGET_END_TO_END_MS = 1.0

# Targets of the earlier design (every planner at one steer distance), which these replace; run_all.py
# drops their rows from the targets table when this section is rewritten.
RETIRED_TARGETS = [
    "canonical, gap after 0.1 s: gridnav RRT* <= 1/2 OMPL RRTstar",
    "canonical, gap after 1 s: gridnav RRT* <= 1/2 OMPL RRTstar",
    "MovingAI: gridnav RRT's time to first solution <= 1/3 OMPL RRT's",
    "MovingAI: gridnav RRT's success rate no lower than OMPL RRT's",
]

NEAREST_SIZES = [1000, 3000, 10000, 30000, 100000]
NEAREST_QUERIES = 5000
NEAREST_LINEAR_QUERIES = 200  # the linear scan costs O(size) per query
SCALING_ITERATIONS = [1000, 3000, 10000, 30000, 100000]
SCALING_SEEDS = 3


@dataclass
class Problem:
    """One planning query and what the sweep needs to know of it."""

    name: str
    options: dict[str, Any]  # gridnav_plan_bench's PROBLEM options
    diagonal: float  # of the map's extent, world units: the unit of the steer distances swept
    default_step: float  # gridnav's default steer distance on this map
    kind: str  # "canonical", "movingai" or "willow"
    anytime: bool = False  # the anytime planners run on it too
    info: dict[str, Any] = field(default_factory=dict)  # the bench's problem line


def movingai_size(map_name: str) -> tuple[int, int]:
    """(width, height) from a .map header."""
    header = dict(line.split() for line in (MOVINGAI_DIR / map_name).read_text().splitlines()[1:3])
    return int(header["width"]), int(header["height"])


def map_default(side: float, canonical_value: float) -> float:
    return canonical_value * side / CANONICAL_SIDE


def problems(willow: dict[str, Any], quick: bool) -> list[Problem]:
    out = [Problem("canonical", {"problem": "canonical"}, math.hypot(1000, 1000), CANONICAL_STEP, "canonical",
                   anytime=True)]
    for map_name, scen_name in MOVINGAI[:1] if quick else MOVINGAI:
        width, height = movingai_size(map_name)
        step = map_default(max(width, height), CANONICAL_STEP)
        for q in (MOVINGAI_ANYTIME_QUERY,) if quick else MOVINGAI_QUERIES:
            out.append(Problem(f"{map_name}#{q}", {"map": MOVINGAI_DIR / map_name, "scen": MOVINGAI_DIR / scen_name,
                                                   "query": q, "step": step, "goal_radius": MOVINGAI_GOAL_RADIUS},
                               math.hypot(width, height), step, "movingai", anytime=q == MOVINGAI_ANYTIME_QUERY))
    side = max(willow["width"], willow["height"])
    step = map_default(side, CANONICAL_STEP)
    out.append(Problem("willow", {"map": willow["map"], "start": willow["start"], "goal": willow["goal"], "step": step,
                                  "goal_radius": map_default(side, CANONICAL_GOAL_RADIUS)},
                       math.hypot(willow["width"], willow["height"]), step, "willow", anytime=True))
    return out


# --- settings -------------------------------------------------------------------------------------

def configs(planner: str, p: Problem) -> list[str]:
    """Every setting swept, as gridnav_plan_bench spells it; the bare name is the planner's default
    (gridnav: the problem's step; OMPL: its own default, which for a range is the 0.2 of the sweep)."""
    if planner in BATCH_PLANNERS:
        return [planner if b == OMPL_DEFAULT_BATCH else f"{planner}@{b}" for b in BATCHES]
    steps = [planner if f == OMPL_DEFAULT_FRACTION and planner.startswith("ompl-") else f"{planner}@{f * p.diagonal:.9g}"
             for f in FRACTIONS]
    return ([planner] if planner.startswith("gridnav-") else []) + steps


def default_config(planner: str) -> str:
    return planner


def setting_text(run: dict[str, Any], p: Problem) -> str:
    """A run's setting as the report names it: the steer distance as a fraction of the diagonal (and
    in cells), or the samples per batch."""
    if run["planner"] in BATCH_PLANNERS:
        return f"{run['setting']:g}/batch"
    return f"{run['setting'] / p.diagonal:.3g} diag ({run['setting']:.3g})"


# --- runs and their statistics --------------------------------------------------------------------

@dataclass
class Runs:
    """Every run of one gridnav_plan_bench compare call, by config."""

    problem: dict[str, Any]
    runs: list[dict[str, Any]]

    def of(self, config: str) -> list[dict[str, Any]]:
        return [r for r in self.runs if r["config"] == config]

    def merged(self, other: "Runs") -> "Runs":
        return Runs(self.problem, self.runs + other.runs)


# OMPL 1.5.2's AIT* can abort its process on an internal assertion (AITstar.cpp,
# performForwardSearchIteration). So AIT* runs one seed per process (gridnav_plan_bench --first-seed,
# which also seeds OMPL's generator from the seed), and a run whose process aborts counts as failed
# (crashed); the other planners stay interleaved in one process.
CRASH_PRONE = ("ompl-aitstar",)


def crashed_run(config: str, problem: str, seed: int, budget: float) -> dict[str, Any]:
    planner, _, value = config.partition("@")
    return {"kind": "run", "problem": problem, "planner": planner, "config": config,
            "setting": float(value) if value else float(OMPL_DEFAULT_BATCH), "seed": seed, "solved": False,
            "path_valid": False, "time_to_first_solution_s": None, "first_length": None, "final_length": None,
            "iterations": 0, "vertices": 0, "elapsed_s": budget, "setup_s": 0.0, "improvements": [], "crashed": True}


def compare(exe: Path, p: Problem, config_list: list[str], budget: float, seeds: int) -> Runs:
    def bench(planners: list[str], first_seed: int = 1, count: int = seeds) -> list[dict[str, Any]]:
        return run_bench(exe, "compare", **p.options, planners=planners, seeds=count, first_seed=first_seed,
                         first_limit=FIRST_SOLUTION_LIMIT, budget=budget)

    apart = [c for c in config_list if c.split("@")[0] in CRASH_PRONE]
    together = [c for c in config_list if c not in apart]
    lines = bench(together) if together else []
    problem = lines[0] if lines else None
    for config in apart:
        for seed in range(1, seeds + 1):
            try:
                own = bench([config], seed, 1)
            except RuntimeError as e:
                if "failed (-6)" not in str(e):  # SIGABRT: the assertion; anything else is a real error
                    raise
                own = [crashed_run(config, p.name, seed, budget)]
            problem = problem or next((line for line in own if line["kind"] == "problem"), None)
            lines += [line for line in own if line["kind"] == "run"]
    if problem is None:
        problem = run_bench(exe, "compare", **p.options, planners=["gridnav-rrt"], seeds=1)[0]
    lines = [problem] + [line for line in lines if line["kind"] == "run"]
    runs = lines[1:]
    invalid = [r for r in runs if r["solved"] and not r["path_valid"]]
    if invalid:
        raise RuntimeError(f"{len(invalid)} paths fail gridnav's exact check: {invalid[0]}")
    for r in runs:
        # An anytime run's trace must end at the path it returns: the gaps read from the trace are
        # those of paths the planner would have returned. AIT* may return one of its exact solutions
        # that is a little longer than the best it added to the problem definition: its trace is then
        # capped at the returned length (counted as `capped`), which is what the planner gives its user.
        if not (r["solved"] and r["improvements"]):
            continue
        end, final = r["improvements"][-1][1], r["final_length"]
        if abs(end - final) <= 1e-6 * final:
            continue
        if r["planner"] in BATCH_PLANNERS and end < final:
            r["improvements"] = [[t, max(length, final)] for t, length in r["improvements"]]
            r["capped"] = True
        else:
            raise RuntimeError(f"{r['config']} on {r['problem']}: trace ends at {end}, path {final}")
        if r["planner"].startswith("ompl-") and r["config"] == r["planner"] and r["planner"] not in BATCH_PLANNERS:
            if abs(r["setting"] - OMPL_DEFAULT_FRACTION * p.diagonal) > 1e-9 * p.diagonal:
                raise RuntimeError(f"OMPL's default range {r['setting']} is not {OMPL_DEFAULT_FRACTION} of the diagonal")
    return Runs(lines[0], runs)


def quantile(values: list[float], q: float) -> float:
    """Linear interpolation between order statistics (numpy's default); an infinite neighbour gives inf."""
    v = sorted(values)
    if not v:
        return math.nan
    at = q * (len(v) - 1)
    lo, hi = math.floor(at), math.ceil(at)
    if lo == hi or v[lo] == v[hi]:
        return v[lo]
    if math.isinf(v[hi]):
        return math.inf
    return v[lo] + (v[hi] - v[lo]) * (at - lo)


def spread(values: list[float], scale: float = 1.0, digits: int = 3) -> str:
    """'median [q1, q3]' of the values times scale."""
    return (f"{format_number(scale * median(values), digits)} "
            f"[{format_number(scale * quantile(values, 0.25), digits)}, {format_number(scale * quantile(values, 0.75), digits)}]")


def first_time(r: dict[str, Any]) -> float:
    return r["time_to_first_solution_s"] if r["solved"] else math.inf


def success_rate(runs: list[dict[str, Any]]) -> float:
    return sum(r["solved"] for r in runs) / len(runs) if runs else math.nan


def length_at(r: dict[str, Any], t: float) -> float:
    """The path an anytime run would have returned had it stopped after t seconds; inf without one."""
    lengths = [length for when, length in r["improvements"] if when <= t]
    return lengths[-1] if lengths else math.inf


def gaps(runs: list[dict[str, Any]], optimum: float, t: float) -> list[float]:
    return [(length_at(r, t) - optimum) / optimum for r in runs]


def median_first(runs: list[dict[str, Any]]) -> float:
    return median([first_time(r) for r in runs])


def best_first_config(sweep: Runs, planner: str, p: Problem) -> str:
    """The setting with the highest success rate, then the shortest median time to a first solution."""
    return min(configs(planner, p), key=lambda c: (-success_rate(sweep.of(c)), median_first(sweep.of(c))))


def best_anytime_config(sweep: Runs, planner: str, p: Problem, optimum: float, t: float) -> str:
    """The setting with the smallest median gap after t seconds."""
    return min(configs(planner, p), key=lambda c: median(gaps(sweep.of(c), optimum, t)))


def canonical_reference(problem: dict[str, Any]) -> float:
    """The canonical optimum worked out by hand, to check the visibility-graph search: the start lies
    left of the square and the goal right of it, so the shortest path runs to a corner of the square's
    left side, along its top or bottom side, and from the corner there to the goal."""
    lo, hi = CANONICAL_SQUARE
    start, goal = (problem["start_x"], problem["start_y"]), (problem["goal_x"], problem["goal_y"])
    assert start[0] < lo and goal[0] > hi, "the start left of the square, the goal right of it"
    return min(math.dist(start, (lo, y)) + (hi - lo) + math.dist((hi, y), goal) for y in (lo, hi))


@dataclass
class ProblemResult:
    """One problem's sweep, the settings chosen from it and the runs at those settings."""

    p: Problem
    optimum: float
    first_sweep: Runs
    first_best: dict[str, str]  # planner -> config
    first_final: Runs
    anytime_sweep: Runs | None = None
    anytime_best: dict[str, str] = field(default_factory=dict)
    anytime_final: dict[float, Runs] = field(default_factory=dict)  # budget -> runs at the chosen settings

    def final_runs(self, planner: str, t: float) -> list[dict[str, Any]]:
        """The runs at the planner's chosen setting that lasted at least t seconds (the shortest such
        budget that ran it): [] where it did not run that long."""
        cfg = self.anytime_best[planner]
        for b in sorted(self.anytime_final):
            if b >= t and self.anytime_final[b].of(cfg):
                return self.anytime_final[b].of(cfg)
        return []

    def final_gap(self, planner: str, t: float) -> float:
        runs = self.final_runs(planner, t)
        return median(gaps(runs, self.optimum, t)) if runs else math.nan


def run_problem(exe: Path, p: Problem, budgets: tuple[float, ...], sweep_seeds: int, seeds: int,
                log: Any) -> ProblemResult:
    optimum = run_bench(exe, "optimum", **p.options)[0]["length"]
    log(f"  {p.name}: first-solution sweep")
    first_configs = [c for planner in FIRST_PLANNERS for c in configs(planner, p)]
    first_sweep = compare(exe, p, first_configs, budgets[0], sweep_seeds)
    p.info = first_sweep.problem
    first_best = {planner: best_first_config(first_sweep, planner, p) for planner in FIRST_PLANNERS}
    first_final = compare(exe, p, list(first_best.values()), budgets[0], seeds)
    result = ProblemResult(p, optimum, first_sweep, first_best, first_final)
    if not p.anytime:
        return result
    short, long = budgets
    log(f"  {p.name}: anytime sweep at {short:g} s")
    anytime_configs = [c for planner in ANYTIME_PLANNERS for c in configs(planner, p)]
    sweep = compare(exe, p, anytime_configs, short, sweep_seeds)
    result.anytime_sweep = sweep
    result.anytime_best = {planner: best_anytime_config(sweep, planner, p, optimum, short) for planner in ANYTIME_PLANNERS}
    best = list(result.anytime_best.values())
    if p.kind == "canonical":
        log(f"  {p.name}: every anytime planner at its chosen setting, {long:g} s")
        result.anytime_final[long] = compare(exe, p, best, long, seeds)
        return result
    log(f"  {p.name}: every anytime planner at its chosen setting, {short:g} s")
    result.anytime_final[short] = compare(exe, p, best, short, seeds)
    if p.kind == "movingai":
        g = min(GRIDNAV_ANYTIME, key=lambda planner: result.final_gap(planner, short))
        o = sorted(OMPL_ANYTIME, key=lambda planner: result.final_gap(planner, short))[:MOVINGAI_LONG_OMPL]
        log(f"  {p.name}: {', '.join([g, *o])} at {long:g} s")
        result.anytime_final[long] = compare(exe, p, [result.anytime_best[x] for x in [g, *o]], long, seeds)
    return result


def all_runs(pr: ProblemResult) -> list[dict[str, Any]]:
    out = pr.first_sweep.runs + pr.first_final.runs
    if pr.anytime_sweep:
        out += pr.anytime_sweep.runs + [r for runs in pr.anytime_final.values() for r in runs.runs]
    return out


def check_optimum(pr: ProblemResult) -> None:
    """No planner may beat the optimum: a shorter path would prove the visibility graph wrong."""
    shortest = min((r["final_length"] for r in all_runs(pr) if r["solved"]), default=math.inf)
    if shortest < pr.optimum * (1 - 1e-9):
        raise RuntimeError(f"{pr.p.name}: a path of {shortest} beats the optimum {pr.optimum}")


def optimum_table(results: list[ProblemResult], canonical_by_hand: float) -> str:
    rows = []
    for pr in results:
        info, p = pr.p.info, pr.p
        octile = info["octile_length"]
        if p.kind == "canonical":
            reference = f"{canonical_by_hand:.4f} (around the square, by hand)"
        elif octile is None:
            reference = "the same search in metres from Python, x 10"
        else:
            reference = f"{octile:.4f} (8-connected, .scen)"
        query = f"({info['start_x']:g}, {info['start_y']:g}) -> ({info['goal_x']:g}, {info['goal_y']:g})"
        rows.append([p.name, f"{info['width']} x {info['height']}", f"{info['free_fraction']:.0%}", query,
                     format_number(p.diagonal, 4), f"{format_number(p.default_step, 3)} / {format_number(info['goal_radius'], 3)}",
                     f"{pr.optimum:.4f}", reference])
    return markdown_table(["problem", "cells", "free", "query (cells)", "diagonal", "gridnav's step / goal radius",
                           "any-angle optimum", "reference"], rows)


def first_solution_analysis(results: list[ProblemResult]) -> tuple[str, dict[str, Any], str, list[str]]:
    """The first-solution table, the headline figures, gridnav's fastest planner and the queries where
    its success rate is below OMPL RRTConnect's."""
    rows = []
    ratios: dict[str, list[float]] = {g: [] for g in GRIDNAV_FIRST}
    per_query: dict[str, dict[str, Any]] = {}
    for pr in results:
        base = median_first(pr.first_final.of(pr.first_best["ompl-rrtconnect"]))
        for planner in FIRST_PLANNERS:
            d_runs = pr.first_sweep.of(default_config(planner))
            b_runs = pr.first_final.of(pr.first_best[planner])
            t = median_first(b_runs)
            if planner in ratios:
                ratios[planner].append(base / t)
            rows.append([pr.p.name, LABELS[planner], setting_text(d_runs[0], pr.p),
                         format_number(1e3 * median_first(d_runs)), f"{success_rate(d_runs):.0%}",
                         setting_text(b_runs[0], pr.p), spread([first_time(r) for r in b_runs], 1e3),
                         f"{success_rate(b_runs):.0%}", format_number(base / t)])
    fastest = max(GRIDNAV_FIRST, key=lambda g: geometric_mean(ratios[g]))
    worse = []
    for pr, ratio in zip(results, ratios[fastest]):
        mine = success_rate(pr.first_final.of(pr.first_best[fastest]))
        theirs = success_rate(pr.first_final.of(pr.first_best["ompl-rrtconnect"]))
        if mine < theirs:
            worse.append(pr.p.name)
        per_query[pr.p.name] = {"ratio": ratio, "success": mine, "ompl_rrtconnect_success": theirs,
                                "gridnav_setting": pr.first_final.of(pr.first_best[fastest])[0]["setting"],
                                "ompl_rrtconnect_setting": pr.first_final.of(pr.first_best["ompl-rrtconnect"])[0]["setting"]}
    headline = {"first_solution_vs_ompl_rrtconnect": geometric_mean(ratios[fastest]),
                "first_solution_vs_ompl_rrtconnect_min": min(ratios[fastest]),
                "first_solution_planner": fastest,
                "first_solution_vs_ompl_rrtconnect_by_planner": {g: geometric_mean(v) for g, v in ratios.items()},
                "first_solution_queries": per_query}
    header = ["query", "planner", "default setting", "default: median ms (sweep)", "success",
              "best setting", "best: median ms [IQR]", "success", "OMPL RRTConnect (best) / this"]
    return markdown_table(header, rows), headline, fastest, worse


def anytime_table(results: list[ProblemResult], budgets: tuple[float, ...]) -> str:
    rows = []
    short = budgets[0]
    for pr in results:
        if not pr.p.anytime:
            continue
        for planner in ANYTIME_PLANNERS:
            d_runs = pr.anytime_sweep.of(default_config(planner))
            b_runs = pr.final_runs(planner, short)
            cells = []
            for t in budgets:
                runs = pr.final_runs(planner, t)
                cells.append(spread(gaps(runs, pr.optimum, t), 100, 3) if runs else "-")
            rows.append([pr.p.name, LABELS[planner], setting_text(d_runs[0], pr.p),
                         format_percent(median(gaps(d_runs, pr.optimum, short))), setting_text(b_runs[0], pr.p),
                         format_number(1e3 * median_first(b_runs)), *cells])
    header = ["problem", "planner", "default setting", f"default: gap after {short:g} s (sweep)", "best setting",
              "first solution (ms)", *(f"gap after {t:g} s, % [IQR]" for t in budgets)]
    return markdown_table(header, rows)


def best_against_best(results: list[ProblemResult], budgets: tuple[float, ...]) -> tuple[str, dict[str, Any]]:
    """Per problem and budget: gridnav's better anytime planner against OMPL's best, both at their
    chosen settings, at equal time."""
    rows = []
    per_problem: dict[str, dict[str, Any]] = {}
    for pr in results:
        if not pr.p.anytime:
            continue
        entry: dict[str, Any] = {}
        for t in budgets:
            g_gaps = {x: pr.final_gap(x, t) for x in GRIDNAV_ANYTIME}
            o_gaps = {x: pr.final_gap(x, t) for x in OMPL_ANYTIME}
            g_gaps = {k: v for k, v in g_gaps.items() if not math.isnan(v)}
            o_gaps = {k: v for k, v in o_gaps.items() if not math.isnan(v)}
            if not g_gaps or not o_gaps:
                continue
            g = min(g_gaps, key=g_gaps.get)
            o = min(o_gaps, key=o_gaps.get)
            ratio = g_gaps[g] / o_gaps[o] if o_gaps[o] > 0 and math.isfinite(o_gaps[o]) else (
                0.0 if math.isinf(o_gaps[o]) and math.isfinite(g_gaps[g]) else math.nan)
            entry[f"{t:g}s"] = {"ratio": ratio, "gridnav_planner": g, "gridnav_gap": g_gaps[g], "ompl_planner": o,
                                "ompl_gap": o_gaps[o], "gaps": {**g_gaps, **o_gaps}}
            rows.append([pr.p.name, f"{t:g} s", f"{LABELS[g]}: {format_percent(g_gaps[g])}",
                         f"{LABELS[o]}: {format_percent(o_gaps[o])}", format_number(ratio),
                         f"{len(o_gaps)} of {len(OMPL_ANYTIME)}"])
        per_problem[pr.p.name] = entry
    return markdown_table(["problem", "time", "gridnav's best (median gap)", "OMPL's best (median gap)",
                           "gridnav / OMPL", "OMPL planners run this long"], rows), per_problem


def sweep_cost(results: list[ProblemResult]) -> tuple[dict[str, float], dict[str, int]]:
    seconds = {"first-solution sweep": 0.0, "first solution, best settings": 0.0, "anytime sweep": 0.0,
               "anytime, best settings": 0.0}
    counts = dict.fromkeys(seconds, 0)
    for pr in results:
        stages = [("first-solution sweep", pr.first_sweep), ("first solution, best settings", pr.first_final)]
        if pr.anytime_sweep:
            stages.append(("anytime sweep", pr.anytime_sweep))
            stages += [("anytime, best settings", runs) for runs in pr.anytime_final.values()]
        for name, runs in stages:
            seconds[name] += sum(r["elapsed_s"] for r in runs.runs)
            counts[name] += len(runs.runs)
    return seconds, counts


def peers_section(lines: list[dict[str, Any]], canon: ProblemResult, budgets: tuple[float, ...]) -> tuple[str, dict[str, Any]]:
    """The Python peers' lines (planning_peers.py) beside gridnav's C++ figures on the canonical problem."""
    missing = [f"`{line['package']}` ({line['error']})" for line in lines if line["kind"] == "peer_missing"]
    versions = {line["package"]: line["version"] for line in lines if line["kind"] == "peer_version"}
    best = [r for r in lines if r["kind"] == "peer_run" and r["stage"] == "best"]
    rows, data = [], {}
    for planner in dict.fromkeys(r["planner"] for r in best):
        for budget in dict.fromkeys(r.get("budget") for r in best if r["planner"] == planner):
            runs = [r for r in best if r["planner"] == planner and r.get("budget") == budget]
            valid = sum(r.get("valid", False) for r in runs)
            solved = sum(r["solved"] for r in runs)
            if budget is None:
                times = [r["time_s"] if r["solved"] else math.inf for r in runs]
                measure = f"first solution {spread(times, 1e3)} ms"
                data[planner] = {"first_solution_ms": 1e3 * median(times), "runs": len(runs)}
            else:
                g = [(r["length"] - canon.optimum) / canon.optimum if r["solved"] else math.inf for r in runs]
                measure = f"gap after {budget:g} s {spread(g, 100)} %"
                data.setdefault(planner, {})[f"gap_{budget:g}s"] = median(g)
            rows.append([planner, f"{runs[0]['setting'] / canon.p.diagonal:.3g} diag", str(len(runs)),
                         f"{solved} / {len(runs)}", f"{valid} / {solved}", measure])
    g_first = median_first(canon.first_final.of(canon.first_best["gridnav-rrt-connect"]))
    table = markdown_table(["peer (Python)", "best setting", "runs", "solved", "exact-valid paths", "median [IQR]"], rows)
    note = ("" if not missing else "Not run: " + "; ".join(missing) + ".\n\n")
    version_note = ", ".join(f"`{k}` {v}" for k, v in versions.items())
    md = f"""{note}Versions: {version_note or 'none installed'}. For scale, gridnav's RRT-Connect (C++, best setting) takes
{format_number(1e3 * g_first)} ms to a first solution on this problem, and its RRT*/Informed RRT* reach the gaps of
the anytime table above.

{table}"""
    return md, data


def nearest_section(lines: list[dict[str, Any]]) -> str:
    rows = []
    gnat = {r["size"]: r for r in lines if r["structure"] == "gnat"}
    for r in lines:
        g = gnat[r["size"]]
        rows.append([r["structure"], f"{r['size']:,}", format_number(1e6 * r["insert_s"]),
                     format_number(1e6 * r["nearest_s"]), format_number(r["nearest_s"] / g["nearest_s"]),
                     format_number(r["near_radius"]), format_number(1e6 * r["near_s"]),
                     f"{r['queries']:,}", f"{r['exact_fraction']:.1%}"])
    return markdown_table(["structure", "points", "insert (us)", "nearest (us)", "nearest vs GNAT",
                           "RRT* radius", "radius query (us)", "queries", "nearest exact"], rows)


def scaling_medians(lines: list[dict[str, Any]], planner: str) -> tuple[list[int], list[float]]:
    """The iteration counts and the median time at each."""
    sizes = sorted({r["iterations"] for r in lines if r["planner"] == planner})
    times = [median([r["elapsed_s"] for r in lines if r["planner"] == planner and r["iterations"] == n]) for n in sizes]
    return sizes, times


def run_python_step(python: Path, *args: str) -> list[dict[str, Any]]:
    return run_json_lines([str(python), str(BENCH_DIR / args[0]), *args[1:]])


def planning(ctx: Context) -> Section:
    """Every planner at its default and at its best setting on every problem; Python peers; the exact
    optimum's time; a whole Python call; nearest neighbours; scaling. The quick run (seconds, for
    development) takes 2 sweep seeds, 3 final seeds, budgets of 0.01 and 0.05 s, one MovingAI map."""
    started = time.monotonic()
    ctx.log("planning")
    exe, docs_dir = ctx.plan_bench_exe, ctx.out_dir
    docs_dir.mkdir(parents=True, exist_ok=True)
    quick = ctx.quick
    sweep_seeds, seeds = (2, 3) if quick else (SWEEP_SEEDS, SEEDS)
    budgets = (0.01, 0.05) if quick else BUDGETS
    with tempfile.TemporaryDirectory() as tmp:
        willow = run_python_step(ctx.python, "planning_python.py", "export-willow", tmp)[0]
        problem_list = problems(willow, quick)
        results = [run_problem(exe, p, budgets, sweep_seeds, seeds, ctx.log) for p in problem_list]
        willow_result = next(pr for pr in results if pr.p.kind == "willow")
        willow_cells_check = abs(willow_result.optimum * willow["resolution"] - willow["optimum_m"])
        if willow_cells_check > 1e-6 * willow["optimum_m"]:
            raise RuntimeError(f"Willow optimum in cells {willow_result.optimum} x {willow['resolution']} != "
                               f"{willow['optimum_m']} m")
    for pr in results:
        check_optimum(pr)
    canon = results[0]
    canonical_by_hand = canonical_reference(canon.p.info)
    if abs(canon.optimum - canonical_by_hand) > 1e-4:
        raise RuntimeError(f"visibility-graph optimum {canon.optimum} != {canonical_by_hand} around the square")

    ctx.log("  the exact optimum and a whole Python call, timed")
    optimum_line = run_bench(exe, "optimum", problem="canonical", repeat=3 if quick else OPTIMUM_REPEAT)[0]
    any_angle_ms = 1e3 * median(optimum_line["times_s"])
    python_lines = run_python_step(ctx.python, "planning_python.py", "end-to-end", "--calls",
                                   str(30 if quick else END_TO_END_CALLS))
    e2e = {line["variant"]: line for line in python_lines if line["kind"] == "end_to_end"}
    any_angle_python = next(line for line in python_lines if line["kind"] == "any_angle_python")
    e2e_ms = 1e3 * median(e2e["default_seed"]["times_s"])

    ctx.log("  Python peers")
    peer_args = ["planning_peers.py"] + (["--quick"] if quick else [])
    peer_lines = run_python_step(ctx.python, *peer_args)

    ctx.log("  nearest neighbours and scaling")
    nearest = run_bench(exe, "nearest", sizes=NEAREST_SIZES[:3] if quick else NEAREST_SIZES, queries=NEAREST_QUERIES,
                        linear_queries=NEAREST_LINEAR_QUERIES)
    scaling_iterations = SCALING_ITERATIONS[:3] if quick else SCALING_ITERATIONS
    scaling = run_bench(exe, "scaling", iterations=scaling_iterations, seeds=SCALING_SEEDS)

    first_md, first_headline, fastest, worse = first_solution_analysis(results)
    anytime_md = anytime_table(results, budgets)
    bab_md, bab = best_against_best(results, budgets)
    peers_md, peers_data = peers_section(peer_lines, canon, budgets)
    seconds, counts = sweep_cost(results)
    scaling_names = {"rrt": "gridnav RRT", "rrt-star": "gridnav RRT*"}
    scaling_times = {scaling_names[planner]: scaling_medians(scaling, planner) for planner in scaling_names}
    radius_note = ", ".join(f"{r['near_radius']:.3g} at {r['size']:,} vertices"
                            for r in nearest if r["structure"] == "gnat")

    # Figures: the canonical convergence of every anytime planner at its chosen setting (its 1 s runs),
    # and the time to a first solution of every first-solution planner at its best, per query.
    times = [10 ** (k / 20) for k in range(-80, 1)]  # 1e-4 .. 1 s
    curves = {}
    for planner in ANYTIME_PLANNERS:
        runs = canon.final_runs(planner, budgets[-1])
        curves[f"{LABELS[planner]} ({setting_text(runs[0], canon.p)})"] = (
            times, [median(gaps(runs, canon.optimum, t)) for t in times])
    plot_convergence(curves, budgets, docs_dir / "performance_planning_convergence.png")
    plot_first_solutions([(pr.p.name, {LABELS[planner]: [first_time(r) for r in pr.first_final.of(pr.first_best[planner])]
                                       for planner in FIRST_PLANNERS}) for pr in results],
                         docs_dir / "performance_planning_first_solution.png")
    plot_nearest(nearest, docs_dir / "performance_planning_nearest.png")
    plot_scaling(scaling_times, docs_dir / "performance_planning_scaling.png")

    # Targets.
    short_key, long_key = (f"{t:g}s" for t in budgets)
    movingai = [pr.p.name for pr in results if pr.p.kind == "movingai" and pr.p.anytime]

    def gap_ratio(problem: str, key: str) -> float:
        return bab.get(problem, {}).get(key, {}).get("ratio", math.nan)

    gap_targets = {}
    for key in (short_key, long_key):
        canonical_ratio = gap_ratio("canonical", key)
        movingai_ratios = [gap_ratio(q, key) for q in movingai]
        gap_targets[key] = {"canonical": canonical_ratio, "movingai_median": median(movingai_ratios),
                            "movingai": dict(zip(movingai, movingai_ratios)),
                            "willow": gap_ratio("willow", key)}
    first_ratio = first_headline["first_solution_vs_ompl_rrtconnect"]
    fair = {
        "first_solution_vs_ompl_rrtconnect": first_ratio,
        "first_solution": first_headline,
        **{f"gap_{key}_vs_best_ompl": gap_targets[key] for key in (short_key, long_key)},
        "anytime": bab,
        "sweep": {"fractions_of_diagonal": list(FRACTIONS), "batches": list(BATCHES), "sweep_seeds": sweep_seeds,
                  "seeds": seeds, "planner_seconds": seconds, "runs": counts,
                  "section_seconds": round(time.monotonic() - started)},
        "chosen": {pr.p.name: {"first": {k: pr.first_final.of(v)[0]["setting"] for k, v in pr.first_best.items()},
                               "anytime": {k: (pr.final_runs(k, budgets[0]) or [{"setting": math.nan}])[0]["setting"]
                                           for k in pr.anytime_best}} for pr in results},
    }
    data = {"planning": {
        "fair": fair,
        "optimum": {pr.p.name: pr.optimum for pr in results},
        "any_angle": {"canonical_ms": any_angle_ms, "canonical_ms_min": 1e3 * min(optimum_line["times_s"]),
                      "canonical_ms_python": 1e3 * median(any_angle_python["times_s"])},
        "end_to_end": {"rrt_connect_canonical_ms": e2e_ms,
                       "rrt_connect_canonical_ms_seeds": 1e3 * median(e2e["seeds"]["times_s"]),
                       "rrt_connect_canonical_setup_ms": 1e3 * median(e2e["default_seed"]["setup_s"]),
                       "rrt_connect_canonical_plan_ms": 1e3 * median(e2e["default_seed"]["plan_s"])},
        "peers": peers_data,
    }}
    targets = [
        TargetCheck(
            "planning.fair.first_solution_vs_ompl_rrtconnect: gridnav's fastest planner >= 2x OMPL RRTConnect to a "
            "first solution, both at their best setting, geometric mean over all queries, success no lower on any",
            f"{format_number(first_ratio)}x ({LABELS[fastest]}; least {format_number(first_headline['first_solution_vs_ompl_rrtconnect_min'])}x"
            f"{'; success lower on ' + ', '.join(worse) if worse else '; success no lower on any query'})",
            first_ratio >= TARGET_FIRST_RATIO and not worse),
    ]
    for key, t in zip((short_key, long_key), budgets):
        g = gap_targets[key]
        targets.append(TargetCheck(
            f"planning.fair.gap_{key}_vs_best_ompl: gridnav's best anytime gap / OMPL's best after {t:g} s <= 0.5, "
            "both at their best setting, canonical and median over the MovingAI queries",
            f"canonical {format_number(g['canonical'])}, MovingAI median {format_number(g['movingai_median'])}",
            g["canonical"] <= TARGET_GAP_RATIO and g["movingai_median"] <= TARGET_GAP_RATIO,
            "per problem and planner in Planning" + ("" if key == short_key else
                                                     "; at 1 s on MovingAI: gridnav's better planner, OMPL's two best at 0.1 s")))
    targets.append(TargetCheck(
        "planning.any_angle.canonical_ms: the exact optimum of the canonical problem <= 10 ms",
        f"{format_number(any_angle_ms)} ms (median of {len(optimum_line['times_s'])} calls, C++)",
        any_angle_ms <= TARGET_ANY_ANGLE_MS,
        f"from Python {format_number(1e3 * median(any_angle_python['times_s']))} ms"))
    targets.append(TargetCheck(
        "planning.end_to_end.rrt_connect_canonical_ms: gridnav.plan(world, ..., planner=\"rrt-connect\") from Python, "
        "set-up included, <= 1 ms",
        f"{format_number(e2e_ms, 3)} ms (median of {len(e2e['default_seed']['times_s'])} calls)",
        e2e_ms <= TARGET_END_TO_END_MS,
        f"of which set-up {format_number(1e3 * median(e2e['default_seed']['setup_s']))} ms, planning "
        f"{format_number(1e3 * median(e2e['default_seed']['plan_s']))} ms; seeds 1..N: "
        f"{format_number(1e3 * median(e2e['seeds']['times_s']))} ms"))

    total_planner_s = sum(seconds.values())
    capped = sum(r.get("capped", False) for pr in results for r in all_runs(pr))
    ait_runs = sum(r["planner"] == "ompl-aitstar" for pr in results for r in all_runs(pr))
    crashes: dict[str, int] = {}
    for pr in results:
        for r in all_runs(pr):
            if r.get("crashed"):
                crashes[pr.p.name] = crashes.get(pr.p.name, 0) + 1
    crash_note = ("it did in " + ", ".join(f"{n} runs on {name}" for name, n in crashes.items())
                  + " (of its runs there), which count as failures (no path)" if crashes else "it did not in this run")
    cost_rows = [[name, f"{counts[name]:,}", format_number(seconds[name], 3)] for name in seconds]
    md = f"""## Planning

Every planner at its own best setting: gridnav's RRT, RRT-Connect, RRT* and Informed RRT* (the
any-angle planner is the reference optimum) beside OMPL's RRT, RRTConnect, RRTstar, InformedRRTstar,
SORRTstar, BITstar, ABITstar and AITstar (Debian's OMPL 1.5.2, all eight present in it), all on
gridnav's exact checks: a state is valid on a free cell, an edge when `segment_is_free` accepts it
both ways (`cpp/ompl_adapter/include/gridnav/ompl_exact_checks.hpp`; OMPL's own sampled motion check
would let paths clip corners). `gridnav_plan_bench compare` runs the planners of one problem
interleaved, seed by seed, in one process, in an order that rotates with the seed; only `plan()` /
`solve()` is timed, both sides set up beforehand. Goal bias 0.05 and the goal region (within the goal
radius of the goal point, with a free edge to it; the path ends at the goal point) are the same for
all; the BIT* family samples the goal point itself. Every returned path passed gridnav's directed exact
check, none beat the optimum, and every anytime trace ends at the path returned (AIT* sometimes returns
one of its exact solutions a little longer than the best it had reported: its trace is then capped at
the returned length, in {capped} of its {ait_runs} runs). AIT* runs in a process of its own, one per
seed, because OMPL 1.5.2's AIT* can abort on an internal assertion
(`performForwardSearchIteration`): {crash_note}.

**The sweep.** A steer distance that suits one planner handicaps another, so each planner's setting
is swept on every problem: the steer distance (OMPL's `setRange`) at {", ".join(f"{f:g}" for f in FRACTIONS)}
of the map's diagonal, which includes OMPL's default (0.2 of the diagonal, checked against the range
OMPL's `setup()` picks), plus gridnav's default (the canonical 25 cells, on a map from a file 25 x the
larger side / 1000, as `gridnav plan --map`); the BIT* family has no range, so its samples per batch at
{", ".join(map(str, BATCHES))} (OMPL's default {OMPL_DEFAULT_BATCH}). The sweep runs {sweep_seeds} seeds per
setting and picks, per planner and problem, the best setting for the measure at hand: the highest success
rate, then the shortest median time to a first solution (RRT, RRT-Connect; they stop there, and fail after
{FIRST_SOLUTION_LIMIT:g} s); the smallest median gap to the optimum after {budgets[0]:g} s (the anytime
planners, on the canonical problem, the longest query of each MovingAI map and the Willow Garage map).
Then {seeds} seeds at the chosen settings: the first-solution planners on every query; the anytime planners
for {budgets[-1]:g} s on the canonical problem (which gives both gaps), for {budgets[0]:g} s on the others,
and for {budgets[-1]:g} s on the MovingAI queries only gridnav's better anytime planner and OMPL's
{MOVINGAI_LONG_OMPL} best at {budgets[0]:g} s. The setting for {budgets[-1]:g} s is the one chosen at
{budgets[0]:g} s: sweeping at {budgets[-1]:g} s would cost ten times as much. Defaults are reported from the
sweep's seeds. Gaps are (length - optimum) / optimum of the best path a run had after t seconds (inf
without one); medians with the interquartile range.

{markdown_table(["stage", "runs", "planner seconds"], cost_rows)}

Planner time {format_number(total_planner_s, 3)} s; the whole section {round(time.monotonic() - started)} s.

**The optimum** is the shortest path of straight segments that gridnav's exact check accepts, from A*
on the visibility graph of the blocked cells' convex corners (`cpp/src/any_angle_optimum.cpp`). On the
canonical problem it equals the path around the square worked out by hand; on the MovingAI maps it lies
below the `.scen` files' 8-connected optimum, as an any-angle path may. **The Willow Garage map**
(`data/ros_maps/willow_garage/`, 0.1 m cells) is planned in cells: `benchmarks/planning_python.py`
reads it with `gridnav.load_map`, takes `occupancy(unknown="occupied")` inflated by a robot radius of
0.2 m (the README's command) and writes it as a MovingAI-style `.map` that `gridnav_plan_bench` reads
with the core's reader; a point (x, y) in metres is ((x - origin_x) / 0.1 - 0.5, (y - origin_y) / 0.1 - 0.5)
in cells, so the README's query (41.8, 39.8) -> (30.0, 8.8) is the one below, and a length in cells is
10 x the length in metres (the optimum in cells equals the Python search's {willow['optimum_m']:.4f} m x 10).

{optimum_table(results, canonical_by_hand)}

### First solution: every planner at its best setting

Time to a first solution, default setting (sweep, {sweep_seeds} seeds) and best setting ({seeds} seeds);
the last column is OMPL RRTConnect's median at its best over this planner's at its best.

{first_md}

gridnav's fastest planner to a first solution is {LABELS[fastest]}: {format_number(first_ratio)}x OMPL
RRTConnect's time, geometric mean over the {len(results)} queries (least {format_number(first_headline['first_solution_vs_ompl_rrtconnect_min'])}x;
{'its success rate lower on ' + ', '.join(worse) if worse else 'its success rate no lower on any query'}).
By planner: {", ".join(f"{LABELS[g]} {format_number(v)}x" for g, v in first_headline['first_solution_vs_ompl_rrtconnect_by_planner'].items())}.

![time to first solution per planner and query, at the best settings](performance_planning_first_solution.png)

### Anytime: the gap to the optimum at equal time, every planner at its best setting

{anytime_md}

Best against best: gridnav's better anytime planner against the best OMPL planner on that problem,
each at its chosen setting, after the same time.

{bab_md}

![gap to the optimum against time, canonical problem, every planner at its best setting](performance_planning_convergence.png)

### Python peers (canonical problem)

`benchmarks/planning_peers.py`, run by the interpreter that has gridnav (benchmark-only packages,
`benchmarks/requirements-peers.txt`): OMPL's own Python bindings (the `ompl` wheel, a newer OMPL than the
C++ bench's) with a state validity checker and a motion validator written in Python that call gridnav's
`is_free_point` and `segment_is_free` (both ways); and python-motion-planning's RRT, RRT-Connect and RRT* on
its own `Grid` built from the canonical world, which checks edges with its own line of cells between the
rounded end points (every path it returns is checked with gridnav's exact check afterwards; its goal
radius is its steer distance). Each sweeps the same steer distances on a few runs, then runs its best
setting as often as its speed allows (the run counts). The Python planners cannot report their
intermediate paths (OMPL's callback is not bound), so each anytime budget is a run of its own.

{peers_md}

### The exact optimum and a whole Python call

- `any_angle_optimum` on the canonical problem: {format_number(any_angle_ms)} ms (C++, median of
  {len(optimum_line['times_s'])} calls, least {format_number(1e3 * min(optimum_line['times_s']))} ms; from Python
  {format_number(1e3 * median(any_angle_python['times_s']))} ms). It builds the visibility graph from scratch on
  every call: a scan of every grid vertex for convex corners (a million on this map) before A* relaxes the
  few corners of the square, so its time is the scan's.
- `gridnav.plan(world, (70, 422), (658, 435), planner="rrt-connect")` from Python, set-up included:
  {format_number(e2e_ms)} ms (median of {len(e2e['default_seed']['times_s'])} calls with its default seed; set-up
  {format_number(1e3 * median(e2e['default_seed']['setup_s']))} ms, planning {format_number(1e3 * median(e2e['default_seed']['plan_s']))} ms,
  the rest the options' validation and the bindings; seeds 1..{len(e2e['seeds']['times_s'])}: {format_number(1e3 * median(e2e['seeds']['times_s']))} ms).

### Nearest neighbours (OMPL's structures, as gridnav's planner uses them)

`gridnav_plan_bench nearest`: {NEAREST_QUERIES:,} nearest and radius queries ({NEAREST_LINEAR_QUERIES} for the linear
scan) on uniform random points over the canonical map, the distance function of gridnav's tree; the
radius is RRT*'s neighbourhood radius on the canonical map at that size. "nearest exact": share of
answers at the true nearest distance (SqrtApprox is approximate by design).

{nearest_section(nearest)}

![nearest-neighbour query time](performance_planning_nearest.png)

### Planner scaling (canonical problem, fixed iterations, {SCALING_SEEDS} seeds, medians)

{markdown_table(["planner", *(f"{n:,} it. (ms)" for n in scaling_iterations), "slope of log time vs log iterations"],
                [[name, *(format_number(1e3 * t) for t in times_), f"{power_law_fit(sizes, times_)[0]:.2f}"]
                 for name, (sizes, times_) in scaling_times.items()])}

![time against iterations](performance_planning_scaling.png)

RRT* connects each new vertex within min(gamma sqrt(log n / n), step) (Karaman & Frazzoli's radius,
capped by the step); on the canonical map that radius is {radius_note}, so while
it is capped the neighbourhoods fill up as the tree densifies and the time per iteration grows with
n: hence a slope above 1 for RRT* over this range. RRT's per-iteration cost stays nearly constant.
"""
    return Section(md, data, targets)


def main() -> int:
    parser = argparse.ArgumentParser(description="Run the planning benchmarks on their own.")
    parser.add_argument("--bench-exe", type=Path, default=ROOT / "build" / "bench" / "gridnav_plan_bench")
    parser.add_argument("--docs-dir", type=Path, default=ROOT / "docs")
    parser.add_argument("--quick", action="store_true", help="a small smoke run (not for the report)")
    args = parser.parse_args()
    if not args.bench_exe.exists():
        print(f"planning_bench.py: {args.bench_exe} not found (build with -DGRIDNAV_BUILD_BENCHMARKS=ON)",
              file=sys.stderr)
        return 2
    ctx = Context(bench_exe=ROOT / "build" / "bench" / "gridnav_bench", plan_bench_exe=args.bench_exe,
                  python=Path(sys.executable), out_dir=args.docs_dir, repetitions=1, quick=args.quick)
    section = planning(ctx)
    print(section.markdown)
    for t in section.targets:
        print(f"  {'met   ' if t.met else 'MISSED'} {t.target}: {t.measured}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
