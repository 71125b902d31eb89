"""The files of a MovingAI sweep (``gridnav movingai``), every one written atomically:

- ``runs.csv``: one row a run (map, query, bucket, planner, seed, success, path length, the ``.scen``
  octile optimum, the any-angle optimum, both ratios, time to the first solution, final time,
  iterations, tree size, why it stopped); a sweep with a robot adds ``ROBOT_COLUMNS`` after them (the
  robot's kind and motion model, the headings' seed and the start's and goal's yaw in radians), and
  its optimums are still the point's;
- ``paths.json``: the paths (map, query, planner, seed, start, goal, path; a robot's run: start and
  goal as poses (x, y, yaw) and the curve's ``segments``, None unless solved);
- ``summary.json`` and ``summary.md``: per planner, the success rate, the median path length over
  each optimum, the median times (see ``summary_rows``);
- ``ompl/<map>_q<query>.log``: each query as an experiment in OMPL's benchmark log format, every
  planner and seed of it (see ``gridnav.formats.ompl_benchmark_log``), for ``ompl_benchmark_statistics.py``
  and Planner Arena;
- ``sweep.json``: the sweep's settings, size, where it ran, its time, the tasks resumed from an
  earlier run, retried after a worker died, or failed.
"""

from __future__ import annotations

import csv
import io
import json
import platform
import socket
import statistics
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from gridnav import __version__
from gridnav.config import PLANNER_TITLES, planner_info
from gridnav.formats.atomic import atomic_write
from gridnav.formats.ompl_benchmark_log import (STATUS_EXACT_SOLUTION, STATUS_TIMEOUT, BenchmarkExperiment,
                                           BenchmarkPlanner, write_ompl_benchmark_log)
from gridnav.pipelines.movingai_runs import MovingAISweepResult

CSV_COLUMNS = ("map", "query", "bucket", "planner", "seed", "success", "path_length", "octile_optimum",
               "any_angle_optimum", "length_over_octile", "length_over_any_angle", "time_to_first_solution_s",
               "final_time_s", "iterations", "tree_size", "stop_reason")
# A robot sweep's columns after CSV_COLUMNS: a point sweep's CSV has CSV_COLUMNS only, as before robots.
ROBOT_COLUMNS = ("robot", "motion", "heading_seed", "start_yaw", "goal_yaw")
# What a log's run holds (names and types as OMPL's own logs have them where OMPL measures the same
# thing), in OMPL's order: sorted by name. ompl_benchmark_statistics.py makes each name a column of
# its SQLite table with the spaces as underscores and no quotes: a name is words of letters only.
# For the same reason an experiment's name and the version are one word each (it keeps the last).
RUN_PROPERTIES = sorted([
    ("approximate solution", "BOOLEAN"), ("graph states", "INTEGER"), ("iterations", "INTEGER"),
    ("seed", "INTEGER"), ("solution length", "REAL"), ("solution segments", "INTEGER"), ("solved", "BOOLEAN"),
    ("status", "ENUM"), ("time", "REAL"), ("time to first solution", "REAL"),
    ("length over octile optimum", "REAL"), ("length over any angle optimum", "REAL"),
])
# The anytime planners' progress: the best length after each improvement, as OMPL's RRT* logs it.
PROGRESS_PROPERTIES = [("best cost", "REAL"), ("iterations", "INTEGER"), ("time", "REAL")]


def ratio(length: float | None, optimum: float | None) -> float | None:
    return None if length is None or not optimum else length / optimum


def csv_columns(runs: list[dict[str, Any]]) -> tuple[str, ...]:
    """CSV_COLUMNS, and ROBOT_COLUMNS after them when the runs are a robot's."""
    return CSV_COLUMNS + ROBOT_COLUMNS if any("robot" in r for r in runs) else CSV_COLUMNS


def csv_row(run: dict[str, Any], columns: tuple[str, ...] = CSV_COLUMNS) -> dict[str, Any]:
    row = {k: run.get(k) for k in columns}
    row["length_over_octile"] = ratio(run["path_length"], run["octile_optimum"])
    row["length_over_any_angle"] = ratio(run["path_length"], run["any_angle_optimum"])
    return {k: ("" if v is None else v) for k, v in row.items()}


