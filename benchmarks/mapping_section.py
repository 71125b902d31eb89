"""Mapping throughput: 1000 scans x 360 beams into a 1000 x 1000 grid at ranges 50 and 200, gridnav
beside OctoMap on the same beams and beside the traversal floor.

Every timed run is its own process (so that its peak RSS is its own), and the runs of all variants
are interleaved, repetition by repetition, so that a slow moment of the machine hits them alike.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bench_commands import run_bench, run_json_lines
from bench_statistics import median
from figure_files import save_figure
from report_format import format_bytes, format_rate, markdown_table
from section_protocol import Context, Section, TargetCheck

import matplotlib.pyplot as plt  # noqa: E402  (after figure_files, which picks the file backend)
from matplotlib.ticker import NullFormatter  # noqa: E402

SCANS = 1000
BEAMS = 360
MAP_CELLS = 1000
RANGES = (50, 200)
# OctoMap runs on the first OCTOMAP_SCANS scans (gridnav, for the ratios, on the same ones). All of
# them: OctoMap's rate per ray changes as its tree grows (allocating nodes costs more than updating
# them), so a prefix would not be the same workload. The quick run uses a prefix.
OCTOMAP_SCANS = {50: SCANS, 200: SCANS}
GRIDNAV_REPETITIONS = 9
# gridnav's rows against its own floor: one process running floor, per-scan and per-beam in turn
# (gridnav_bench scaling with a single value), so that each triple is measured within a fraction of
# a second and a busy moment of a shared machine cannot fall on one row only.
PAIRED_REPETITIONS = 15

LABELS = {
    "per_scan": "gridnav per-scan",
    "per_beam": "gridnav per-beam",
    "python_per_scan": "gridnav per-scan, Python batch (`insert_scans`, one call)",
    "octomap_cloud": "OctoMap `insertPointCloud`",
    "octomap_ray": "OctoMap `insertRay`",
    "floor": "traversal floor (visit the cells only)",
}
# The OctoMap call that does what a row does: per-scan semantics is insertPointCloud's.
OCTOMAP_PEER = {
    "per_scan": "octomap_cloud",
    "python_per_scan": "octomap_cloud",
    "per_beam": "octomap_ray",
    "floor": "octomap_cloud",
}


@dataclass
class Job:
    """One process to run per repetition."""

    key: str  # variant, or variant@subset
    variant: str
    scans: int


@dataclass
class Measured:
    seconds: float  # median over repetitions
    rays: int
    cell_updates: int
    map_bytes: int
    scratch_bytes: int
    peak_rss_bytes: int  # largest over repetitions


def _jobs(range_cells: int, quick: bool) -> list[Job]:
    scans = 50 if quick else SCANS
    octomap_scans = min(scans, 20 if quick else OCTOMAP_SCANS[range_cells])
    jobs = [Job(v, v, scans) for v in ("floor", "per_scan", "per_beam", "python_per_scan")]
    jobs += [Job(v, v, octomap_scans) for v in ("octomap_cloud", "octomap_ray")]
    if octomap_scans < scans:
        jobs += [Job(f"{v}@octomap", v, octomap_scans) for v in ("floor", "per_scan", "per_beam", "python_per_scan")]
    return jobs


def _measure_range(ctx: Context, range_cells: int, scans_dir: Path) -> tuple[dict[str, Measured], dict[str, Any]]:
    jobs = _jobs(range_cells, ctx.quick)
    full_scans = jobs[0].scans
    workload = {"range": range_cells, "beams": BEAMS, "map": MAP_CELLS}
    dumped = run_bench(ctx.bench_exe, "dump-scans", **workload, scans=full_scans, out=scans_dir)[0]
    setup = run_bench(ctx.bench_exe, "mapping", **workload, variant="setup", scans=full_scans)[0]
    runs: dict[str, list[dict[str, Any]]] = {job.key: [] for job in jobs}
    # gridnav's runs take a fraction of a second, OctoMap's many seconds: on a shared machine the
    # medians of gridnav's ratios to one another need more rounds than OctoMap's hundredfold ratios.
    rounds = ctx.repetitions if ctx.quick else max(ctx.repetitions, GRIDNAV_REPETITIONS)
    for rep in range(rounds):
        for job in jobs:
            if job.variant.startswith("octomap") and rep >= ctx.repetitions:
                continue
            if job.variant == "python_per_scan":
                cmd = [str(ctx.python), str(Path(__file__).with_name("python_batch.py")), "--scans-dir", str(scans_dir),
                       "--scans", str(full_scans), "--use-scans", str(job.scans), "--beams", str(BEAMS),
                       "--range", str(range_cells), "--map", str(MAP_CELLS), "--mode", "per_scan"]
                result = run_json_lines(cmd)[0]
            else:
                # OctoMap's own update count is recomputed (untimed) in the first repetition only.
                count = rep == 0 and job.variant.startswith("octomap")
                result = run_bench(ctx.bench_exe, "mapping", **workload, variant=job.variant, scans=job.scans,
                                   count=count)[0]
            runs[job.key].append(result)
        ctx.log(f"  range {range_cells}: round {rep + 1}/{rounds} done")
    measured = {}
    for key, results in runs.items():
        counted = [r["cell_updates"] for r in results if r.get("cell_updates", -1) >= 0]
        measured[key] = Measured(
            seconds=median([r["seconds"] for r in results]),
            rays=results[0]["rays"],
            cell_updates=counted[0] if counted else -1,
            map_bytes=results[-1].get("map_bytes", 0),
            scratch_bytes=results[-1].get("scratch_bytes", 0),
            peak_rss_bytes=max(r["peak_rss_bytes"] for r in results),
        )
    paired = run_bench(ctx.bench_exe, "scaling", axis="range", values=range_cells, scans=full_scans, beams=BEAMS,
                       map=MAP_CELLS, repetitions=1 if ctx.quick else PAIRED_REPETITIONS)[0]
    # The Python batch call runs right after the C++ per-scan run in every round; the median of the
    # rounds' ratios cancels the load that a shared machine puts on both, where a ratio of two medians
    # taken over different moments would not.
    python_vs_cpp = median([c["seconds"] / p["seconds"] for c, p in zip(runs["per_scan"], runs["python_per_scan"])])
    context = {
        "python_vs_cpp": python_vs_cpp,
        "paired": {key: paired[f"{key}_seconds"] for key in ("floor", "per_scan", "per_beam")},
        "scans": full_scans,
        "octomap_scans": next(j.scans for j in jobs if j.variant == "octomap_cloud"),
        "hit_fraction": dumped["hits"] / (full_scans * BEAMS),
        "setup_rss_bytes": setup["peak_rss_bytes"],
    }
    return measured, context


def _peer_ratio(m: dict[str, Measured], row: str) -> float:
    """How many times faster the row is than its OctoMap peer, on the same rays."""
    peer = m[OCTOMAP_PEER[row]]
    mine = m.get(f"{row}@octomap", m[row])
    assert peer.rays == mine.rays, "peer ratios compare the same rays"
    return peer.seconds / mine.seconds


def _floor_ratio(m: dict[str, Measured], context: dict[str, Any], key: str) -> float:
    """The floor's time over the row's, on the same rays: paired in one process for gridnav's C++ rows."""
    if key in context["paired"]:
        return context["paired"]["floor"] / context["paired"][key]
    r = m[key]
    floor = m["floor"] if m["floor"].rays == r.rays else m["floor@octomap"]
    return floor.seconds / r.seconds


