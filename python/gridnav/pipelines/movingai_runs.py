"""A MovingAI sweep: the chosen queries of a ``.scen`` file, each with every planner and seed, on its
``.map``, and each query's exact any-angle optimum, as the tasks of ``gridnav.pipelines.sweep_engine``.

The queries. ``queries=None`` takes all of them; ``queries=N`` takes N spread evenly over the
scenario's buckets: the queries sorted by bucket (then by their order in the file), and of those the
first, the last and N - 2 evenly between.

The runs. Each run plans with the core's Planner on the map as read (``read_movingai_map``: a
query's cells are its points), with PlannerSettings' defaults except the distances (step, goal
radius), which scale with the map's larger side as on any map file (``scaled_distances``), the step
never below one cell. A run's
result depends only on its map, query, planner, settings and seed, wherever it runs, as long as it
ends on its sample budget or its first solution rather than on the clock (a run that hits its time
limit has drawn as many samples as the machine allowed).

The two optimums. The ``.scen`` file gives the shortest 8-connected path (octile moves, no corner
cutting); an any-angle path (every planner's here) can be shorter than it, down to the exact
any-angle optimum (``any_angle_optimum``), which the sweep computes once per query. Both ratios are
reported: over the octile optimum a good any-angle path scores below 1.

With a robot (``MovingAISweep.robot``). A query's cells are the positions of its start and goal
poses; their headings are drawn by ``draw_headings``: the generator
``numpy.random.default_rng([heading_seed, query index])`` gives pairs (start yaw, goal yaw), each
uniform in [-pi, pi) as ``-pi + 2 pi * random(2)``, and the first pair whose two poses have the
footprint on no occupied cell (``FootprintChecker.pose_free``) is the query's; after
``heading_draws`` pairs without one the query is skipped (``MovingAISweepResult.skipped``). Every
planner and seed of a query plans between the same two poses, with the core's PosePlanner. The two
optimums stay the point's, as the ``.scen`` file and ``any_angle_optimum`` define them.
"""

from __future__ import annotations

import dataclasses
import functools
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gridnav import _core
from gridnav.config.movingai_sweep import MovingAISweep
from gridnav.config.robot import Robot
from gridnav.pipelines.map_planning import scaled_distances
from gridnav.config import planner_info
from gridnav.pipelines.planning import Planner, shortest_path, tree_vertices
from gridnav.pipelines.pose_planning import PosePlanner, check_tolerance, core_footprint
from gridnav.pipelines.sweep_engine import Progress, SweepOutcome, SweepTask, run_sweep
from gridnav.sources.world import check_point_free


@dataclass(frozen=True)
class MovingAIQuery:
    """One chosen query: its index in the scenario file (0 = the first query line), bucket, start and
    goal (cells, which are points of the map's frame) and the file's octile optimum."""

    index: int
    bucket: int
    start: tuple[float, float]
    goal: tuple[float, float]
    octile_optimum: float


@dataclass(frozen=True)
class QueryHeadings:
    """The headings a query's start and goal got (radians counter-clockwise in the map's frame): drawn
    from ``seed`` (the sweep's heading_seed), the pair ``draw`` (0 = the first) of its stream."""

    seed: int
    draw: int
    start_yaw: float
    goal_yaw: float


@dataclass(frozen=True)
class RunTask:
    """What a worker needs for one run (picklable, small): the map file and one query, planner, seed;
    with a robot, the robot (Robot's fields) and the query's headings."""

    map_file: str
    query: MovingAIQuery
    settings: dict[str, Any]  # PlannerSettings' fields, planner and seed included
    robot: dict[str, Any] | None = None
    headings: QueryHeadings | None = None


@dataclass(frozen=True)
class OptimumTask:
    map_file: str
    query: MovingAIQuery


@functools.lru_cache(maxsize=8)
def _map(path: str) -> _core.OccupancyGrid:
    """A worker reads each map once."""
    return _core.read_movingai_map(path)


def chosen_queries(queries: list[_core.MovingAIQuery], count: int | None) -> list[int]:
    """The indices of the queries a sweep runs, in file order (see the module's docstring)."""
    if count is None:
        return list(range(len(queries)))
    if count > len(queries):
        raise ValueError(f"queries: {count} asked for, the scenario has {len(queries)}")
    by_bucket = sorted(range(len(queries)), key=lambda i: (queries[i].bucket, i))
    picks = np.round(np.linspace(0, len(queries) - 1, count)).astype(int) if count > 1 else np.array([0])
    return sorted(by_bucket[i] for i in picks)


