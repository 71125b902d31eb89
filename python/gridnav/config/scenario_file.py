"""Reading scenario files (TOML) into the schema. The canonical scenario of the assignment ships
with the package as ``gridnav/data/canonical.toml``."""

from __future__ import annotations

import tomllib
from importlib import resources
from pathlib import Path

from gridnav.config.errors import ConfigError
from gridnav.config.planner_settings import validated
from gridnav.config.scenario import Scenario

CANONICAL_SCENARIO = "canonical.toml"
# The scenarios the package ships, by name (python/gridnav/data/NAME.toml): the canonical one, the
# canonical map with a car, and a parallel-parking scene that needs reverse.
SHIPPED_SCENARIOS = ("canonical", "canonical-car", "parallel-parking")


def load_scenario(path: str | Path | None = None) -> Scenario:
    """Read and validate a scenario file; ``None`` gives the canonical scenario, and a name of
    SHIPPED_SCENARIOS that is not a file here gives the package's own.

    Raises ConfigError (a ValueError) naming the file, the ``table.key``, the value and what was
    expected, and OSError when the file cannot be read.
    """
    if path is None or (str(path) in SHIPPED_SCENARIOS and not Path(path).exists()):
        name = CANONICAL_SCENARIO if path is None else f"{path}.toml"
        text = resources.files("gridnav").joinpath("data", name).read_text(encoding="utf-8")
        source = f"<gridnav>/{name}"
    else:
        text = Path(path).read_text(encoding="utf-8")
        source = str(path)
    return parse_scenario(text, source)


def parse_scenario(text: str, source: str = "<string>") -> Scenario:
    """A scenario from TOML text; ``source`` names it in messages."""
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{source}: not valid TOML: {exc}") from None
    return validated(Scenario, document, source).from_source(source)
