"""The files a mapping run writes: a picture per step, a montage, and the maps as npz."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from gridnav.formats.atomic import atomic_write
from gridnav.pipelines.mapping import MappingRun
from gridnav.viz.map_figures import map_step_figure, steps_montage, zoom_box
from gridnav.viz.map_legend import add_map_legend, add_probability_bar


def save_figure(fig, path: Path) -> None:
    with atomic_write(path) as f:
        fig.savefig(f, format="png")


def mapping_zoom(run: MappingRun) -> tuple[float, float, float, float]:
    """The crop of the map figures: every pose with the sensor's reach around it, and every obstacle."""
    return zoom_box(run.poses, run.max_range + 20.0, run.geometry, run.obstacle_boxes)


def beam_spacing(angles: np.ndarray) -> tuple[int, float]:
    """(beams per scan, degrees between neighbours) of a run's beam angles (K, B); 0 for one beam."""
    angles = np.asarray(angles, dtype=np.float64)
    beams = angles.shape[-1]
    return beams, float(abs(angles.reshape(-1, beams)[0, 1] - angles.reshape(-1, beams)[0, 0])) if beams > 1 else 0.0


def step_figure(run: MappingRun, k: int) -> Figure:
    """The k-th kept map: whole, around the obstacles and close up, with colour bar and legend."""
    pose = run.step_poses()[k]
    x, y, h = pose
    title = (f"after step {run.steps[k]} of {len(run.poses)} ({run.mode} updates): robot at ({x:g}, {y:g}), "
             f"heading {h:g}°")
    fig = map_step_figure(run.log_odds[k], run.geometry, pose, run.beam_ends()[k], title, mapping_zoom(run),
                          run.obstacle_boxes)
    add_probability_bar(fig, fig.axes, shrink=0.8, pad=0.01)
    add_map_legend(fig, *beam_spacing(run.angles), run.max_range)
    return fig


def steps_figure(run: MappingRun) -> Figure:
    """The montage of every kept map, with the probability's colour bar and the legend."""
    fig = steps_montage(run.log_odds, run.geometry, run.step_poses(), run.beam_ends(), mapping_zoom(run),
                        run.obstacle_boxes, run.steps)
    add_probability_bar(fig, fig.axes, shrink=0.6, pad=0.01)
    add_map_legend(fig, *beam_spacing(run.angles), run.max_range)
    fig.suptitle(f"The map after each step ({run.mode} updates); y grows downward as in the assignment")
    return fig


def write_mapping_files(run: MappingRun, out_dir: Path, progress=None) -> list[Path]:
    """Write ``map_step_NN.png`` per kept step (NN the scan count), ``steps.png`` and ``map.npz``.

    The ground-truth obstacles are drawn dashed for reference. map.npz holds ``log_odds`` float32
    (K, height, width) indexed [k, iy, ix], the maps kept, and ``poses`` float64 (K, 3) as x, y,
    compass heading of the scan each was kept after. Every file is written atomically.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for i, step in enumerate(run.steps):  # one figure per kept map: a handful
        path = out_dir / f"map_step_{step:02d}.png"
        save_figure(step_figure(run, i), path)
        written.append(path)
        if progress is not None:
            progress(f"wrote {path.name}")
    path = out_dir / "steps.png"
    save_figure(steps_figure(run), path)
    written.append(path)
    path = out_dir / "map.npz"
    with atomic_write(path) as f:
        np.savez_compressed(f, log_odds=run.log_odds, poses=run.step_poses())
    written.append(path)
    return written