def _table(m: dict[str, Measured], context: dict[str, Any]) -> str:
    rows = []
    for key in ("per_scan", "per_beam", "python_per_scan", "octomap_cloud", "octomap_ray", "floor"):
        r = m[key]
        vs_octomap = f"{_peer_ratio(m, key):.1f}x" if key in OCTOMAP_PEER else "(the peer)"
        vs_floor = f"{_floor_ratio(m, context, key):.3f}"
        updates = format_rate(r.cell_updates / r.seconds) if r.cell_updates >= 0 else "n/a"
        if key.startswith("octomap"):
            memory = f"{format_bytes(r.map_bytes)} (tree)"
        elif key == "floor":
            memory = "none"
        elif key == "python_per_scan":
            memory = f"{format_bytes(r.map_bytes)} (grid)"
        else:
            memory = f"{format_bytes(r.map_bytes)} (grid) + {format_bytes(r.scratch_bytes)} (scratch)"
        rows.append([LABELS[key], format_rate(r.rays / r.seconds), updates, vs_octomap, vs_floor, memory,
                     format_bytes(r.peak_rss_bytes)])
    header = ["", "rays/s", "cell updates/s", "x OctoMap", "floor / time", "map structure", "peak RSS"]
    return markdown_table(header, rows)


def _plot(results: dict[int, dict[str, Measured]], path: Path) -> None:
    keys = ["floor", "per_scan", "per_beam", "python_per_scan", "octomap_cloud", "octomap_ray"]
    fig, axes = plt.subplots(1, len(results), figsize=(11, 3.6), sharey=True)
    for ax, (range_cells, m) in zip(axes, results.items()):
        rates = [m[k].rays / m[k].seconds for k in keys]
        colors = ["0.6", "C0", "C0", "C2", "C3", "C3"]
        # Bars on a log axis need a common base to be read as lengths: 10^4 rays/s, below every row.
        ax.barh(range(len(keys)), [r - 1e4 for r in rates], left=1e4, color=colors)
        for i, rate in enumerate(rates):
            ax.text(rate * 1.1, i, format_rate(rate), va="center", fontsize=8)
        ax.set_xscale("log")
        ax.set_xlim(1e4, max(rates) * 6)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_title(f"range {range_cells} cells")
        ax.set_xlabel("rays per second (log)")
        ax.grid(axis="x", which="major", alpha=0.3)
    axes[0].set_yticks(range(len(keys)))
    axes[0].set_yticklabels(["floor", "per-scan", "per-beam", "Python batch", "insertPointCloud", "insertRay"])
    axes[0].invert_yaxis()
    fig.suptitle("Mapping throughput: 360-beam scans into a 1000 x 1000 grid")
    save_figure(fig, path, dpi=120)