def _median(values: list[float]) -> float | None:
    return statistics.median(values) if values else None


def summary_rows(runs: list[dict[str, Any]], planners: tuple[str, ...]) -> list[dict[str, Any]]:
    """Per planner: runs, success rate, and over the solved runs the medians of the path length over
    the octile optimum and over the any-angle optimum, of the time to the first solution and of the
    final time (over all runs)."""
    rows = []
    for planner in planners:
        mine = [r for r in runs if r["planner"] == planner]
        solved = [r for r in mine if r["success"]]
        rows.append({
            "planner": planner, "runs": len(mine),
            "success_rate": len(solved) / len(mine) if mine else None,
            "median_length_over_octile": _median([ratio(r["path_length"], r["octile_optimum"]) for r in solved]),
            "median_length_over_any_angle": _median(
                [ratio(r["path_length"], r["any_angle_optimum"]) for r in solved if r["any_angle_optimum"]]),
            "median_time_to_first_solution_s": _median([r["time_to_first_solution_s"] for r in solved]),
            "median_final_time_s": _median([r["final_time_s"] for r in mine]),
        })
    return rows


def _shown(value: float | None, digits: int = 3) -> str:
    """Significant digits, without exponents: 0.952, 1.45, 4,030."""
    if value is None:
        return "-"
    if abs(value) >= 10 ** digits:
        return f"{value:,.0f}"
    return f"{float(f'{value:.{digits}g}'):,}".removesuffix(".0")


def summary_markdown(rows: list[dict[str, Any]]) -> str:
    header = ("planner", "runs", "success", "length / octile optimum", "length / any-angle optimum",
              "time to first solution (ms)", "final time (ms)")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        ms = [None if r[k] is None else 1000 * r[k] for k in ("median_time_to_first_solution_s", "median_final_time_s")]
        lines.append("| " + " | ".join([
            PLANNER_TITLES[r["planner"]], str(r["runs"]),
            "-" if r["success_rate"] is None else f"{100 * r['success_rate']:.0f} %",
            _shown(r["median_length_over_octile"], 4), _shown(r["median_length_over_any_angle"], 4),
            _shown(ms[0]), _shown(ms[1])]) + " |")
    return "\n".join(lines) + "\n"


def _write_text(path: Path, text: str) -> None:
    with atomic_write(path, "w") as f:
        f.write(text)


def write_csv(path: Path, runs: list[dict[str, Any]], robot: bool = False) -> None:
    columns = CSV_COLUMNS + ROBOT_COLUMNS if robot else csv_columns(runs)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(csv_row(r, columns) for r in runs)
    _write_text(path, buffer.getvalue())


def ompl_experiment(result: MovingAISweepResult, query: int, started: str) -> BenchmarkExperiment:
    """One query of the sweep as an OMPL benchmark experiment: a planner per gridnav planner, a run per seed."""
    runs = [r for r in result.runs if r["query"] == query]
    q = next(q for q in result.queries if q.index == query)
    optimum = result.optimums.get(query, {}).get("length")
    planners = []
    for planner in result.sweep.planners:
        mine = [r for r in runs if r["planner"] == planner]
        if not mine:
            continue
        settings = mine[0]["settings"]
        common = {k: ("none" if v is None else str(v).lower() if isinstance(v, bool) else str(v))
                  for k, v in sorted(settings.items()) if k != "seed"}
        values = []
        for r in mine:
            by_name = {
                "approximate solution": False, "graph states": r["tree_size"], "iterations": r["iterations"],
                "seed": r["seed"], "solution length": r["path_length"],
                "solution segments": len(r["path"]) - 1 if r["success"] else None, "solved": r["success"],
                "status": STATUS_EXACT_SOLUTION if r["success"] else STATUS_TIMEOUT, "time": r["final_time_s"],
                "time to first solution": r["time_to_first_solution_s"],
                "length over octile optimum": ratio(r["path_length"], r["octile_optimum"]),
                "length over any angle optimum": ratio(r["path_length"], optimum),
            }
            values.append([by_name[name] for name, _ in RUN_PROPERTIES])
        p = BenchmarkPlanner(f"gridnav_{planner}", common, RUN_PROPERTIES, values)
        if planner_info(planner).anytime:
            p.progress_properties = PROGRESS_PROPERTIES
            p.progress = [[[cost, int(iteration), t] for iteration, t, cost in r["improvements"]] for r in mine]
        planners.append(p)
    seeds = result.sweep.seed_list
    setup = "\n".join([
        f"gridnav {__version__}: MovingAI map {result.map_file.name}, scenario {result.scenario_file.name}, "
        f"query {query} (bucket {q.bucket})",
        f"start {q.start}, goal {q.goal} (cells; the map's frame: cell (x, y) is centred on the point (x, y))",
        f"octile optimum (.scen) {q.octile_optimum}, any-angle optimum {optimum}",
        f"seeds {seeds[0]}..{seeds[-1]}, one run per seed; 0 MB per run: no memory limit",
    ])
    machine = f"{platform.platform()}\n{platform.processor() or platform.machine()}"
    time_limit = max((r["settings"]["time_limit"] for r in runs), default=0.0)
    return BenchmarkExperiment(
        name=f"{result.map_file.stem}_q{query}", version=f"gridnav-{__version__}",
        host=socket.gethostname(), start=started, setup=setup, machine=machine, seed=seeds[0],
        time_limit_s=time_limit, memory_limit_mb=0.0, run_count=len(seeds),
        total_time_s=sum(r["final_time_s"] for r in runs), planners=planners,
        properties=[("map", "STRING", result.map_file.name), ("query", "INTEGER", query),
                    ("bucket", "INTEGER", q.bucket), ("octile optimum", "REAL", q.octile_optimum),
                    ("any angle optimum", "REAL", optimum)])


