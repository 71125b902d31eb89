"""The planning benchmarks: gridnav's RRT and RRT* beside OMPL's RRT, RRTstar, InformedRRTstar and
RRTConnect, OMPL's nearest-neighbour structures, and the planners' scaling with iterations.

`planning(ctx)` is a section of the report (section_protocol.py): it runs gridnav_plan_bench
(benchmarks/planning/*.cpp) and returns the markdown (tables, links to the PNG figures it saves in
ctx.out_dir), the headline figures, nested as {"planning": {"canonical": {...}, "movingai": {...}}},
and the planning targets. Run as a script it prints them (a quick look while developing):

    python benchmarks/planning_bench.py [--bench-exe build/bench/gridnav_plan_bench] [--docs-dir docs] [--quick]

Every planner gets the same steer distance, goal bias (0.05), goal radius and gridnav's exact
validity checks (gridnav/ompl_exact_checks.hpp); the planners of one problem run interleaved, seed by
seed, in one process, so that machine noise hits all of them alike. Read the ratios; absolute times are
context only.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_commands import run_bench  # noqa: E402
from bench_statistics import geometric_mean, median, power_law_fit  # noqa: E402
from planning_plots import plot_convergence, plot_first_solutions, plot_nearest, plot_scaling  # noqa: E402
from report_format import format_number, format_percent, markdown_table  # noqa: E402
from section_protocol import Context, Section, TargetCheck  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
MOVINGAI_DIR = ROOT / "data" / "movingai"

# (map, scenario): each scenario file holds the map's two longest queries (data/movingai).
MOVINGAI = [
    ("arena.map", "arena.map.scen"),
    ("den312d.map", "den312d.map.scen"),
    ("Berlin_0_256.map", "Berlin_0_256.map.scen"),
    ("room-32-32-4.map", "room-32-32-4-even-1.scen"),
]
MOVINGAI_QUERIES = (0, 1)
MOVINGAI_ANYTIME_QUERY = 1  # the longest query of each map: the RRT* family runs on it
MOVINGAI_STEP = 10.0  # cells; the canonical problem keeps its own 25 and 10
MOVINGAI_GOAL_RADIUS = 2.0
# The canonical square obstacle's extent, in x and in y alike: cells 250..500 (docs/conventions.md).
CANONICAL_SQUARE = (249.5, 500.5)

SEEDS = 30
BUDGETS = (0.1, 1.0)  # seconds: the RRT* family's path after each
MOVINGAI_BUDGET = 0.1  # the RRT* family on the MovingAI maps: the first budget only, to keep the bench short
FIRST_SOLUTION_LIMIT = 1.0  # seconds: a planner that stops at its first solution fails after this

FIRST_SOLUTION_PLANNERS = ["gridnav-rrt", "ompl-rrt", "ompl-rrtconnect"]
ANYTIME_PLANNERS = ["gridnav-rrt-star", "ompl-rrtstar", "ompl-informed-rrtstar"]
LABELS = {
    "gridnav-rrt": "gridnav RRT",
    "ompl-rrt": "OMPL RRT",
    "ompl-rrtconnect": "OMPL RRTConnect",
    "gridnav-rrt-star": "gridnav RRT*",
    "ompl-rrtstar": "OMPL RRTstar",
    "ompl-informed-rrtstar": "OMPL InformedRRTstar",
}

NEAREST_SIZES = [1000, 3000, 10000, 30000, 100000]
NEAREST_QUERIES = 5000
NEAREST_LINEAR_QUERIES = 200  # the linear scan costs O(size) per query
SCALING_ITERATIONS = [1000, 3000, 10000, 30000, 100000]
SCALING_SEEDS = 3


def movingai_options(map_name: str, scen_name: str, query: int) -> dict[str, Any]:
    return {"map": MOVINGAI_DIR / map_name, "scen": MOVINGAI_DIR / scen_name, "query": query,
            "step": MOVINGAI_STEP, "goal_radius": MOVINGAI_GOAL_RADIUS}


@dataclass
class ProblemRuns:
    """Every run of the planners on one problem, and the problem's any-angle optimum."""

    problem: dict[str, Any]
    optimum: float
    runs: list[dict[str, Any]]

    def of(self, planner: str) -> list[dict[str, Any]]:
        return [r for r in self.runs if r["planner"] == planner]


