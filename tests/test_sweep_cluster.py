"""Sweeps on a real local dask cluster of two worker processes: the same results as in this
process, a worker killed for real (os._exit) whose task is run again and reported, a sweep killed
mid-way and restarted with the same folder, and the progress lines."""

import contextlib
import csv
import dataclasses
import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gridnav.cli import main
from gridnav.config.movingai_sweep import MovingAISweep
from gridnav.pipelines.movingai_runs import movingai_sweep_result, prepare_movingai_sweep, run_key
from gridnav.pipelines.sweep_engine import SweepTask, run_sweep
from worker_crash import CrashOnce

DATA = Path(__file__).resolve().parent.parent / "data" / "movingai"
MAP, SCEN = DATA / "den312d.map", DATA / "den312d.map.scen"
ARGS = ["--planners", "rrt,rrt-connect,rrt-star", "--seeds", "3", "--max-iterations", "3000"]
# What differs from one run of the same seed to the next: the clock.
TIMES = ("time_to_first_solution_s", "final_time_s")


def rows(out: Path) -> list[dict]:
    with (out / "runs.csv").open() as f:
        return [{k: v for k, v in r.items() if k not in TIMES} for r in csv.DictReader(f)]


def sweep_cli(out: Path, *extra: str) -> int:
    return main(["movingai", str(MAP), str(SCEN), "--out", str(out), *ARGS, *extra])


@pytest.fixture(scope="module")
def serial_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    assert sweep_cli(out, "--serial") == 0
    return out


@pytest.fixture(scope="module")
def cluster_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cluster")
    stderr = io.StringIO()  # not a terminal: the progress comes as lines
    with contextlib.redirect_stderr(stderr):
        code = sweep_cli(out, "--workers", "2")
    err = stderr.getvalue()
    return code, out, err


def test_a_local_cluster_gives_the_results_of_a_serial_run(serial_out, cluster_run):
    code, out, _ = cluster_run
    assert code == 0
    assert rows(out) == rows(serial_out) and len(rows(out)) == 2 * 3 * 3
    assert (out / "paths.json").read_text() == (serial_out / "paths.json").read_text()
    sweep = json.loads((out / "sweep.json").read_text())
    assert sweep["where"] == "on a local cluster of 2 workers" and sweep["workers"] == 2
    assert sweep["failed"] == {} and sweep["retried"] == {} and sweep["resumed"] == []


def test_progress_counts_the_tasks_done_failed_and_running(cluster_run):
    _, _, err = cluster_run
    lines = [line for line in err.splitlines() if " tasks done, " in line]
    assert lines[0] == "gridnav: movingai: 0 of 20 tasks done, 0 failed, 2 running"
    assert lines[-1] == "gridnav: movingai: 20 of 20 tasks done, 0 failed, 0 running"


def test_a_worker_that_dies_has_its_task_run_again_and_reported(serial_out, tmp_path):
    sweep = MovingAISweep(planners=("rrt", "rrt-connect", "rrt-star"), seeds=3, settings={"max_iterations": 3000})
    victim = run_key(MAP.name, 1, "rrt-star", 2)
    marker = tmp_path / "crashed"
    queries, tasks = prepare_movingai_sweep(MAP, SCEN, sweep)
    # The victim's worker ends itself the first time it runs the task; the scheduler hands the task on.
    tasks = [dataclasses.replace(t, function=CrashOnce(t.function, marker)) if t.key == victim else t for t in tasks]
    outcome = run_sweep(tasks, tmp_path / "journal", workers=2)
    result = movingai_sweep_result(MAP, SCEN, sweep, queries, tasks, outcome)
    assert marker.exists()  # the worker did end itself, once
    assert result.outcome.retried.get(victim, 0) >= 1 and not result.outcome.failed
    assert len(result.runs) == 18
    from gridnav.io.movingai_results import write_movingai_results

    write_movingai_results(result, tmp_path / "out")
    assert rows(tmp_path / "out") == rows(serial_out)
    assert victim in json.loads((tmp_path / "out" / "sweep.json").read_text())["retried"]


def test_a_sweep_killed_midway_restarts_where_it_stopped(tmp_path, capfd):
    # RRT* runs long enough (20000 samples) to be killed between two runs; the optimums and the
    # runs of RRT and RRT-Connect of the first query come before it (6 tasks), then RRT*'s.
    slow = ["--planners", "rrt,rrt-connect,rrt-star", "--seeds", "2", "--max-iterations", "20000", "--serial"]
    out = tmp_path / "out"
    command = [sys.executable, "-m", "gridnav", "movingai", str(MAP), str(SCEN), "--out", str(out), *slow]
    process = subprocess.Popen(command, stderr=subprocess.DEVNULL, stdout=subprocess.DEVNULL)
    journal = tmp_path / "out.journal"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(list(journal.glob("*.json"))) < 7 and process.poll() is None:
        time.sleep(0.01)
    process.send_signal(signal.SIGKILL)
    process.wait()
    done = sorted(p.stem for p in journal.glob("*.json"))
    assert 7 <= len(done) < 14 and not (out / "runs.csv").exists()
    assert main(["movingai", str(MAP), str(SCEN), "--out", str(out), *slow]) == 0
    sweep = json.loads((out / "sweep.json").read_text())
    assert sorted(sweep["resumed"]) == done and sweep["done"] == 14
    fresh = tmp_path / "fresh"
    assert main(["movingai", str(MAP), str(SCEN), "--out", str(fresh), *slow]) == 0
    assert rows(out) == rows(fresh)
    # The same folder with other settings: refused before any work, in one line.
    capfd.readouterr()
    assert main(["movingai", str(MAP), str(SCEN), "--out", str(out), *slow[:-2], "3000", "--serial"]) == 2
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and err.startswith("gridnav movingai: error: journal: ") and "other settings" in err


def _fail_on_odd(n: int) -> int:
    if n % 2:
        raise ValueError(f"odd {n}")
    return n * n


def test_a_task_that_raises_counts_as_failed_and_runs_again_on_restart(tmp_path):
    tasks = [SweepTask(f"t{n}", _fail_on_odd, n) for n in range(4)]
    seen = []
    outcome = run_sweep(tasks, tmp_path, workers=2, progress=seen.append)
    assert outcome.results == {"t0": 0, "t2": 4}
    assert outcome.failed == {"t1": "ValueError: odd 1", "t3": "ValueError: odd 3"}
    assert (seen[-1].done, seen[-1].failed, seen[-1].running, seen[-1].total) == (2, 2, 0, 4)
    again = run_sweep(tasks, tmp_path, serial=True)
    assert sorted(again.resumed) == ["t0", "t2"] and sorted(again.failed) == ["t1", "t3"]