def ompl_log_name(map_file: Path, query: int) -> str:
    return f"{map_file.stem}_q{query}.log"


def write_movingai_results(result: MovingAISweepResult, out_dir: Path, started: datetime | None = None) -> list[Path]:
    """Write the sweep's files (see the module's docstring) into ``out_dir``; returns their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    started = started or datetime.now(timezone.utc)
    written = []
    write_csv(out_dir / "runs.csv", result.runs, robot=result.sweep.robot is not None)
    # A robot's run adds its curve's segments (start pose, kinds, signed lengths, radii) to its path.
    paths = [{k: r[k] for k in ("map", "query", "planner", "seed", "start", "goal", "path", "segments") if k in r}
             for r in result.runs]
    _write_text(out_dir / "paths.json", json.dumps(paths, allow_nan=False) + "\n")
    rows = summary_rows(result.runs, result.sweep.planners)
    _write_text(out_dir / "summary.json", json.dumps(rows, indent=1, allow_nan=False) + "\n")
    _write_text(out_dir / "summary.md", summary_markdown(rows))
    written += [out_dir / n for n in ("runs.csv", "paths.json", "summary.json", "summary.md")]
    stamp = started.astimezone(timezone.utc).strftime("%Y-%m-%d %H:%M:%S")
    for q in result.queries:
        if any(r["query"] == q.index for r in result.runs):
            path = out_dir / "ompl" / ompl_log_name(result.map_file, q.index)
            written.append(write_ompl_benchmark_log(path, ompl_experiment(result, q.index, stamp)))
    o = result.outcome
    manifest = {
        "map": str(result.map_file), "scenario": str(result.scenario_file),
        "sweep": result.sweep.as_json(), "queries": [q.index for q in result.queries],
        "tasks": result.total_tasks, "done": len(o.results), "runs": len(result.runs),
        "where": o.where, "workers": o.workers, "elapsed_s": o.elapsed_s,
        "resumed": o.resumed, "retried": o.retried, "failed": o.failed,
    }
    if result.sweep.robot is not None:
        manifest["skipped_queries"] = [q.index for q in result.skipped]
        manifest["headings"] = {str(r["query"]): {k: r[k] for k in ("heading_seed", "heading_draw", "start_yaw",
                                                                     "goal_yaw")} for r in result.runs}
    _write_text(out_dir / "sweep.json", json.dumps(manifest, indent=1, allow_nan=False) + "\n")
    written.append(out_dir / "sweep.json")
    return written


__all__ = ["CSV_COLUMNS", "ROBOT_COLUMNS", "RUN_PROPERTIES", "csv_columns", "csv_row", "ompl_experiment", "summary_markdown", "summary_rows",
           "write_movingai_results"]
