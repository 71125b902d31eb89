"""A task function for the tests of retries that kills the worker process running it, as a crash or
the machine's out-of-memory killer would, on its first call only."""

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class CrashOnce:
    """``function``, except that the first call (the one that finds no ``marker`` file, which it
    creates) ends its process with ``os._exit``: no exception, no clean-up, as a killed worker. Only
    for a task on a cluster's worker: in the test's own process it would end the test run."""

    function: Callable[[Any], Any]
    marker: Path

    def __call__(self, argument: Any) -> Any:
        if not self.marker.exists():
            self.marker.touch()
            os._exit(70)
        return self.function(argument)