def read_sweep_queries(map_file: Path, scenario_file: Path, count: int | None) -> tuple[_core.OccupancyGrid, list[MovingAIQuery]]:
    """The map and the chosen queries, checked before any run: the scenario's map size must be the
    map's, and every start and goal a free cell. Raises OSError or ValueError naming the file."""
    grid = _core.read_movingai_map(str(map_file))
    lines = _core.read_movingai_scenario(str(scenario_file))
    if not lines:
        raise ValueError(f"{scenario_file}: the scenario has no queries")
    g = grid.geometry
    chosen = []
    for i in chosen_queries(lines, count):
        q = lines[i]
        if (q.map_width, q.map_height) != (g.width, g.height):
            raise ValueError(f"{scenario_file}: query {i} is for a {q.map_width} x {q.map_height} map "
                             f"({q.map}), {map_file} is {g.width} x {g.height}")
        for what, point in (("start", q.start), ("goal", q.goal)):
            check_point_free(grid, *point, f"{scenario_file}: query {i}'s {what}")
        chosen.append(MovingAIQuery(i, q.bucket, tuple(map(float, q.start)), tuple(map(float, q.goal)),
                                    float(q.octile_length)))
    return grid, chosen


def heading_generator(seed: int, query: int) -> np.random.Generator:
    """The stream of one query's headings: independent of the other queries and of which are chosen."""
    return np.random.default_rng([seed, query])


def draw_headings(checker: _core.FootprintChecker, query: MovingAIQuery, seed: int,
                  draws: int) -> QueryHeadings | None:
    """The first of ``draws`` heading pairs of the query's stream (see the module's docstring) whose
    start and goal poses are free for ``checker``'s footprint; None when none is."""
    rng = heading_generator(seed, query.index)
    for draw in range(draws):
        start_yaw, goal_yaw = (float(v) for v in -np.pi + 2.0 * np.pi * rng.random(2))
        if checker.pose_free((*query.start, start_yaw)) and checker.pose_free((*query.goal, goal_yaw)):
            return QueryHeadings(seed, draw, start_yaw, goal_yaw)
    return None


def footprint_checker(grid: _core.OccupancyGrid, robot: Robot) -> _core.FootprintChecker:
    """The check the pose planners make of the robot's poses on ``grid``."""
    return _core.FootprintChecker(grid, core_footprint(robot), check_tolerance(robot, grid))


def query_headings(grid: _core.OccupancyGrid, queries: list[MovingAIQuery],
                   sweep: MovingAISweep) -> dict[int, QueryHeadings | None]:
    """Query index -> its headings (None: skipped) for the sweep's robot; empty for a point sweep."""
    if sweep.robot is None:
        return {}
    checker = footprint_checker(grid, sweep.robot)
    return {q.index: draw_headings(checker, q, sweep.heading_seed, sweep.heading_draws) for q in queries}


def run_key(map_name: str, query: int, planner: str, seed: int) -> str:
    return f"run_{_safe(map_name)}_q{query}_{planner}_s{seed}"


def optimum_key(map_name: str, query: int) -> str:
    return f"optimum_{_safe(map_name)}_q{query}"


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "._-" else "-" for c in name)


def sweep_tasks(map_file: Path, grid: _core.OccupancyGrid, queries: list[MovingAIQuery],
                sweep: MovingAISweep, headings: dict[int, QueryHeadings | None] | None = None) -> list[SweepTask]:
    """The optimum of each query, then every (query, planner, seed) run, as SweepTasks. With a robot,
    ``headings`` (of ``query_headings``) gives each query's; a query without any is left out."""
    name = map_file.name
    headings = query_headings(grid, queries, sweep) if headings is None else headings
    robot = None if sweep.robot is None else sweep.robot.model_dump()
    if robot is not None:
        queries = [q for q in queries if headings.get(q.index) is not None]
    scaled = scaled_distances(grid.geometry)
    # A step below the cell size makes the tree crawl (PointlessSettingWarning): on the small maps
    # (under 40 cells a side) the scaled step is held at one cell.
    scaled["step"] = max(scaled["step"], grid.geometry.resolution)
    tasks = [SweepTask(optimum_key(name, q.index), query_optimum, OptimumTask(str(map_file), q),
                       _fingerprint(name, q)) for q in queries]
    for q in queries:
        for planner in sweep.planners:
            for seed in sweep.seed_list:
                settings = sweep.planner_settings(planner, seed, scaled).model_dump()
                # The anytime planners draw their whole sample budget; the others stop at their first
                # solution, a small part of it. Without an iteration budget, the time limit's worth of
                # samples at about 10^5 a second.
                budget = settings["max_iterations"] or settings["time_limit"] * 1e5
                cost = budget * (1.0 if planner_info(planner).anytime else 0.05)
                task = RunTask(str(map_file), q, settings, robot, headings.get(q.index))
                tasks.append(SweepTask(run_key(name, q.index, planner, seed), run_query, task,
                                       _fingerprint(name, q, settings, task), cost))
    return tasks


