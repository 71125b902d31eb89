"""Planning: the assignment's RRT tree and path, RRT-Connect and the best anytime planner (Informed
RRT*) on the canonical problem; length against time with the exact optimum; success and length over
seeds; the goal bias and the steer distance; the nearest-neighbour structures. Every run goes to the
core's planners; Python loops over seeds and settings, never over a tree's vertices."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from gridnav.config import PLANNER_TITLES, planner_info
from gridnav.io.planning_files import run_figure
from gridnav.pipelines.planning import plan, run_planning, shortest_path, tree_vertices
from gridnav.report.context import ReportContext
from gridnav.report.tables import Table

TITLE = "Planning"
TEMPLATE = "planning.md.j2"
STEPS = 5
PICTURED = ("rrt", "rrt-connect", "informed-rrt-star")
OVER_SEEDS = ("rrt", "rrt-connect", "rrt-star", "informed-rrt-star")
GOAL_BIASES = (0.0, 0.05, 0.2, 0.5)
STEER_DISTANCES = (10.0, 25.0, 50.0, 100.0)
NEAREST = ("gnat", "sqrt-approx", "linear")
FIRST_SEED = 1


def build(ctx: ReportContext) -> dict:
    spec = ctx.scenario.planning
    optimum, optimum_path = shortest_path(ctx.world, spec.start, spec.goal)
    data = {"start": spec.start, "goal": spec.goal, "optimum": optimum, "optimum_corners": len(optimum_path) - 2,
            "step": spec.step, "goal_bias": spec.goal_bias, "goal_radius": spec.goal_radius, "seed": spec.seed,
            "anytime_iterations": ctx.budgets.anytime_iterations}
    data["pictures"] = pictures(ctx)
    ctx.step("trees")
    data.update(convergence(ctx, optimum))
    ctx.step("convergence")
    data.update(over_seeds(ctx, optimum))
    ctx.step("seeds")
    data.update(bias_and_steer(ctx))
    ctx.step("goal bias and steer")
    data.update(nearest_neighbours(ctx))
    ctx.step("nearest neighbours")
    data["quoted_from"] = ctx.benchmark.provenance("planning")
    # The benchmark's best-against-best comparison: each side's best anytime planner at its best setting.
    fair = ("planning", "fair", "anytime", "canonical")
    data["quoted"] = {budget: {"gridnav_gap": ctx.benchmark.value(*fair, budget, "gridnav_gap"),
                               "gridnav_planner": ctx.benchmark.text(*fair, budget, "gridnav_planner"),
                               "ompl_gap": ctx.benchmark.value(*fair, budget, "ompl_gap"),
                               "ompl_planner": ctx.benchmark.text(*fair, budget, "ompl_planner")}
                      for budget in ("0.1s", "1s")}
    data["quoted_available"] = all(v is not None for q in data["quoted"].values() for v in q.values())
    return data


def _with(ctx: ReportContext, **changes):
    return ctx.scenario.replaced_in("planning", "report", **changes)


def pictures(ctx: ReportContext) -> list[dict]:
    out = []
    for planner in PICTURED:  # three runs, each one picture
        changes = {"planner": planner}
        if planner_info(planner).anytime:  # it improves for the anytime budget
            changes["max_iterations"] = ctx.budgets.anytime_iterations
        scenario = _with(ctx, **changes)
        run = run_planning(scenario)
        r = run.result
        name = ctx.save(run_figure(run, outlines=ctx.canonical_run.obstacle_boxes), f"plan_{planner.replace('-', '_')}.png")
        out.append({"planner": PLANNER_TITLES[planner], "figure": name, "length": r.path_length,
                    "samples": r.iterations, "vertices": tree_vertices(r),
                    "first_ms": r.time_to_first_solution_s * 1e3, "elapsed_s": r.elapsed_s, "solved": r.solved})
    return out


def _settings(ctx: ReportContext, **changes) -> dict:
    settings = ctx.scenario.planning.settings().model_dump()
    settings.update(changes)
    return settings


def convergence(ctx: ReportContext, optimum: float) -> dict:
    """Best length against time for RRT* and Informed RRT*, one seed, the same time budget."""
    spec = ctx.scenario.planning
    budget = ctx.budgets.anytime_time_limit * (5 if not ctx.budgets.quick else 3)
    fig = Figure(figsize=(10, 4.6), dpi=120, layout="constrained")
    ax = fig.subplots()
    finals = {}
    for planner, colour in (("rrt-star", "tab:blue"), ("informed-rrt-star", "tab:green")):
        r = plan(ctx.world, spec.start, spec.goal, **_settings(ctx, planner=planner, max_iterations=10**8,
                                                                time_limit=budget, seed=FIRST_SEED))
        imp = np.asarray(r.convergence).reshape(-1, 3)
        t = np.append(imp[:, 1], r.elapsed_s)
        length = np.append(imp[:, 2], imp[-1, 2])
        ax.step(t * 1e3, length, where="post", color=colour, linewidth=1.5,
                label=f"{PLANNER_TITLES[planner]} ({r.iterations:,} samples, ends {100 * (imp[-1, 2] / optimum - 1):.2f} % "
                      f"above)")
        finals[planner] = (float(imp[-1, 2]), r.iterations)
    ax.axhline(optimum, color="k", linestyle="--", linewidth=1, label=f"exact optimum {optimum:.2f} (any-angle search)")
    ax.set_xscale("log")
    ax.set_xlabel("time since the call (ms, log scale)")
    ax.set_ylabel("best path length (cells)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Length against time, canonical problem, seed {FIRST_SEED}, {budget:g} s budget (measured now)")
    return {"convergence_figure": ctx.save(fig, "plan_length_vs_time.png"), "convergence_budget": budget,
            "rrt_star_final": finals["rrt-star"][0], "informed_final": finals["informed-rrt-star"][0]}


def _runs(ctx: ReportContext, seeds: int, **changes) -> dict:
    """One planner setting over seeds FIRST_SEED..: success rate, median length, time and samples to the
    first solution (over the solved runs)."""
    spec = ctx.scenario.planning
    results = [plan(ctx.world, spec.start, spec.goal, **_settings(ctx, seed=FIRST_SEED + k, **changes))
               for k in range(seeds)]
    solved = [r for r in results if r.solved]
    median = (lambda values: float(np.median(values)) if solved else float("nan"))
    return {"success": len(solved) / len(results), "length": median([r.path_length for r in solved]),
            "first_ms": median([r.time_to_first_solution_s * 1e3 for r in solved]),
            "first_samples": median([r.first_solution_iteration for r in solved]),
            "elapsed_ms": median([r.elapsed_s * 1e3 for r in results])}


def over_seeds(ctx: ReportContext, optimum: float) -> dict:
    seeds = ctx.budgets.planning_seeds
    limit = ctx.budgets.anytime_time_limit
    table = Table(["planner", "success (%)", "median length (cells)", "median gap to the optimum (%)",
                   "median time to the first solution (ms)", "median samples to the first solution (count)",
                   "median run time (ms)"])
    for planner in OVER_SEEDS:
        anytime = planner_info(planner).anytime
        s = _runs(ctx, seeds, planner=planner, **({"max_iterations": 10**8, "time_limit": limit} if anytime else {}))
        label = PLANNER_TITLES[planner] + (f" ({limit:g} s)" if anytime else " (first solution)")
        table.add(label, 100 * s["success"], s["length"], 100 * (s["length"] / optimum - 1), s["first_ms"],
                  s["first_samples"], s["elapsed_ms"])
    return {"seeds_table": table.markdown(), "seeds": seeds, "anytime_limit": limit}


def bias_and_steer(ctx: ReportContext) -> dict:
    seeds = ctx.budgets.sweep_seeds
    spec = ctx.scenario.planning
    bias = Table(["goal bias", "goal bias (-)", "success (%)", "median samples to the first solution (count)",
                  "median time to the first solution (ms)", "median length (cells)"])
    samples = []
    for value in GOAL_BIASES:
        s = _runs(ctx, seeds, planner="rrt", goal_bias=value)
        samples.append(s["first_samples"])
        bias.add(f"{value:g}{' (default)' if value == spec.goal_bias else ''}", value, 100 * s["success"],
                 s["first_samples"], s["first_ms"], s["length"])
    steer = Table(["steer distance", "steer distance (cells)", "success (%)",
                   "median samples to the first solution (count)", "median time to the first solution (ms)",
                   "median length (cells)", "RRT* length after the budget (cells)"])
    for value in STEER_DISTANCES:
        s = _runs(ctx, seeds, planner="rrt", step=value)
        star = _runs(ctx, seeds, planner="rrt-star", step=value, max_iterations=10**8,
                     time_limit=ctx.budgets.anytime_time_limit)
        steer.add(f"{value:g}{' (default)' if value == spec.step else ''}", value, 100 * s["success"],
                  s["first_samples"], s["first_ms"], s["length"], star["length"])
    return {"bias_table": bias.markdown(), "steer_table": steer.markdown(), "sweep_seeds": seeds,
            "bias_samples": samples, "biases": GOAL_BIASES}


def nearest_neighbours(ctx: ReportContext) -> dict:
    spec = ctx.scenario.planning
    n = ctx.budgets.nearest_iterations
    table = Table(["structure", "run time (s)", "time per sample (µs)", "path length (cells)", "tree vertices (count)"])
    lengths = {}
    for name in NEAREST:
        r = plan(ctx.world, spec.start, spec.goal, **_settings(ctx, planner="rrt-star", nearest=name, max_iterations=n,
                                                                time_limit=float("inf"), seed=FIRST_SEED))
        lengths[name] = r.path_length
        table.add(name, r.elapsed_s, r.elapsed_s / r.iterations * 1e6, r.path_length, r.tree.size)
    return {"nearest_table": table.markdown(), "nearest_iterations": n,
            "gnat_equals_linear": lengths["gnat"] == lengths["linear"]}
