"""gridnav's OMPL benchmark logs against one that OMPL's own ompl::tools::Benchmark writes (the
program tests/ompl_reference/write_ompl_benchmark_log.cpp, built with the C++ tests): the same
sections in the same order, the same types for the fields both have, the same status enum and
progress properties; gridnav's reader reads both back, and so does OMPL's ompl_benchmark_statistics,
which turns them into the database Planner Arena shows."""

import csv
import re
import shutil
import sqlite3
import subprocess
from pathlib import Path

import pytest

from gridnav.cli import main
from gridnav.formats.ompl_benchmark_log import (STATUS_ENUM, LogFormatError, read_ompl_benchmark_log)

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data" / "movingai"
REFERENCE = "gridnav_ompl_reference_log"
# What OMPL measures in every run that gridnav measures too: Planner Arena's usual columns.
SHARED_RUN_FIELDS = {"approximate solution", "graph states", "solution length", "solution segments", "solved",
                     "status", "time"}


def reference_program(tmp_path_factory) -> Path:
    """The reference program of the C++ test build (make test builds it first); where that build is
    missing, the program alone is built in a folder of its own."""
    built = ROOT / "build" / "cpp" / REFERENCE
    if built.exists():
        return built
    build = tmp_path_factory.mktemp("ompl-reference-build")
    subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DGRIDNAV_BUILD_TESTS=ON",
                    "-DCMAKE_BUILD_TYPE=Release"], check=True, capture_output=True)
    subprocess.run(["cmake", "--build", str(build), "--target", REFERENCE, "-j2"], check=True, capture_output=True)
    return build / REFERENCE


