"""Scaling, the complexity that docs/analysis.md predicts, measured: the time of ray casting (the
traversal floor) and of updates (per-scan and per-beam insertion) against the number of beams, the
range and the map size, each with the other two fixed. Log-log plots with slopes fitted by least squares.

The world is empty, so that every beam runs its full range and the cells a scan visits are exactly
proportional to beams x range: what is measured is then the cost of the work, not how far beams get
before they hit something."""

from __future__ import annotations

from typing import Any

from bench_commands import run_bench
from bench_statistics import power_law_fit
from figure_files import save_figure
from report_format import markdown_table
from section_protocol import Context, Section

import matplotlib.pyplot as plt  # noqa: E402  (after figure_files, which picks the file backend)
from matplotlib.ticker import FuncFormatter, NullFormatter  # noqa: E402

# Each axis: the values swept and the fixed parameters (gridnav_bench options).
AXES: dict[str, dict[str, Any]] = {
    "beams": {"values": [13, 45, 90, 180, 360, 720, 1440], "fixed": {"range": 100, "map": 1000},
              "label": "beams per scan", "fixed_text": "range 100 cells, 1000 x 1000 map"},
    "range": {"values": [12.5, 25, 50, 100, 200, 400], "fixed": {"beams": 360, "map": 1000},
              "label": "range (cells)", "fixed_text": "360 beams, 1000 x 1000 map"},
    "map": {"values": [250, 500, 1000, 2000, 4000], "fixed": {"beams": 360, "range": 50},
            "label": "map side (cells)", "fixed_text": "360 beams, range 50 cells"},
}
SCANS = 200
REPETITIONS = 5  # at least; each point is a fraction of a second
SERIES = (("floor_seconds", "ray casting (traversal floor)", "0.4"), ("per_scan_seconds", "per-scan insertion", "C0"),
          ("per_beam_seconds", "per-beam insertion", "C1"))


def _repetitions(ctx: Context) -> int:
    return ctx.repetitions if ctx.quick else max(ctx.repetitions, REPETITIONS)


def _slope(x: list[float], y: list[float]) -> float:
    """Least-squares slope of log y against log x."""
    return power_law_fit(x, y)[0]


def _upper_slope(x: list[float], y: list[float]) -> float:
    """The slope over the upper half of the points: where fixed costs per beam or per scan have faded."""
    half = len(x) // 2
    return _slope(x[half:], y[half:])


def scaling(ctx: Context) -> Section:
    ctx.log("scaling")
    measured: dict[str, list[dict[str, Any]]] = {}
    for axis, spec in AXES.items():
        values = spec["values"][:3] if ctx.quick else spec["values"]
        measured[axis] = run_bench(ctx.bench_exe, "scaling", axis=axis, values=values, empty=True,
                                   scans=20 if ctx.quick else SCANS, repetitions=_repetitions(ctx), **spec["fixed"])
        ctx.log(f"  {axis} done")

    figure = ctx.out_dir / "performance_scaling.png"
    fig, axes = plt.subplots(1, len(AXES), figsize=(13, 4))
    slopes: dict[str, dict[str, float]] = {}
    upper: dict[str, dict[str, float]] = {}
    for ax, (axis, points) in zip(axes, measured.items()):
        x = [p["value"] for p in points]
        slopes[axis], upper[axis] = {}, {}
        for key, label, color in SERIES:
            y = [p[key] * 1e3 for p in points]
            slopes[axis][key] = _slope(x, y)
            upper[axis][key] = _upper_slope(x, y)
            ax.loglog(x, y, "o-", color=color,
                      label=f"{label}: slope {slopes[axis][key]:.2f} (upper half {upper[axis][key]:.2f})")
        ax.set_xscale("log")
        ax.set_xticks(x)
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel(AXES[axis]["label"])
        ax.set_ylabel("time for the scans (ms)")
        ax.set_title(AXES[axis]["fixed_text"], fontsize=9)
        ax.grid(which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Scaling of ray casting and updates ({SCANS if not ctx.quick else 20} scans per point, log-log)")
    save_figure(fig, figure, dpi=120)

    parts = [
        "## Scaling\n",
        f"Each point is the median of {_repetitions(ctx)} interleaved repetitions (floor, per-scan, per-beam in "
        f"turn, one process) over {SCANS if not ctx.quick else 20} scans of the mapping workload, one parameter "
        "varied and the others fixed, in an empty world (every beam a miss of the full range, so that a scan "
        "visits cells in proportion to beams x range). The slopes are least-squares fits of log time against "
        "log parameter (`numpy.polyfit`, degree 1) over all points and over the upper half of them, where "
        "the fixed costs per beam (its direction, the walker's set-up) and per scan have faded: 1 is linear, "
        "0 is independent.\n\n"
        "`docs/analysis.md` predicts Theta(B R / res) operations per scan, independent of the map size: slopes "
        "1 (beams), 1 (range) and 0 (map size). Fixed costs per beam (its direction, the walker's set-up) and "
        "per scan flatten the short-range and few-beam ends; where a scan's working set (its marks and the "
        "rows of the map it touches) outgrows the caches, time grows faster than the operation count, which "
        "the column *ns / visited cell* shows.\n",
    ]
    for axis, points in measured.items():
        parts.append(f"\n### Against {AXES[axis]['label']} ({AXES[axis]['fixed_text']})\n\n")
        rows = [[f"{p['value']:g}", f"{p['cells_visited']:,}", f"{p['floor_seconds'] * 1e3:.2f}",
                 f"{p['per_scan_seconds'] * 1e3:.2f}", f"{p['per_beam_seconds'] * 1e3:.2f}",
                 f"{p['per_scan_seconds'] / p['cells_visited'] * 1e9:.2f}"] for p in points]
        rows.append(["**slope**", "", *(f"**{slopes[axis][key]:.2f}**" for key, _, _ in SERIES), ""])
        rows.append(["**slope, upper half**", "", *(f"**{upper[axis][key]:.2f}**" for key, _, _ in SERIES), ""])
        parts.append(markdown_table([AXES[axis]["label"], "cells visited", "ray casting (ms)", "per-scan (ms)",
                                     "per-beam (ms)", "per-scan ns / visited cell"], rows) + "\n")
    parts.append(f"\n![Scaling]({figure.name})\n")
    data = {"scaling": {axis: {**{f"{key.removesuffix('_seconds')}_slope": v for key, v in slopes[axis].items()},
                               **{f"{key.removesuffix('_seconds')}_slope_upper_half": v for key, v in upper[axis].items()}}
                        for axis in slopes}}
    return Section(markdown="".join(parts), data=data)
