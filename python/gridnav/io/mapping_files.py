"""The files a mapping run writes: a picture per step, a montage, and the maps as npz."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gridnav.io.atomic import atomic_write
from gridnav.pipelines.mapping import MappingRun
from gridnav.viz.map_figures import map_step_figure, steps_montage, zoom_box


def save_figure(fig, path: Path) -> None:
    with atomic_write(path) as f:
        fig.savefig(f, format="png")


def write_mapping_files(run: MappingRun, out_dir: Path, progress=None) -> list[Path]:
    """Write ``map_step_NN.png`` per kept step (NN the scan count), ``steps.png`` and ``map.npz``.

    The ground-truth obstacles are drawn dashed for reference. map.npz holds ``log_odds`` float32
    (K, height, width) indexed [k, iy, ix], the maps kept, and ``poses`` float64 (K, 3) as x, y,
    compass heading of the scan each was kept after. Every file is written atomically.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    ends = run.beam_ends()
    poses = run.step_poses()
    zoom = zoom_box(run.poses, run.max_range + 20.0, run.geometry)
    written = []
    n = len(run.poses)
    for i, step in enumerate(run.steps):  # one figure per kept map: a handful
        x, y, h = poses[i]
        title = f"after step {step} of {n}: robot at ({x:g}, {y:g}), heading {h:g}°"
        path = out_dir / f"map_step_{step:02d}.png"
        fig = map_step_figure(run.log_odds[i], run.geometry, poses[i], ends[i], title, zoom, run.obstacle_boxes)
        save_figure(fig, path)
        written.append(path)
        if progress is not None:
            progress(f"wrote {path.name}")
    path = out_dir / "steps.png"
    save_figure(steps_montage(run.log_odds, run.geometry, poses, ends, zoom, run.obstacle_boxes, run.steps), path)
    written.append(path)
    path = out_dir / "map.npz"
    with atomic_write(path) as f:
        np.savez_compressed(f, log_odds=run.log_odds, poses=poses)
    written.append(path)
    return written