@pytest.fixture(scope="module")
def ompl_log(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("ompl") / "ompl.log"
    subprocess.run([str(reference_program(tmp_path_factory)), str(path)], check=True)
    return path


@pytest.fixture(scope="module")
def gridnav_sweep(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("movingai")
    assert main(["movingai", str(DATA / "arena.map"), str(DATA / "arena.map.scen"), "--out", str(out), "--serial",
                 "--queries", "1", "--planners", "rrt,rrt-connect,rrt-star", "--seeds", "2",
                 "--max-iterations", "1500"]) == 0
    return out


@pytest.fixture(scope="module")
def gridnav_log(gridnav_sweep) -> Path:
    logs = sorted((gridnav_sweep / "ompl").glob("*.log"))
    assert [p.name for p in logs] == ["arena_q0.log"]
    return logs[0]


# The kinds of line of the format, in the order a reader meets them; the free text between <<<| and
# |>>> is not classified (it is the problem's and the machine's description).
LINE_KINDS = [
    ("version", r"OMPL version .*"), ("experiment", r"Experiment .+"),
    ("experiment properties", r"\d+ experiment properties"), ("running on", r"Running on .*"),
    ("starting at", r"Starting at \d{4}-\d\d-\d\d \d\d:\d\d:\d\d"), ("seed", r"\d+ is the random seed"),
    ("time limit", r"\S+ seconds per run"), ("memory limit", r"\S+ MB per run"),
    ("run count", r"\d+ runs per planner"), ("total time", r"\S+ seconds spent to collect the data"),
    ("enum types", r"\d+ enum types?"), ("enum", r"[^|]+(\|[^|]+)+"), ("planners", r"\d+ planners"),
    ("common properties", r"\d+ common properties"), ("run properties", r"\d+ properties for each run"),
    ("progress properties", r"\d+ progress properties for each run"), ("runs", r"\d+ runs"),
    ("run", r"([^;]*; )+"), ("progress run", r"(([^,;]*,)+;)*"), ("end of planner", r"\."),
    ("typed property value", r".+ (BOOLEAN|INTEGER|REAL|STRING|ENUM) = .*"),
    ("typed name", r".+ (BOOLEAN|INTEGER|REAL|STRING|ENUM)"), ("property value", r".+ = .*"),
]


def skeleton(path: Path) -> list[str]:
    """The log as the sequence of its kinds of line, repeats collapsed, free text as "block", a
    planner's name as "planner"."""
    kinds, in_block = [], False
    lines = path.read_text().splitlines()
    for i, line in enumerate(lines):
        if line == "<<<|":
            in_block = True
            kind = "block"
        elif line == "|>>>":
            in_block = False
            continue
        elif in_block:
            continue
        elif i > 0 and (re.fullmatch(r"\d+ planners", lines[i - 1]) or lines[i - 1] == "."):
            kind = "planner"
        else:
            kind = next((k for k, pattern in LINE_KINDS if re.fullmatch(pattern, line)), f"unknown: {line!r}")
        if not kinds or kinds[-1] != kind:
            kinds.append(kind)
    return kinds


def test_the_reference_log_has_every_section(ompl_log):
    kinds = skeleton(ompl_log)
    assert not [k for k in kinds if k.startswith("unknown")]
    for kind in ("typed property value", "block", "enum", "common properties", "run", "progress properties",
                 "progress run", "end of planner"):
        assert kind in kinds


def test_gridnav_logs_have_the_sections_of_ompls_in_its_order(ompl_log, gridnav_log):
    assert skeleton(gridnav_log) == skeleton(ompl_log)


def test_the_fields_both_logs_have_have_the_same_types(ompl_log, gridnav_log):
    ours, theirs = read_ompl_benchmark_log(gridnav_log), read_ompl_benchmark_log(ompl_log)
    theirs_types = {name: kind for p in theirs.planners for name, kind in p.run_properties}
    ours_types = {name: kind for p in ours.planners for name, kind in p.run_properties}
    assert SHARED_RUN_FIELDS <= set(theirs_types) and SHARED_RUN_FIELDS <= set(ours_types)
    shared = set(ours_types) & set(theirs_types)
    assert shared >= SHARED_RUN_FIELDS
    assert {n: ours_types[n] for n in shared} == {n: theirs_types[n] for n in shared}
    for p in ours.planners + theirs.planners:  # OMPL's order of the fields: sorted by name
        assert [n for n, _ in p.run_properties] == sorted(n for n, _ in p.run_properties)
    # OMPL 1.6 (Debian 13) lists one status more than 1.5 (Debian 12), after the ones gridnav writes:
    # the enum a log carries is the one its reader uses, so gridnav's must be a prefix of OMPL's.
    assert ours.enums == [STATUS_ENUM] and [name for name, _ in theirs.enums] == ["status"]
    theirs_values = theirs.enums[0][1]
    assert len(theirs_values) >= len(STATUS_ENUM[1]) and theirs_values[:len(STATUS_ENUM[1])] == STATUS_ENUM[1]
    ompl_progress = [p.progress_properties for p in theirs.planners if p.progress_properties]
    ours_progress = [p.progress_properties for p in ours.planners if p.progress_properties]
    assert ompl_progress and ours_progress and set(map(tuple, ours_progress)) == set(map(tuple, ompl_progress))


def test_gridnav_logs_read_back_as_the_runs_of_the_sweep(gridnav_sweep, gridnav_log):
    log = read_ompl_benchmark_log(gridnav_log)
    with (gridnav_sweep / "runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [p.name for p in log.planners] == ["gridnav_rrt", "gridnav_rrt-connect", "gridnav_rrt-star"]
    assert log.run_count == 2 and log.seed == 1
    assert dict((n, v) for n, _, v in log.properties)["map"] == "arena.map"
    for p in log.planners:
        assert len(p.runs) == 2
        assert p.common["max_iterations"] == "1500"
        planner = p.name.removeprefix("gridnav_")
        for values in p.runs:
            run = dict(zip((n for n, _ in p.run_properties), values))
            row = next(r for r in rows if r["planner"] == planner and int(r["seed"]) == run["seed"])
            assert run["solved"] == (row["success"] == "True")
            assert run["solution length"] == float(row["path_length"])
            assert run["time"] == float(row["final_time_s"])
            assert STATUS_ENUM[1][run["status"]] == ("Exact solution" if run["solved"] else "Timeout")
    rrt_star = log.planners[2]
    assert len(rrt_star.progress) == 2
    for points, values in zip(rrt_star.progress, rrt_star.runs):
        costs = [pt[0] for pt in points]
        assert costs == sorted(costs, reverse=True) and len(set(costs)) == len(costs)  # each an improvement
        run = dict(zip((n for n, _ in rrt_star.run_properties), values))
        assert costs[-1] == run["solution length"]


def test_ompls_statistics_script_makes_a_planner_arena_database_of_them(gridnav_sweep, gridnav_log, ompl_log,
                                                                       tmp_path):
    """OMPL's own ompl_benchmark_statistics (Debian's ompl-demos) reads gridnav's log beside OMPL's."""
    script = shutil.which("ompl_benchmark_statistics")
    assert script is not None, "ompl_benchmark_statistics (Debian package ompl-demos) is not installed: make deps"
    database = tmp_path / "benchmark.db"
    subprocess.run([script, str(gridnav_log), str(ompl_log), "-d", str(database)], check=True, capture_output=True)
    with sqlite3.connect(database) as db:
        experiments = dict(db.execute("SELECT name, runcount FROM experiments"))
        planners = [name for (name,) in db.execute("SELECT name FROM plannerConfigs ORDER BY id")]
        runs = db.execute("SELECT p.name, r.seed, r.solution_length, r.solved, r.time FROM runs r "
                          "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id "
                          "WHERE e.name = 'arena_q0'").fetchall()
        progress = db.execute("SELECT COUNT(*) FROM progress p JOIN runs r ON p.runid = r.id "
                              "JOIN plannerConfigs c ON r.plannerid = c.id WHERE c.name = 'gridnav_rrt-star'").fetchone()[0]
    assert experiments == {"arena_q0": 2, "trivial": 2}
    assert planners[:3] == ["gridnav_rrt", "gridnav_rrt-connect", "gridnav_rrt-star"]
    with (gridnav_sweep / "runs.csv").open() as f:
        rows = {(f"gridnav_{r['planner']}", int(r["seed"])): r for r in csv.DictReader(f)}
    assert len(runs) == len(rows) == 6
    for name, seed, length, solved, elapsed in runs:
        row = rows[(name, seed)]
        assert (length, bool(solved), elapsed) == (float(row["path_length"]), row["success"] == "True",
                                                   float(row["final_time_s"]))
    log = read_ompl_benchmark_log(gridnav_log)
    assert progress == sum(len(points) for points in log.planners[2].progress) > 0


def test_a_truncated_or_mistyped_log_is_refused_naming_the_line(gridnav_log, tmp_path):
    lines = gridnav_log.read_text().splitlines()
    cut = tmp_path / "cut.log"
    cut.write_text("\n".join(lines[: len(lines) // 2]) + "\n")
    with pytest.raises(LogFormatError, match="cut.log"):
        read_ompl_benchmark_log(cut)
    i = next(i for i, line in enumerate(lines) if line.endswith("; ") and line.startswith(("0; ", "1; ")))
    bad = tmp_path / "bad.log"
    lines[i] = "x" + lines[i][1:]
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(LogFormatError, match=rf"bad.log:{i + 1}: expected a BOOLEAN value"):
        read_ompl_benchmark_log(bad)
