"""Mapping: batches of scans into a log-odds grid through the core's reusable inserter, keeping the
maps it is asked for (every k-th scan, or only the final one), never one per scan by default."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from gridnav import _core
from gridnav.config import Scenario
from gridnav.sources.scans import ScanBatch, simulated_scans
from gridnav.sources.sensor import beam_fan, new_log_odds_grid, sensor_model
from gridnav.sources.world import check_scenario, obstacle_boxes

Progress = Callable[[int, int | None], None]


@dataclass(frozen=True)
class MappingRun:
    """The result of mapping a run of scans.

    grid:     the final map (the core's LogOddsGrid; ``grid.log_odds`` is a zero-copy view).
    log_odds: float32 (K, height, width), the map after each kept step, indexed [k, iy, ix]; the last
              one is the final map. With one kept map (the final one) it is a zero-copy view of
              ``grid.log_odds``; with more, a copy.
    steps:    int64 (K,), the 1-based scan count after which each map was kept.
    poses:    float64 (S, 3), x, y, compass heading of every scan.
    angles:   float64 (K, B), the beam angles of the scan of each kept step (degrees from +x toward +y).
    ranges:   float64 (K, B), that scan's ranges, +inf for a miss.
    """

    grid: _core.LogOddsGrid
    log_odds: np.ndarray
    steps: np.ndarray
    poses: np.ndarray
    angles: np.ndarray
    ranges: np.ndarray
    max_range: float
    mode: str
    obstacle_boxes: np.ndarray

    @property
    def geometry(self) -> _core.GridGeometry:
        return self.grid.geometry

    def step_poses(self) -> np.ndarray:
        """float64 (K, 3): the pose of each kept step."""
        return self.poses[self.steps - 1]

    def beam_ends(self) -> np.ndarray:
        """float64 (K, B, 2): where each beam of each kept step stops (its hit, or its end at max range)."""
        length = np.minimum(self.ranges, self.max_range)
        rad = np.radians(self.angles)
        origin = self.step_poses()[:, None, :2]
        return origin + length[..., None] * np.stack([np.cos(rad), np.sin(rad)], axis=-1)


def map_scans(grid: _core.LogOddsGrid, inserter: _core.ScanInserter, batches: Iterable[ScanBatch],
              max_range: float, snapshot_every: int = 0, total: int | None = None,
              progress: Progress | None = None):
    """Insert every batch; returns (snapshots, steps, poses, angles, ranges) as in MappingRun.

    Each batch goes to the core in one call, split only after the scans whose map is kept: every
    ``snapshot_every``-th scan and the last one (scan ``total`` when the number is known, else the
    last of the last batch). ``progress(done, total)`` is called after each call. Raises ValueError
    when there is no scan at all.
    """
    if total is not None:
        kept = total // snapshot_every + (total % snapshot_every > 0) if snapshot_every > 0 else 1
        g = grid.geometry
        # Every kept map but the last is a copy of the grid.
        _core.require_memory((kept - 1) * g.width * g.height * 4.0,
                             f"keeping {kept} maps of a {g.width} x {g.height} grid", "map_scans")
    snapshots, steps, poses, angles, ranges = [], [], [], [], []
    done = 0
    batch = None
    for batch in batches:
        poses.append(batch.poses)
        counts = done + 1 + np.arange(len(batch))
        keep = counts == total
        if snapshot_every > 0:
            keep |= counts % snapshot_every == 0
        start = 0
        for end in sorted(set((np.flatnonzero(keep) + 1).tolist()) | {len(batch)}):
            inserter.insert_scans(grid, batch.origins[start:end], batch.angles_deg[start:end],
                                  batch.ranges[start:end], max_range)
            if keep[end - 1]:
                # The final map is the grid itself: a view, so that a long log costs one grid.
                snapshots.append(grid.log_odds if done + end == total else grid.log_odds.copy())
                steps.append(done + end)
                angles.append(batch.angles_deg[end - 1])
                ranges.append(batch.ranges[end - 1])
            if progress is not None:
                progress(done + end, total)
            start = end
        done += len(batch)
    if batch is None or done == 0:
        raise ValueError("map_scans: there are no scans to insert")
    if steps[-1:] != [done]:  # the run's length was not known: keep the final map
        snapshots.append(grid.log_odds)
        steps.append(done)
        angles.append(batch.angles_deg[-1])
        ranges.append(batch.ranges[-1])
    kept = snapshots[0][None] if len(snapshots) == 1 else np.stack(snapshots)
    return kept, np.array(steps, dtype=np.int64), np.concatenate(poses), np.stack(angles), np.stack(ranges)


def run_mapping(scenario: Scenario, snapshot_every: int | None = None,
                progress: Progress | None = None) -> MappingRun:
    """Simulate one scan per pose of the scenario against its world and map them into a fresh grid.

    snapshot_every: keep the map after every k-th scan (0: only the final map); default the
    scenario's ``mapping.snapshot_every``. Raises ValueError before any work for a pose that is not
    on a free cell.
    """
    every = scenario.mapping.snapshot_every if snapshot_every is None else snapshot_every
    if isinstance(every, bool) or not isinstance(every, int) or every < 0:
        raise ValueError(f"run_mapping: snapshot_every must be an integer >= 0, got {every!r}")
    world = check_scenario(scenario)
    fan = beam_fan(scenario.sensor)
    grid = new_log_odds_grid(scenario)
    inserter = _core.ScanInserter(sensor_model(scenario.sensor_model), scenario.mapping.mode)
    poses = scenario.mapping.all_poses()
    snapshots, steps, all_poses, angles, ranges = map_scans(
        grid, inserter, simulated_scans(world, fan, poses), fan.max_range, every, len(poses), progress)
    return MappingRun(grid, snapshots, steps, all_poses, angles, ranges, fan.max_range, scenario.mapping.mode,
                      obstacle_boxes(scenario.world))
