"""The figures of the planning benchmarks (benchmarks/planning_bench.py): each function draws one PNG
from figures already computed."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from bench_statistics import power_law_fit
from figure_files import save_figure

import matplotlib.pyplot as plt  # noqa: E402  (after figure_files, which picks the file backend)
import numpy as np  # noqa: E402

DPI = 110


def _log_log_axes(ax: Any, xlabel: str, ylabel: str, title: str = "") -> None:
    """Both axes logarithmic and labelled, with a light grid at the decades and between them."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)


def plot_convergence(curves: dict[str, tuple[list[float], list[float]]], budgets: tuple[float, ...],
                     path: Path) -> Path:
    """Median gap to the optimum (fraction) against time, per planner; gaps still infinite are not drawn."""
    fig, ax = plt.subplots(figsize=(8, 5))
    for label, (times, gaps) in curves.items():
        finite = [(t, 100 * g) for t, g in zip(times, gaps) if math.isfinite(g) and g > 0]
        if finite:
            ax.plot(*zip(*finite), label=label)
    for b in budgets:
        ax.axvline(b, color="grey", linestyle=":", linewidth=1)
    _log_log_axes(ax, "time (s)", "median gap to the optimum (%)",
                  "Canonical problem: every anytime planner at its best setting, median over the seeds")
    ax.legend(fontsize="small")
    return save_figure(fig, path, DPI)


def plot_times_per_problem(problems: list[tuple[str, dict[str, list[float]]]], ylabel: str, path: Path) -> Path:
    """Times per problem and series (the same series on every problem), as box plots on a log scale
    (failures, infinite, left out)."""
    labels = list(problems[0][1])
    fig, ax = plt.subplots(figsize=(max(7.0, 1.4 * len(problems)), 4.5))
    width = 0.8 / len(labels)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, label in enumerate(labels):
        data = [[t for t in times[label] if math.isfinite(t)] or [math.nan] for _, times in problems]
        positions = [i + (k - (len(labels) - 1) / 2) * width for i in range(len(problems))]
        box = ax.boxplot(data, positions=positions, widths=width * 0.9, patch_artist=True, showfliers=False)
        for patch in box["boxes"]:
            patch.set_facecolor(colors[k % len(colors)])
            patch.set_alpha(0.6)
        ax.plot([], [], color=colors[k % len(colors)], linewidth=6, alpha=0.6, label=label)
    ax.set_xticks(range(len(problems)))
    ax.set_xticklabels([name for name, _ in problems], rotation=20, ha="right")
    ax.set_yscale("log")
    ax.set_ylabel(ylabel)
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.legend()
    return save_figure(fig, path, DPI)


def plot_nearest(lines: list[dict[str, Any]], path: Path) -> Path:
    """Per-operation time of each structure against its size (log-log): nearest, radius query, insert."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, structure in enumerate(dict.fromkeys(r["structure"] for r in lines)):
        rows = [r for r in lines if r["structure"] == structure]
        sizes = [r["size"] for r in rows]
        c = colors[k % len(colors)]
        ax.plot(sizes, [1e6 * r["nearest_s"] for r in rows], "o-", color=c, label=f"{structure}: nearest")
        ax.plot(sizes, [1e6 * r["near_s"] for r in rows], "s--", color=c, label=f"{structure}: radius query")
        ax.plot(sizes, [1e6 * r["insert_s"] for r in rows], "^:", color=c, label=f"{structure}: insert")
    _log_log_axes(ax, "points in the structure", "time per operation (us)")
    ax.legend(fontsize="small", ncol=3)
    return save_figure(fig, path, DPI)


def plot_scaling(medians: dict[str, tuple[list[int], list[float]]], path: Path) -> Path:
    """Median plan() time against iterations (log-log) with the fitted power law of each planner."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, (sizes, times) in medians.items():
        slope, intercept = power_law_fit(sizes, times)
        line = ax.plot(sizes, times, "o", label=f"{label}: slope {slope:.2f}")[0]
        ax.plot(sizes, 10**intercept * np.asarray(sizes, dtype=float) ** slope, "-", color=line.get_color(), alpha=0.6)
    _log_log_axes(ax, "iterations", "plan() time (s)", "Canonical problem, running past the first solution")
    ax.legend()
    return save_figure(fig, path, DPI)
