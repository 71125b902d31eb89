"""Running the benchmark executables (gridnav_bench, gridnav_plan_bench, python_batch.py): each prints
one JSON object per line, which is parsed strictly (NaN and infinity are not JSON; the executables
write null for them)."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any


def _reject_constant(name: str) -> Any:
    raise ValueError(f"{name} is not JSON")


def run_json_lines(cmd: list[str]) -> list[dict[str, Any]]:
    """Run a command that prints one JSON object per line; raise with its stderr if it fails."""
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    return [json.loads(line, parse_constant=_reject_constant) for line in proc.stdout.splitlines() if line.strip()]


def command_line(exe: Path, command: str, **options: Any) -> list[str]:
    """EXE COMMAND --key value ...: underscores in keys become dashes, a list is comma-separated, True
    is a bare flag, and False or None leaves the option out."""
    cmd = [str(exe), command]
    for key, value in options.items():
        name = f"--{key.replace('_', '-')}"
        if value is True:
            cmd.append(name)
        elif value is not False and value is not None:
            cmd += [name, ",".join(map(str, value)) if isinstance(value, (list, tuple)) else str(value)]
    return cmd


def run_bench(exe: Path, command: str, **options: Any) -> list[dict[str, Any]]:
    """The JSON lines of `exe command --options...` (see command_line)."""
    return run_json_lines(command_line(exe, command, **options))
