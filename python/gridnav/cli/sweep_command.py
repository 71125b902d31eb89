"""``gridnav sweep LOG [LOG ...] --out DIR``: a mapping sweep, each CARMEN log mapped at each
resolution (``--resolutions``) with each update mode (``--modes``), on a local cluster of worker
processes (default), an existing ``dask.distributed`` cluster (``--scheduler``) or in this process
(``--serial``); DIR/runs.csv, DIR/sweep.json and each run's map files in a folder of its own.

Every argument is checked before any work (one line ``gridnav sweep: ...``, exit code 2); the tasks
done are kept beside the results in DIR.journal, so that a sweep run again with the same --out runs
only what is not done. Exit code 1 when a task failed.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gridnav.cli.common import add_schema_options, option_name, say
from gridnav.cli.sweep_options import (add_out_option, add_where_options, check_where, comma_choices, journal_folder,
                                       retried_text, where_text)
from gridnav.cli.sweep_progress import SweepProgress
from gridnav.config import INSERT_MODES, CarmenMappingConfig
from gridnav.config.mapping_sweep import SWEEP_MAPPING_SETTINGS, MappingSweep
from gridnav.config.planner_settings import validated
from gridnav.io.mapping_sweep_files import write_mapping_sweep
from gridnav.pipelines.mapping_sweep import mapping_tasks
from gridnav.pipelines.sweep_engine import check_journal, run_sweep

COMMAND = "sweep"


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(COMMAND, help="map CARMEN logs x resolutions x modes on a cluster: runs.csv and the maps",
                       description="Map each CARMEN log at each resolution with each update mode, on a local "
                                   "cluster of worker processes (default), an existing dask.distributed cluster "
                                   "(--scheduler) or in this process (--serial). Writes DIR/runs.csv, "
                                   "DIR/sweep.json and DIR/<log>_<resolution>m_<mode>/ (map.png, map.npz, "
                                   "map.yaml + map.pgm, as gridnav carmen writes them). Run again with the same "
                                   "--out, only what is not done yet runs (DIR.journal).")
    p.add_argument("logs", type=Path, nargs="+", metavar="LOG", help="CARMEN logs (.log or .log.gz)")
    add_out_option(p)
    p.add_argument("--resolutions", default="0.05", metavar="R,R,...",
                   help="cell sides in metres, comma-separated (default: %(default)s)")
    p.add_argument("--modes", default="per-scan", metavar="M,M,...",
                   help=f"update modes, comma-separated, of {', '.join(INSERT_MODES)} (default: %(default)s)")
    add_schema_options(p, CarmenMappingConfig, SWEEP_MAPPING_SETTINGS)
    add_where_options(p)
    p.set_defaults(func=run)


def _numbers(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"--resolutions: expected numbers separated by commas, got {text!r}") from None


def check_arguments(args: argparse.Namespace):
    """The sweep and its tasks, everything checked: the options, the logs, the journal."""
    settings = {n: getattr(args, n) for n in SWEEP_MAPPING_SETTINGS if getattr(args, n) is not None}
    validated(CarmenMappingConfig, settings, "command line", option_name)
    sweep = validated(MappingSweep, {"resolutions": _numbers(args.resolutions), "modes": comma_choices(args.modes, "--modes", INSERT_MODES, "mode"),
                                     "settings": settings}, "command line", option_name)
    check_where(args)
    for log in args.logs:
        if not log.is_file():
            raise ValueError(f"{log}: no such log file")
    if len({log.name for log in args.logs}) != len(args.logs):
        raise ValueError("LOG: two logs of the same name would map into the same folders")
    tasks = mapping_tasks(args.logs, sweep)
    check_journal(tasks, journal_folder(args))
    return sweep, tasks


def run(args: argparse.Namespace) -> int:
    sweep, tasks = check_arguments(args)
    say(f"{COMMAND}: {len(args.logs)} logs x {len(sweep.resolutions)} resolutions x {len(sweep.modes)} modes = "
        f"{len(tasks)} maps, {where_text(args)}; journal {journal_folder(args)}/")
    progress = SweepProgress(COMMAND)
    try:
        outcome = run_sweep(tasks, journal_folder(args), serial=args.serial, scheduler=args.scheduler,
                            workers=args.workers, progress=progress)
    finally:
        progress.close()
    records = [(t.key, outcome.results[t.key]) for t in tasks if t.key in outcome.results]
    manifest = {"logs": [str(log) for log in args.logs], "sweep": sweep.model_dump(mode="json"), "tasks": len(tasks),
                "done": len(records), "where": outcome.where, "workers": outcome.workers,
                "elapsed_s": outcome.elapsed_s, "resumed": outcome.resumed, "retried": outcome.retried,
                "failed": outcome.failed}
    write_mapping_sweep(records, args.out, manifest)
    say(f"{COMMAND}: {len(tasks)} maps {outcome.where}, {outcome.elapsed_s:.2f} s; resumed from the journal "
        f"{len(outcome.resumed)}, failed {len(outcome.failed)}, on a worker that died and run again: "
        f"{retried_text(outcome.retried)}")
    for key, message in outcome.failed.items():
        say(f"{COMMAND}: failed: {key}: {message}")
    return 1 if outcome.failed else 0
