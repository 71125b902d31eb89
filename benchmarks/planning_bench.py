"""The planning benchmarks: every planner and pipeline at its own best setting, gridnav's against
OMPL's, on the canonical problem, the MovingAI maps and a real ROS map; Python peers; the exact
optimum's time and a whole Python planning call; OMPL's nearest-neighbour structures and the planners'
scaling.

`planning(ctx)` is a section of the report (section_protocol.py): it runs gridnav_plan_bench
(benchmarks/planning/*.cpp), benchmarks/planning_python.py and benchmarks/planning_peers.py, and
returns the markdown (tables, links to the PNG figures it saves in ctx.out_dir), the headline figures
nested under {"planning": {...}} and the planning targets. Run as a script it prints them:

    python benchmarks/planning_bench.py [--bench-exe build/bench/gridnav_plan_bench] [--docs-dir docs] [--quick]

The headline is the time to a path within 1 % and within 0.1 % of the optimum (gridnav's exact
any-angle search), for every planner and every pipeline (a planner, then gridnav's shortcut or OMPL's
path simplifier), each at its best setting. Each library is set up as its own users set it up: OMPL
plans to the exact goal state (as SimpleSetup does) and simplifies with its PathSimplifier, on
gridnav's exact checks (gridnav/ompl_exact_checks.hpp). Why a sweep: a setting that suits one planner
handicaps another (OMPL's default range is 0.2 of the map's diagonal, gridnav's step 25 cells on the
1000-cell canonical map), so each planner runs at each of a few steer distances and goal biases on a
few seeds, and is then compared at the setting best for the measure at hand, on more seeds. The
planners of one problem run interleaved, seed by seed, in one process, so that machine noise hits all
of them alike. Read the ratios; absolute times are context only.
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
from planning_plots import plot_convergence, plot_nearest, plot_scaling, plot_times_per_problem  # noqa: E402
from report_format import format_number, format_percent, markdown_table  # noqa: E402
from section_protocol import Context, Section, TargetCheck  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BENCH_DIR = Path(__file__).resolve().parent
MOVINGAI_DIR = ROOT / "data" / "movingai"

# (map, scenario): each scenario file holds the map's two longest queries (data/movingai); the longer
# (query 1; query 0 is nearly the same) is the problem of each map.
MOVINGAI = [
    ("arena.map", "arena.map.scen"),
    ("den312d.map", "den312d.map.scen"),
    ("Berlin_0_256.map", "Berlin_0_256.map.scen"),
    ("room-32-32-4.map", "room-32-32-4-even-1.scen"),
]
MOVINGAI_QUERY = 1
MOVINGAI_GOAL_RADIUS = 2.0  # cells: gridnav's goal radius (the canonical problem keeps its 10)
# gridnav's defaults on a map from a file (gridnav plan --map): the canonical step 25 and goal radius
# 10 times the map's larger side over 1000 (python/gridnav/pipelines/map_planning.py).
CANONICAL_STEP, CANONICAL_GOAL_RADIUS, CANONICAL_SIDE = 25.0, 10.0, 1000.0
# The canonical square obstacle's extent, in x and in y alike: cells 250..500 (docs/conventions.md).
CANONICAL_SQUARE = (249.5, 500.5)

# The settings swept: steer distances (OMPL's range) as fractions of the map's diagonal, OMPL's
# default range being 0.2 of it (OMPL's SelfConfig: 0.2 of the space's maximum extent, which for a
# rectangle of the plane is its diagonal), plus gridnav's default step; goal biases (both libraries'
# default 0.05); the BIT* family has no range or goal bias, so its samples per batch (OMPL's default
# 100). The planners that stop at a first solution cost milliseconds and sweep every fraction; the
# anytime planners, whose runs last the sweep's budget, sweep fewer.
FRACTIONS = (0.01, 0.02, 0.05, 0.1, 0.2)
ANYTIME_FRACTIONS = (0.02, 0.05, 0.1, 0.2)
OMPL_DEFAULT_FRACTION = 0.2
GOAL_BIASES = (0.05, 0.2)
DEFAULT_GOAL_BIAS = 0.05
BATCHES = (25, 100, 400)
OMPL_DEFAULT_BATCH = 100

# The methods compared: a planner, or a pipeline (planner+shortcut, planner+simplify).
GRIDNAV_FIRST = ["gridnav-rrt", "gridnav-rrt-connect", "gridnav-rrt+shortcut", "gridnav-rrt-connect+shortcut"]
OMPL_FIRST = ["ompl-rrt", "ompl-rrtconnect", "ompl-rrt+simplify", "ompl-rrtconnect+simplify",
              "ompl-rrt+simplify-converged", "ompl-rrtconnect+simplify-converged"]
FIRST_METHODS = GRIDNAV_FIRST + OMPL_FIRST
GRIDNAV_ANYTIME = ["gridnav-rrt-star", "gridnav-informed-rrt-star"]
OMPL_ANYTIME = ["ompl-rrtstar", "ompl-informed-rrtstar", "ompl-sorrtstar", "ompl-bitstar", "ompl-abitstar",
                "ompl-aitstar"]
ANYTIME_PLANNERS = GRIDNAV_ANYTIME + OMPL_ANYTIME
# An anytime planner run for T seconds, then post-processed: each side's best anytime planners of the
# earlier design (gridnav's Informed RRT*; OMPL's InformedRRTstar and BITstar), at the setting chosen
# for the planner alone, T swept.
TIMED_PIPELINES = ["gridnav-informed-rrt-star+shortcut", "ompl-informed-rrtstar+simplify",
                   "ompl-informed-rrtstar+simplify-converged", "ompl-bitstar+simplify-converged"]
PIPELINE_BUDGETS = (0.01, 0.03, 0.1, 0.3)
BATCH_PLANNERS = {"ompl-bitstar", "ompl-abitstar", "ompl-aitstar"}
NO_GOAL_BIAS = BATCH_PLANNERS | {"gridnav-rrt-connect", "ompl-rrtconnect"}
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
POST_LABELS = {"shortcut": " + shortcut", "simplify": " + PathSimplifier",
               "simplify-converged": " + PathSimplifier until converged"}

THRESHOLDS = (0.01, 0.001)  # within 1 % and within 0.1 % of the optimum
SEEDS = 8  # at the best settings
SWEEP_SEEDS = 3  # to choose them (the first-solution planners and pipelines, which cost milliseconds: 10)
FIRST_SWEEP_SEEDS = 10
FIRST_SEEDS = 30
SWEEP_BUDGET = 0.3  # seconds: the anytime sweep's runs
BUDGETS = (0.1, 1.0)  # seconds: the anytime planners' gap after each; the second is their whole run
FIRST_SOLUTION_LIMIT = 1.0  # seconds: a planner that stops at its first solution fails after this
OPTIMUM_REPEAT = 30
END_TO_END_CALLS = 300
TARGET_TIME_RATIO = 2.0
TARGET_GAP_RATIO = 0.5
TARGET_ANY_ANGLE_MS = 10.0
TARGET_END_TO_END_MS = 1.0

# Targets of earlier designs, which these replace; run_all.py drops their rows from the targets table
# when this section is rewritten.
RETIRED_TARGETS = [
    "canonical, gap after 0.1 s: gridnav RRT* <= 1/2 OMPL RRTstar",
    "canonical, gap after 1 s: gridnav RRT* <= 1/2 OMPL RRTstar",
    "MovingAI: gridnav RRT's time to first solution <= 1/3 OMPL RRT's",
    "MovingAI: gridnav RRT's success rate no lower than OMPL RRT's",
    "planning.fair.first_solution_vs_ompl_rrtconnect: gridnav's fastest planner >= 2x OMPL RRTConnect to a "
    "first solution, both at their best setting, geometric mean over all queries, success no lower on any",
    "planning.fair.gap_0.1s_vs_best_ompl: gridnav's best anytime gap / OMPL's best after 0.1 s <= 0.5, both at "
    "their best setting, canonical and median over the MovingAI queries",
    "planning.fair.gap_1s_vs_best_ompl: gridnav's best anytime gap / OMPL's best after 1 s <= 0.5, both at "
    "their best setting, canonical and median over the MovingAI queries",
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
    info: dict[str, Any] = field(default_factory=dict)  # the bench's problem line


def movingai_size(map_name: str) -> tuple[int, int]:
    """(width, height) from a .map header."""
    header = dict(line.split() for line in (MOVINGAI_DIR / map_name).read_text().splitlines()[1:3])
    return int(header["width"]), int(header["height"])


def map_default(side: float, canonical_value: float) -> float:
    return canonical_value * side / CANONICAL_SIDE


def problems(willow: dict[str, Any], quick: bool) -> list[Problem]:
    out = [Problem("canonical", {"problem": "canonical"}, math.hypot(1000, 1000), CANONICAL_STEP, "canonical")]
    for map_name, scen_name in MOVINGAI[:1] if quick else MOVINGAI:
        width, height = movingai_size(map_name)
        step = map_default(max(width, height), CANONICAL_STEP)
        out.append(Problem(f"{map_name}#{MOVINGAI_QUERY}",
                           {"map": MOVINGAI_DIR / map_name, "scen": MOVINGAI_DIR / scen_name, "query": MOVINGAI_QUERY,
                            "step": step, "goal_radius": MOVINGAI_GOAL_RADIUS},
                           math.hypot(width, height), step, "movingai"))
    side = max(willow["width"], willow["height"])
    step = map_default(side, CANONICAL_STEP)
    out.append(Problem("willow", {"map": willow["map"], "start": willow["start"], "goal": willow["goal"], "step": step,
                                  "goal_radius": map_default(side, CANONICAL_GOAL_RADIUS)},
                       math.hypot(willow["width"], willow["height"]), step, "willow"))
    return out


# --- methods and settings -------------------------------------------------------------------------

def planner_of(method: str) -> str:
    """The planner of a method: 'gridnav-rrt-connect+shortcut' -> 'gridnav-rrt-connect'."""
    return method.split("@")[0].split("+")[0]


def post_of(method: str) -> str:
    """'shortcut', 'simplify' or '' (no post-processing)."""
    name = method.split("@")[0]
    return name.split("+")[1] if "+" in name else ""


def method_of(config: str) -> str:
    return config.split("@")[0]


def label(method: str) -> str:
    return LABELS[planner_of(method)] + POST_LABELS.get(post_of(method), "")


def is_gridnav(method: str) -> bool:
    return method.startswith("gridnav-")


def configs(method: str, p: Problem, fractions: tuple[float, ...]) -> list[str]:
    """Every setting swept, as gridnav_plan_bench spells it; the bare name is the method's default
    (gridnav: the problem's step, goal bias 0.05; OMPL: its own defaults, range 0.2 of the diagonal
    and goal bias 0.05)."""
    planner = planner_of(method)
    if planner in BATCH_PLANNERS:
        return [method if b == OMPL_DEFAULT_BATCH else f"{method}@{b}" for b in BATCHES]
    steps: list[float | None] = [None] + [f * p.diagonal for f in fractions if not
                                          (planner.startswith("ompl-") and f == OMPL_DEFAULT_FRACTION)]
    biases = (None,) if planner in NO_GOAL_BIAS else GOAL_BIASES
    out = []
    for step in steps:
        for bias in biases:
            if step is None and bias in (None, DEFAULT_GOAL_BIAS):
                out.append(method)
                continue
            value = (p.default_step if is_gridnav(method) else OMPL_DEFAULT_FRACTION * p.diagonal) if step is None else step
            out.append(f"{method}@{value:.9g}" + ("" if bias is None else f":{bias:g}"))
    return out


def with_method(config: str, method: str) -> str:
    """The same setting for another method: ('ompl-bitstar@400', 'ompl-bitstar+simplify') -> 'ompl-bitstar+simplify@400'."""
    _, at, value = config.partition("@")
    return method + at + value


def setting_text(run: dict[str, Any], p: Problem) -> str:
    """A run's setting as the report names it: the steer distance as a fraction of the diagonal (and
    in cells) and the goal bias, or the samples per batch."""
    if run["planner"] in BATCH_PLANNERS:
        return f"{run['setting']:g}/batch"
    bias = "" if run.get("goal_bias") is None else f", bias {run['goal_bias']:g}"
    return f"{run['setting'] / p.diagonal:.3g} diag ({run['setting']:.3g}){bias}"


# --- runs and their statistics --------------------------------------------------------------------

@dataclass
class Runs:
    """Every run of one gridnav_plan_bench compare call, by config."""

    problem: dict[str, Any]
    runs: list[dict[str, Any]]

    def of(self, config: str) -> list[dict[str, Any]]:
        return [r for r in self.runs if r["config"] == config]


# OMPL 1.5.2's AIT* can abort its process on an internal assertion (AITstar.cpp,
# performForwardSearchIteration). So AIT* runs one seed per process (gridnav_plan_bench --first-seed,
# which also seeds OMPL's generator from the seed), and a run whose process aborts counts as failed
# (crashed); the other planners stay interleaved in one process.
CRASH_PRONE = ("ompl-aitstar",)


def crashed_run(config: str, problem: str, seed: int, budget: float) -> dict[str, Any]:
    planner, _, value = config.partition("@")
    return {"kind": "run", "problem": problem, "planner": planner_of(planner), "config": config,
            "setting": float(value) if value else float(OMPL_DEFAULT_BATCH), "goal_bias": None, "seed": seed,
            "solved": False, "path_valid": False, "time_to_first_solution_s": None, "first_length": None,
            "final_length": None, "planner_length": None, "post_s": 0.0, "iterations": 0, "vertices": 0,
            "elapsed_s": budget, "setup_s": 0.0, "improvements": [], "crashed": True}


def compare(exe: Path, p: Problem, config_list: list[str], budget: float, seeds: int) -> Runs:
    def bench(planners: list[str], first_seed: int = 1, count: int = seeds) -> list[dict[str, Any]]:
        return run_bench(exe, "compare", **p.options, planners=planners, seeds=count, first_seed=first_seed,
                         first_limit=FIRST_SOLUTION_LIMIT, budget=budget)

    config_list = list(dict.fromkeys(config_list))
    apart = [c for c in config_list if planner_of(c) in CRASH_PRONE]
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
    runs = [line for line in lines if line["kind"] == "run"]
    invalid = [r for r in runs if r["solved"] and not r["path_valid"]]
    if invalid:
        raise RuntimeError(f"{len(invalid)} paths fail gridnav's exact check: {invalid[0]}")
    for r in runs:
        if r["planner"].startswith("ompl-") and method_of(r["config"]) == r["config"] and r["planner"] not in BATCH_PLANNERS:
            if abs(r["setting"] - OMPL_DEFAULT_FRACTION * p.diagonal) > 1e-9 * p.diagonal:
                raise RuntimeError(f"OMPL's default range {r['setting']} is not {OMPL_DEFAULT_FRACTION} of the diagonal")
        # An anytime run's trace must end at the path the planner returns (before any post-processing):
        # the gaps read from the trace are those of paths the planner would have returned. AIT* may
        # return one of its exact solutions that is a little longer than the best it added to the
        # problem definition: its trace is then capped at the returned length (counted as `capped`),
        # which is what the planner gives its user.
        if not (r["solved"] and r["improvements"]):
            continue
        end, final = r["improvements"][-1][1], r["planner_length"]
        if abs(end - final) <= 1e-6 * final:
            continue
        if r["planner"] in BATCH_PLANNERS and end < final:
            r["improvements"] = [[t, max(length, final)] for t, length in r["improvements"]]
            r["capped"] = True
        else:
            raise RuntimeError(f"{r['config']} on {r['problem']}: trace ends at {end}, path {final}")
    return Runs(problem, runs)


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


def final_gap(r: dict[str, Any], optimum: float) -> float:
    return (r["final_length"] - optimum) / optimum if r["solved"] else math.inf


def reach_time(r: dict[str, Any], optimum: float, within: float) -> float:
    """Seconds until the run's path was within `within` (0.01: 1 %) of the optimum; inf if never.
    An anytime planner on its own: the first improvement that short (its trace, timed from the start
    of solve()/plan()). A planner that stops at its first solution, or any pipeline: the whole timed
    call, planner and post-processing, if the path it returns is that short."""
    if not r["solved"]:
        return math.inf
    bound = (1 + within) * optimum * (1 + 1e-12)
    if r["improvements"] and not post_of(r["config"]):
        return next((t for t, length in r["improvements"] if length <= bound), math.inf)
    return r["elapsed_s"] if r["final_length"] <= bound else math.inf


def reach_times(runs: list[dict[str, Any]], optimum: float, within: float) -> list[float]:
    return [reach_time(r, optimum, within) for r in runs]


def reached(runs: list[dict[str, Any]], optimum: float, within: float) -> float:
    """The share of runs that got within `within` of the optimum."""
    times = reach_times(runs, optimum, within)
    return sum(math.isfinite(t) for t in times) / len(times) if times else math.nan


def time_key(runs: list[dict[str, Any]], optimum: float) -> tuple[float, ...]:
    """What the best setting for the time measures minimises: the median time to 0.1 %, then to 1 %
    (failures infinite: the time by which half the runs got there), then the median gap of the
    returned path."""
    return (*(median(reach_times(runs, optimum, w)) for w in reversed(THRESHOLDS)),
            median([final_gap(r, optimum) for r in runs]))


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
    """One problem's sweeps, the settings chosen from them and the runs at those settings."""

    p: Problem
    optimum: float
    sweeps: list[Runs] = field(default_factory=list)  # every sweep's runs (defaults are read from here)
    # method -> its chosen config, and the runs at it (the measured ones): for the time measures
    # (every method), and for the gap after the short budget (the anytime planners).
    best: dict[str, str] = field(default_factory=dict)
    final: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    best_short: dict[str, str] = field(default_factory=dict)
    final_short: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    timed_best: dict[str, float] = field(default_factory=dict)  # a timed pipeline's chosen T

    def sweep_runs(self, config: str) -> list[dict[str, Any]]:
        return [r for s in self.sweeps for r in s.of(config)]

    def gap(self, planner: str, t: float) -> float:
        """An anytime planner's median gap after t, at the setting chosen for t."""
        runs = self.final_short.get(planner) if t < BUDGETS[-1] else None
        runs = runs or self.final[planner]
        return median(gaps(runs, self.optimum, t))

    def all_runs(self) -> list[dict[str, Any]]:
        seen: dict[int, dict[str, Any]] = {}
        for runs in [*(s.runs for s in self.sweeps), *self.final.values(), *self.final_short.values()]:
            for r in runs:
                seen[id(r)] = r
        return list(seen.values())


