"""OMPL's benchmark log format (the text ``ompl::tools::Benchmark::saveResultsToFile`` writes, which
OMPL's ``ompl_benchmark_statistics.py`` turns into the SQLite database Planner Arena reads), written
and read back.

One file holds one experiment (one problem), as OMPL's does:

    OMPL version V
    Experiment NAME
    K experiment properties           then K lines "name TYPE = value"
    Running on HOST
    Starting at YYYY-MM-DD HH:MM:SS
    <<<| free text: the problem's set-up |>>>
    <<<| free text: the machine |>>>
    S is the random seed
    T seconds per run
    M MB per run
    R runs per planner
    D seconds spent to collect the data
    E enum type(s)                    then E lines "name|value 0|value 1|..."
    P planners
    per planner: its name; "C common properties" and C lines "name = value"; "N properties for each
    run" and N lines "name TYPE"; "R runs" and R lines of N values, each followed by "; " (an empty
    value is a property the run does not have); optionally "Q progress properties for each run", Q
    lines "name TYPE", "R runs" and R lines of time points "v1,...,vQ,;" ; then a line ".".

TYPE is one of BOOLEAN, INTEGER, REAL, STRING, ENUM (an ENUM value is the index of a name in the
enum type of the same name). The layout was taken from the logs OMPL 1.5 (Debian's libompl-dev)
writes; tests/test_ompl_benchmark_log.py compares a gridnav log with one of those, section by section.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from gridnav.formats.atomic import atomic_write

TYPES = ("BOOLEAN", "INTEGER", "REAL", "STRING", "ENUM")
# OMPL's enum of a run's status (ompl::base::PlannerStatus), in its order: a status is an index. This is
# OMPL 1.5's list; OMPL 1.6 appends one more status. A log carries its own enum, which its reader
# uses, and the indices gridnav writes (timeout, exact solution) are the same in both.
STATUS_ENUM = ("status", ("Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout",
                          "Approximate solution", "Exact solution", "Crash", "Unknown status"))
STATUS_TIMEOUT = 4
STATUS_EXACT_SOLUTION = 6

Value = bool | int | float | str | None


@dataclass
class BenchmarkPlanner:
    """One planner of an experiment: its settings (common), what is measured in each run (name, TYPE),
    the runs (one value per property; None: not measured in that run) and, for planners that improve
    over time, the progress of each run (time points of one value per progress property)."""

    name: str
    common: dict[str, str]
    run_properties: list[tuple[str, str]]
    runs: list[list[Value]]
    progress_properties: list[tuple[str, str]] = field(default_factory=list)
    progress: list[list[list[Value]]] = field(default_factory=list)


@dataclass
class BenchmarkExperiment:
    name: str
    version: str
    host: str
    start: str  # "YYYY-MM-DD HH:MM:SS"
    setup: str
    machine: str
    seed: int
    time_limit_s: float
    memory_limit_mb: float
    run_count: int
    total_time_s: float
    planners: list[BenchmarkPlanner]
    properties: list[tuple[str, str, Value]] = field(default_factory=list)  # (name, TYPE, value)
    enums: list[tuple[str, tuple[str, ...]]] = field(default_factory=lambda: [STATUS_ENUM])


def format_value(value: Value) -> str:
    """A value as OMPL writes it: booleans 0/1, numbers in the shortest form that reads back the same."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        return repr(value) if math.isfinite(value) else ("inf" if value > 0 else "-inf")
    return str(value)


