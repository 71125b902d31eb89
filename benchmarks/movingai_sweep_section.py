"""The MovingAI sweep on a local dask cluster against the same sweep in one process: every query of
the MovingAI maps in data/movingai (benchmarks/movingai_sweep_run.py), each with RRT, RRT-Connect and
RRT* and the same seeds, serially and on a local cluster of two worker processes, each sweep its own
process with a journal of its own, the two interleaved round by round. The cluster's time includes
its start (the scheduler and the workers' processes), as a user of `gridnav movingai` waits for it.
The results (every task's, without its timings) must be identical.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from bench_commands import run_json_lines
from bench_statistics import median
from report_format import format_number, markdown_table
from section_protocol import Context, Section, TargetCheck

HERE = Path(__file__).resolve().parent
PLANNERS = "rrt,rrt-connect,rrt-star"
SEEDS, QUICK_SEEDS = 10, 1
ROUNDS = 2
WORKERS = 2
TARGET = 1.7


def _sweep(ctx: Context, journal: Path, seeds: int, *where: str) -> dict:
    return run_json_lines([str(ctx.python), str(HERE / "movingai_sweep_run.py"), "--journal", str(journal),
                           "--planners", PLANNERS, "--seeds", str(seeds), *where])[0]


def movingai_sweep(ctx: Context) -> Section:
    seeds = QUICK_SEEDS if ctx.quick else SEEDS
    rounds = 1 if ctx.quick else ROUNDS
    serial, cluster = [], []
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(rounds):
            serial.append(_sweep(ctx, Path(tmp) / f"serial{r}", seeds, "--serial"))
            cluster.append(_sweep(ctx, Path(tmp) / f"cluster{r}", seeds, "--workers", str(WORKERS)))
            ctx.log(f"  movingai sweep: round {r + 1}/{rounds}: serial {serial[-1]['seconds']:.1f} s, "
                    f"{WORKERS} workers {cluster[-1]['seconds']:.1f} s")
    load_after = os.getloadavg()[0]
    identical = len({s["digest"] for s in serial + cluster}) == 1
    speedups = [s["seconds"] / c["seconds"] for s, c in zip(serial, cluster)]
    speedup = median(speedups)
    overhead = median(c["seconds"] - c["planning_seconds"] / WORKERS for c in cluster)
    s0 = serial[0]
    size = (f"{s0['tasks']} tasks: {s0['queries']} queries of {s0['maps']} maps x 3 planners x {seeds} seeds = "
            f"{s0['runs']} runs, and each query's any-angle optimum")
    table = markdown_table(
        ["", "wall time (s)", "speed-up", "results"],
        [["one process (`--serial`)", format_number(median(s["seconds"] for s in serial)), "1", "the reference"],
         [f"local cluster, {WORKERS} workers", format_number(median(c["seconds"] for c in cluster)),
          f"{format_number(speedup)}x", "identical" if identical else "**differ**"]])
    markdown = (
        "## MovingAI sweep on a local cluster\n"
        f"{__doc__.strip()}\n\n{size}; RRT* runs its 50,000 samples (PlannerSettings' default), RRT and "
        f"RRT-Connect stop at their first solution. {rounds} rounds; medians; per round the speed-ups were "
        f"{', '.join(format_number(x) for x in speedups)}. The planners' own time (the runs' final times) adds up to "
        f"{format_number(median(s['planning_seconds'] for s in serial))} s in the serial sweep and "
        f"{format_number(median(c['planning_seconds'] for c in cluster))} s on the cluster: a run is slower when "
        f"both cores are busy, the more so on a machine shared with other work (the load average, 1 min, was "
        f"{load_before:.1f} before and {load_after:.1f} after). The engine's own overhead is the cluster's wall time "
        f"less half its planners' time: {format_number(overhead)} s, the cluster's start included."
        f"\n\n{table}\n")
    data = {"movingai_sweep": {"tasks": s0["tasks"], "runs": s0["runs"], "seeds": seeds, "rounds": rounds,
                               "workers": WORKERS, "serial_seconds": median(s["seconds"] for s in serial),
                               "cluster_seconds": median(c["seconds"] for c in cluster),
                               "cluster_vs_serial": speedup, "speedups": speedups, "identical": identical,
                               "load_average": [load_before, load_after],
                               "serial_planning_seconds": median(s["planning_seconds"] for s in serial),
                               "cluster_planning_seconds": median(c["planning_seconds"] for c in cluster),
                               "cluster_overhead_seconds": overhead}}
    target = TargetCheck(f"movingai_sweep.cluster_vs_serial: the MovingAI sweep on a local cluster of {WORKERS} "
                         f"workers >= {TARGET}x the serial sweep, results identical",
                         f"{format_number(speedup)}x ({'identical' if identical else 'results differ'})",
                         speedup >= TARGET and identical, size)
    return Section(markdown, data, [target])