def run_problem(exe: Path, p: Problem, sweep_seeds: int, seeds: int, first_sweep_seeds: int, first_seeds: int,
                sweep_budget: float, budgets: tuple[float, ...], pipeline_budgets: tuple[float, ...],
                log: Any) -> ProblemResult:
    optimum = run_bench(exe, "optimum", **p.options)[0]["length"]
    result = ProblemResult(p, optimum)
    short, long = budgets

    log(f"  {p.name}: first-solution planners and their pipelines, sweep")
    sweep = compare(exe, p, [c for m in FIRST_METHODS for c in configs(m, p, FRACTIONS)], long, first_sweep_seeds)
    p.info = sweep.problem
    result.sweeps.append(sweep)
    chosen = {m: min(configs(m, p, FRACTIONS), key=lambda c: time_key(sweep.of(c), optimum)) for m in FIRST_METHODS}
    final = compare(exe, p, list(chosen.values()), long, first_seeds)
    for m, c in chosen.items():
        result.best[m], result.final[m] = c, final.of(c)

    log(f"  {p.name}: anytime sweep, {sweep_budget:g} s")
    sweep = compare(exe, p, [c for m in ANYTIME_PLANNERS for c in configs(m, p, ANYTIME_FRACTIONS)], sweep_budget,
                    sweep_seeds)
    result.sweeps.append(sweep)
    for m in ANYTIME_PLANNERS:
        options = configs(m, p, ANYTIME_FRACTIONS)
        # The long measures (the times to 1 % and 0.1 %, the gap after the long budget) by what the
        # sweep's runs reached; the gap after the short budget by that gap.
        result.best[m] = min(options, key=lambda c: time_key([{**r, "final_length": length_at(r, sweep_budget)}
                                                                for r in sweep.of(c)], optimum))
        result.best_short[m] = min(options, key=lambda c: median(gaps(sweep.of(c), optimum, short)))
    log(f"  {p.name}: every anytime planner at its chosen setting, {long:g} s")
    final = compare(exe, p, [result.best[m] for m in ANYTIME_PLANNERS], long, seeds)
    for m in ANYTIME_PLANNERS:
        result.final[m] = final.of(result.best[m])
    shorts = [result.best_short[m] for m in ANYTIME_PLANNERS if result.best_short[m] != result.best[m]]
    if shorts:
        log(f"  {p.name}: the settings chosen for {short:g} s, {short:g} s")
        final = compare(exe, p, shorts, short, seeds)
        for m in ANYTIME_PLANNERS:
            if result.best_short[m] != result.best[m]:
                result.final_short[m] = final.of(result.best_short[m])

    log(f"  {p.name}: anytime planner for T, then post-processed, T swept")
    timed_sweep: dict[float, Runs] = {}
    timed = [with_method(result.best[planner_of(m)], m) for m in TIMED_PIPELINES]
    for t in pipeline_budgets:
        timed_sweep[t] = compare(exe, p, timed, t, sweep_seeds)
        result.sweeps.append(timed_sweep[t])
    for m, c in zip(TIMED_PIPELINES, timed):
        result.timed_best[m] = min(pipeline_budgets, key=lambda t: time_key(timed_sweep[t].of(c), optimum))
        result.best[m] = c
    for t in sorted(set(result.timed_best.values())):
        chosen_here = [c for m, c in zip(TIMED_PIPELINES, timed) if result.timed_best[m] == t]
        final = compare(exe, p, chosen_here, t, seeds)
        for m, c in zip(TIMED_PIPELINES, timed):
            if result.timed_best[m] == t:
                result.final[m] = final.of(c)
    return result


