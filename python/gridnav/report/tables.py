"""A table of the report: named columns, each with its unit, and rows of values formatted once.

Every column but the first (the row's label) states its unit in the header, "memory (MB)", so that a
reader (and the tests, which parse report.md) knows what each number is; "(count)" and "(-)" for
counts and ratios."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field


def number(value: float, digits: int = 3) -> str:
    """``digits`` significant digits, thousands separated, no exponent for the sizes the report has."""
    value = float(value)
    if not math.isfinite(value):
        return str(value)
    if value == 0:
        return "0"
    if value.is_integer():
        return f"{int(value):,}"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(value))))
    text = f"{value:,.{decimals}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text  # 0.0500 -> 0.05


@dataclass
class Table:
    """columns: the headers, e.g. ("structure", "memory (MB)"); rows: label and values (numbers are
    formatted with ``digits`` significant digits, strings kept)."""

    columns: Sequence[str]
    rows: list[list[str]] = field(default_factory=list)
    digits: int = 3

    def add(self, label: str, *values) -> None:
        if len(values) != len(self.columns) - 1:
            raise ValueError(f"Table.add: {len(values)} values for {len(self.columns) - 1} columns")
        self.rows.append([label] + [v if isinstance(v, str) else number(v, self.digits) for v in values])

    def markdown(self) -> str:
        lines = ["| " + " | ".join(self.columns) + " |", "|" + "---|" * len(self.columns)]
        lines += ["| " + " | ".join(row) + " |" for row in self.rows]
        return "\n".join(lines)
