"""Beyond the assignment: the map's quality against the ground truth after every step, per-scan
against per-beam updates, the inverse sensor model from probabilities, the assignment's Bayes example
computed with gridnav's own update, clamping, what the OctoMap cross-validation showed (quoted from
the C++ tests), and a real log's map."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.colors import TwoSlopeNorm
from matplotlib.figure import Figure

from gridnav import _core
from gridnav.config.carmen import OCTOMAP_SENSOR_MODEL
from gridnav.pipelines.mapping import run_mapping
from gridnav.report.context import ReportContext
from gridnav.report.tables import Table
from gridnav.viz.map_figures import grid_extent

TITLE = "Beyond the assignment"
TEMPLATE = "beyond.md.j2"
STEPS = 5
# The landing-zone sensor: likelihoods of a bright reading for a safe and an unsafe zone, for which one
# bright reading turns an even prior into 2/3.
BRIGHT_IF_SAFE, BRIGHT_IF_UNSAFE = 0.6, 0.3
CLAMP_HITS = 30
CLOSE_UP = 7.0  # cells either side of the robot in the per-scan / per-beam picture: where they differ


def build(ctx: ReportContext) -> dict:
    data = quality(ctx)
    ctx.step("quality")
    data.update(per_scan_vs_per_beam(ctx))
    ctx.step("per-scan vs per-beam")
    data.update(sensor_models())
    ctx.step("sensor models")
    data.update(bayes_example())
    ctx.step("Bayes example")
    data.update(clamping(ctx))
    ctx.step("clamping")
    data["real_map"] = ctx.shared.get("intel_map")
    data["real_map_facts"] = ctx.shared.get("intel_facts")
    return data


def true_faces(occupied: np.ndarray) -> np.ndarray:
    """The occupied cells with a free 4-neighbour: the obstacle's faces, all a range sensor can see."""
    free = ~occupied
    edge = np.zeros_like(occupied)
    edge[1:, :] |= free[:-1, :]
    edge[:-1, :] |= free[1:, :]
    edge[:, 1:] |= free[:, :-1]
    edge[:, :-1] |= free[:, 1:]
    return occupied & edge


def map_quality(log_odds: np.ndarray, occupied: np.ndarray, faces: np.ndarray, prior: float) -> dict:
    mapped_occupied = log_odds > 0
    mapped_free = log_odds < 0
    hits = int((mapped_occupied & occupied).sum())
    return {"known": int((log_odds != prior).sum()), "occupied": int(mapped_occupied.sum()),
            "precision": hits / mapped_occupied.sum() if mapped_occupied.any() else float("nan"),
            "recall": int((mapped_occupied & faces).sum()) / faces.sum(),
            "wrongly_free": int((mapped_free & occupied).sum()),
            "wrongly_occupied": int((mapped_occupied & ~occupied).sum())}


def quality(ctx: ReportContext) -> dict:
    run = ctx.canonical_run
    occupied = ctx.world.cells.astype(bool)
    faces = true_faces(occupied)
    table = Table(["step", "cells known (count)", "cells with p > 0.5 (count)", "precision of p > 0.5 (%)",
                   "recall of the true faces (%)", "true obstacle cells with p < 0.5 (count)",
                   "free cells with p > 0.5 (count)"])
    rows = []
    for step, snapshot in zip(run.steps, run.log_odds):  # ten snapshots, each measured with numpy
        q = map_quality(snapshot, occupied, faces, run.grid.prior_log_odds)
        rows.append(q)
        table.add(str(step), q["known"], q["occupied"], 100 * q["precision"], 100 * q["recall"], q["wrongly_free"],
                  q["wrongly_occupied"])
    fig = Figure(figsize=(10, 4), dpi=120, layout="constrained")
    left, right = fig.subplots(1, 2)
    left.plot(run.steps, [r["known"] for r in rows], "o-", color="tab:blue")
    left.set_xlabel("step")
    left.set_ylabel("cells known (count)")
    left.grid(True, alpha=0.3)
    right.plot(run.steps, [100 * r["recall"] for r in rows], "o-", color="tab:green", label="recall of the true faces")
    right.plot(run.steps, [100 * r["precision"] for r in rows], "s--", color="tab:orange",
               label="precision of the cells with p > 0.5")
    right.set_xlabel("step")
    right.set_ylabel("(%)")
    right.set_ylim(0, 105)
    right.grid(True, alpha=0.3)
    right.legend(fontsize=8)
    fig.suptitle(f"Map quality against the ground truth after each step ({run.mode}; {int(faces.sum())} face cells)")
    return {"quality_table": table.markdown(), "quality_figure": ctx.save(fig, "beyond_quality.png"),
            "faces": int(faces.sum()), "final": rows[-1], "beam_spacing_deg": ctx.scenario.sensor.step_deg}


