"""The one-line description of the machine that performance.md's numbers come from."""

from __future__ import annotations

import os
import platform
import re
import sys
from pathlib import Path


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def _memory_gib() -> float | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) / 2**20
    except OSError:
        pass
    return None


def _os_name() -> str:
    try:
        text = Path("/etc/os-release").read_text()
        match = re.search(r'^PRETTY_NAME="?([^"\n]*)"?', text, re.M)
        if match:
            return f"{match.group(1)}, Linux {platform.release()}"
    except OSError:
        pass
    return f"{platform.system()} {platform.release()}"


def machine_description(compiler: str) -> str:
    """One line: CPU model, cores, memory, OS, compiler, Python."""
    memory = _memory_gib()
    memory_text = f"{memory:.1f} GiB RAM" if memory is not None else "unknown RAM"
    return (
        f"{_cpu_model()}, {os.cpu_count()} cores, {memory_text}, {_os_name()}, {compiler}, "
        f"Python {sys.version.split()[0]}"
    )