def check_optimum(pr: ProblemResult) -> None:
    """No planner may beat the optimum: a shorter path would prove the visibility graph wrong."""
    shortest = min((r["final_length"] for r in pr.all_runs() if r["solved"]), default=math.inf)
    if shortest < pr.optimum * (1 - 1e-9):
        raise RuntimeError(f"{pr.p.name}: a path of {shortest} beats the optimum {pr.optimum}")


def default_config(method: str) -> str:
    return method


def methods(side: str) -> list[str]:
    """Every method of one side ('gridnav' or 'ompl'), in the tables' order."""
    all_methods = FIRST_METHODS + ANYTIME_PLANNERS + TIMED_PIPELINES
    return [m for m in all_methods if m.startswith(side + "-")]


def best_method(pr: ProblemResult, side: str, within: float) -> tuple[str, float]:
    """The side's method with the shortest median time to within `within` at its chosen setting
    (failures infinite), and that time."""
    times = {m: median(reach_times(pr.final[m], pr.optimum, within)) for m in methods(side)}
    m = min(times, key=lambda k: (times[k], median([final_gap(r, pr.optimum) for r in pr.final[k]])))
    return m, times[m]


def best_default(pr: ProblemResult, side: str, within: float) -> tuple[str, float]:
    """The same at every method's defaults, from the sweeps' runs (the timed pipelines have no
    default T and are left out)."""
    times = {m: median(reach_times(pr.sweep_runs(default_config(m)), pr.optimum, within))
             for m in methods(side) if m not in TIMED_PIPELINES}
    m = min(times, key=times.get)
    return m, times[m]


