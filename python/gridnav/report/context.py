"""What every section of the report shares: where it writes, how much work it may do, the canonical
runs computed once for all sections, the benchmark's record, the figures saved and the progress bar
of the stage being built."""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from matplotlib.figure import Figure
from tqdm import tqdm

from gridnav.config import Scenario, load_scenario
from gridnav.formats.atomic import atomic_write
from gridnav.pipelines.mapping import MappingRun, run_mapping
from gridnav.report.benchmark_record import BenchmarkRecord
from gridnav.report.budgets import Budgets
from gridnav.sources.world import build_world


@dataclass
class ReportContext:
    out_dir: Path
    budgets: Budgets
    benchmark: BenchmarkRecord
    carmen_log: Path
    scenario: Scenario = field(default_factory=load_scenario)
    figures: list[Path] = field(default_factory=list)
    shared: dict = field(default_factory=dict)  # what a section hands a later one (the Intel map)
    _bar: tqdm | None = None

    @functools.cached_property
    def canonical_run(self) -> MappingRun:
        """The canonical scenario mapped per-scan, every step kept: the montage, the 10th measurement
        and the quality section read the same run."""
        return run_mapping(self.scenario, snapshot_every=1)

    @functools.cached_property
    def world(self):
        return build_world(self.scenario.world)

    def save(self, fig: Figure, name: str) -> str:
        """Write the figure as DIR/name (a PNG) and return the name, as the markdown refers to it."""
        path = self.out_dir / name
        with atomic_write(path) as f:
            fig.savefig(f, format="png")
        self.figures.append(path)
        return name

    @contextlib.contextmanager
    def stage(self, name: str, steps: int) -> Iterator[None]:
        """A progress bar of ``steps`` steps for one section (on stderr, off when it is no terminal)."""
        with tqdm(total=steps, desc=name, unit="step", disable=None, leave=True) as bar:
            self._bar = bar
            try:
                yield
            finally:
                self._bar = None

    def step(self, what: str = "") -> None:
        """One step of the current stage done."""
        if self._bar is not None:
            if what:
                self._bar.set_postfix_str(what, refresh=False)
            self._bar.update(1)