def compare(exe: Path, problem_options: dict[str, Any], planners: list[str], budget: float, seeds: int) -> ProblemRuns:
    lines = run_bench(exe, "compare", **problem_options, planners=planners, seeds=seeds,
                      first_limit=FIRST_SOLUTION_LIMIT, budget=budget)
    optimum = run_bench(exe, "optimum", **problem_options)[0]["length"]
    runs = [r for r in lines if r["kind"] == "run"]
    invalid = [r for r in runs if r["solved"] and not r["path_valid"]]
    if invalid:
        raise RuntimeError(f"{len(invalid)} paths fail gridnav's exact check: {invalid[0]}")
    return ProblemRuns(lines[0], optimum, runs)


def length_at(run: dict[str, Any], t: float) -> float:
    """The path an anytime run would have returned had it stopped after t seconds; inf without one."""
    lengths = [length for when, length in run["improvements"] if when <= t]
    return lengths[-1] if lengths else math.inf


def first_solution_time(run: dict[str, Any]) -> float:
    return run["time_to_first_solution_s"] if run["solved"] else math.inf


def success_rate(runs: list[dict[str, Any]]) -> float:
    return sum(r["solved"] for r in runs) / len(runs)


def gap(length: float, optimum: float) -> float:
    return (length - optimum) / optimum


def median_gap(runs: list[dict[str, Any]], optimum: float, t: float) -> float:
    return median([gap(length_at(r, t), optimum) for r in runs])


def check_optimum(runs: ProblemRuns) -> None:
    """No planner may beat the optimum: a shorter path would prove the visibility graph wrong."""
    shortest = min((r["final_length"] for r in runs.runs if r["solved"]), default=math.inf)
    if shortest < runs.optimum * (1 - 1e-9):
        raise RuntimeError(f"{runs.problem['problem']}: a path of {shortest} beats the optimum {runs.optimum}")


def canonical_reference(problem: dict[str, Any]) -> float:
    """The canonical optimum worked out by hand, to check the visibility-graph search: the start lies
    left of the square and the goal right of it, so the shortest path runs to a corner of the square's
    left side, along its top or bottom side, and from the corner there to the goal."""
    lo, hi = CANONICAL_SQUARE
    start, goal = (problem["start_x"], problem["start_y"]), (problem["goal_x"], problem["goal_y"])
    assert start[0] < lo and goal[0] > hi, "the start left of the square, the goal right of it"
    return min(math.dist(start, (lo, y)) + (hi - lo) + math.dist((hi, y), goal) for y in (lo, hi))


def canonical_section(canon: ProblemRuns) -> tuple[str, dict[str, float]]:
    rows = []
    base_first = median([first_solution_time(r) for r in canon.of("gridnav-rrt")])
    base_star_first = median([first_solution_time(r) for r in canon.of("gridnav-rrt-star")])
    for planner in FIRST_SOLUTION_PLANNERS + ANYTIME_PLANNERS:
        runs = canon.of(planner)
        anytime = planner in ANYTIME_PLANNERS
        t_first = median([first_solution_time(r) for r in runs])
        base = base_star_first if anytime else base_first
        rows.append([
            LABELS[planner], f"{success_rate(runs):.0%}", format_number(1e3 * t_first), format_number(t_first / base),
            format_number(median([r["first_length"] for r in runs if r["solved"]]), 5),
            *(format_percent(median_gap(runs, canon.optimum, b)) if anytime else "-" for b in BUDGETS),
            format_number(median([r["iterations"] / r["elapsed_s"] for r in runs]) if anytime else math.nan),
        ])
    header = ["planner", "success", "time to first solution (ms)", "vs gridnav (same kind)",
              "first path length", *(f"gap after {b:g} s" for b in BUDGETS), "iterations/s"]
    star = canon.of("gridnav-rrt-star")
    ompl = canon.of("ompl-rrtstar")
    headline = {}
    for b in BUDGETS:
        key = f"{b:g}s"
        headline[f"rrt_star_gap_{key}"] = median_gap(star, canon.optimum, b)
        headline[f"ompl_rrtstar_gap_{key}"] = median_gap(ompl, canon.optimum, b)
        headline[f"ompl_informed_rrtstar_gap_{key}"] = median_gap(canon.of("ompl-informed-rrtstar"), canon.optimum, b)
    headline["rrt_first_solution_vs_ompl"] = median(
        [first_solution_time(r) for r in canon.of("ompl-rrt")]) / base_first
    return markdown_table(header, rows), headline