def longest_run(pr: ProblemResult, side: str) -> float:
    """The longest time any of the side's measured runs had: a side that never got there would have
    needed more than this."""
    return max(r["elapsed_s"] for m in methods(side) for r in pr.final[m])


def time_ratio(pr: ProblemResult, within: float, pick: Any = best_method) -> dict[str, Any]:
    """OMPL's best time / gridnav's best time. Where one side never got there in half its runs, its
    time is bounded by its longest run and the ratio is a bound: 'at least' (OMPL never) or 'at most'
    (gridnav never); neither: no ratio."""
    g, g_t = pick(pr, "gridnav", within)
    o, o_t = pick(pr, "ompl", within)
    bound = ""
    if math.isinf(g_t) and math.isinf(o_t):
        ratio = math.nan
    elif math.isinf(o_t):
        ratio, bound = longest_run(pr, "ompl") / g_t, "at least"
    elif math.isinf(g_t):
        ratio, bound = o_t / longest_run(pr, "gridnav"), "at most"
    else:
        ratio = o_t / g_t
    return {"ratio": ratio, "bound": bound, "gridnav_method": g, "gridnav_s": g_t, "ompl_method": o, "ompl_s": o_t}


def mean_ratio(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """The geometric mean of the ratios that exist; a bound in one direction only carries over."""
    usable = [e for e in entries if math.isfinite(e["ratio"]) and e["ratio"] > 0]
    bounds = {e["bound"] for e in usable} - {""}
    return {"ratio": geometric_mean([e["ratio"] for e in usable]) if usable else math.nan,
            "bound": bounds.pop() if len(bounds) == 1 else ("mixed bounds" if bounds else ""),
            "problems": len(usable), "of": len(entries)}


def ratio_text(entry: dict[str, Any]) -> str:
    if math.isnan(entry["ratio"]):
        return "- (neither side)"
    return (entry["bound"] + " " if entry["bound"] else "") + f"{format_number(entry['ratio'])}x"


def ms_text(seconds: float) -> str:
    return "never" if math.isinf(seconds) else format_number(1e3 * seconds)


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




def time_table(pr: ProblemResult) -> str:
    """Every method on one problem: its default and best settings, and how soon it got within 1 % and
    0.1 % of the optimum."""
    rows = []
    for m in methods("gridnav") + methods("ompl"):
        runs = pr.final[m]
        setting = setting_text(runs[0], pr.p)
        if m in TIMED_PIPELINES:
            setting += f", then {pr.timed_best[m]:g} s"
            default = "-"
        else:
            default = ms_text(median(reach_times(pr.sweep_runs(default_config(m)), pr.optimum, THRESHOLDS[-1])))
        cells = []
        for w in THRESHOLDS:
            times = reach_times(runs, pr.optimum, w)
            cells += [f"{reached(runs, pr.optimum, w):.0%}",
                      "never" if math.isinf(median(times)) else spread(times, 1e3)]
        rows.append([label(m), default, setting, *cells, format_percent(median([final_gap(r, pr.optimum) for r in runs]))])
    return markdown_table(["method", "default: median ms to 0.1 % (sweep)", "best setting", "within 1 %",
                           "ms to 1 %, median [IQR]", "within 0.1 %", "ms to 0.1 %, median [IQR]",
                           "median gap at the end"], rows)


def headline_table(results: list[ProblemResult], entries: dict[str, dict[str, dict[str, Any]]]) -> str:
    return threshold_table(results, entries, ["gridnav's best to 1 % (median ms)", "OMPL's best to 1 %", "OMPL / gridnav",
                                              "gridnav's best to 0.1 % (median ms)", "OMPL's best to 0.1 %",
                                              "OMPL / gridnav"])


def defaults_table(results: list[ProblemResult], entries: dict[str, dict[str, dict[str, Any]]]) -> str:
    return threshold_table(results, entries, ["gridnav at defaults, to 1 %", "OMPL at defaults, to 1 %", "OMPL / gridnav",
                                              "gridnav at defaults, to 0.1 %", "OMPL at defaults, to 0.1 %",
                                              "OMPL / gridnav"])


def threshold_table(results: list[ProblemResult], entries: dict[str, dict[str, dict[str, Any]]],
                    columns: list[str]) -> str:
    """Per problem and threshold: each side's method, its median time and the ratio, under ``columns``."""
    rows = []
    for pr in results:
        row = [pr.p.name]
        for w in THRESHOLDS:
            e = entries[pr.p.name][pct_key(w)]
            row += [f"{label(e['gridnav_method'])}: {ms_text(e['gridnav_s'])}",
                    f"{label(e['ompl_method'])}: {ms_text(e['ompl_s'])}", ratio_text(e)]
        rows.append(row)
    return markdown_table(["problem", *columns], rows)


def pct_key(within: float) -> str:
    """0.01 -> '1pct', 0.001 -> '0.1pct'."""
    return f"{100 * within:g}pct"


def anytime_table(results: list[ProblemResult], budgets: tuple[float, ...], sweep_budget: float) -> str:
    rows = []
    short, long = budgets
    for pr in results:
        for planner in ANYTIME_PLANNERS:
            d_runs = pr.sweep_runs(default_config(planner))
            b_runs = pr.final[planner]
            short_runs = pr.final_short.get(planner) or b_runs
            rows.append([pr.p.name, LABELS[planner], setting_text(d_runs[0], pr.p),
                         format_percent(median(gaps(d_runs, pr.optimum, short))),
                         setting_text(short_runs[0], pr.p), spread(gaps(short_runs, pr.optimum, short), 100, 3),
                         setting_text(b_runs[0], pr.p), format_number(1e3 * median([first_time(r) for r in b_runs])),
                         spread(gaps(b_runs, pr.optimum, long), 100, 3)])
    header = ["problem", "planner", "default setting", f"default: gap after {short:g} s (sweep)",
              f"best setting for {short:g} s", f"gap after {short:g} s, % [IQR]",
              f"best setting for {long:g} s", "first solution (ms)", f"gap after {long:g} s, % [IQR]"]
    return markdown_table(header, rows)


def best_against_best(results: list[ProblemResult], budgets: tuple[float, ...]) -> tuple[str, dict[str, Any]]:
    """Per problem and budget: gridnav's better anytime planner against OMPL's best, both at their
    chosen settings, at equal time."""
    rows = []
    per_problem: dict[str, dict[str, Any]] = {}
    for pr in results:
        entry: dict[str, Any] = {}
        for t in budgets:
            g_gaps = {x: pr.gap(x, t) for x in GRIDNAV_ANYTIME}
            o_gaps = {x: pr.gap(x, t) for x in OMPL_ANYTIME}
            g = min(g_gaps, key=g_gaps.get)
            o = min(o_gaps, key=o_gaps.get)
            ratio = g_gaps[g] / o_gaps[o] if o_gaps[o] > 0 and math.isfinite(o_gaps[o]) else (
                0.0 if math.isinf(o_gaps[o]) and math.isfinite(g_gaps[g]) else math.nan)
            entry[f"{t:g}s"] = {"ratio": ratio, "gridnav_planner": g, "gridnav_gap": g_gaps[g], "ompl_planner": o,
                                "ompl_gap": o_gaps[o], "gaps": {**g_gaps, **o_gaps}}
            rows.append([pr.p.name, f"{t:g} s", f"{LABELS[g]}: {format_percent(g_gaps[g])}",
                         f"{LABELS[o]}: {format_percent(o_gaps[o])}", format_number(ratio)])
        per_problem[pr.p.name] = entry
    return markdown_table(["problem", "time", "gridnav's best (median gap)", "OMPL's best (median gap)",
                           "gridnav / OMPL"], rows), per_problem


def sweep_cost(results: list[ProblemResult]) -> tuple[float, int]:
    runs = [r for pr in results for r in pr.all_runs()]
    return sum(r["elapsed_s"] for r in runs), len(runs)


def peers_section(lines: list[dict[str, Any]], canon: ProblemResult) -> tuple[str, dict[str, Any]]:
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
    g_first = median([first_time(r) for r in canon.final["gridnav-rrt-connect"]])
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
    """Every planner and pipeline at its default and at its best setting on every problem; Python
    peers; the exact optimum's time; a whole Python call; nearest neighbours; scaling. The quick run
    (for development) takes 2 sweep seeds, 3 final seeds, short budgets, one MovingAI map."""
    started = time.monotonic()
    ctx.log("planning")
    exe, docs_dir = ctx.plan_bench_exe, ctx.out_dir
    docs_dir.mkdir(parents=True, exist_ok=True)
    quick = ctx.quick
    sweep_seeds, seeds, first_sweep_seeds, first_seeds = (2, 3, 2, 3) if quick else (
        SWEEP_SEEDS, SEEDS, FIRST_SWEEP_SEEDS, FIRST_SEEDS)
    budgets = (0.01, 0.05) if quick else BUDGETS
    sweep_budget = 0.02 if quick else SWEEP_BUDGET
    pipeline_budgets = (0.01, 0.03) if quick else PIPELINE_BUDGETS
    with tempfile.TemporaryDirectory() as tmp:
        willow = run_python_step(ctx.python, "planning_python.py", "export-willow", tmp)[0]
        problem_list = problems(willow, quick)
        results = [run_problem(exe, p, sweep_seeds, seeds, first_sweep_seeds, first_seeds, sweep_budget, budgets,
                               pipeline_budgets, ctx.log) for p in problem_list]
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

    # The headline: time to within 1 % and 0.1 %, best against best and at the defaults.
    entries = {pr.p.name: {pct_key(w): time_ratio(pr, w) for w in THRESHOLDS} for pr in results}
    default_entries = {pr.p.name: {pct_key(w): time_ratio(pr, w, best_default) for w in THRESHOLDS} for pr in results}
    means = {pct_key(w): mean_ratio([entries[pr.p.name][pct_key(w)] for pr in results]) for w in THRESHOLDS}
    default_means = {pct_key(w): mean_ratio([default_entries[pr.p.name][pct_key(w)] for pr in results])
                     for w in THRESHOLDS}
    time_md = "\n\n".join(f"**{pr.p.name}** (optimum {pr.optimum:.4f})\n\n{time_table(pr)}" for pr in results)
    anytime_md = anytime_table(results, budgets, sweep_budget)
    bab_md, bab = best_against_best(results, budgets)
    peers_md, peers_data = peers_section(peer_lines, canon)
    planner_seconds, run_count = sweep_cost(results)
    scaling_names = {"rrt": "gridnav RRT", "rrt-star": "gridnav RRT*"}
    scaling_times = {scaling_names[planner]: scaling_medians(scaling, planner) for planner in scaling_names}
    radius_note = ", ".join(f"{r['near_radius']:.3g} at {r['size']:,} vertices"
                            for r in nearest if r["structure"] == "gnat")

    # Figures: the canonical convergence of every anytime planner at its chosen setting (its long
    # runs), and each side's best time to 1 % and to 0.1 %, per problem.
    times = [10 ** (k / 20) for k in range(-80, 1)]  # 1e-4 .. 1 s
    curves = {}
    for planner in ANYTIME_PLANNERS:
        runs = canon.final[planner]
        curves[f"{LABELS[planner]} ({setting_text(runs[0], canon.p)})"] = (
            times, [median(gaps(runs, canon.optimum, t)) for t in times])
    plot_convergence(curves, budgets, docs_dir / "performance_planning_convergence.png")
    per_problem_times = []
    for pr in results:
        box: dict[str, list[float]] = {}
        for w in THRESHOLDS:
            e = entries[pr.p.name][pct_key(w)]
            for side in ("gridnav", "ompl"):
                box[f"{'gridnav' if side == 'gridnav' else 'OMPL'}'s best, to {100 * w:g} %"] = reach_times(
                    pr.final[e[f"{side}_method"]], pr.optimum, w)
        per_problem_times.append((pr.p.name, box))
    plot_times_per_problem(per_problem_times, "time to a path that close to the optimum (s)",
                           docs_dir / "performance_planning_time_to_optimum.png")
    plot_nearest(nearest, docs_dir / "performance_planning_nearest.png")
    plot_scaling(scaling_times, docs_dir / "performance_planning_scaling.png")

    # Targets.
    short_key, long_key = (f"{t:g}s" for t in budgets)
    movingai = [pr.p.name for pr in results if pr.p.kind == "movingai"]

    def gap_ratio(problem: str, key: str) -> float:
        return bab.get(problem, {}).get(key, {}).get("ratio", math.nan)

    gap_targets = {}
    for key in (short_key, long_key):
        movingai_ratios = [gap_ratio(q, key) for q in movingai]
        gap_targets[key] = {"canonical": gap_ratio("canonical", key), "movingai_median": median(movingai_ratios),
                            "movingai": dict(zip(movingai, movingai_ratios)), "willow": gap_ratio("willow", key)}
    headline = means[pct_key(THRESHOLDS[-1])]
    fair = {
        **{f"time_to_{pct_key(w)}_vs_best_ompl": means[pct_key(w)]["ratio"] for w in THRESHOLDS},
        "time_to": {"best": means, "defaults": default_means, "problems": entries, "problems_defaults": default_entries},
        **{f"gap_{key}_vs_best_ompl": gap_targets[key] for key in (short_key, long_key)},
        "anytime": bab,
        "sweep": {"fractions_of_diagonal": list(FRACTIONS), "anytime_fractions_of_diagonal": list(ANYTIME_FRACTIONS),
                  "goal_biases": list(GOAL_BIASES), "batches": list(BATCHES), "pipeline_budgets": list(pipeline_budgets),
                  "sweep_seeds": sweep_seeds, "seeds": seeds, "first_sweep_seeds": first_sweep_seeds,
                  "first_seeds": first_seeds, "sweep_budget": sweep_budget, "planner_seconds": planner_seconds,
                  "runs": run_count, "section_seconds": round(time.monotonic() - started)},
        "chosen": {pr.p.name: {m: {"setting": pr.final[m][0]["setting"], "goal_bias": pr.final[m][0].get("goal_bias"),
                                   **({"then_s": pr.timed_best[m]} if m in pr.timed_best else {})}
                               for m in pr.final} for pr in results},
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
    one = means[pct_key(THRESHOLDS[0])]
    targets = [
        TargetCheck(
            "planning.fair.time_to_0.1pct_vs_best_ompl: gridnav's best planner or pipeline reaches a path within 0.1 % "
            "of the optimum >= 2x as fast as OMPL's best (median time, failures never), each at its best setting, "
            "geometric mean over the canonical, MovingAI and Willow Garage problems",
            f"{ratio_text(headline)} (over {headline['problems']} of {headline['of']} problems)",
            headline["ratio"] >= TARGET_TIME_RATIO and headline["bound"] in ("", "at least"),
            f"within 1 %: {ratio_text(one)}; at the defaults {ratio_text(default_means[pct_key(THRESHOLDS[-1])])} "
            f"and {ratio_text(default_means[pct_key(THRESHOLDS[0])])}; per problem in Planning"),
    ]
    for key, t in zip((short_key, long_key), budgets):
        g = gap_targets[key]
        targets.append(TargetCheck(
            f"planning.fair.gap_{key}_vs_best_ompl: gridnav's best anytime gap / OMPL's best after {t:g} s <= 0.5, "
            "both at their best setting, OMPL to the exact goal, canonical and median over the MovingAI queries",
            f"canonical {format_number(g['canonical'])}, MovingAI median {format_number(g['movingai_median'])}",
            g["canonical"] <= TARGET_GAP_RATIO and g["movingai_median"] <= TARGET_GAP_RATIO,
            f"Willow Garage {format_number(g['willow'])}; per problem and planner in Planning"))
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

    all_runs = [r for pr in results for r in pr.all_runs()]
    capped = sum(r.get("capped", False) for r in all_runs)
    ait_runs = sum(r["planner"] == "ompl-aitstar" for r in all_runs)
    crashes: dict[str, int] = {}
    for pr in results:
        for r in pr.all_runs():
            if r.get("crashed"):
                crashes[pr.p.name] = crashes.get(pr.p.name, 0) + 1
    crash_note = ("it did in " + ", ".join(f"{n} runs on {name}" for name, n in crashes.items())
                  + " (of its runs there), which count as failures (no path)" if crashes else "it did not in this run")
    missed = "" if targets[0].met else (
        f"**The target is missed**: gridnav's best is {ratio_text(headline)} as fast as OMPL's best to 0.1 %, "
        f"not the 2x aimed at. ")
    gap_missed = [t.target.split(":")[0] for t in targets[1:3] if not t.met]
    gap_note = ("" if not gap_missed else "**Missed**: " + ", ".join(gap_missed) +
                " (the ratio must be <= 0.5 on the canonical problem and as the MovingAI median). ")
    md = f"""## Planning

Every planner and every pipeline at its own best setting: gridnav's RRT, RRT-Connect, RRT* and
Informed RRT* (the any-angle planner is the reference optimum), alone and followed by gridnav's exact
shortcut (`--shortcut`), beside OMPL's RRT, RRTConnect, RRTstar, InformedRRTstar, SORRTstar, BITstar,
ABITstar and AITstar (Debian's OMPL 1.5.2), alone and followed by OMPL's `PathSimplifier`, all on
gridnav's exact checks: a state is valid on a free cell, an edge when `segment_is_free` accepts it
both ways (`cpp/ompl_adapter/include/gridnav/ompl_exact_checks.hpp`; OMPL's own sampled motion check
would let paths clip corners). **OMPL plans to the exact goal state**, as an OMPL user plans to a
point (`setStartAndGoalStates` with its default threshold, machine epsilon): its planners reach the
goal by sampling it (goal bias, RRTConnect's goal tree, the BIT* family's goal vertex), optimise the
whole path to it, and the length measured is that of the path OMPL returns, nothing appended.
gridnav's planners connect a vertex within their goal radius to the goal point when that edge is free
(their own design) and return a path to exactly the goal point. **The simplifier** is what
`SimpleSetup::simplifySolution()` runs by default: one `PathSimplifier::simplifyMax` call (vertex
reduction, up to five rounds of shortcutting, B-spline smoothing) with the problem's goal and
objective, on the same exact motion check; and, for the user who wants the shortest path it gives,
"until converged": that call repeated until it shortens the path by less than a billionth (at most 32
calls). gridnav's shortcut is `shortcut_path` (`cpp/include/gridnav/path_shortcut.hpp`: rounds of
greedy and random exact shortcuts until a round shortens nothing, at most 32). `gridnav_plan_bench compare` runs the planners of one
problem interleaved, seed by seed, in one process, in an order that rotates with the seed; only
`plan()` / `solve()` and the post-processing are timed, both sides set up beforehand. Every returned
path passed gridnav's directed exact check and ended at the goal, none beat the optimum, and every
anytime trace ends at the path the planner returned (AIT* sometimes returns one of its exact solutions
a little longer than the best it had reported: its trace is then capped at the returned length, in
{capped} of its {ait_runs} runs). AIT* runs in a process of its own, one per seed, because OMPL 1.5.2's
AIT* can abort on an internal assertion (`performForwardSearchIteration`): {crash_note}.

**The measure: time to a path within 1 % and within 0.1 % of the optimum.** A run reaches a
threshold at the first time its best path is at most 1.01 (1.001) x the optimum: an anytime planner on
its own at the improvement that got there (its trace, timed from the start of `solve()` / `plan()`);
a planner that stops at its first solution, and every pipeline, at the end of the whole timed call
(planner, then shortcut or simplifier) if the path it returns is that short, else never. The
**pipelines**: RRT and RRT-Connect, then the shortcut or simplifier; and an anytime planner run for T
seconds, then the shortcut or simplifier (gridnav's Informed RRT*; OMPL's InformedRRTstar and BITstar,
each at the setting chosen for it alone), with T swept over {", ".join(f"{t:g}" for t in pipeline_budgets)} s.
A run that never gets there within its budget (the anytime planners {budgets[-1]:g} s, the first-solution
planners {FIRST_SOLUTION_LIMIT:g} s, a timed pipeline its T) counts as a failure, time infinite. **Equal
success**: each method's time is the median over its seeds, failures infinite, that is the time by which
half of its runs had got there; so every method is compared at the same success rate, 50 %, and one
that gets there in fewer than half its runs has no time ("never"). Each side's best is the method with
the shortest such time on that problem; the ratio is OMPL's best time over gridnav's. Where one side
never gets there, its time is bounded by its longest run and the ratio by that ("at least": OMPL
never; "at most": gridnav never); where neither does, that problem has no ratio and is left out of the
geometric mean (the count of problems in it is given).

**The sweep.** A setting that suits one planner handicaps another, so each planner's settings are
swept on every problem, on both sides alike: the steer distance (OMPL's `setRange`) at
{", ".join(f"{f:g}" for f in FRACTIONS)} of the map's diagonal for the planners that stop at a first
solution and their pipelines ({", ".join(f"{f:g}" for f in ANYTIME_FRACTIONS)} for the anytime planners),
which includes OMPL's default (0.2 of the diagonal, checked against the range OMPL's `setup()` picks),
plus gridnav's default step (the canonical 25 cells, on a map from a file 25 x the larger side / 1000,
as `gridnav plan --map`); the goal bias at {", ".join(f"{b:g}" for b in GOAL_BIASES)} (both libraries'
default {DEFAULT_GOAL_BIAS:g}; RRT-Connect and the BIT* family have none); the BIT* family's samples per
batch at {", ".join(map(str, BATCHES))} (OMPL's default {OMPL_DEFAULT_BATCH}); a timed pipeline's T. The
first-solution planners and their pipelines (milliseconds a run) sweep on {first_sweep_seeds} seeds and are
measured on {first_seeds}; the anytime planners sweep on {sweep_seeds} seeds of {sweep_budget:g} s and are
measured on {seeds} seeds of {budgets[-1]:g} s; the timed pipelines sweep T on {sweep_seeds} seeds and are
measured on {seeds}. The best setting minimises the median time to 0.1 %, then to 1 %, then the median
gap at the end (for the anytime planners on the sweep's {sweep_budget:g} s runs); for the gap after
{budgets[0]:g} s, the median gap then. Defaults are reported from the sweep's runs (for the anytime planners
runs of {sweep_budget:g} s). {run_count:,} runs, {format_number(planner_seconds, 3)} planner seconds; the whole
section {round(time.monotonic() - started)} s.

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

### Time to within 1 % and 0.1 % of the optimum: best against best

{missed}gridnav's best planner or pipeline against OMPL's best, each at its best setting, median time
(failures never): OMPL's best / gridnav's best is **{ratio_text(headline)}** to 0.1 % and
**{ratio_text(one)}** to 1 %, geometric mean over {headline['problems']} and {one['problems']} of the
{len(results)} problems (target for 0.1 %: >= {TARGET_TIME_RATIO:g}x).

{headline_table(results, entries)}

Each at its defaults (every method's default setting, from the sweep; the timed pipelines, which have
no default T, left out): {ratio_text(default_means[pct_key(THRESHOLDS[-1])])} to 0.1 %,
{ratio_text(default_means[pct_key(THRESHOLDS[0])])} to 1 %.

{defaults_table(results, default_entries)}

![each side's best time to 1 % and 0.1 % of the optimum, per problem](performance_planning_time_to_optimum.png)

### Every planner and pipeline, per problem

{time_md}

### Anytime: the gap to the optimum at equal time, every planner at its best setting

{gap_note}Gaps are (length - optimum) / optimum of the best path a run had after t seconds (inf without
one); medians with the interquartile range.

{anytime_md}

Best against best: gridnav's better anytime planner against the best OMPL planner on that problem,
each at its chosen setting, after the same time.

{bab_md}

![gap to the optimum against time, canonical problem, every planner at its best setting](performance_planning_convergence.png)

### Python peers (canonical problem)

`benchmarks/planning_peers.py`, run by the interpreter that has gridnav (benchmark-only packages,
`benchmarks/requirements-peers.txt`): OMPL's own Python bindings (the `ompl` wheel, a newer OMPL than the
C++ bench's) with a state validity checker and a motion validator written in Python that call gridnav's
`is_free_point` and `segment_is_free` (both ways), planning to the exact goal state; and
python-motion-planning's RRT, RRT-Connect and RRT* on its own `Grid` built from the canonical world,
which checks edges with its own line of cells between the rounded end points (every path it returns is
checked with gridnav's exact check afterwards; its goal radius is its steer distance). Each sweeps the
same steer distances on a few runs, then runs its best setting as often as its speed allows (the run
counts). The Python planners cannot report their intermediate paths (OMPL's callback is not bound), so
each anytime budget is a run of its own.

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
