"""The ``gridnav`` console script's entry point, and how every run stops on SIGINT and SIGTERM.

It lives outside the ``gridnav`` package and imports only the standard library: importing ``gridnav``
(numpy, the C++ core, pydantic, matplotlib) takes a second or more, and a Ctrl-C or a SIGTERM in that
second must end like one later does, in one line and exit code 130 or 143, not in a traceback (or,
for SIGTERM, no word at all). So the handlers are installed first, and the command line imported after.
"""

from __future__ import annotations

import signal
import sys
import threading

# Why a run stopped, as its last line says it, and the exit code (128 + the signal's number, as a shell
# reports a process the signal ended).
STOPS = {signal.SIGINT: ("interrupted (Ctrl-C)", 130), signal.SIGTERM: ("terminated (SIGTERM)", 143)}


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
            for signum in STOPS:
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


def stopped(signum: int, kept: str = "") -> int:
    """The one line of a run ended by ``signum`` (``kept``: what became of its output), and its exit code."""
    why, code = STOPS[signum]
    print(f"\ngridnav: {why}{kept}", file=sys.stderr, flush=True)
    return code


def main() -> int:
    """``gridnav ...``: the stop handlers, then the command line (``gridnav.cli.main``), which installs
    its own for the run and hands these back when it returns. A stop before it has (while Python
    imports, or parses the arguments) has no output folder to keep and ends here."""
    try:
        with StopSignals() as signals:
            from gridnav.cli import main as command_line

            signals.check()  # a stop whose exception an import lost
            return command_line()
    except KeyboardInterrupt:
        return stopped(signal.SIGINT)
    except Terminated:
        return stopped(signal.SIGTERM)