def log_text(experiment: BenchmarkExperiment) -> str:
    """The experiment in OMPL's benchmark log format."""
    e = experiment
    for what, text in (("setup", e.setup), ("machine", e.machine)):
        if "|>>>" in text or "<<<|" in text:
            raise ValueError(f"{what}: must not hold the log's block markers <<<| and |>>>")
    lines = [f"OMPL version {e.version}", f"Experiment {e.name}", f"{len(e.properties)} experiment properties"]
    lines += [f"{name} {_checked_type(kind)} = {format_value(value)}" for name, kind, value in e.properties]
    lines += [f"Running on {e.host}", f"Starting at {e.start}", "<<<|", e.setup.rstrip("\n"), "|>>>",
              "<<<|", e.machine.rstrip("\n"), "|>>>",
              f"{e.seed} is the random seed", f"{format_value(float(e.time_limit_s))} seconds per run",
              f"{format_value(float(e.memory_limit_mb))} MB per run", f"{e.run_count} runs per planner",
              f"{format_value(float(e.total_time_s))} seconds spent to collect the data",
              f"{len(e.enums)} enum type" + ("s" if len(e.enums) != 1 else "")]
    lines += ["|".join((name, *values)) for name, values in e.enums]
    lines.append(f"{len(e.planners)} planners")
    for p in e.planners:
        lines += [p.name, f"{len(p.common)} common properties"]
        lines += [f"{name} = {value}" for name, value in p.common.items()]
        lines.append(f"{len(p.run_properties)} properties for each run")
        lines += [f"{name} {_checked_type(kind)}" for name, kind in p.run_properties]
        lines.append(f"{len(p.runs)} runs")
        for run in p.runs:
            if len(run) != len(p.run_properties):
                raise ValueError(f"{p.name}: a run of {len(run)} values for {len(p.run_properties)} properties")
            lines.append("".join(f"{format_value(v)}; " for v in run))
        if p.progress_properties:
            lines.append(f"{len(p.progress_properties)} progress properties for each run")
            lines += [f"{name} {_checked_type(kind)}" for name, kind in p.progress_properties]
            lines.append(f"{len(p.progress)} runs")
            for points in p.progress:
                lines.append("".join("".join(f"{format_value(v)}," for v in point) + ";" for point in points))
        lines.append(".")
    return "\n".join(lines) + "\n"


def _checked_type(kind: str) -> str:
    if kind not in TYPES:
        raise ValueError(f"type: {kind!r} is not one of {', '.join(TYPES)}")
    return kind


def write_ompl_benchmark_log(path: str | os.PathLike[str], experiment: BenchmarkExperiment) -> Path:
    """Write ``experiment`` to ``path`` (atomically) in OMPL's benchmark log format."""
    text = log_text(experiment)
    with atomic_write(path, "w") as f:
        f.write(text)
    return Path(path)


class LogFormatError(ValueError):
    """A file that is not in OMPL's benchmark log format: the message names the file and the line."""


class _Lines:
    def __init__(self, path: Path) -> None:
        self.path = path
        self.lines = path.read_text().splitlines()
        self.i = 0

    def next(self) -> str:
        if self.i >= len(self.lines):
            raise LogFormatError(f"{self.path}: ends early (line {self.i + 1})")
        self.i += 1
        return self.lines[self.i - 1]

    def fail(self, expected: str, got: str) -> LogFormatError:
        return LogFormatError(f"{self.path}:{self.i}: expected {expected}, got {got!r}")

    def prefixed(self, prefix: str) -> str:
        line = self.next()
        if not line.startswith(prefix):
            raise self.fail(f"'{prefix}...'", line)
        return line[len(prefix):]

    def counted(self, suffix: str) -> int:
        """'<n> <suffix>' -> n."""
        line = self.next()
        number, _, rest = line.partition(" ")
        if rest != suffix or not number.isdigit():
            raise self.fail(f"'<count> {suffix}'", line)
        return int(number)

    def number(self, suffix: str) -> float:
        line = self.next()
        number, _, rest = line.partition(" ")
        try:
            if rest != suffix:
                raise ValueError
            return float(number)
        except ValueError:
            raise self.fail(f"'<number> {suffix}'", line) from None

    def block(self) -> str:
        if self.next() != "<<<|":
            raise self.fail("'<<<|'", self.lines[self.i - 1])
        start = self.i
        while self.next() != "|>>>":
            pass
        return "\n".join(self.lines[start:self.i - 1])

    def typed_name(self) -> tuple[str, str]:
        line = self.next()
        name, _, kind = line.rpartition(" ")
        if not name or kind not in TYPES:
            raise self.fail(f"'<name> <TYPE>' with TYPE one of {', '.join(TYPES)}", line)
        return name, kind


def parse_value(text: str, kind: str) -> Value:
    """A logged value of TYPE ``kind`` as Python data; an empty value is None."""
    text = text.strip()
    if text == "":
        return None
    if kind == "BOOLEAN":
        if text not in ("0", "1"):
            raise ValueError(f"not a BOOLEAN: {text!r}")
        return text == "1"
    if kind in ("INTEGER", "ENUM"):
        return int(text)
    if kind == "REAL":
        return float(text)
    return text


