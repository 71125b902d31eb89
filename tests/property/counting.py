"""How many generated inputs the property tests tried, by test: each test body calls tried()."""

from __future__ import annotations

import sys
from collections import Counter

TRIED: Counter = Counter()

# The exceptions bad input may raise: anything else (or a crash) is a bug.
INPUT_ERRORS = (ValueError, TypeError, IndexError)


def tried() -> None:
    TRIED[sys._getframe(1).f_code.co_name] += 1