def mapping_throughput(ctx: Context) -> Section:
    ctx.log("mapping throughput")
    results: dict[int, dict[str, Measured]] = {}
    contexts: dict[int, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for range_cells in RANGES:
            scans_dir = Path(tmp) / f"range_{range_cells}"
            scans_dir.mkdir()
            results[range_cells], contexts[range_cells] = _measure_range(ctx, range_cells, scans_dir)
    figure = ctx.out_dir / "performance_mapping.png"
    _plot(results, figure)

    data: dict[str, Any] = {"mapping": {}, "memory": {}}
    parts = [
        "## Mapping throughput\n",
        f"{SCANS if not ctx.quick else contexts[RANGES[0]]['scans']} scans of {BEAMS} beams (1 degree apart) "
        f"into a {MAP_CELLS} x {MAP_CELLS} grid of cells of size 1, from random poses in the free space of a "
        "world with obstacles (about an eighth of it occupied: random rectangles and a central square); "
        "poses keep the range from the border, so that both libraries walk exactly the same rays. The ranges "
        "are simulated exactly (`BeamFan`); gridnav inserts them as angles and ranges, OctoMap as point clouds "
        "in one z-plane of an `OcTree` of resolution 1 (a hit's point in the middle of the hit cell, a miss's "
        "beyond max range). Only the insertion is timed. Each run is its own process (so that its peak RSS is "
        f"its own); the runs of all rows are interleaved, round by round: gridnav's "
        f"{ctx.repetitions if ctx.quick else max(ctx.repetitions, GRIDNAV_REPETITIONS)} rounds, OctoMap's "
        f"{ctx.repetitions} (its runs take seconds, and its ratios are large); times are medians.\n",
        "- *x OctoMap*: how many times faster per ray than the OctoMap call with the same semantics "
        "(per-scan and the Python batch: `insertPointCloud`; per-beam: `insertRay`; the floor: "
        "`insertPointCloud`), measured on the same rays.\n"
        "- *floor / time*: the traversal floor's time divided by the row's, on the same rays (1 = as fast "
        "as only visiting the cells). For gridnav's C++ rows it comes from one process that runs the floor, "
        f"per-scan and per-beam in turn, {1 if ctx.quick else PAIRED_REPETITIONS} times (medians), the "
        "tightest pairing; for the other rows from the interleaved processes.\n"
        "- `python_vs_cpp` (performance.json): the median over the rounds of the C++ per-scan call's time "
        "over the Python batch call's, the two run back to back in each round.\n"
        "- *cell updates/s*: cells updated (for per-scan each distinct cell of a scan once; for the floor, "
        "cells visited); OctoMap's counts come from its own `computeUpdate` / `computeRayKeys`.\n"
        "- *map structure*: `LogOddsGrid::memory_bytes` and the per-scan `ScanScratch::memory_bytes`; "
        "OctoMap's `memoryUsage()` after the run. *Peak RSS* is the whole process's (inputs included).\n",
    ]
    for range_cells in RANGES:
        m, c = results[range_cells], contexts[range_cells]
        subset = c["octomap_scans"] < c["scans"]
        parts.append(f"\n### Range {range_cells} cells\n")
        parts.append(
            f"{c['hit_fraction'] * 100:.1f} % of the beams hit an obstacle; the others are max-range misses. "
            f"A process holding only the inputs peaks at {format_bytes(c['setup_rss_bytes'])} RSS.\n"
        )
        if subset:
            parts.append(
                f"OctoMap ran on the first {c['octomap_scans']} of the {c['scans']} scans; its *x OctoMap* "
                "ratios compare it with gridnav run on those same scans "
                f"(gridnav per-scan on them: {format_rate(m['per_scan@octomap'].rays / m['per_scan@octomap'].seconds)} "
                "rays/s).\n"
            )
        parts.append("\n" + _table(m, c) + "\n")
        data["mapping"][f"range_{range_cells}"] = {
            "per_scan_vs_octomap": _peer_ratio(m, "per_scan"),
            "per_beam_vs_octomap_insert_ray": _peer_ratio(m, "per_beam"),
            "floor_vs_per_scan": _floor_ratio(m, c, "per_scan"),
            "floor_vs_per_beam": _floor_ratio(m, c, "per_beam"),
            "python_vs_cpp": c["python_vs_cpp"],
            "per_scan_rays_per_s": m["per_scan"].rays / m["per_scan"].seconds,
            "octomap_scans": c["octomap_scans"],
        }
    parts.append(f"\n![Mapping throughput]({figure.name})\n")

    m50 = results[50]
    data["memory"] = {
        "canonical_grid_bytes": run_bench(ctx.bench_exe, "machine")[0]["canonical_grid_bytes"],
        "per_scan_scratch_bytes_range_50": m50["per_scan"].scratch_bytes,
        "per_scan_scratch_bytes_range_200": results[200]["per_scan"].scratch_bytes,
        "octomap_tree_bytes_range_50": m50["octomap_cloud"].map_bytes,
    }
    r50, r200 = data["mapping"]["range_50"], data["mapping"]["range_200"]
    grid_bytes = data["memory"]["canonical_grid_bytes"]
    targets = [
        TargetCheck("per-scan >= 20x OctoMap insertPointCloud, range 50", f"{r50['per_scan_vs_octomap']:.1f}x",
                    r50["per_scan_vs_octomap"] >= 20),
        TargetCheck("per-scan >= 50x OctoMap insertPointCloud, range 200", f"{r200['per_scan_vs_octomap']:.1f}x",
                    r200["per_scan_vs_octomap"] >= 50),
        TargetCheck("per-scan within 1.5x of the floor (floor / per-scan >= 0.667), range 50",
                    f"{r50['floor_vs_per_scan']:.3f} ({1 / r50['floor_vs_per_scan']:.2f}x the floor)",
                    r50["floor_vs_per_scan"] >= 1 / 1.5, f"range 200: {r200['floor_vs_per_scan']:.3f}"),
        TargetCheck("per-beam within 1.2x of the floor (floor / per-beam >= 0.833), range 50",
                    f"{r50['floor_vs_per_beam']:.3f} ({1 / r50['floor_vs_per_beam']:.2f}x the floor)",
                    r50["floor_vs_per_beam"] >= 1 / 1.2, f"range 200: {r200['floor_vs_per_beam']:.3f}"),
        TargetCheck("Python batch within 1.2x of the C++ call (C++ / Python >= 0.833), range 50",
                    f"{r50['python_vs_cpp']:.3f}", r50["python_vs_cpp"] >= 1 / 1.2),
        TargetCheck("canonical 1000 x 1000 grid <= 4 MB", f"{grid_bytes:,} bytes", grid_bytes <= 4_000_000,
                    f"plus per-scan scratch {format_bytes(data['memory']['per_scan_scratch_bytes_range_50'])} at range 50"),
    ]
    return Section(markdown="".join(parts), data=data, targets=targets)
