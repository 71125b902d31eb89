"""make run's map figures read on their own: a colour bar of the probability, a legend of the beams,
the robot's arrow (with its heading convention) and the obstacles, the mode in the title, and a crop
that holds every obstacle of the scenario, not only the one the robot scans."""

import numpy as np
import pytest

import gridnav
from gridnav.io.mapping_files import beam_spacing, mapping_zoom, step_figure, steps_figure, write_mapping_files
from gridnav.viz.map_figures import zoom_box


def _two_obstacle_run(canonical, mode):
    """The canonical run on a world with a second obstacle far beyond the sensor's reach."""
    data = canonical.model_dump()
    data["world"]["obstacles"] = [*data["world"]["obstacles"], {"x_min": 800, "y_min": 850, "x_max": 880, "y_max": 900}]
    scenario = gridnav.config.Scenario.model_validate(data)
    return gridnav.run_mapping(scenario.with_mapping(mode=mode, snapshot_every=5))


def _legend_texts(fig):
    return [t.get_text() for legend in fig.legends for t in legend.get_texts()]


def _colour_bar_labels(fig):
    return [ax.get_ylabel() for ax in fig.axes if "probability" in ax.get_ylabel()]


@pytest.mark.parametrize("mode", ["per-scan", "per-beam"])
def test_steps_figure_has_colour_bar_legend_mode_and_every_obstacle(canonical, mode):
    run = _two_obstacle_run(canonical, mode)
    fig = steps_figure(run)
    assert _colour_bar_labels(fig) == ["occupancy probability p (0.5: unknown)"]
    texts = _legend_texts(fig)
    assert any(t.startswith("beams (13, 15° apart") for t in texts), texts
    assert any("compass: 0° = up, clockwise" in t for t in texts), texts
    assert f"({mode} updates)" in fig.get_suptitle()
    x0, x1, y0, y1 = mapping_zoom(run)
    for bx0, by0, bx1, by1 in run.obstacle_boxes:  # every obstacle inside the crop
        assert x0 <= bx0 and bx1 <= x1 and y0 <= by0 and by1 <= y1, (mapping_zoom(run), run.obstacle_boxes)
    for ax in fig.axes:
        if ax.get_images():  # the map panels (the colour bar draws no image)
            assert sorted(ax.get_xlim()) == [x0, x1]


def test_every_step_picture_names_the_mode_and_has_the_legend(canonical, tmp_path):
    run = _two_obstacle_run(canonical, "per-beam")
    for k, step in enumerate(run.steps):
        fig = step_figure(run, k)
        assert fig.get_suptitle().startswith(f"after step {step} of 10 (per-beam updates)")
        assert _colour_bar_labels(fig) == ["occupancy probability p (0.5: unknown)"]
        assert any(t.startswith("beams (13, 15° apart") for t in _legend_texts(fig))
        around = fig.axes[1]
        assert around.get_title() == "around the obstacles"
        assert sorted(around.get_xlim()) == list(mapping_zoom(run)[:2])
    written = write_mapping_files(run, tmp_path)
    assert [p.name for p in written] == ["map_step_05.png", "map_step_10.png", "steps.png", "map.npz"]


def test_zoom_without_boxes_is_the_poses_reach_and_boxes_only_widen_it():
    geometry = gridnav.GridGeometry(1000, 1000, 1.0, (0.5, 0.5))
    poses = np.array([[300.0, 300.0, 0.0], [400.0, 300.0, 90.0]])
    plain = zoom_box(poses, 50.0, geometry)
    assert plain == (250.0, 450.0, 200.0, 400.0)
    assert zoom_box(poses, 50.0, geometry, np.array([[320.0, 310.0, 330.0, 320.0]])) == plain
    far = zoom_box(poses, 50.0, geometry, np.array([[900.0, 900.0, 950.0, 960.0]]))
    assert far[0] <= 250.0 and far[1] >= 955.0 and far[2] <= 250.0 and far[3] >= 965.0  # poses and box


def test_beam_spacing_of_the_canonical_fan(canonical_run):
    assert beam_spacing(canonical_run.angles) == (13, 15.0)
