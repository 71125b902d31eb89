"""``gridnav movingai MAP SCEN --out DIR``: a MovingAI benchmark sweep, every chosen query with every
planner and seed, on a local cluster of worker processes (``--workers N``, default the core count),
on an existing ``dask.distributed`` cluster (``--scheduler ADDRESS``) or in this process
(``--serial``); the files of ``gridnav.io.movingai_results`` and the ``plan.png`` of
``gridnav.io.movingai_picture``.

With ``--robot car|diff-drive`` and the robot's options (as ``gridnav plan``'s), every run plans poses
with a pose planner; the headings of each query are drawn from ``--heading-seed`` (docs/sweeps.md).

Every argument is checked, and the map and the queries read, before any work starts: a mistake is
one line ``gridnav movingai: ...`` and exit code 2. The results folder is written beside and swapped
in whole, as every command's; the journal of the tasks done is kept beside it (``DIR.journal``), so
that the sweep run again with the same ``--out`` runs only what is not done yet. Exit code 1 when a
task failed.
"""

from __future__ import annotations

import argparse
import sys
from datetime import datetime, timezone
from pathlib import Path

from gridnav.cli.common import add_schema_options, option_name, say
from gridnav.cli.robot_options import add_robot_options, robot_from
from gridnav.cli.sweep_options import (add_out_option, add_where_options, check_where, comma_choices, journal_folder,
                                       retried_text, where_text)
from gridnav.cli.sweep_progress import SweepProgress
from gridnav.config import PLANNER_TITLES, PLANNERS, PlannerSettings
from gridnav.config.movingai_sweep import DEFAULT_PLANNERS, SWEEP_SETTINGS, MovingAISweep
from gridnav.config.planner_settings import validated
from gridnav.io.movingai_picture import write_movingai_picture
from gridnav.io.movingai_results import write_movingai_results
from gridnav.pipelines.movingai_runs import prepare_movingai_sweep, run_movingai_sweep
from gridnav.pipelines.sweep_engine import check_journal

COMMAND = "movingai"


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(COMMAND, help="a MovingAI benchmark sweep: runs.csv, paths.json, summary, OMPL logs, plan.png",
                       description="Run the chosen queries of a MovingAI scenario with each planner and seed on "
                                   "the map, on a local cluster of worker processes (default), an existing "
                                   "dask.distributed cluster (--scheduler) or in this process (--serial). Writes "
                                   "DIR/runs.csv, DIR/paths.json, DIR/summary.json, DIR/summary.md, "
                                   "DIR/ompl/*.log (OMPL benchmark logs, one a query), DIR/sweep.json and "
                                   "DIR/plan.png. The distances (--step, --goal-radius) default to the schema's "
                                   "scaled to the map's larger side over 1000. Run again with the same --out, "
                                   "only what is not done yet runs (DIR.journal).")
    p.add_argument("map", type=Path, metavar="MAP", help="the MovingAI .map file")
    p.add_argument("scenario", type=Path, metavar="SCEN", help="its .scen file")
    add_out_option(p)
    p.add_argument("--queries", default="all", metavar="N|all",
                   help="how many queries, spread evenly over the buckets (default: all)")
    p.add_argument("--planners", default=",".join(DEFAULT_PLANNERS), metavar="P,P,...",
                   help=f"the planners, comma-separated, of {', '.join(PLANNERS)} (default: %(default)s)")
    p.add_argument("--seeds", type=int, default=None, metavar="K",
                   help=f"runs per planner and query (default: {MovingAISweep.model_fields['seeds'].default})")
    p.add_argument("--first-seed", type=int, default=None, metavar="S",
                   help="the first run's seed; the others follow it (default: 1)")
    add_schema_options(p, PlannerSettings, SWEEP_SETTINGS)
    add_robot_options(p)
    p.add_argument("--heading-seed", type=int, default=None, metavar="S",
                   help="with a robot: the seed of the queries' start and goal headings (default: "
                        f"{MovingAISweep.model_fields['heading_seed'].default})")
    p.add_argument("--heading-draws", type=int, default=None, metavar="N",
                   help="with a robot: the heading pairs a query may draw until both poses are free, else it is "
                        f"skipped (default: {MovingAISweep.model_fields['heading_draws'].default})")
    add_where_options(p)
    p.set_defaults(func=run)