def movingai_first_section(problems: list[ProblemRuns]) -> tuple[str, dict[str, float]]:
    rows = []
    ratios = []
    for p in problems:
        t = {planner: median([first_solution_time(r) for r in p.of(planner)]) for planner in FIRST_SOLUTION_PLANNERS}
        ratios.append(t["ompl-rrt"] / t["gridnav-rrt"])
        for planner in FIRST_SOLUTION_PLANNERS:
            runs = p.of(planner)
            lengths = [r["first_length"] for r in runs if r["solved"]]
            rows.append([
                p.problem["problem"], LABELS[planner], f"{success_rate(runs):.0%}", format_number(1e3 * t[planner]),
                format_number(t[planner] / t["gridnav-rrt"]), format_number(median(lengths) / p.optimum),
                format_number(median([r["iterations"] for r in runs])),
                format_number(median([r["vertices"] for r in runs])),
            ])
    header = ["query", "planner", "success", "time to first solution (ms)", "vs gridnav RRT",
              "first path / optimum", "iterations", "vertices"]
    gridnav = [r for p in problems for r in p.of("gridnav-rrt")]
    ompl = [r for p in problems for r in p.of("ompl-rrt")]
    headline = {
        # The geometric mean over the queries of (OMPL RRT's median / gridnav RRT's median).
        "rrt_first_solution_vs_ompl": geometric_mean(ratios),
        "rrt_first_solution_vs_ompl_min": min(ratios),
        "success_rate": success_rate(gridnav),
        "ompl_success_rate": success_rate(ompl),
    }
    return markdown_table(header, rows), headline


def ratio_breakdown(problems: list[ProblemRuns]) -> str:
    """OMPL RRT's time over gridnav RRT's, split into two factors whose product it is (medians): the
    iterations each planner needs, and OMPL's time per iteration against gridnav's (both on OMPL's GNAT)."""
    rows = []
    for p in problems:
        t = {k: median([first_solution_time(r) for r in p.of(k)]) for k in ("gridnav-rrt", "ompl-rrt")}
        it = {k: median([r["iterations"] for r in p.of(k)]) for k in ("gridnav-rrt", "ompl-rrt")}
        rows.append([p.problem["problem"], format_number(t["ompl-rrt"] / t["gridnav-rrt"]),
                     format_number(it["ompl-rrt"] / it["gridnav-rrt"]),
                     format_number((t["ompl-rrt"] / it["ompl-rrt"]) / (t["gridnav-rrt"] / it["gridnav-rrt"]))])
    return markdown_table(["query", "OMPL RRT / gridnav RRT (time)", "= OMPL's / gridnav's iterations",
                           "x time per iteration, OMPL vs gridnav"], rows)


def movingai_anytime_section(problems: list[ProblemRuns]) -> tuple[str, dict[str, float]]:
    rows = []
    star, ompl = [], []
    for p in problems:
        for planner in ANYTIME_PLANNERS:
            runs = p.of(planner)
            g = median_gap(runs, p.optimum, MOVINGAI_BUDGET)
            if planner == "gridnav-rrt-star":
                star.append(g)
            if planner == "ompl-rrtstar":
                ompl.append(g)
            rows.append([
                p.problem["problem"], LABELS[planner], f"{success_rate(runs):.0%}",
                format_number(1e3 * median([first_solution_time(r) for r in runs])), format_percent(g),
                format_number(median([r["iterations"] for r in runs])),
            ])
    header = ["query", "planner", "success", "time to first solution (ms)",
              f"gap after {MOVINGAI_BUDGET:g} s", "iterations"]
    headline = {f"rrt_star_gap_{MOVINGAI_BUDGET:g}s": median(star),
                f"ompl_rrtstar_gap_{MOVINGAI_BUDGET:g}s": median(ompl)}
    return markdown_table(header, rows), headline


def optimum_table(problems: list[ProblemRuns], canonical_by_hand: float) -> str:
    rows = []
    for p in problems:
        octile = p.problem["octile_length"]
        reference = (f"{canonical_by_hand:.4f} (around the square, by hand)" if octile is None
                     else f"{octile:.4f} (8-connected, .scen)")
        start, goal = (p.problem["start_x"], p.problem["start_y"]), (p.problem["goal_x"], p.problem["goal_y"])
        query = f"({start[0]:g}, {start[1]:g}) -> ({goal[0]:g}, {goal[1]:g})"
        rows.append([p.problem["problem"], f"{p.problem['width']} x {p.problem['height']}",
                     f"{p.problem['free_fraction']:.0%}", query,
                     f"{p.problem['step']:g} / {p.problem['goal_radius']:g}", f"{p.optimum:.4f}", reference])
    return markdown_table(["problem", "cells", "free", "query", "step / goal radius", "any-angle optimum",
                           "reference"], rows)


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


