"""Task 1, the data structure: the dense float32 log-odds grid against what a student would weigh (a
Python dict of cells, the same grid in numpy, int16 log-odds updated through lookup tables, a coarser
grid) on the canonical run and on a real log, memory and update and query time measured in the same
run; OctoMap's tree quoted from the benchmark.

Every structure applies the same updates: the list of (cell, log-odds change) of each scan, which the
core's per-scan insertion computes (each cell once a scan). The dict and the lookup tables are
emulated in Python and numpy, which the table says: they measure the structure as a Python user would
have it, not a C++ implementation of it."""

from __future__ import annotations

import itertools
import operator
import tracemalloc
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure

from gridnav import _core
from gridnav.config import CarmenMappingConfig
from gridnav.report.context import ReportContext
from gridnav.report.tables import Table
from gridnav.report.timing import best_time
from gridnav.sources.carmen_scans import carmen_scans, log_grid_geometry, survey_carmen_log
from gridnav.sources.sensor import sensor_model
from gridnav.viz.probability_map import probability_map_figure

TITLE = "Task 1: the data structure"
TEMPLATE = "task1_data_structure.md.j2"
STEPS = 4
LUT_SCALE = 1024          # int16 log-odds in steps of 1/1024
SEED = 11


@dataclass
class Workload:
    """What every structure is given: the grid, each scan's updates as flat cell indices and
    log-odds changes, the clamping, and the scans themselves for the core."""

    name: str
    geometry: _core.GridGeometry
    keys: list[np.ndarray]
    deltas: list[np.ndarray]
    clamp: tuple[float, float]
    model: _core.SensorModel
    origins: np.ndarray
    angles: np.ndarray
    ranges: np.ndarray
    max_range: float
    coarse: _core.GridGeometry

    @property
    def updates(self) -> int:
        return int(sum(len(k) for k in self.keys))


def build(ctx: ReportContext) -> dict:
    canonical = canonical_workload(ctx)
    ctx.step("canonical updates")
    log, real_map = carmen_workload(ctx)
    ctx.step("the Intel log's updates")
    tables = {w.name: compare(ctx, w) for w in (canonical, log)}
    metrics = {w.name: tables[w.name][1] for w in (canonical, log)}
    ctx.step("structures timed")
    figure = structures_figure(ctx, metrics, canonical.name, log.name)
    b = ctx.benchmark
    data = {
        "canonical": tables[canonical.name][0], "log": tables[log.name][0],
        "m_canonical": metrics[canonical.name], "m_log": metrics[log.name],
        "canonical_updates": canonical.updates, "log_updates": log.updates, "log_scans": len(log.keys),
        "log_cells": log.geometry.width * log.geometry.height, "log_resolution": log.geometry.resolution,
        "log_side": (log.geometry.width, log.geometry.height), "quoted_from": b.provenance("real-log"),
        "quoted_memory_from": b.provenance(None),
        "octomap_bench_bytes": b.value("memory", "octomap_tree_bytes_range_50"),
        "octomap_log_bytes": b.value("real_log", "intel", "octomap", "octomap_cloud", "map_bytes"),
        "octomap_log_seconds": b.value("real_log", "intel", "octomap", "octomap_cloud", "seconds"),
        "gridnav_log_seconds": b.value("real_log", "intel", "octomap", "per_scan", "seconds"),
        "octomap_ratio": b.value("real_log", "intel", "octomap", "per_scan_vs_octomap_cloud"),
        "octomap_ratio_50": b.value("mapping", "range_50", "per_scan_vs_octomap"),
        "real_map": real_map, "figure": figure,
    }
    ctx.step("figure")
    return data


