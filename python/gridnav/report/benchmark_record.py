"""The benchmark's record, docs/performance.json (written by ``make bench``): figures the report quotes
rather than measures (OctoMap's tree, the C++ timings), always with the date and machine of the run
that measured them. A missing file or key is reported as not available, never guessed."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class BenchmarkRecord:
    path: Path
    data: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def read(cls, path: Path) -> "BenchmarkRecord":
        try:
            return cls(path, json.loads(path.read_text()))
        except (OSError, ValueError):
            return cls(path, {})

    @property
    def available(self) -> bool:
        return bool(self.data)

    def value(self, *keys: str) -> float | None:
        """The number at data[k0][k1]..., None when the record has none."""
        node = self._at(keys)
        return float(node) if isinstance(node, (int, float)) and not isinstance(node, bool) else None

    def text(self, *keys: str) -> str | None:
        """The string at data[k0][k1]..., None when the record has none."""
        node = self._at(keys)
        return node if isinstance(node, str) else None

    def _at(self, keys: tuple[str, ...]) -> Any:
        node: Any = self.data
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                return None
            node = node[key]
        return node

    def provenance(self, section: str | None = None) -> str:
        """'make bench, 2026-12-14, on <machine>': the run of ``section`` when the record names one
        (sections are re-run on their own), else the whole run's."""
        run = self.data.get("section_runs", {}).get(section, {}) if section else {}
        date = str(run.get("date", self.data.get("date", "an unknown date")))[:10]
        machine = run.get("machine", self.data.get("machine", "an unknown machine"))
        return f"`make bench` of {date} on {machine}"