def read_ompl_benchmark_log(path: str | os.PathLike[str]) -> BenchmarkExperiment:
    """An OMPL benchmark log read back: every section, each value parsed by its declared TYPE (an
    ENUM value checked against its enum). Raises LogFormatError (ValueError) naming the line."""
    r = _Lines(Path(path))
    version = r.prefixed("OMPL version ")
    name = r.prefixed("Experiment ")
    properties = []
    for _ in range(r.counted("experiment properties")):
        line = r.next()
        left, sep, value = line.partition("=")
        kind_name, _, kind = left.strip().rpartition(" ")
        if not sep or kind not in TYPES:
            raise r.fail("'<name> <TYPE> = <value>'", line)
        properties.append((kind_name, kind, _parsed(r, value, kind)))
    host = r.prefixed("Running on ")
    start = r.prefixed("Starting at ")
    setup = r.block()
    machine = r.block()
    seed = int(r.number("is the random seed"))
    time_limit = r.number("seconds per run")
    memory_limit = r.number("MB per run")
    run_count = int(r.number("runs per planner"))
    total_time = r.number("seconds spent to collect the data")
    enum_line = r.next()
    count, _, rest = enum_line.partition(" ")
    if rest not in ("enum type", "enum types") or not count.isdigit():
        raise r.fail("'<count> enum type(s)'", enum_line)
    enums = []
    for _ in range(int(count)):
        enum_name, *values = r.next().split("|")
        enums.append((enum_name, tuple(values)))
    enum_sizes = {n: len(v) for n, v in enums}
    planners = []
    for _ in range(r.counted("planners")):
        planner_name = r.next()
        common = {}
        for _ in range(r.counted("common properties")):
            line = r.next()
            key, sep, value = line.partition(" = ")
            if not sep:
                raise r.fail("'<name> = <value>'", line)
            common[key] = value
        run_properties = [r.typed_name() for _ in range(r.counted("properties for each run"))]
        runs = []
        for _ in range(r.counted("runs")):
            line = r.next()
            fields = line.split(";")
            if len(fields) != len(run_properties) + 1 or fields[-1].strip():
                raise r.fail(f"{len(run_properties)} values each followed by ';'", line)
            run = [_parsed(r, text, kind) for text, (_, kind) in zip(fields, run_properties)]
            for value, (prop, kind) in zip(run, run_properties):
                if kind == "ENUM" and value is not None and not 0 <= value < enum_sizes.get(prop, 0):
                    raise r.fail(f"an index of the enum {prop!r}", line)
            runs.append(run)
        planner = BenchmarkPlanner(planner_name, common, run_properties, runs)
        line = r.next()
        if line != ".":
            r.i -= 1
            planner.progress_properties = [r.typed_name() for _ in range(r.counted("progress properties for each run"))]
            for _ in range(r.counted("runs")):
                line = r.next()
                points = []
                for point in line.split(";")[:-1]:
                    values = point.split(",")
                    if len(values) != len(planner.progress_properties) + 1 or values[-1]:
                        raise r.fail(f"time points of {len(planner.progress_properties)} values 'v,...,;'", line)
                    points.append([_parsed(r, v, kind) for v, (_, kind) in zip(values, planner.progress_properties)])
                planner.progress.append(points)
            line = r.next()
            if line != ".":
                raise r.fail("'.'", line)
        planners.append(planner)
    return BenchmarkExperiment(name, version, host, start, setup, machine, seed, time_limit, memory_limit,
                               run_count, total_time, planners, properties, enums)


def _parsed(r: _Lines, text: str, kind: str) -> Value:
    try:
        return parse_value(text, kind)
    except ValueError:
        raise r.fail(f"a {kind} value", text) from None


__all__ = ["BenchmarkExperiment", "BenchmarkPlanner", "LogFormatError", "STATUS_ENUM", "STATUS_EXACT_SOLUTION",
           "STATUS_TIMEOUT", "TYPES", "log_text", "parse_value", "read_ompl_benchmark_log",
           "write_ompl_benchmark_log"]
