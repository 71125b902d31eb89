"""The ``gridnav`` command, one module per command: ``gridnav map``, ``gridnav plan``, ``gridnav run``,
``gridnav carmen``, ``gridnav bag``, ``gridnav report``, ``gridnav movingai``, ``gridnav sweep``.

Exit codes: 0 done; 1 the planner found no path within its budget (the files are written all the
same); 2 a bad argument, scenario or file (one line on stderr, ``gridnav COMMAND: error: ...``); 130 interrupted by Ctrl-C (SIGINT),
143 terminated (SIGTERM), each with one line and no traceback.

A command that writes a folder (``--out``) writes into a staging folder beside it and swaps it in
when it has finished (``gridnav.io.output_folder``): an interrupted or failed run leaves the previous
results as they were.
"""

from __future__ import annotations

import signal
import sys
import threading
import warnings

from gridnav.cli import (bag_command, carmen_command, map_command, movingai_command, plan_command, report_command,
                         run_command, sweep_command)
from gridnav.cli.common import OneLineParser, say
from gridnav.io.output_folder import OutputFolder

COMMANDS = (map_command, plan_command, run_command, carmen_command, bag_command, report_command, movingai_command,
            sweep_command)


class Terminated(BaseException):
    """SIGTERM, raised in the main thread like KeyboardInterrupt for SIGINT, so that the same clean-up
    runs (a BaseException: no ``except Exception`` swallows it)."""


class StopSignals:
    """SIGINT and SIGTERM raise KeyboardInterrupt and Terminated, and are remembered: Python drops an
    exception raised inside a finalizer (a ``__del__`` that runs at that moment), so the exception
    alone could be lost and the run go on to commit. ``check()`` before committing raises it again.
    Handlers are installed from the main thread only (Python allows no other), and not for a signal
    the process was started ignoring (a background job of a script, nohup): that choice is kept."""

    def __init__(self) -> None:
        self.received: int | None = None
        self._previous: dict[int, object] = {}

    def __enter__(self) -> "StopSignals":
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                if signal.getsignal(signum) is not signal.SIG_IGN:
                    self._previous[signum] = signal.signal(signum, self._stop)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)

    def _stop(self, signum, frame) -> None:
        self.received = signum
        self.check()

    def check(self) -> None:
        if self.received == signal.SIGINT:
            raise KeyboardInterrupt
        if self.received == signal.SIGTERM:
            raise Terminated


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="gridnav", description="Occupancy-grid mapping and RRT planning.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for command in COMMANDS:
        command.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:  # --help, or a usage error already printed in one line
        return int(exc.code or 0)
    with StopSignals() as signals, warnings.catch_warnings():  # warnings: once each, one line, whatever
        warnings.simplefilter("default")                          # filters the caller set
        warnings.showwarning = _one_line_warning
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
        return _stopped("interrupted (Ctrl-C)", folder, 130)
    except Terminated:
        return _stopped("terminated (SIGTERM)", folder, 143)


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """A warning (e.g. gridnav.PointlessSettingWarning) as one line, not Python's two with the source."""
    print(f"gridnav: warning: {message}", file=sys.stderr, flush=True)


def _stopped(why: str, folder: OutputFolder | None, code: int) -> int:
    kept = "" if folder is None else f"; {folder.path} holds what it held before"
    print(f"\ngridnav: {why}{kept}", file=sys.stderr)
    return code