def per_scan_vs_per_beam(ctx: ReportContext) -> dict:
    per_scan = ctx.canonical_run
    per_beam = run_mapping(ctx.scenario.replaced_in("mapping", "report", mode="per-beam"), snapshot_every=0)
    a = per_scan.log_odds[-1].astype(np.float64)
    b = per_beam.log_odds[-1].astype(np.float64)
    differ = a != b
    occupied = ctx.world.cells.astype(bool)
    faces = true_faces(occupied)
    prior = per_scan.grid.prior_log_odds
    qa, qb = (map_quality(m, occupied, faces, prior) for m in (a, b))
    x, y = (int(v) for v in per_scan.step_poses()[0, :2])
    ix, iy = per_scan.geometry.world_to_cell(x, y)
    robot = (iy, ix)
    table = Table(["update rule", "robot's own cell after step 1 (log-odds)", "lowest log-odds (-)",
                   "cells known (count)", "cells with p > 0.5 (count)", "recall of the true faces (%)"])
    first_scan = {}
    for name, mode in (("per-scan (each cell once a scan)", "per-scan"), ("per-beam (each beam in turn)", "per-beam")):
        grid = _core.LogOddsGrid(per_scan.geometry)
        _core.insert_scan(grid, _core.SensorModel(ctx.scenario.sensor_model.l_occ, ctx.scenario.sensor_model.l_free),
                          per_scan.step_poses()[0, :2], per_scan.angles[0], per_scan.ranges[0], per_scan.max_range, mode)
        first_scan[mode] = float(grid.log_odds[robot])
    for name, mode, m, q in (("per-scan (each cell once a scan)", "per-scan", a, qa),
                             ("per-beam (each beam in turn)", "per-beam", b, qb)):
        table.add(name, first_scan[mode], float(m.min()), q["known"], q["occupied"], 100 * q["recall"])
    fig = Figure(figsize=(6.5, 5.8), dpi=120, layout="constrained")
    ax = fig.subplots()
    diff = np.where(differ, b - a, np.nan)
    limit = float(np.nanmax(np.abs(diff))) if differ.any() else 1.0
    shown = ax.imshow(diff, cmap="coolwarm", norm=TwoSlopeNorm(0.0, -limit, limit), extent=grid_extent(per_scan.geometry),
                      interpolation="nearest")
    ax.plot([x], [y], "o", color="k", markersize=6, label="the robot at step 1")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_facecolor("0.92")
    ax.set_xlim(x - CLOSE_UP, x + CLOSE_UP)
    ax.set_ylim(y + CLOSE_UP, y - CLOSE_UP)
    ax.set_xlabel("x (cells)")
    ax.set_ylabel("y (cells, downward)")
    fig.colorbar(shown, ax=ax, label="per-beam minus per-scan (log-odds)")
    ax.set_title(f"The final maps differ in {int(differ.sum())} cells: where beams share cells\n(round step 1's pose; blue: "
                 "freer per-beam)")
    return {"modes_table": table.markdown(), "modes_figure": ctx.save(fig, "beyond_per_scan_vs_per_beam.png"),
            "modes_differ": int(differ.sum()), "modes_max_diff": float(np.abs(b - a).max())}


