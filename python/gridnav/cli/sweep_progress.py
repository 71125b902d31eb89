"""How a sweep's progress shows on stderr: a tqdm bar (tasks done of all, with failed and running)
when stderr is a terminal; otherwise one line at most every LINE_EVERY_S seconds, and the last."""

from __future__ import annotations

import sys
import time

from tqdm import tqdm

from gridnav.pipelines.sweep_engine import Progress

LINE_EVERY_S = 5.0


class SweepProgress:
    def __init__(self, command: str) -> None:
        self.command = command
        self.terminal = sys.stderr.isatty()
        self.bar = None
        self.last_line = 0.0

    def __call__(self, p: Progress) -> None:
        if self.terminal:
            if self.bar is None:
                self.bar = tqdm(total=p.total, unit="task", desc=f"gridnav: {self.command}", file=sys.stderr,
                                leave=False, dynamic_ncols=True)
            self.bar.set_postfix(failed=p.failed, running=p.running, refresh=False)
            self.bar.update(p.done + p.failed - self.bar.n)
            return
        now = time.monotonic()
        if now - self.last_line >= LINE_EVERY_S or p.done + p.failed == p.total:
            self.last_line = now
            print(f"gridnav: {self.command}: {p.done} of {p.total} tasks done, {p.failed} failed, {p.running} running",
                  file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
