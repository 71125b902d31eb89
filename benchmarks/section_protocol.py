"""What a section of the performance report is: a function `section(ctx: Context) -> Section`.

run_all.py calls every section in order with the same Context. A section's markdown goes into
docs/performance.md in that order; its nested `data` is merged into docs/performance.json (a section
adds or replaces its own keys and leaves the others, from an earlier run, in place); its targets join
the report's table of targets.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable


@dataclass
class Context:
    """Where things are and how hard to try; shared by all sections."""

    bench_exe: Path  # the gridnav_bench executable
    plan_bench_exe: Path  # the gridnav_plan_bench executable
    python: Path  # the interpreter with gridnav installed (the Python batch measurement)
    out_dir: Path  # performance.md, performance.json and the figures go here
    repetitions: int  # interleaved repetitions of every timed run (medians are reported)
    quick: bool  # a small smoke run for development, not for the report
    log: Callable[[str], None] = print


@dataclass
class TargetCheck:
    """One of the project's performance targets, as measured."""

    target: str
    measured: str
    met: bool
    note: str = ""


@dataclass
class Section:
    """A section's contribution to performance.md and performance.json."""

    markdown: str
    data: dict[str, Any] = field(default_factory=dict)  # nested, merged into performance.json
    targets: list[TargetCheck] = field(default_factory=list)


SectionFunction = Callable[[Context], Section]
