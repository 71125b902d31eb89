"""The statistics of the report: medians over repetitions and seeds, geometric means of ratios,
power-law fits. (Not `statistics.py`: benchmarks/ is on sys.path and would shadow the standard
library's module.)"""

from __future__ import annotations

import math
import statistics
from collections.abc import Iterable, Sequence

import numpy as np


def median(values: Iterable[float]) -> float:
    """The median; NaN for no values (a planner that never solved), which the report prints as '-'."""
    values = list(values)
    return float(statistics.median(values)) if values else math.nan


def geometric_mean(values: Iterable[float]) -> float:
    """The geometric mean: the mean of ratios that treats 2x and 1/2x alike."""
    return math.exp(statistics.fmean(math.log(v) for v in values))


def power_law_fit(x: Sequence[float], y: Sequence[float]) -> tuple[float, float]:
    """(slope, intercept) of the least-squares line of log10 y against log10 x: y ~ 10**intercept * x**slope."""
    slope, intercept = np.polyfit(np.log10(x), np.log10(y), 1)
    return float(slope), float(intercept)
