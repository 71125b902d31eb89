"""Running a sweep's tasks: in this process, on a local cluster of worker processes, or on an
existing ``dask.distributed`` cluster, with a journal that makes an interrupted sweep resumable.

A task is a key (unique in the sweep, a file name) and a picklable call ``function(argument)`` that
returns JSON data. Each finished task is written at once to ``journal/<key>.json`` (atomically, by
this process, not the workers, so that a remote cluster needs no shared folder); a sweep started
again with the same journal runs only the tasks without an entry (and refuses a journal whose
entries were computed with other settings). A task's result depends only on
its argument (every random process is seeded from it), so where it runs does not change it.

Retries. A worker that dies (a crash, the machine's out-of-memory killer) takes its running tasks
with it; the scheduler gives them to another worker, up to ``distributed``'s
``scheduler.allowed-failures`` times (3 by default) before it gives up on a task (KilledWorker, then
a failed task). How often each task was on a worker that died is the scheduler's count
(``TaskState.suspicious``), asked for when the sweep ends: the tasks it retried. A task that raises
an exception is not retried (the same argument raises again) and counts as failed; its message is
kept, and a restarted sweep tries it again.
"""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gridnav.formats.atomic import atomic_write


@dataclass(frozen=True)
class SweepTask:
    """One unit of work: ``function(argument)`` -> JSON data. ``key`` names it (letters, digits,
    '.', '_', '-', as it names its journal file); ``fingerprint`` says what it computes (its
    settings), so that a journal entry of the same key but other settings is never taken for it;
    ``cost`` orders the work on a cluster, never the results."""

    key: str
    function: Callable[[Any], Any]
    argument: Any
    fingerprint: str = ""
    cost: float = 0.0  # a guess of its relative time: on a cluster the costliest start first


@dataclass(frozen=True)
class Progress:
    """Where a sweep stands: tasks done (this run or before it), failed, running, of total."""

    done: int
    failed: int
    running: int
    total: int


@dataclass
class SweepOutcome:
    """results: key -> the task's result, for every task done (this run or a run before, from the
    journal). resumed: the keys found done in the journal. retried: key -> how often the task was
    on a worker that died (and was run again). failed: key -> the error of a task that failed.
    where: "in this process", "on a local cluster of N workers" or "on the cluster at ADDRESS"."""

    results: dict[str, Any] = field(default_factory=dict)
    resumed: list[str] = field(default_factory=list)
    retried: dict[str, int] = field(default_factory=dict)
    failed: dict[str, str] = field(default_factory=dict)
    where: str = "in this process"
    workers: int = 1
    elapsed_s: float = 0.0


def run_sweep(tasks: Sequence[SweepTask], journal: Path, *, serial: bool = False, scheduler: str | None = None,
              workers: int | None = None, progress: Callable[[Progress], None] | None = None) -> SweepOutcome:
    """Run ``tasks`` not yet in ``journal``: in this process (``serial``), on the cluster whose
    scheduler is at ``scheduler``, or else on a local cluster of ``workers`` processes (default:
    the core count), one thread each. ``progress`` is called at the start and after every task.

    Raises ValueError for duplicate or unusable keys, a bad worker count, or conflicting choices;
    OSError when the scheduler cannot be reached.
    """
    if serial and (scheduler is not None or workers is not None):
        raise ValueError("serial: a serial sweep takes no scheduler and no worker count")
    if scheduler is not None and workers is not None:
        raise ValueError("workers: the cluster at the scheduler has its own workers")
    if workers is not None and workers < 1:
        raise ValueError(f"workers: must be at least 1, got {workers}")
    entries = check_journal(tasks, journal)
    outcome = SweepOutcome()
    outcome.results = {k: e["result"] for k, e in entries.items() if e is not None}
    outcome.resumed = [t.key for t in tasks if t.key in outcome.results]
    todo = [t for t in tasks if t.key not in outcome.results]
    started = time.perf_counter()
    if serial:
        _run_here(todo, journal, outcome, len(tasks), progress)
    else:
        _run_on_cluster(todo, journal, outcome, len(tasks), progress, scheduler, workers)
    outcome.elapsed_s = time.perf_counter() - started
    return outcome


