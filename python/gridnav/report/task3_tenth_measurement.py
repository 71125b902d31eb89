"""Task 3, the 10th measurement: the pose chosen, the map before and after it, and the cells it
changed and by how much, from the canonical run's snapshots after steps 9 and 10."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import TwoSlopeNorm
from matplotlib.figure import Figure

from gridnav import _core
from gridnav.report.context import ReportContext
from gridnav.sources.scans import compass_to_angle
from gridnav.sources.sensor import beam_fan, new_log_odds_grid, sensor_model
from gridnav.report.tables import Table
from gridnav.viz.map_figures import grid_extent, plot_log_odds, plot_outlines, plot_scan
from gridnav.viz.map_legend import add_map_legend, add_probability_bar

TITLE = "Task 3: the 10th measurement"
TEMPLATE = "task3_tenth_measurement.md.j2"
STEPS = 3
# Poses on the same diagonal, facing the same corner from nearer: what the 10th scan could have added.
ALTERNATIVE_OFFSETS = (14.0, 21.0, 28.0, 35.0)
CLOSE_UP = 75.0  # half the side of the pictures' window around the robot (cells)


def build(ctx: ReportContext) -> dict:
    run = ctx.canonical_run
    before, after = run.log_odds[-2].astype(np.float64), run.log_odds[-1].astype(np.float64)
    prior = run.grid.prior_log_odds
    change = after - before
    changed = change != 0
    newly_known = (before == prior) & (after != prior)
    was_occupied, is_occupied = before > 0, after > 0
    x, y, heading = run.step_poses()[-1]
    ranges = run.ranges[-1]
    model = ctx.scenario.sensor_model

    table = Table(["change of log-odds", "cells (count)", "of them never seen before (count)",
                   "log-odds after, min (-)", "log-odds after, max (-)"], digits=4)
    kinds = np.round(change[changed], 5)
    for value in np.unique(kinds):  # the distinct updates: a handful
        cells = changed & (np.round(change, 5) == value)
        label = (f"{value:+.4g} (a hit: l_occ)" if np.isclose(value, model.l_occ) else
                 f"{value:+.4g} (a miss: l_free)" if np.isclose(value, model.l_free) else f"{value:+.4g}")
        table.add(label, int(cells.sum()), int((cells & newly_known).sum()), float(after[cells].min()),
                  float(after[cells].max()))
    ctx.step("changes")

    fig = Figure(figsize=(15.5, 5.6), dpi=110, layout="constrained")
    axes = fig.subplots(1, 3)
    ends = run.beam_ends()[-1]
    for ax, values, title in ((axes[0], before, f"before: after step {run.steps[-2]} (red: where scan {run.steps[-1]} will go)"),
                              (axes[1], after, f"after: step {run.steps[-1]} from ({x:g}, {y:g}) heading {heading:g}°")):
        plot_log_odds(ax, values, run.geometry)
        plot_outlines(ax, run.obstacle_boxes)
        plot_scan(ax, run.step_poses()[-1], ends)
        ax.set_title(title)
    add_probability_bar(fig, list(axes[:2]), shrink=0.8, location="bottom")
    limit = max(abs(model.l_free), model.l_occ)
    shown = axes[2].imshow(np.where(changed, change, np.nan), cmap="coolwarm",
                           norm=TwoSlopeNorm(0.0, -limit, limit), extent=grid_extent(run.geometry),
                           interpolation="nearest")
    plot_outlines(axes[2], run.obstacle_boxes)
    plot_scan(axes[2], run.step_poses()[-1], ends)
    axes[2].set_title(f"what it changed: {int(changed.sum())} cells")
    axes[2].set_facecolor("0.92")
    fig.colorbar(shown, ax=axes[2], location="bottom", shrink=0.8, label="change of log-odds (red: toward occupied)")
    for ax in axes:
        ax.set_xlim(x - CLOSE_UP, x + CLOSE_UP)
        ax.set_ylim(y + CLOSE_UP, y - CLOSE_UP)
    sensor = ctx.scenario.sensor
    add_map_legend(fig, sensor.beams, sensor.step_deg, sensor.max_range)
    fig.suptitle(f"The 10th measurement ({run.mode} updates): the map around the robot before and after it")
    figure = ctx.save(fig, "task3_tenth_measurement.png")
    ctx.step("figure")

    alternatives = _alternatives(ctx, before, (float(x), float(y), float(heading)))
    ctx.step("alternatives")
    x0, y0, x1, y1 = run.obstacle_boxes.min(axis=0)[0], run.obstacle_boxes.min(axis=0)[1], \
        run.obstacle_boxes.max(axis=0)[2], run.obstacle_boxes.max(axis=0)[3]
    distance = float(np.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1)))
    return {
        "alternatives": alternatives, "obstacle_distance": distance, "max_range": float(run.max_range),
        "pose": (float(x), float(y), float(heading)), "figure": figure, "table": table.markdown(),
        "changed": int(changed.sum()), "newly_known": int(newly_known.sum()),
        "known_before": int((before != prior).sum()), "known_after": int((after != prior).sum()),
        "hits": int(np.isfinite(ranges).sum()), "beams": int(ranges.size),
        "occupied_before": int(was_occupied.sum()), "occupied_after": int(is_occupied.sum()),
        "new_occupied": int((is_occupied & ~was_occupied).sum()), "mode": run.mode,
    }



def _alternatives(ctx: ReportContext, before: np.ndarray, pose: tuple[float, float, float]) -> str:
    """The 10th scan from the chosen pose and from poses nearer the corner along the same diagonal,
    each inserted into a copy of the map after step 9: what each would change."""
    run = ctx.canonical_run
    fan = beam_fan(ctx.scenario.sensor)
    model = sensor_model(ctx.scenario.sensor_model)
    x, y, heading = pose
    table = Table(["10th pose (x, y, heading)", "beams that hit (count)", "cells changed (count)",
                   "cells seen for the first time (count)", "new cells with p > 0.5 (count)"])
    rad = np.radians(compass_to_angle(heading))
    for offset in (0.0,) + ALTERNATIVE_OFFSETS:  # a few candidate poses, one scan each
        px, py = float(np.rint(x + offset * np.cos(rad))), float(np.rint(y + offset * np.sin(rad)))  # cell centres
        grid = new_log_odds_grid(ctx.scenario)
        grid.log_odds[...] = before
        angle = compass_to_angle(heading)
        ranges = fan.simulate(ctx.world, px, py, angle)
        _core.insert_scan(grid, model, (px, py), fan.angles_deg(angle), ranges, fan.max_range, run.mode)
        after = grid.log_odds
        label = f"({px:g}, {py:g}, {heading:g}°){' (chosen)' if offset == 0 else ''}"
        table.add(label, int(np.isfinite(ranges).sum()), int((after != before).sum()),
                  int(((before == grid.prior_log_odds) & (after != grid.prior_log_odds)).sum()),
                  int(((after > 0) & (before <= 0)).sum()))
    return table.markdown()
