"""Task 2, ray casting: the map after each step, one beam's exact traversal, and whether the dense
row-major grid suits the walk: throughput by beam direction, measured through the core, and what a
tiled layout would change, measured on the memory accesses alone (numpy)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.colors import ListedColormap
from matplotlib.patches import Rectangle

from gridnav import _core
from gridnav.io.mapping_files import steps_figure
from gridnav.report.context import ReportContext
from gridnav.report.tables import Table
from gridnav.report.timing import best_time
from gridnav.sources.scans import compass_to_angle
from gridnav.sources.sensor import beam_fan

TITLE = "Task 2: ray casting"
TEMPLATE = "task2_ray_casting.md.j2"
STEPS = 4
# The beam drawn cell by cell: step 1's beam 15° to the right of the heading, which hits the
# obstacle's left face obliquely, so that its walk has both x and y steps.
TRAVERSAL_STEP = 0
TRAVERSAL_BEAM_OFFSET_DEG = 15.0
# Direction sweep: long beams (200 cells) so that a beam's fixed cost weighs little against its cells.
SWEEP_RANGE = 200.0
# The tiled layout emulated: square tiles of TILE x TILE cells stored one after the other.
TILE = 8
SEED = 20261215


def build(ctx: ReportContext) -> dict:
    run = ctx.canonical_run
    model = ctx.scenario.sensor_model
    data: dict = {"mode": run.mode, "steps": len(run.steps),
                  "p_one_miss": _core.log_odds_to_probability(model.prior_log_odds + model.l_free),
                  "p_one_hit": _core.log_odds_to_probability(model.prior_log_odds + model.l_occ)}
    data["montage"] = montage(ctx)
    ctx.step("montage")
    data.update(traversal(ctx))
    ctx.step("one beam")
    data.update(directions(ctx))
    ctx.step("directions")
    data.update(tiled_layout(ctx))
    ctx.step("tiled layout")
    return data


def montage(ctx: ReportContext) -> str:
    run = ctx.canonical_run
    fig = steps_figure(run)
    fig.suptitle(f"The map after each of the {len(run.steps)} steps ({run.mode} updates, l_occ "
                 f"{ctx.scenario.sensor_model.l_occ:+g}, l_free {ctx.scenario.sensor_model.l_free:+g}); "
                 f"y grows downward as in the assignment")
    return ctx.save(fig, "task2_steps.png")


def traversal(ctx: ReportContext) -> dict:
    """One beam's cells and entry distances from the core's cast_ray, drawn over the cells."""
    run = ctx.canonical_run
    x, y, heading = run.step_poses()[TRAVERSAL_STEP]
    angle = compass_to_angle(heading) + TRAVERSAL_BEAM_OFFSET_DEG
    direction = _core.direction_from_degrees(angle)
    fan = beam_fan(ctx.scenario.sensor)
    cells, entries, hit = _core.cast_ray(run.geometry, (x, y), direction, fan.max_range, ctx.world)
    length = float(entries[-1])
    predicted = 1 + (abs(direction[0]) + abs(direction[1])) * length / run.geometry.resolution

    fig = Figure(figsize=(14, 4.8), dpi=120, layout="constrained")
    whole, close = fig.subplots(1, 2, width_ratios=[2.2, 1])
    for ax, count in ((whole, len(cells)), (close, 8)):
        _draw_walk(ax, run.geometry, (x, y), direction, cells[:count], entries[:count], hit and count == len(cells),
                   close_up=ax is close)
    whole.set_title(f"the {len(cells)} cells of one beam, entered in order (beam at {angle:g}° from +x)")
    close.set_title("its first 8 cells, with the distance\nat which the ray enters each")
    fig.suptitle(f"Step {TRAVERSAL_STEP + 1}'s beam {TRAVERSAL_BEAM_OFFSET_DEG:+g}° from the heading: exact "
                 f"Amanatides-Woo traversal (cast_ray), hit at {length:.3f} cells")
    figure = ctx.save(fig, "task2_one_beam.png")

    table = Table(["cell", "ix (cell)", "iy (cell)", "entry distance (cells)", "step (x or y)"], digits=5)
    steps = ["start"] + ["x" if dx else "y" for dx in np.diff(cells[:, 0]) != 0]
    shown = list(range(min(10, len(cells)))) + list(range(max(10, len(cells) - 3), len(cells)))
    for i in shown:
        table.add(f"{i + 1}{' (hit)' if hit and i == len(cells) - 1 else ''}", int(cells[i, 0]) + 1,
                  int(cells[i, 1]) + 1, float(entries[i]), steps[i])
    return {"beam_figure": figure, "beam_angle": angle, "beam_cells": len(cells), "beam_length": length,
            "beam_predicted_cells": predicted, "beam_hit": bool(hit), "beam_table": table.markdown(),
            "beam_origin": (float(x), float(y))}


def _draw_walk(ax, geometry, origin, direction, cells, entries, hit_last: bool, close_up: bool) -> None:
    ox, oy = geometry.origin
    res = geometry.resolution
    # The cells as one image of the window around them: 0 not visited, 1 visited (freed), 2 the hit.
    wx0, wy0 = cells[:, 0].min() - 1, cells[:, 1].min() - 1
    window = np.zeros((cells[:, 1].max() - wy0 + 2, cells[:, 0].max() - wx0 + 2), dtype=np.int8)
    window[cells[:, 1] - wy0, cells[:, 0] - wx0] = 1
    if hit_last:
        window[cells[-1, 1] - wy0, cells[-1, 0] - wx0] = 2
    x0, y0 = ox + wx0 * res, oy + wy0 * res
    x1, y1 = x0 + window.shape[1] * res, y0 + window.shape[0] * res
    ax.imshow(window, cmap=ListedColormap(["white", "#9ecae1", "black"]), vmin=0, vmax=2, extent=(x0, x1, y1, y0),
              origin="upper", interpolation="nearest", zorder=1)
    ax.set_xticks(np.arange(x0, x1 + res / 2, res), minor=True)
    ax.set_yticks(np.arange(y0, y1 + res / 2, res), minor=True)
    ax.grid(True, which="minor", color="#3182bd", linewidth=0.4, alpha=0.6)
    d = np.asarray(direction)
    end = np.asarray(origin) + d * entries[-1] + d * (res if not hit_last else 0.0)
    points = np.asarray(origin) + entries[:, None] * d
    ax.plot([origin[0], end[0]], [origin[1], end[1]], color="tab:red", linewidth=1.2, label="the ray", zorder=3)
    ax.plot(points[:, 0], points[:, 1], "o", color="tab:red", markersize=3, label="cell entry points", zorder=4)
    ax.plot([origin[0]], [origin[1]], "o", color="tab:blue", markersize=6, label="the robot (the ray's origin)",
            zorder=5)
    if close_up:  # eight labels, alternately above and below the ray so that they do not overlap
        for k, ((px, py), t) in enumerate(zip(points, entries)):
            ax.annotate(f"{t:.2f}", (px, py), textcoords="offset points", xytext=(-8, 9 if k % 2 else -14),
                        fontsize=8, color="darkred")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y1, y0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cells)")
    ax.set_ylabel("y (cells, downward)")
    handles = [Rectangle((0, 0), 1, 1, facecolor="#9ecae1", edgecolor="#3182bd", label="cell visited (freed)")]
    if hit_last:
        handles.append(Rectangle((0, 0), 1, 1, facecolor="black", label="the hit cell (occupied)"))
    if not close_up:
        ax.legend(handles=ax.get_legend_handles_labels()[0] + handles, loc="upper right", fontsize=8, framealpha=0.9)


def _random_origins(rng: np.random.Generator, count: int, side: int, reach: float) -> np.ndarray:
    low, high = reach + 2.0, side - reach - 2.0
    return rng.uniform(low, high, size=(count, 2))


def directions(ctx: ReportContext) -> dict:
    """Throughput of the core's per-beam insertion by beam direction, 0..90°, on a large grid.

    Each beam is its own scan from its own random origin, so that no beam finds its cells in the cache
    because the one before walked them; per-beam insertion updates every cell it visits once, so the
    updates are the visits."""
    b = ctx.budgets
    side = b.direction_grid_side
    geometry = _core.GridGeometry(side, side, 1.0, (0.0, 0.0))
    grid = _core.LogOddsGrid(geometry)
    inserter = _core.ScanInserter(_core.SensorModel(0.9, -0.7), "per-beam")
    rng = np.random.default_rng(SEED)
    origins = _random_origins(rng, b.direction_beams, side, SWEEP_RANGE)
    ranges = np.full((b.direction_beams, 1), np.inf)
    angles = np.arange(0.0, 90.0 + 1e-9, b.direction_step_deg)
    rows = []
    for angle in angles:  # one batched call per direction
        beam_angles = np.full((b.direction_beams, 1), angle)
        stats = inserter.insert_scans(grid, origins, beam_angles, ranges, SWEEP_RANGE)
        seconds = best_time(lambda: inserter.insert_scans(grid, origins, beam_angles, ranges, SWEEP_RANGE),
                            b.timing_repeats)
        cells = stats.free_updates
        rad = np.radians(angle)
        rows.append((angle, 1 + (abs(np.cos(rad)) + abs(np.sin(rad))) * SWEEP_RANGE, cells / b.direction_beams,
                     seconds / b.direction_beams * 1e9, seconds / cells * 1e9, cells / seconds / 1e6))
    rows = np.array(rows)
    table = Table(["direction", "angle (deg)", "cells per beam, theory (count)", "cells per beam, measured (count)",
                   "time per beam (ns)", "time per cell (ns)", "throughput (Mcells/s)"])
    for r in rows:
        table.add(f"{r[0]:g}°", *r)
    per_cell = rows[:, 4]
    fastest, slowest = int(np.argmin(per_cell)), int(np.argmax(per_cell))

    fig = Figure(figsize=(11, 4.2), dpi=120, layout="constrained")
    left, right = fig.subplots(1, 2)
    left.plot(rows[:, 0], rows[:, 4], "o-", color="tab:blue")
    left.set_xlabel("beam direction (degrees from +x; 0 = along a row, 90 = down a column)")
    left.set_ylabel("time per cell visited (ns)")
    left.set_ylim(0, None)
    left.grid(True, alpha=0.3)
    left.set_title(f"per-beam insertion, {side} x {side} float32 grid ({side * side * 4 / 1e6:.0f} MB)")
    fine = np.linspace(0, 90, 181)
    right.plot(fine, 1 + (np.abs(np.cos(np.radians(fine))) + np.abs(np.sin(np.radians(fine)))) * SWEEP_RANGE,
               color="k", linewidth=1, label="theory 1 + (|cos a| + |sin a|) L")
    right.plot(rows[:, 0], rows[:, 2], "o", color="tab:orange", label="measured (the core's update count)")
    right.set_xlabel("beam direction (degrees)")
    right.set_ylabel(f"cells per beam of L = {SWEEP_RANGE:g} cells (count)")
    right.legend(fontsize=8)
    right.grid(True, alpha=0.3)
    right.set_title("cells a beam visits")
    fig.suptitle(f"Throughput by beam direction: {b.direction_beams:,} beams per direction, best of "
                 f"{b.timing_repeats} (measured now)")
    return {"direction_figure": ctx.save(fig, "task2_directions.png"), "direction_table": table.markdown(),
            "direction_side": side, "direction_mb": side * side * 4 / 1e6, "direction_beams": b.direction_beams,
            "direction_range": SWEEP_RANGE, "fastest_angle": rows[fastest, 0], "fastest_ns": rows[fastest, 4],
            "slowest_angle": rows[slowest, 0], "slowest_ns": rows[slowest, 4],
            "row_ns": rows[0, 4], "column_ns": rows[-1, 4], "column_vs_row": rows[-1, 4] / rows[0, 4]}


def _staircase(origins: np.ndarray, length: int, angle: int) -> tuple[np.ndarray, np.ndarray]:
    """(ix, iy) (B, L) of the cells of B beams of L cells at 0°, 45° (x and y steps alternating, as the
    exact walk takes them) or 90°, built with numpy from integer origins."""
    k = np.arange(length)
    dx, dy = {0: (k, 0 * k), 45: ((k + 1) // 2, k // 2), 90: (0 * k, k)}[angle]
    return origins[:, :1] + dx[None, :], origins[:, 1:] + dy[None, :]


def tiled_layout(ctx: ReportContext) -> dict:
    """The memory accesses of the walk alone, in numpy: gather the cells of many beams from a
    row-major array and from the same cells stored in TILE x TILE tiles. It measures the layout, not
    the core (whose grid is row-major), and leaves out the walk's arithmetic."""
    b = ctx.budgets
    side = b.direction_grid_side - b.direction_grid_side % TILE
    length = int(SWEEP_RANGE)
    rng = np.random.default_rng(SEED + 1)
    origins = rng.integers(0, side - length - 1, size=(b.direction_beams, 2))
    values = rng.standard_normal(side * side).astype(np.float32)
    table = Table(["direction", "row-major (ns per cell)", f"{TILE} x {TILE} tiles (ns per cell)",
                   "tiled / row-major (-)"])
    ratios = {}
    for angle in (0, 45, 90):
        ix, iy = _staircase(origins, length, angle)
        row_major = (iy * side + ix).ravel()
        tiles_per_row = side // TILE
        tiled = (((iy // TILE) * tiles_per_row + ix // TILE) * TILE * TILE + (iy % TILE) * TILE + ix % TILE).ravel()
        times = [best_time(lambda idx=idx: values.take(idx).sum(), b.timing_repeats) / idx.size * 1e9
                 for idx in (row_major, tiled)]
        ratios[angle] = times[1] / times[0]
        table.add(f"{angle}°", times[0], times[1], ratios[angle])
    return {"tiled_table": table.markdown(), "tile": TILE, "tiled_ratio_0": ratios[0], "tiled_ratio_90": ratios[90]}
