"""Task 4, complexity: the cost of ray casting and of the updates counted on the canonical run against
the formula, then timed while the beams per scan and the range grow (an empty world, so that every
beam runs its full length), with slopes fitted on log-log axes."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from gridnav import _core
from gridnav.report.context import ReportContext
from gridnav.report.tables import Table
from gridnav.report.timing import best_time
from gridnav.sources.sensor import sensor_model

TITLE = "Task 4: complexity"
TEMPLATE = "task4_complexity.md.j2"
STEPS = 4
MODES = ("per-beam", "per-scan")
SWEEP_SIDE = 2000          # cells per side of the empty grid the sweeps run on
BEAM_SWEEP_RANGE = 50.0    # the canonical range, for the beams sweep
BEAM_SWEEP = (16, 1024)    # beams per scan, first and last
RANGE_SWEEP_BEAMS = 360    # beams per scan for the range sweep
RANGE_SWEEP = (12.5, 400.0)
SEED = 4


def build(ctx: ReportContext) -> dict:
    data = canonical_counts(ctx)
    ctx.step("canonical counts")
    beams = sweep(ctx, "beams")
    ctx.step("beams sweep")
    ranges = sweep(ctx, "range")
    ctx.step("range sweep")
    data.update(beams=beams, ranges=ranges, figure=scaling_figure(ctx, beams, ranges))
    data["quoted"] = {
        key: ctx.benchmark.value("scaling", sweep_name, f"{mode}_slope_upper_half")
        for key, sweep_name, mode in (("beams_per_scan", "beams", "per_scan"), ("beams_per_beam", "beams", "per_beam"),
                                      ("range_per_scan", "range", "per_scan"), ("range_per_beam", "range", "per_beam"),
                                      ("range_floor", "range", "floor"), ("beams_floor", "beams", "floor"))}
    data["quoted_from"] = ctx.benchmark.provenance("scaling")
    data["quoted_available"] = all(v is not None for v in data["quoted"].values())
    ctx.step("figure")
    return data


def predicted_cells(angles_deg: np.ndarray, lengths: np.ndarray, resolution: float) -> np.ndarray:
    """1 + (|cos a| + |sin a|) L / res per beam: the cells a segment of length L crosses, on average
    over its position in the cell."""
    rad = np.radians(angles_deg)
    return 1.0 + (np.abs(np.cos(rad)) + np.abs(np.sin(rad))) * lengths / resolution


def canonical_counts(ctx: ReportContext) -> dict:
    """The canonical run's ten scans inserted again per-beam (every visit an update) and per-scan
    (every cell once a scan), against the formula summed over its beams."""
    run = ctx.canonical_run
    origins = run.step_poses()[:, :2]
    lengths = np.minimum(run.ranges, run.max_range)
    predicted = float(predicted_cells(run.angles, lengths, run.geometry.resolution).sum())
    model = sensor_model(ctx.scenario.sensor_model)
    counts = {}
    for mode in MODES:
        grid = _core.LogOddsGrid(run.geometry)
        stats = _core.insert_scans(grid, model, origins, run.angles, run.ranges, run.max_range, mode)
        counts[mode] = stats.free_updates + stats.occupied_updates
    scans, beams = run.angles.shape
    bound = scans * beams * (1 + np.sqrt(2) * run.max_range / run.geometry.resolution)
    mean = scans * beams * (1 + 4 / np.pi * run.max_range / run.geometry.resolution)
    table = Table(["count over the ten scans", "cell updates (count)", "per scan (count)"])
    table.add("formula, every beam at full range: S B (1 + 4/pi R / res)", mean, mean / scans)
    table.add("formula, worst direction: S B (1 + sqrt(2) R / res)", bound, bound / scans)
    table.add("formula, the beams' own directions and lengths", predicted, predicted / scans)
    table.add("per-beam insertion (every visit an update)", counts["per-beam"], counts["per-beam"] / scans)
    table.add("per-scan insertion (each cell once a scan)", counts["per-scan"], counts["per-scan"] / scans)
    return {"canonical_table": table.markdown(), "scans": scans, "beams_per_scan": beams,
            "max_range": run.max_range, "per_beam_updates": counts["per-beam"], "per_scan_updates": counts["per-scan"],
            "predicted_updates": predicted, "dedup_saving": 1 - counts["per-scan"] / counts["per-beam"],
            "formula_error": counts["per-beam"] / predicted - 1}


def _fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """(slope, intercept) of log y against log x, least squares (numpy polyfit)."""
    slope, intercept = np.polyfit(np.log(x), np.log(y), 1)
    return float(slope), float(intercept)


def sweep(ctx: ReportContext, what: str) -> dict:
    """Time per scan while the beams per scan (``what`` = "beams") or the range ("range") grows."""
    b = ctx.budgets
    geometry = _core.GridGeometry(SWEEP_SIDE, SWEEP_SIDE, 1.0, (0.0, 0.0))
    rng = np.random.default_rng(SEED)
    if what == "beams":
        values = np.unique(np.geomspace(*BEAM_SWEEP, b.scaling_points).round().astype(int)).astype(float)
    else:
        values = np.geomspace(*RANGE_SWEEP, b.scaling_points)
    rows = {mode: [] for mode in MODES}
    cells, scratch = [], []
    for value in values:  # one batched call per point and mode
        beams = int(value) if what == "beams" else RANGE_SWEEP_BEAMS
        reach = BEAM_SWEEP_RANGE if what == "beams" else float(value)
        scans = max(4, b.scaling_beams * 4 // beams)
        origins = rng.uniform(reach + 2, SWEEP_SIDE - reach - 2, size=(scans, 2))
        angles = rng.uniform(0.0, 360.0, size=(scans, beams))
        ranges = np.full((scans, beams), np.inf)
        for mode in MODES:
            inserter = _core.ScanInserter(_core.SensorModel(0.9, -0.7), mode)
            grid = _core.LogOddsGrid(geometry)
            stats = inserter.insert_scans(grid, origins, angles, ranges, reach)
            seconds = best_time(lambda: inserter.insert_scans(grid, origins, angles, ranges, reach), b.timing_repeats)
            rows[mode].append(seconds / scans)
            if mode == "per-beam":
                cells.append(stats.free_updates / scans)
            else:
                scratch.append(inserter.scratch_bytes)
    times = {mode: np.array(t) for mode, t in rows.items()}
    cells = np.array(cells)
    half = len(values) // 2
    fits = {mode: _fit(values, t) for mode, t in times.items()}
    upper = {mode: _fit(values[half:], t[half:])[0] for mode, t in times.items()}
    unit = "beams per scan (count)" if what == "beams" else "range (cells)"
    table = Table(["sweep point", unit, "cells visited per scan (count)", "per-beam time per scan (µs)",
                   "per-scan time per scan (µs)", "per-scan scratch (KB)"])
    for i, value in enumerate(values):
        table.add(f"{i + 1}", value, cells[i], times["per-beam"][i] * 1e6, times["per-scan"][i] * 1e6,
                  scratch[i] / 1024)
    slopes = Table(["fitted slope of log time against log " + ("beams" if what == "beams" else "range"),
                    "whole sweep (-)", "upper half (-)"])
    slopes.add("cells visited (the operation count)", _fit(values, cells)[0], _fit(values[half:], cells[half:])[0])
    for mode in MODES:
        slopes.add(f"{mode} insertion time", fits[mode][0], upper[mode])
    return {"values": values, "times": times, "cells": cells, "fits": fits, "upper": upper, "table": table.markdown(),
            "slopes": slopes.markdown(), "cells_slope": _fit(values, cells)[0], "scratch_kb": np.array(scratch) / 1024,
            "beams": RANGE_SWEEP_BEAMS, "range": BEAM_SWEEP_RANGE, "first": values[0], "last": values[-1]}


def scaling_figure(ctx: ReportContext, beams: dict, ranges: dict) -> str:
    fig = Figure(figsize=(12, 4.6), dpi=120, layout="constrained")
    for ax, result, xlabel in zip(fig.subplots(1, 2), (beams, ranges),
                                  (f"beams per scan (range {BEAM_SWEEP_RANGE:g} cells)",
                                   f"range (cells; {RANGE_SWEEP_BEAMS} beams per scan)")):
        x = result["values"]
        for mode, colour in zip(MODES, ("tab:blue", "tab:orange")):
            slope, intercept = result["fits"][mode]
            ax.loglog(x, result["times"][mode] * 1e6, "o", color=colour)
            ax.loglog(x, np.exp(intercept) * x ** slope * 1e6, "-", color=colour,
                      label=f"{mode}: slope {slope:.2f}")
        reference = result["times"]["per-beam"][-1] * 1e6 * x / x[-1]
        ax.loglog(x, reference, ":", color="k", label="slope 1 (linear)")
        ax.xaxis.set_minor_formatter(NullFormatter())  # the sweep's own values label the axis
        ax.set_xticks(x, [f"{v:.4g}" for v in x])
        ax.set_xlabel(xlabel)
        ax.set_ylabel("time per scan (µs)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Measured scaling on an empty {SWEEP_SIDE} x {SWEEP_SIDE} grid (every beam a miss at full range), "
                 f"best of {ctx.budgets.timing_repeats}; lines: least-squares fits on log-log axes")
    return ctx.save(fig, "task4_scaling.png")