def _fingerprint(map_name: str, query: MovingAIQuery, settings: dict[str, Any] | None = None,
                 task: RunTask | None = None) -> str:
    """What a task computes, as one string: the map's name, the query, the settings (and a robot run's
    robot and headings: a point run's string is what it was before robots)."""
    what = {"map": map_name, "query": dataclasses.asdict(query), "settings": settings}
    if task is not None and task.robot is not None:
        what.update(robot=task.robot, headings=dataclasses.asdict(task.headings))
    return json.dumps(what, sort_keys=True)


def query_optimum(task: OptimumTask) -> dict[str, Any]:
    """The exact any-angle optimum of one query: length (inf without a path) and vertices."""
    length, path = shortest_path(_map(task.map_file), task.query.start, task.query.goal)
    return {"query": task.query.index, "length": length if np.isfinite(length) else None,
            "path": path.tolist()}


def run_query(task: RunTask) -> dict[str, Any]:
    """One planner run on one query: the record of the results files (see io/movingai_results)."""
    grid = _map(task.map_file)
    q = task.query
    start, goal = run_endpoints(q, task.headings)
    result = plan_run(grid, task.settings, task.robot, start, goal)
    poses = {}
    if task.robot is not None:
        robot = Robot.model_validate(task.robot)
        poses = {"robot": robot.kind, "motion": robot.motion, "robot_fields": task.robot,
                 "heading_seed": task.headings.seed, "heading_draw": task.headings.draw,
                 "start_yaw": task.headings.start_yaw, "goal_yaw": task.headings.goal_yaw, "segments": None}
        if result.solved and result.poses is not None:
            # The curve as driven, exactly: what FootprintChecker.curve_free certifies.
            curve = result.poses
            poses["segments"] = {"start": list(curve.start), "kinds": list(curve.kinds),
                                 "lengths": curve.lengths.tolist(), "radii": curve.radii.tolist()}
    return {
        "map": Path(task.map_file).name, "query": q.index, "bucket": q.bucket,
        "planner": task.settings["planner"], "seed": task.settings["seed"],
        "start": list(start), "goal": list(goal), **poses,
        "success": bool(result.solved),
        "path_length": float(result.path_length) if result.solved else None,
        "octile_optimum": q.octile_optimum,
        "time_to_first_solution_s": float(result.time_to_first_solution_s) if result.solved else None,
        "final_time_s": float(result.elapsed_s),
        "iterations": int(result.iterations), "tree_size": tree_vertices(result),
        "stop_reason": result.stop_reason,
        "settings": task.settings,
        "improvements": result.convergence.tolist(),
        "path": result.path.tolist(),
    }


def run_endpoints(query: MovingAIQuery, headings: QueryHeadings | None) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The query's start and goal: points, or with headings poses (x, y, yaw)."""
    if headings is None:
        return query.start, query.goal
    return (*query.start, headings.start_yaw), (*query.goal, headings.goal_yaw)


def plan_run(grid: _core.OccupancyGrid, settings: dict[str, Any], robot: dict[str, Any] | None,
             start: tuple[float, ...], goal: tuple[float, ...]) -> _core.PlannerResult:
    """One run: the core's Planner for a point, its PosePlanner for a robot (Robot's fields)."""
    if robot is None:
        return Planner(grid, **settings).plan(start, goal)
    return PosePlanner(grid, Robot.model_validate(robot), **settings).plan(start, goal)


@dataclass
class MovingAISweepResult:
    """runs: the run records in task order (query, planner, seed); optimums: query index -> the
    any-angle optimum's record; outcome: how the sweep ran (resumed, retried, failed tasks).
    queries: the chosen queries that ran; skipped: those a robot sweep left out, as no heading pair
    it drew put the footprint on free cells at both ends."""

    map_file: Path
    scenario_file: Path
    sweep: MovingAISweep
    queries: list[MovingAIQuery]
    runs: list[dict[str, Any]]
    optimums: dict[int, dict[str, Any]]
    outcome: SweepOutcome
    total_tasks: int
    skipped: list[MovingAIQuery] = dataclasses.field(default_factory=list)


def prepare_movingai_sweep(map_file: Path, scenario_file: Path,
                           sweep: MovingAISweep) -> tuple[list[MovingAIQuery], list[SweepTask]]:
    """The chosen queries (checked, see read_sweep_queries) that run and the sweep's tasks: with a
    robot, the queries without free headings are left out (see ``prepared_sweep``)."""
    queries, _, tasks = prepared_sweep(map_file, scenario_file, sweep)
    return queries, tasks


