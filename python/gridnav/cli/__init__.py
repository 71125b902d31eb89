"""The ``gridnav`` command, one module per command: ``gridnav map``, ``gridnav plan``, ``gridnav run``,
``gridnav carmen``, ``gridnav bag``, ``gridnav report``, ``gridnav movingai``, ``gridnav sweep``.

``gridnav`` alone prints the help; ``gridnav --version`` the version, with those of the libraries the
core was built against. A value may start with a minus (``--start -3.5,-26.9``), and a renamed option
keeps its old name as an alias that warns (``gridnav.cli.common.RENAMED_OPTIONS``).

Exit codes: 0 done; 1 the planner found no path within its budget (the files are written all the
same); 2 a bad argument, scenario or file (one line on stderr, ``gridnav COMMAND: error: ...``); 130 interrupted by Ctrl-C (SIGINT),
143 terminated (SIGTERM), each with one line and no traceback, from the first instant: the console
script's entry (``gridnav_entry``) handles both before this package is imported.

A command that writes a folder (``--out``) writes into a staging folder beside it and swaps it in
when it has finished (``gridnav.io.output_folder``): an interrupted or failed run leaves the previous
results as they were.
"""

from __future__ import annotations

import signal
import sys
import warnings

from gridnav.cli import (bag_command, carmen_command, map_command, movingai_command, plan_command, report_command,
                         run_command, sweep_command)
from gridnav.cli.common import OneLineParser, say
from gridnav.cli.version import ShowVersion
from gridnav.io.output_folder import OutputFolder
from gridnav_entry import StopSignals, Terminated, stopped

COMMANDS = (map_command, plan_command, run_command, carmen_command, bag_command, report_command, movingai_command,
            sweep_command)


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="gridnav", description="Occupancy-grid mapping and RRT planning.")
    parser.add_argument("--version", action=ShowVersion)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for command in COMMANDS:
        command.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    if not (sys.argv[1:] if argv is None else argv):  # `gridnav` alone: what it can do, not a usage error
        parser.print_help()
        return 0
    with StopSignals() as signals, warnings.catch_warnings():  # warnings: once each, one line, whatever
        warnings.simplefilter("default")                          # filters the caller set (and an old
        warnings.showwarning = _one_line_warning                  # option's name while parsing)
        try:
            args = parser.parse_args(argv)
        except SystemExit as exc:  # --help, --version, or a usage error already printed in one line
            return int(exc.code or 0)
        return _run(args, argv, signals)


def _run(args, argv: list[str] | None, signals: StopSignals) -> int:
    folder = None
    try:
        out = getattr(args, "out", None)
        if out is None:
            return args.func(args) or 0
        folder = OutputFolder(out, args.command, sys.argv[1:] if argv is None else argv)
        with folder:
            args.out = folder.staging
            code = args.func(args) or 0
            signals.check()  # a stop whose exception was lost: the folder is not committed
        say(f"{args.command}: files in {folder.path}/")
        return code
    except (ValueError, OSError) as exc:
        print(f"gridnav {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return _stopped(signal.SIGINT, folder)
    except Terminated:
        return _stopped(signal.SIGTERM, folder)


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A warning (e.g. gridnav.PointlessSettingWarning) as one line, not Python's two with the source."""
    print(f"gridnav: warning: {message}", file=sys.stderr, flush=True)


def _stopped(signum: int, folder: OutputFolder | None) -> int:
    return stopped(signum, "" if folder is None else f"; {folder.path} holds what it held before")
