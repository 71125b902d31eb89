"""``gridnav report``: the assignment's questions answered from gridnav's own runs: DIR/report.md,
DIR/report.html (self-contained) and the figures as PNG files beside them."""

from __future__ import annotations

import argparse
from pathlib import Path

from gridnav.cli.common import say


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="the assignment's report from gridnav's own runs: report.md, report.html",
                       description="Run every measurement of the report and write DIR/report.md, DIR/report.html "
                                   "(one file, figures embedded) and the figures as PNG files. Run it from the "
                                   "repository's root, where docs/performance.json (quoted) and the Intel log are.")
    p.add_argument("--out", type=Path, required=True, help="folder for the report and its figures")
    p.add_argument("--quick", action="store_true", help="reduced budgets (seconds instead of minutes), for tests")
    p.add_argument("--benchmark", type=Path, default=Path("docs/performance.json"), metavar="FILE",
                   help="the benchmark's record quoted for OctoMap and the C++ figures (default: %(default)s)")
    p.add_argument("--carmen-log", type=Path, default=Path("data/carmen/intel-corrected.log.gz"), metavar="FILE",
                   help="the real laser log of the data-structure section and the real map (default: %(default)s)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from gridnav.report import build_report  # matplotlib and jinja2 only when a report is asked for

    built = build_report(args.out, quick=args.quick, benchmark=args.benchmark, carmen_log=args.carmen_log)
    say(f"report: {built.markdown.name} and {built.html.name} ({len(built.figures)} figures) in {built.seconds:.1f} s")
    return 0
