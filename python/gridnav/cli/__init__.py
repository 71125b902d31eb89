"""The ``gridnav`` command, one module per command: ``gridnav map``, ``gridnav plan``, ``gridnav run``.

Exit codes: 0 done; 1 the planner found no path within its budget (the files are written all the
same); 2 a bad argument, scenario or file (one line on stderr).
"""

from __future__ import annotations

import sys

from gridnav.cli import bag_command, carmen_command, map_command, plan_command, report_command, run_command
from gridnav.cli.common import OneLineParser


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="gridnav", description="Occupancy-grid mapping and RRT planning.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for command in (map_command, plan_command, run_command, carmen_command, bag_command, report_command):
        command.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help, or a usage error already printed in one line
        return int(exc.code or 0)
    try:
        return args.func(args) or 0
    except (ValueError, OSError) as exc:
        print(f"gridnav: error: {exc}", file=sys.stderr)
        return 2