def planning(ctx: Context) -> Section:
    """gridnav's RRT / RRT* beside OMPL's planners, OMPL's nearest-neighbour structures, planner scaling.
    The quick run takes 3 seeds and smaller sweeps."""
    ctx.log("planning")
    bench_exe, docs_dir = ctx.plan_bench_exe, ctx.out_dir
    docs_dir.mkdir(parents=True, exist_ok=True)
    seeds = 3 if ctx.quick else SEEDS
    nearest_sizes = NEAREST_SIZES[:3] if ctx.quick else NEAREST_SIZES
    scaling_iterations = SCALING_ITERATIONS[:3] if ctx.quick else SCALING_ITERATIONS
    canon = compare(bench_exe, {"problem": "canonical"}, FIRST_SOLUTION_PLANNERS + ANYTIME_PLANNERS, max(BUDGETS),
                    seeds)
    check_optimum(canon)
    canonical_by_hand = canonical_reference(canon.problem)
    if abs(canon.optimum - canonical_by_hand) > 1e-4:
        raise RuntimeError(f"visibility-graph optimum {canon.optimum} != {canonical_by_hand} around the square")
    first, anytime = [], []
    for map_name, scen_name in MOVINGAI:
        for q in MOVINGAI_QUERIES:
            first.append(compare(bench_exe, movingai_options(map_name, scen_name, q), FIRST_SOLUTION_PLANNERS,
                                 MOVINGAI_BUDGET, seeds))
        anytime.append(compare(bench_exe, movingai_options(map_name, scen_name, MOVINGAI_ANYTIME_QUERY),
                               ANYTIME_PLANNERS, MOVINGAI_BUDGET, seeds))
    for p in first + anytime:
        check_optimum(p)
    nearest = run_bench(bench_exe, "nearest", sizes=nearest_sizes, queries=NEAREST_QUERIES,
                        linear_queries=NEAREST_LINEAR_QUERIES)
    scaling = run_bench(bench_exe, "scaling", iterations=scaling_iterations, seeds=SCALING_SEEDS)

    canon_table, canon_headline = canonical_section(canon)
    first_table, first_headline = movingai_first_section(first)
    anytime_table, anytime_headline = movingai_anytime_section(anytime)
    scaling_names = {"rrt": "gridnav RRT", "rrt-star": "gridnav RRT*"}
    scaling_times = {scaling_names[planner]: scaling_medians(scaling, planner) for planner in scaling_names}
    radius_note = ", ".join(f"{r['near_radius']:.3g} at {r['size']:,} vertices"
                            for r in nearest if r["structure"] == "gnat")

    times = [10 ** (k / 20) for k in range(-80, 1)]  # 1e-4 .. 1 s
    plot_convergence({LABELS[planner]: (times, [median_gap(canon.of(planner), canon.optimum, t) for t in times])
                      for planner in ANYTIME_PLANNERS}, BUDGETS, docs_dir / "performance_planning_convergence.png")
    plot_first_solutions([(p.problem["problem"], {LABELS[planner]: [first_solution_time(r) for r in p.of(planner)]
                                                  for planner in FIRST_SOLUTION_PLANNERS}) for p in [canon] + first],
                         docs_dir / "performance_planning_first_solution.png")
    plot_nearest(nearest, docs_dir / "performance_planning_nearest.png")
    plot_scaling(scaling_times, docs_dir / "performance_planning_scaling.png")

    headline = {"planning": {"canonical": canon_headline, "movingai": {**first_headline, **anytime_headline}}}
    c, m = canon_headline, headline["planning"]["movingai"]
    targets = []
    for b in BUDGETS:
        key = f"{b:g}s"
        targets.append(TargetCheck(
            f"canonical, gap after {b:g} s: gridnav RRT* <= 1/2 OMPL RRTstar",
            f"{format_percent(c[f'rrt_star_gap_{key}'])} vs {format_percent(c[f'ompl_rrtstar_gap_{key}'])} "
            f"({format_number(c[f'ompl_rrtstar_gap_{key}'] / c[f'rrt_star_gap_{key}'])}x smaller)",
            c[f"rrt_star_gap_{key}"] <= 0.5 * c[f"ompl_rrtstar_gap_{key}"]))
    targets.append(TargetCheck(
        "MovingAI: gridnav RRT's time to first solution <= 1/3 OMPL RRT's",
        f"{format_number(m['rrt_first_solution_vs_ompl'])}x faster (geometric mean over the queries; "
        f"least {format_number(m['rrt_first_solution_vs_ompl_min'])}x)",
        m["rrt_first_solution_vs_ompl"] >= 3.0,
        "both RRTs query OMPL's GNAT, which dominates an iteration; see the breakdown in Planning"))
    targets.append(TargetCheck(
        "MovingAI: gridnav RRT's success rate no lower than OMPL RRT's",
        f"{m['success_rate']:.1%} vs {m['ompl_success_rate']:.1%}", m["success_rate"] >= m["ompl_success_rate"]))

    md = f"""## Planning

gridnav's RRT and RRT* beside OMPL's `RRT`, `RRTstar`, `InformedRRTstar` and `RRTConnect`
(`gridnav_plan_bench compare`). Every planner gets the same steer distance (OMPL `setRange`), goal
bias 0.05 (`setGoalBias`; RRTConnect has none) and goal region (within the goal radius of the goal
point, with a free edge to it; the path then ends exactly at the goal point, as gridnav's does), and
gridnav's exact checks: a state is valid on a free cell, an edge when `segment_is_free` accepts it
both ways (`cpp/ompl_adapter/include/gridnav/ompl_exact_checks.hpp`; OMPL's own sampled motion check would let
paths clip corners). OMPL's other parameters are its defaults (RRTstar: k-nearest rewiring, rewire
factor 1.1). {seeds} seeds per problem; in each seed the planners run one after the other in this
process, in an order that rotates with the seed. Only `plan()` / `solve()` is timed; both sides set up
their planner and problem beforehand. A planner that stops at its first solution (RRT, RRTConnect)
fails after {FIRST_SOLUTION_LIMIT:g} s; the RRT* family runs for its whole budget, and its gap after t
seconds is that of the best path it had found by then ((length - optimum) / optimum; inf without a
path). Every returned path was checked with gridnav's directed exact check: all valid.

The optimum is the shortest path of straight segments that gridnav's exact check accepts, from A*
on the visibility graph of the blocked cells' convex corners (`cpp/src/any_angle_optimum.cpp`).
On the canonical problem it equals the path around the square worked out by hand; on the MovingAI
maps it lies below the `.scen` files' 8-connected optimum, as an any-angle path may.

{optimum_table([canon] + first, canonical_by_hand)}

### Canonical problem (step 25, goal radius 10)

{canon_table}

"vs gridnav": median time to first solution over gridnav RRT's (RRT, RRTConnect) or gridnav RRT*'s
(the RRT* family). ![gap to the optimum against time](performance_planning_convergence.png)

### MovingAI maps: time to first solution (step {MOVINGAI_STEP:g}, goal radius {MOVINGAI_GOAL_RADIUS:g} cells)

Maps and queries from `data/movingai` (the two longest queries of each map; query `#k` is
line k of its trimmed `.scen` file). Cells are 1 x 1, centred on the map's integer coordinates.
Both RRTs find nearest vertices with OMPL's GNAT, so the comparison is of the planners, not of
their nearest-neighbour structure.

{first_table}

![time to first solution](performance_planning_first_solution.png)

Where the ratio comes from, as two factors that multiply to it: the iterations each planner needs (gridnav draws samples from the free cells only, OMPL's RRT
from the whole map, obstacles included: which needs fewer depends on the map), and the time per
iteration on the same structure (an iteration whose edge is blocked adds no vertex and costs less,
so a planner with many blocked edges has cheaper iterations).

{ratio_breakdown(first)}

### MovingAI maps: the RRT* family after {MOVINGAI_BUDGET:g} s (the longest query of each map)

{anytime_table}

### Nearest neighbours (OMPL's structures, as gridnav's planner uses them)

`gridnav_plan_bench nearest`: {NEAREST_QUERIES:,} nearest and radius queries ({NEAREST_LINEAR_QUERIES} for the linear
scan) on uniform random points over the canonical map, the distance function of gridnav's tree; the
radius is RRT*'s neighbourhood radius on the canonical map at that size. "nearest exact": share of
answers at the true nearest distance (SqrtApprox is approximate by design).

{nearest_section(nearest)}

![nearest-neighbour query time](performance_planning_nearest.png)

### Planner scaling (canonical problem, fixed iterations, {SCALING_SEEDS} seeds, medians)

{markdown_table(["planner", *(f"{n:,} it. (ms)" for n in scaling_iterations), "slope of log time vs log iterations"],
                [[name, *(format_number(1e3 * t) for t in times), f"{power_law_fit(sizes, times)[0]:.2f}"]
                 for name, (sizes, times) in scaling_times.items()])}

![time against iterations](performance_planning_scaling.png)

RRT* connects each new vertex within min(gamma sqrt(log n / n), step) (Karaman & Frazzoli's radius,
capped by the step); on the canonical map that radius is {radius_note}, so while
it is capped the neighbourhoods fill up as the tree densifies and the time per iteration grows with
n: hence a slope above 1 for RRT* over this range. RRT's per-iteration cost stays nearly constant.
"""
    return Section(md, headline, targets)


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
