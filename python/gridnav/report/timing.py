"""Wall-clock timing of one call, the best of a few: on a shared machine the minimum is the run least
disturbed by others, so it is what the report compares."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any


def best_time(call: Callable[[], Any], repeats: int, setup: Callable[[], Any] | None = None) -> float:
    """Seconds of the fastest of ``repeats`` calls; ``setup`` runs untimed before each."""
    best = float("inf")
    for _ in range(max(1, repeats)):
        if setup is not None:
            setup()
        t0 = time.perf_counter()
        call()
        best = min(best, time.perf_counter() - t0)
    return best
