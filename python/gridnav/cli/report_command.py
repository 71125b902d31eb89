"""``gridnav report``: the assignment's questions answered from gridnav's own runs: DIR/report.md,
DIR/report.html (self-contained) and the figures as PNG files beside them. It runs from any folder:
the benchmark's record it quotes and the Intel log it maps are shipped with gridnav
(``gridnav.report.shipped_inputs``); ``--benchmark`` and ``--carmen-log`` name other files."""

from __future__ import annotations

import argparse
from pathlib import Path

from gridnav.cli.common import say


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="the assignment's report from gridnav's own runs: report.md, report.html",
                       description="Run every measurement of the report and write DIR/report.md, DIR/report.html "
                                   "(one file, figures embedded) and the figures as PNG files. It quotes the "
                                   "benchmark's record (docs/performance.json) and maps the Intel log "
                                   "(data/carmen/intel-corrected.log.gz): by default the copies shipped with "
                                   "gridnav, so it runs from any folder.")
    p.add_argument("--out", type=Path, required=True, help="folder for the report and its figures")
    p.add_argument("--quick", action="store_true", help="reduced budgets (seconds instead of minutes), for tests")
    p.add_argument("--benchmark", type=Path, default=None, metavar="FILE",
                   help="the benchmark's record quoted for OctoMap and the C++ figures, as make bench writes "
                        "docs/performance.json (default: the copy shipped with gridnav)")
    p.add_argument("--carmen-log", type=Path, default=None, metavar="FILE",
                   help="the real laser log of the data-structure section and the real map (default: the copy "
                        "of data/carmen/intel-corrected.log.gz shipped with gridnav)")
    p.set_defaults(func=run)


def check_inputs(args: argparse.Namespace) -> None:
    """Before any work: a file named must exist, and so must the shipped copy a default stands for."""
    from gridnav.report.shipped_inputs import BENCHMARK, CARMEN_LOG, shipped

    for option, given, name in (("--benchmark", args.benchmark, BENCHMARK),
                                ("--carmen-log", args.carmen_log, CARMEN_LOG)):
        if given is not None and not given.is_file():
            raise ValueError(f"{option}: no such file: {given}")
        if given is None and not shipped(name).is_file():
            raise ValueError(f"{option}: this install of gridnav ships no {name} ({shipped(name)}); name the file "
                             f"with {option} FILE")


def run(args: argparse.Namespace) -> int:
    from gridnav.report import build_report  # matplotlib and jinja2 only when a report is asked for

    check_inputs(args)
    built = build_report(args.out, quick=args.quick, benchmark=args.benchmark, carmen_log=args.carmen_log)
    say(f"report: {built.markdown.name} and {built.html.name} ({len(built.figures)} figures) in {built.seconds:.1f} s")
    return 0