def _queries(text: str) -> int | None:
    if text == "all":
        return None
    try:
        return int(text)
    except ValueError:
        raise ValueError(f"--queries: expected a count or 'all', got {text!r}") from None


def sweep_from(args: argparse.Namespace) -> MovingAISweep:
    """The sweep the command line asks for; ValueError naming the option otherwise."""
    settings = {n: getattr(args, n) for n in SWEEP_SETTINGS if getattr(args, n) is not None}
    validated(PlannerSettings, settings, "command line", option_name)
    data = {"queries": _queries(args.queries), "planners": comma_choices(args.planners, "--planners", PLANNERS, "planner"), "settings": settings}
    data.update({k: v for k, v in (("seeds", args.seeds), ("first_seed", args.first_seed)) if v is not None})
    robot = robot_from(args, None)
    headings = {k: v for k, v in (("heading_seed", args.heading_seed), ("heading_draws", args.heading_draws))
                if v is not None}
    if robot is None and headings:
        raise ValueError(f"command line: {option_name((next(iter(headings)),))} needs a robot with a heading "
                         f"(--robot car or diff-drive)")
    if robot is not None:
        data.update(robot=robot, **headings)
    return validated(MovingAISweep, data, "command line", option_name)


def check_arguments(args: argparse.Namespace) -> MovingAISweep:
    """Everything that can be checked before the work: the options, the files, the output folder and
    the journal in it (of this sweep's settings, if any)."""
    sweep = sweep_from(args)
    check_where(args)
    _, tasks = prepare_movingai_sweep(args.map, args.scenario, sweep)
    check_journal(tasks, journal_folder(args))
    return sweep


def run(args: argparse.Namespace) -> int:
    sweep = check_arguments(args)
    started = datetime.now(timezone.utc)
    count = "all" if sweep.queries is None else str(sweep.queries)
    where = where_text(args)
    robot = "" if sweep.robot is None else (f", a {sweep.robot.kind} ({sweep.robot.motion}), headings of seed "
                                            f"{sweep.heading_seed}")
    say(f"{COMMAND}: {args.map.name}: queries {count} x {len(sweep.planners)} planners "
        f"({', '.join(PLANNER_TITLES[p] for p in sweep.planners)}) x {sweep.seeds} seeds{robot}, {where}; journal "
        f"{journal_folder(args)}/")
    progress = SweepProgress(COMMAND)
    try:
        result = run_movingai_sweep(args.map, args.scenario, sweep, journal_folder(args), serial=args.serial,
                                    scheduler=args.scheduler, workers=args.workers, progress=progress)
    finally:
        progress.close()
    o = result.outcome
    write_movingai_results(result, args.out, started)
    write_movingai_picture(result, args.out)
    retried = retried_text(o.retried)
    say(f"{COMMAND}: {result.total_tasks} tasks ({len(result.runs)} runs, {len(result.queries)} optimums) "
        f"{o.where}, {o.elapsed_s:.2f} s; resumed from the journal {len(o.resumed)}, failed {len(o.failed)}, "
        f"on a worker that died and run again: {retried}")
    if sweep.robot is not None:
        skipped = ", ".join(str(q.index) for q in result.skipped) or "none"
        say(f"{COMMAND}: queries skipped, as no heading pair of {sweep.heading_draws} drawn put the footprint on "
            f"free cells at both ends: {len(result.skipped)} ({skipped})")
    for key, message in o.failed.items():
        say(f"{COMMAND}: failed: {key}: {message}")
    sys.stdout.write((args.out / "summary.md").read_text())
    return 1 if o.failed else 0