def sensor_models() -> dict:
    table = Table(["sensor", "p(hit given occupied) (-)", "p(hit given free) (-)", "l_occ (-)", "l_free (-)",
                   "p after one hit from 0.5 (-)", "p after one miss from 0.5 (-)"], digits=4)
    # The probabilities behind the canonical constants +0.9 / -0.7: l_occ = log(a / b), l_free = -log((1-b) / (1-a)).
    b = (math.exp(0.7) - 1) / (math.exp(1.6) - 1)
    a = b * math.exp(0.9)
    octomap_occ = 1 / (1 + math.exp(-OCTOMAP_SENSOR_MODEL.l_occ))
    rows = (("the landing-zone sensor", BRIGHT_IF_SAFE, BRIGHT_IF_UNSAFE),
            ("the canonical model's probabilities", a, b),
            ("OctoMap's defaults (hit 0.7, miss 0.4)", 7 / 15, 1 / 5),
            ("a sharper sensor", 0.9, 0.05))
    for name, p1, p0 in rows:
        m = _core.SensorModel.from_probabilities(p1, p0)
        table.add(name, p1, p0, m.l_occ, m.l_free, _core.log_odds_to_probability(m.l_occ),
                  _core.log_odds_to_probability(m.l_free))
    return {"models_table": table.markdown(), "canonical_p1": a, "canonical_p0": b, "octomap_hit": octomap_occ}


def _one_cell_readings(model: _core.SensorModel, readings: str) -> list[float]:
    """The probability of cell 1 of a 4 x 1 grid after each reading: a bright one ("b") is a beam from
    cell 0 ending in cell 1 (a hit there), a dark one ("d") a beam passing through it (a miss there)."""
    grid = _core.LogOddsGrid(_core.GridGeometry(4, 1, 1.0, (0.0, 0.0)))
    out = []
    for reading in readings:  # a handful of one-beam scans
        _core.insert_scan(grid, model, (0.5, 0.5), [0.0], [1.0 if reading == "b" else 2.0], 3.0)
        out.append(grid.probability(1, 0))
    return out


def bayes_example() -> dict:
    model = _core.SensorModel.from_probabilities(BRIGHT_IF_SAFE, BRIGHT_IF_UNSAFE)
    table = Table(["readings", "gridnav: p(safe) after them (-)", "Bayes' rule by hand (-)"], digits=4)

    def by_hand(readings: str) -> float:
        p = 0.5
        for r in readings:
            like_safe = BRIGHT_IF_SAFE if r == "b" else 1 - BRIGHT_IF_SAFE
            like_unsafe = BRIGHT_IF_UNSAFE if r == "b" else 1 - BRIGHT_IF_UNSAFE
            p = like_safe * p / (like_safe * p + like_unsafe * (1 - p))
        return p
    names = {"b": "bright", "d": "dark"}
    for readings in ("b", "bb", "bbb", "bd", "d", "bbd"):
        table.add(", ".join(names[r] for r in readings), _one_cell_readings(model, readings)[-1], by_hand(readings))
    return {"bayes_table": table.markdown(), "bayes_one": _one_cell_readings(model, "b")[0],
            "bright_if_safe": BRIGHT_IF_SAFE, "bright_if_unsafe": BRIGHT_IF_UNSAFE, "bayes_l_occ": model.l_occ,
            "bayes_l_free": model.l_free}


def clamping(ctx: ReportContext) -> dict:
    """A cell hit CLAMP_HITS times, then missed until it reads free, with two clampings."""
    m = ctx.scenario.sensor_model
    model = _core.SensorModel(m.l_occ, m.l_free)
    table = Table(["clamping", "bounds (log-odds)", f"log-odds after {CLAMP_HITS} hits (-)",
                   "misses until p < 0.5 (count)"], digits=4)
    geometry = _core.GridGeometry(4, 1, 1.0, (0.0, 0.0))
    for name, lo, hi in (("the canonical scenario's", m.clamp_min, m.clamp_max),
                         ("OctoMap's (p in [0.12, 0.97])", OCTOMAP_SENSOR_MODEL.clamp_min, OCTOMAP_SENSOR_MODEL.clamp_max)):
        grid = _core.LogOddsGrid(geometry, 0.0, lo, hi)
        _core.insert_scans(grid, model, np.full((CLAMP_HITS, 2), 0.5), np.zeros((CLAMP_HITS, 1)),
                           np.ones((CLAMP_HITS, 1)), 3.0)
        after_hits = grid.get_log_odds(1, 0)
        misses = 0
        while grid.get_log_odds(1, 0) >= 0 and misses < 1000:  # one miss a scan, a few dozen at most
            _core.insert_scan(grid, model, (0.5, 0.5), [0.0], [2.0], 3.0)
            misses += 1
        table.add(name, f"[{lo:.4g}, {hi:.4g}]", after_hits, misses)
    return {"clamp_table": table.markdown(), "clamp_hits": CLAMP_HITS}