def check_journal(tasks: Sequence[SweepTask], journal: Path) -> dict[str, dict[str, Any] | None]:
    """Each task's journal entry (None: not done yet). Raises ValueError for duplicate or unusable
    keys, and for a journal holding a task of the same key but another fingerprint (other settings)."""
    _check_keys([t.key for t in tasks])
    entries = {t.key: _read_entry(journal, t.key) for t in tasks}
    other = [t.key for t in tasks if entries[t.key] is not None and entries[t.key]["fingerprint"] != t.fingerprint]
    if other:
        raise ValueError(f"journal: {journal} holds {len(other)} tasks of other settings (e.g. {other[0]}); "
                         f"use a new folder, or remove it to start again")
    return entries


def _check_keys(keys: list[str]) -> None:
    seen = set()
    for key in keys:
        if not key or not all(c.isalnum() or c in "._-" for c in key) or key.startswith("."):
            raise ValueError(f"task key: {key!r} is not a file name of letters, digits, '.', '_' and '-'")
        if key in seen:
            raise ValueError(f"task key: {key!r} is given twice")
        seen.add(key)


def _entry_path(journal: Path, key: str) -> Path:
    return journal / f"{key}.json"


def _read_entry(journal: Path, key: str) -> dict[str, Any] | None:
    """{"key", "fingerprint", "result"} of a task done, or None."""
    try:
        return json.loads(_entry_path(journal, key).read_text())
    except FileNotFoundError:
        return None


def _write_entry(journal: Path, task: SweepTask, result: Any) -> None:
    with atomic_write(_entry_path(journal, task.key), "w") as f:
        json.dump({"key": task.key, "fingerprint": task.fingerprint, "result": result}, f, allow_nan=False)


def _report(progress, outcome: SweepOutcome, running: int, total: int) -> None:
    if progress is not None:
        progress(Progress(len(outcome.results), len(outcome.failed), running, total))


def _run_here(todo: Sequence[SweepTask], journal: Path, outcome: SweepOutcome, total: int, progress) -> None:
    _report(progress, outcome, min(1, len(todo)), total)
    for i, task in enumerate(todo):
        try:
            result = task.function(task.argument)
        except Exception as exc:  # a failed task is reported, the others still run
            outcome.failed[task.key] = f"{type(exc).__name__}: {exc}"
        else:
            _write_entry(journal, task, result)
            outcome.results[task.key] = result
        _report(progress, outcome, 1 if i + 1 < len(todo) else 0, total)


def _suspicious_counts(dask_scheduler, keys: list[str]) -> dict[str, int]:
    """On the scheduler: how often each task was on a worker that died."""
    counts = {}
    for key in keys:
        ts = dask_scheduler.tasks.get(key)
        if ts is not None and ts.suspicious:
            counts[key] = int(ts.suspicious)
    return counts


def _run_on_cluster(todo: Sequence[SweepTask], journal: Path, outcome: SweepOutcome, total: int, progress,
                    scheduler: str | None, workers: int | None) -> None:
    # Imported here: a serial sweep, and every other command, does without distributed's start-up.
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        workers = workers if workers is not None else (os.cpu_count() or 1)
        # The scheduler's HTTP server on a free port (":0"): its default, 8787, may be another
        # cluster's, and trying it first warns.
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0",
                               silence_logs=logging.ERROR)
        outcome.where = f"on a local cluster of {workers} workers"
    try:
        try:
            client = Client(cluster if cluster is not None else scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise OSError(f"scheduler: cannot reach {scheduler}: {exc}") from None
        with client:
            if cluster is None:
                outcome.where = f"on the cluster at {scheduler}"
            outcome.workers = len(client.scheduler_info(n_workers=-1)["workers"])
            futures, by_key = {}, {t.key: t for t in todo}
            for task in todo:
                # Costlier tasks first (dask's priority), so that no long task is left for the end
                # while the other workers have nothing to do.
                futures[client.submit(task.function, task.argument, key=task.key, pure=False, retries=0,
                                      priority=task.cost)] = task.key
            _report(progress, outcome, min(len(todo), outcome.workers), total)
            left = len(todo)
            for future in as_completed(futures):
                key = futures[future]
                left -= 1
                try:
                    # A result held by a worker that has died since is computed again: result() waits.
                    result = future.result()
                except Exception as exc:  # the task's own exception, or KilledWorker
                    outcome.failed[key] = f"{type(exc).__name__}: {exc}"
                else:
                    _write_entry(journal, by_key[key], result)
                    outcome.results[key] = result
                _report(progress, outcome, min(left, outcome.workers), total)
            outcome.retried = client.run_on_scheduler(_suspicious_counts, keys=list(futures.values()))
    finally:
        if cluster is not None:
            cluster.close()
