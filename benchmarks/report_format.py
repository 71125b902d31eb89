"""How numbers and tables are written in performance.md."""

from __future__ import annotations

import math
from collections.abc import Sequence


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A markdown table of already formatted cells, without a trailing newline."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def format_number(x: float, digits: int = 3) -> str:
    """Significant digits; '-' for NaN (nothing measured), 'inf' for infinity (never reached)."""
    if math.isnan(x):
        return "-"
    if math.isinf(x):
        return "inf"
    return f"{x:.{digits}g}"


def format_percent(fraction: float) -> str:
    """0.0123 -> '1.23%'; '-' for NaN, 'inf' for infinity."""
    if math.isnan(fraction) or math.isinf(fraction):
        return format_number(fraction)
    return f"{100 * fraction:.2f}%"


def format_rate(per_second: float) -> str:
    """1.23e7 -> '12.3 M'."""
    for scale, unit in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if per_second >= scale:
            return f"{per_second / scale:.3g} {unit}"
    return f"{per_second:.3g}"


def format_bytes(n: float) -> str:
    """Binary units: 24700 -> '24.12 KiB'."""
    for scale, unit in ((2**30, "GiB"), (2**20, "MiB"), (2**10, "KiB")):
        if n >= scale:
            return f"{n / scale:.2f} {unit}"
    return f"{int(n)} B"