def prepared_sweep(map_file: Path, scenario_file: Path,
                   sweep: MovingAISweep) -> tuple[list[MovingAIQuery], list[MovingAIQuery], list[SweepTask]]:
    """The queries that run, those skipped (a robot sweep's queries without a free heading pair in
    heading_draws; none for a point) and the tasks."""
    grid, chosen = read_sweep_queries(map_file, scenario_file, sweep.queries)
    headings = query_headings(grid, chosen, sweep)
    queries = [q for q in chosen if sweep.robot is None or headings[q.index] is not None]
    skipped = [q for q in chosen if q not in queries]
    return queries, skipped, sweep_tasks(map_file, grid, queries, sweep, headings)


def run_movingai_sweep(map_file: Path, scenario_file: Path, sweep: MovingAISweep, journal: Path, *,
                       serial: bool = False, scheduler: str | None = None, workers: int | None = None,
                       progress: Callable[[Progress], None] | None = None) -> MovingAISweepResult:
    """Read and check the map and the queries, then run every task not yet in ``journal`` (see
    ``run_sweep`` for where). The any-angle optimum joins each run record (None without a path)."""
    queries, skipped, tasks = prepared_sweep(map_file, scenario_file, sweep)
    outcome = run_sweep(tasks, journal, serial=serial, scheduler=scheduler, workers=workers, progress=progress)
    result = movingai_sweep_result(map_file, scenario_file, sweep, queries, tasks, outcome)
    result.skipped = skipped
    return result


def movingai_sweep_result(map_file: Path, scenario_file: Path, sweep: MovingAISweep, queries: list[MovingAIQuery],
                          tasks: list[SweepTask], outcome: SweepOutcome) -> MovingAISweepResult:
    """What the sweep of ``tasks`` (those of ``prepare_movingai_sweep``) gave: the run records in task
    order, each with its query's any-angle optimum, and the optimums."""
    optimums = {q.index: outcome.results[optimum_key(map_file.name, q.index)] for q in queries
                if optimum_key(map_file.name, q.index) in outcome.results}
    runs = []
    for task in tasks:
        record = outcome.results.get(task.key)
        if isinstance(task.argument, RunTask) and record is not None:
            optimum = optimums.get(record["query"])
            runs.append({**record, "any_angle_optimum": None if optimum is None else optimum["length"]})
    return MovingAISweepResult(map_file, scenario_file, sweep, queries, runs, optimums, outcome, len(tasks))


def replan(map_file: Path, record: dict[str, Any]) -> _core.PlannerResult:
    """The run of ``record`` again, in this process, for its tree (the records keep only the path)."""
    return plan_run(_map(str(map_file)), record["settings"], record.get("robot_fields"), tuple(record["start"]),
                    tuple(record["goal"]))


@dataclass(frozen=True)
class PicturedRun:
    """The run a sweep's picture shows: the map, the run's record, the run planned again (``replan``)
    for its tree, and its query's any-angle optimum (vertices (K, 2); None without a path)."""

    grid: _core.OccupancyGrid
    record: dict[str, Any]
    result: _core.PlannerResult
    optimum_path: np.ndarray | None


def pictured_run(result: MovingAISweepResult) -> PicturedRun | None:
    """The longest query (by its octile optimum) with the sweep's first planner and first seed, planned
    again here for its tree; None when the sweep has no run of that query."""
    if not result.runs:
        return None
    longest = max(result.queries, key=lambda q: (q.octile_optimum, -q.index))
    first = [r for r in result.runs if r["query"] == longest.index]  # task order: planner, then seed
    if not first:
        return None
    record = first[0]
    optimum = result.optimums.get(longest.index)
    optimum_path = None if optimum is None else np.asarray(optimum["path"], dtype=np.float64).reshape(-1, 2)
    return PicturedRun(_map(str(result.map_file)), record, replan(result.map_file, record), optimum_path)


__all__ = ["QueryHeadings", "draw_headings", "footprint_checker", "heading_generator", "plan_run", "query_headings",
           "prepared_sweep", "run_endpoints",
           "MovingAIQuery", "MovingAISweepResult", "movingai_sweep_result", "prepare_movingai_sweep", "run_movingai_sweep", "OptimumTask", "RunTask", "chosen_queries", "optimum_key", "query_optimum",
           "PicturedRun", "pictured_run", "read_sweep_queries", "replan", "run_key", "run_query", "sweep_tasks"]