def structures_figure(ctx: ReportContext, metrics: dict, *names: str) -> str:
    """Memory and time per cell update of each structure, both workloads side by side (log scales)."""
    fig = Figure(figsize=(12, 4.4), dpi=120, layout="constrained")
    labels = [bar[0] for bar in metrics[names[0]]["bars"]]
    y = np.arange(len(labels))
    for ax, column, xlabel in zip(fig.subplots(1, 2), (1, 2), ("memory (MB, log scale)",
                                                               "time per cell update (ns, log scale)")):
        for k, (name, colour) in enumerate(zip(names, ("tab:blue", "tab:orange"))):
            values = [bar[column] for bar in metrics[name]["bars"]]
            ax.barh(y + (k - 0.5) * 0.38, values, height=0.38, color=colour, label=name)
        ax.set_yticks(y, labels)
        ax.invert_yaxis()
        ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(True, axis="x", which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.suptitle("The structures on the same updates (measured now; the core's time includes casting the rays, the "
                 "others only apply the updates)")
    return ctx.save(fig, "task1_structures.png")


def _updates_of(before: np.ndarray, after: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    flat = np.flatnonzero(after != before)
    return flat, (after.ravel()[flat] - before.ravel()[flat]).astype(np.float64)


def canonical_workload(ctx: ReportContext) -> Workload:
    """The canonical run's ten scans: each scan's updates are the change between its snapshots."""
    run = ctx.canonical_run
    m = ctx.scenario.sensor_model
    previous = np.full(run.geometry.shape, run.grid.prior_log_odds, dtype=np.float32)
    keys, deltas = [], []
    for snapshot in run.log_odds:  # one scan each
        k, d = _updates_of(previous, snapshot)
        keys.append(k)
        deltas.append(d)
        previous = snapshot
    g = run.geometry
    coarse = _core.GridGeometry(g.width // 2, g.height // 2, 2 * g.resolution, g.origin)
    return Workload("canonical", g, keys, deltas, (m.clamp_min, m.clamp_max), sensor_model(m),
                    run.step_poses()[:, :2].copy(), run.angles, run.ranges, run.max_range, coarse)


def carmen_workload(ctx: ReportContext) -> tuple[Workload, str]:
    """The Intel log at 5 cm (its first ``carmen_scans`` scans in a quick run): each scan's updates
    from the core inserting that scan alone into a window of the log's grid around the laser, which
    holds every cell the scan can reach; and the picture of the whole map."""
    config = CarmenMappingConfig()
    survey = survey_carmen_log(ctx.carmen_log)
    geometry = log_grid_geometry(survey, config.resolution, config.max_range, config.margin)
    limit = ctx.budgets.carmen_scans or survey.scans
    batches = list(_scans(ctx, config))
    origins = np.concatenate([b.origins for b in batches])[:limit]
    angles = np.concatenate([b.angles_deg for b in batches])[:limit]
    ranges = np.concatenate([b.ranges for b in batches])[:limit]
    poses = np.concatenate([b.poses for b in batches])[:limit]
    model = sensor_model(config.sensor_model)
    inserter = _core.ScanInserter(model, config.mode)
    half = int(np.ceil(config.max_range / config.resolution)) + 2
    res = geometry.resolution
    ox, oy = geometry.origin
    keys, deltas = [], []
    for origin, a, r in zip(origins, angles, ranges):  # one scan each: its update list
        cx, cy = geometry.world_to_cell(*origin)
        ix0, iy0 = cx - half, cy - half
        window = _core.GridGeometry(2 * half + 1, 2 * half + 1, res, (ox + ix0 * res, oy + iy0 * res))
        grid = _core.LogOddsGrid(window)
        inserter.insert_scan(grid, origin, a, r, config.max_range)
        ly, lx = np.nonzero(grid.log_odds)
        gx, gy = lx + ix0, ly + iy0
        inside = (gx >= 0) & (gx < geometry.width) & (gy >= 0) & (gy < geometry.height)
        keys.append(gy[inside] * geometry.width + gx[inside])
        deltas.append(grid.log_odds[ly[inside], lx[inside]].astype(np.float64))
    coarse = log_grid_geometry(survey, 2 * config.resolution, config.max_range, config.margin)
    m = config.sensor_model
    workload = Workload("Intel log", geometry, keys, deltas, (m.clamp_min, m.clamp_max), model, origins, angles,
                        ranges, config.max_range, coarse)
    full = _core.LogOddsGrid(geometry, m.prior_log_odds, m.clamp_min, m.clamp_max)
    inserter.insert_scans(full, origins, angles, ranges, config.max_range)
    fig = probability_map_figure(full.log_odds, geometry, f"The Intel Research Lab log, {len(origins)} scans at "
                                 f"{config.resolution * 100:g} cm ({config.mode}, OctoMap's sensor model)", poses)
    name = ctx.save(fig, "intel_map.png")
    ctx.shared["intel_map"] = name
    ctx.shared["intel_facts"] = {"scans": len(origins), "known": int((full.log_odds != 0).sum()),
                                 "occupied": int((full.log_odds > 0).sum()), "resolution": config.resolution,
                                 "max_range": config.max_range, "cells": geometry.width * geometry.height}
    return workload, name


def _scans(ctx: ReportContext, config: CarmenMappingConfig):
    return carmen_scans(ctx.carmen_log, config.max_range, config.no_return, config.batch_size)


def _core_grid(w: Workload, geometry: _core.GridGeometry) -> tuple[float, int, _core.LogOddsGrid]:
    """Seconds to insert every scan through the core (best of a few), scratch bytes, the grid."""
    inserter = _core.ScanInserter(w.model, "per-scan")
    grid = _core.LogOddsGrid(geometry, 0.0, *w.clamp)
    seconds = best_time(lambda: inserter.insert_scans(grid, w.origins, w.angles, w.ranges, w.max_range), 3,
                        setup=grid.reset)
    return seconds, inserter.scratch_bytes, grid


def compare(ctx: ReportContext, w: Workload) -> tuple[str, dict]:
    rng = np.random.default_rng(SEED)
    n = ctx.budgets.query_cells
    cells = w.geometry.width * w.geometry.height
    queries = rng.integers(0, cells, size=n)
    qy, qx = np.divmod(queries, w.geometry.width)
    repeats = ctx.budgets.timing_repeats
    lo, hi = w.clamp
    table = Table(["structure", "memory (MB)", "update, whole run (ms)", "update (ns per cell update)",
                   "query (ns per cell)", "largest log-odds error (-)"])

    seconds, scratch, grid = _core_grid(w, w.geometry)
    reference = grid.log_odds.astype(np.float64).ravel()
    view = grid.log_odds
    query = best_time(lambda: view[qy, qx].sum(), repeats) / n * 1e9
    table.add("dense float32 grid, gridnav's core (C++; the time includes casting the rays)",
              (grid.memory_bytes + scratch) / 1e6, seconds * 1e3, seconds / w.updates * 1e9, query, 0.0)
    metrics = {"core_ns": seconds / w.updates * 1e9, "core_mb": grid.memory_bytes / 1e6,
               "bars": [("float32, core", (grid.memory_bytes + scratch) / 1e6, seconds / w.updates * 1e9)]}

    flat = np.zeros(cells, dtype=np.float32)

    def numpy_float32() -> None:
        for k, d in zip(w.keys, w.deltas):  # one vectorised update per scan
            flat[k] = np.clip(flat[k] + d, lo, hi)
    seconds = best_time(numpy_float32, repeats, setup=lambda: flat.fill(0.0))
    metrics["numpy_ns"] = seconds / w.updates * 1e9
    metrics["bars"].append(("float32, numpy", flat.nbytes / 1e6, seconds / w.updates * 1e9))
    table.add("dense float32 grid, numpy", flat.nbytes / 1e6, seconds * 1e3, seconds / w.updates * 1e9,
              best_time(lambda: flat[queries].sum(), repeats) / n * 1e9, float(np.abs(flat - reference).max()))

    coarse_seconds, coarse_scratch, coarse = _core_grid(w, w.coarse)
    table.add(f"coarser float32 grid ({w.coarse.resolution:g} per cell), core", (coarse.memory_bytes + coarse_scratch)
              / 1e6, coarse_seconds * 1e3, coarse_seconds / w.updates * 1e9, "as the grid", "a cell is 4 cells")
    metrics["bars"].append(("coarser float32, core", (coarse.memory_bytes + coarse_scratch) / 1e6,
                            coarse_seconds / w.updates * 1e9))

    step_occ, step_free = (int(round(v * LUT_SCALE)) for v in (w.model.l_occ, w.model.l_free))
    values = np.arange(-32768, 32768, dtype=np.int32)
    limits = (int(np.ceil(lo * LUT_SCALE)), int(np.floor(hi * LUT_SCALE)))
    hit_table = np.clip(values + step_occ, *limits).astype(np.int16)
    miss_table = np.clip(values + step_free, *limits).astype(np.int16)
    quantised = np.zeros(cells, dtype=np.int16)

    def lookup_tables() -> None:
        for k, d in zip(w.keys, w.deltas):  # one vectorised table lookup per scan and kind
            hits, misses = k[d > 0], k[d < 0]
            quantised[hits] = hit_table[quantised[hits].astype(np.int32) + 32768]
            quantised[misses] = miss_table[quantised[misses].astype(np.int32) + 32768]
    seconds = best_time(lookup_tables, repeats, setup=lambda: quantised.fill(0))
    error = float(np.abs(quantised / LUT_SCALE - reference).max())
    metrics.update(lut_ns=seconds / w.updates * 1e9, lut_error=error)
    metrics["bars"].append(("int16 + tables, numpy", (quantised.nbytes + hit_table.nbytes + miss_table.nbytes) / 1e6,
                            seconds / w.updates * 1e9))
    table.add(f"dense int16 grid + lookup tables (1/{LUT_SCALE} steps), numpy",
              (quantised.nbytes + hit_table.nbytes + miss_table.nbytes) / 1e6, seconds * 1e3,
              seconds / w.updates * 1e9, best_time(lambda: quantised[queries].sum(), repeats) / n * 1e9, error)

    def python_dict(cells_map: dict) -> dict:
        get = cells_map.get
        for keys, changes in zip(w.keys, w.deltas):  # per scan; the cells go through map/zip in C
            # Each scan's arrays become Python lists here, not up front: a whole log's updates as Python
            # objects would take far more memory than the dict itself (the conversion is ~5 % of the time).
            k, d = keys.tolist(), changes.tolist()
            sums = map(operator.add, map(get, k, itertools.repeat(0.0)), d)
            cells_map.update(zip(k, map(max, itertools.repeat(lo), map(min, itertools.repeat(hi), sums))))
        return cells_map
    store: dict = {}
    seconds = best_time(lambda: python_dict(store), repeats, setup=store.clear)
    tracemalloc.start()
    kept = python_dict({})
    held, _ = tracemalloc.get_traced_memory()  # what is still allocated: the dict, its keys and values
    tracemalloc.stop()
    del kept
    query_list = queries.tolist()
    query = best_time(lambda: list(map(store.get, query_list)), repeats) / n * 1e9
    dense = np.zeros(cells)
    dense[np.fromiter(store.keys(), np.int64, len(store))] = np.fromiter(store.values(), np.float64, len(store))
    table.add(f"Python dict of cells ({len(store):,} cells known)", held / 1e6, seconds * 1e3,
              seconds / w.updates * 1e9, query, float(np.abs(dense - reference).max()))
    metrics["bars"].append(("Python dict", held / 1e6, seconds / w.updates * 1e9))
    metrics.update(dict_ns=seconds / w.updates * 1e9, dict_mb=held / 1e6, dict_cells=len(store),
                   dict_bytes_per_cell=held / max(1, len(store)), known_share=len(store) / cells)
    return table.markdown(), metrics
