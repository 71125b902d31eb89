"""Mapping CARMEN logs in metres: the frame end to end on synthetic scans, the Intel map against its
preview and against what the robot did, the files ``gridnav carmen`` writes, and its errors."""

import math
import time

import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

import gridnav
from gridnav.cli import main
from gridnav.config import CarmenMappingConfig
from gridnav.formats.ros_map import read_ros_map
from gridnav.formats.saved_map import load_map
from gridnav.pipelines.carmen_mapping import map_carmen_log
from gridnav.sources.carmen_scans import carmen_scans
from gridnav.viz.probability_map import cells_box, probability_map_figure, scale_bar_length
from test_carmen_reader import DATA, INTEL, flaser_line, robotlaser_line, write_log

SENTINEL = 81.83


@pytest.fixture(scope="module")
def intel():
    return map_carmen_log(INTEL)


def _probability_at(run, x, y):
    ix, iy = run.geometry.world_to_cell(x, y)
    return run.grid.probability(ix, iy)


def test_one_flaser_beam_lands_where_the_frame_says(tmp_path):
    # Facing +y (theta = pi/2, counter-clockwise from +x): beam 90 points straight ahead, beam 0 to
    # the right (+x), beam 179 almost to the left (-x); every other beam saw nothing. The grid's
    # cell boundaries lie a whole number of 0.1 m cells from the robot: the ranges end mid-cell.
    ranges = [SENTINEL] * 180
    ranges[90] = 2.05
    ranges[0] = 1.55
    log = write_log(tmp_path / "one.log", [flaser_line(ranges, pose=(1.03, 2.03, math.pi / 2))])
    run = map_carmen_log(log, CarmenMappingConfig(resolution=0.1, max_range=5.0))
    assert _probability_at(run, 1.03, 4.08) > 0.5  # ahead, 2.05 m up
    assert _probability_at(run, 2.58, 2.03) > 0.5  # right of the heading, 1.55 m along +x
    assert int((run.grid.log_odds > 0).sum()) == 2  # and nothing else is occupied
    assert _probability_at(run, 1.03, 3.03) < 0.5  # between the robot and the hit: free
    assert _probability_at(run, -1.97, 2.03) < 0.5  # to the left: no-return misses, free up to 5 m
    assert _probability_at(run, 1.08, 1.0) == 0.5  # behind the robot (the fan spans 180 degrees ahead): never seen


def test_one_robotlaser1_beam_lands_where_the_frame_says(tmp_path):
    # The laser faces -x; beam 0 along its heading hits at 3.05 m, beam 1 (a quarter turn
    # counter-clockwise: -y) reads 50, at or above the line's maximum 40: a miss.
    line = robotlaser_line([3.05, 50.0], start_angle=0.0, resolution=math.pi / 2, maximum_range=40.0,
                           laser=(0.03, 0.03, math.pi), robot=(0.53, 0.03, math.pi))
    run = map_carmen_log(write_log(tmp_path / "robot.log", [line]), CarmenMappingConfig(resolution=0.1, max_range=45.0))
    assert _probability_at(run, -3.02, 0.03) > 0.5
    assert int((run.grid.log_odds > 0).sum()) == 1
    assert _probability_at(run, 0.03, -30.0) < 0.5
    assert _probability_at(run, 0.03, 30.0) == 0.5


def test_intel_maps_every_scan_fast(intel):
    assert intel.survey.scans == len(intel.poses) == 910
    assert intel.report.scans == {"FLASER": 910}
    assert (intel.geometry.width, intel.geometry.height) == (1756, 1761)
    assert intel.grid.memory_bytes == 1756 * 1761 * 4
    start = time.perf_counter()
    map_carmen_log(INTEL)
    assert time.perf_counter() - start < 10.0


def test_the_robot_stood_and_drove_on_free_cells(intel):
    occupied = gridnav.OccupancyGrid.from_log_odds(intel.grid, 0.5, "occupied")
    xy = intel.poses[:, :2]
    assert all(occupied.is_free_point(x, y) for x, y in xy)
    # every straight step between consecutive poses (0.67 m apart in the median) crosses no wall:
    # the free space the robot drove through is connected
    assert all(gridnav.segment_is_free(occupied, tuple(a), tuple(b)) for a, b in zip(xy[:-1], xy[1:]))


def test_cells_where_many_beams_ended_are_occupied(intel):
    g = intel.geometry
    ends_per_cell = np.zeros(g.shape, dtype=np.int64)
    for b in carmen_scans(INTEL, 30.0, 50.0):
        hit = np.isfinite(b.ranges)
        rad = np.radians(b.angles_deg)
        ends = b.origins[:, None, :] + b.ranges[..., None] * np.stack([np.cos(rad), np.sin(rad)], axis=-1)
        cells = g.world_to_cells(ends[hit])
        np.add.at(ends_per_cell, (cells[:, 1], cells[:, 0]), 1)
    many = ends_per_cell >= 10
    assert many.sum() > 5000
    # 87 % measured: the rest are crossed by even more beams of other scans (walls seen at grazing
    # angles, people), so that the filter frees them; a wrong frame would put the ends anywhere
    assert (intel.grid.log_odds[many] > 0).mean() > 0.8


def test_the_surfaces_seen_most_lie_around_the_poses(intel):
    # Intel's walls lie within 3 m of the bounding box of the poses, which spans 25.8 x 26.0 m
    g = intel.geometry
    saturated = intel.grid.log_odds >= np.float32(intel.grid.clamp_max)
    x0, x1, y0, y1 = cells_box(saturated, g, 0.0)
    (px0, py0), (px1, py1) = intel.survey.pose_min, intel.survey.pose_max
    assert px0 - 3 < x0 < px0 and px1 < x1 < px1 + 3
    assert py0 - 3 < y0 < py0 and py1 < y1 < py1 + 3


def _agreement(xy, dark_distance, sx, sy, x0, y0, tolerance_px=2.0):
    """Fraction of the points within ``tolerance_px`` preview pixels of a dark pixel."""
    col = np.floor((xy[:, 0] - x0) * sx).astype(int)
    row = np.floor((xy[:, 1] - y0) * sy).astype(int)
    h, w = dark_distance.shape
    inside = (col >= 0) & (col < w) & (row >= 0) & (row < h)
    d = np.full(len(xy), np.inf)
    d[inside] = dark_distance[row[inside], col[inside]]
    return float(np.mean(d <= tolerance_px))


def test_the_intel_map_agrees_with_its_preview(intel):
    """The walls seen most (log-odds at the clamp) fall on the preview's dark pixels.

    The preview (data/carmen/intel-corrected.png, 199 x 200 pixels) shows the building at about
    0.146 m a pixel, scaled slightly differently in x and y; its scale and offset were found once by
    a grid search over both that maximises the agreement: 6.77 pixels a metre in x and 6.93 in y,
    its lower-left corner at (-10.62, -23.02) m. A map in a wrong frame (mirrored) or off by a metre
    agrees little more than chance (37 % of the preview lies within 2 pixels of a dark one)."""
    preview = np.asarray(Image.open(DATA / "intel-corrected.png").convert("L"))
    dark = np.flipud(preview < 180)  # row 0 at the bottom, as the map's
    distance = gridnav.distance_transform(gridnav.OccupancyGrid.from_array(dark.astype(np.uint8), 1.0, (0.0, 0.0)))
    g = intel.geometry
    iy, ix = np.nonzero(intel.grid.log_odds >= np.float32(intel.grid.clamp_max))
    ox, oy = g.origin
    walls = np.stack([ox + (ix + 0.5) * g.resolution, oy + (iy + 0.5) * g.resolution], axis=1)
    assert len(walls) > 3000
    fit = (6.77, 6.93, -10.62, -23.02)
    agreement = _agreement(walls, distance, *fit)
    assert agreement > 0.72  # 0.78 measured
    mirrored = walls * [1.0, -1.0] + [0.0, walls[:, 1].max() + walls[:, 1].min()]
    wrong = [_agreement(mirrored, distance, *fit)]
    wrong += [_agreement(walls + shift, distance, *fit) for shift in ([1, 0], [-1, 0], [0, 1], [0, -1])]
    assert max(wrong) < agreement - 0.2


def test_per_beam_mode_maps_too(tmp_path):
    per_beam = map_carmen_log(INTEL, CarmenMappingConfig(mode="per-beam", resolution=0.1))
    per_scan = map_carmen_log(INTEL, CarmenMappingConfig(resolution=0.1))
    a, b = per_beam.grid.log_odds, per_scan.grid.log_odds
    assert not np.array_equal(a, b)
    # the two rules disagree only where beams of one scan share cells: few cells change class
    assert np.mean((a > 0) != (b > 0)) < 0.002


def test_map_carmen_log_wants_its_config():
    with pytest.raises(TypeError, match="CarmenMappingConfig"):
        map_carmen_log(INTEL, {"resolution": 0.1})


def test_scale_bar_length_is_round():
    assert scale_bar_length(40.0) == 5.0
    assert scale_bar_length(100.0) == 20.0
    assert scale_bar_length(0.9) == 0.1


def test_the_figure_is_in_metres_y_up_with_both_bars(intel):
    fig = probability_map_figure(intel.grid.log_odds, intel.geometry, "Intel", intel.poses)
    assert isinstance(fig, Figure)
    ax, colour_bar = fig.axes
    assert colour_bar.get_ylabel() == "occupancy probability"
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert ax.get_images()[0].origin == "lower"
    bottom, top = ax.get_ylim()
    assert bottom < top
    assert any(type(a).__name__ == "AnchoredSizeBar" for a in ax.artists)


@pytest.fixture(scope="module")
def intel_files(tmp_path_factory):
    out = tmp_path_factory.mktemp("carmen")
    assert main(["carmen", str(INTEL), "--out", str(out)]) == 0
    return out


def test_gridnav_carmen_writes_the_files(intel_files, intel):
    names = sorted(p.name for p in intel_files.iterdir())
    assert names == ["gridnav-run.json", "map.npz", "map.pgm", "map.png", "map.yaml"]
    assert (intel_files / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    saved = load_map(intel_files / "map.npz")
    assert saved.frame == "metric"
    assert saved.geometry == intel.geometry
    np.testing.assert_array_equal(saved.grid.log_odds, intel.grid.log_odds)
    assert saved.model.l_occ == pytest.approx(0.8473, abs=1e-4)
    ros = read_ros_map(intel_files / "map.yaml")
    assert ros.geometry.shape == intel.geometry.shape
    assert ros.geometry.origin == pytest.approx(intel.geometry.origin)
    # map_saver's classes: occupied above 0.65, free below 0.196
    p = intel.grid.probabilities()
    np.testing.assert_array_equal(ros.grid.log_odds > 0, p > 0.65)


def test_gridnav_carmen_says_what_it_read(tmp_path, capsys):
    assert main(["carmen", str(INTEL), "--out", str(tmp_path), "--resolution", "0.2", "--max-range", "20"]) == 0
    err = capsys.readouterr().err
    assert "read 910 FLASER scans; skipped 14541 ODOM, 910 NEFF" in err
    assert "0 bad laser lines skipped" in err
    assert "cells of 0.2 m" in err and "max range 20 m" in err
    with np.load(tmp_path / "map.npz") as data:
        assert float(data["resolution"]) == 0.2


def _log_with_bad_lines(tmp_path):
    good = flaser_line([1.0] * 180)
    return write_log(tmp_path / "bad.log", [good, good[:300] + "\n", good.replace(" 1.0 ", " x ", 1), good])


def test_gridnav_carmen_stops_at_a_bad_line(tmp_path, capsys):
    log = _log_with_bad_lines(tmp_path)
    assert main(["carmen", str(log), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [err[0]] and err[0].startswith(f"gridnav carmen: error: {log}: line 5: FLASER: expected 191 fields")
    assert not (tmp_path / "out").exists()


def test_gridnav_carmen_skips_bad_lines_when_asked(tmp_path, capsys):
    log = _log_with_bad_lines(tmp_path)
    assert main(["carmen", str(log), "--out", str(tmp_path / "out"), "--skip-bad-lines"]) == 0
    err = capsys.readouterr().err
    assert "read 2 FLASER scans" in err
    assert f"2 bad laser lines skipped, the first: {log}: line 5:" in err


@pytest.mark.parametrize("args, message", [
    (["--resolution", "0"], "command line: --resolution must be > 0, got 0.0"),
    (["--mode", "per-cell"], "invalid choice: 'per-cell'"),
    (["--max-range", "far"], "--max-range: invalid float value: 'far'"),
    (["--resolution", "0.00001"], "cells at 1e-05 m"),
])
def test_gridnav_carmen_bad_options(tmp_path, capsys, args, message):
    assert main(["carmen", str(INTEL), "--out", str(tmp_path), *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]


def test_gridnav_carmen_missing_log(tmp_path, capsys):
    assert main(["carmen", str(tmp_path / "none.log"), "--out", str(tmp_path)]) == 2
    assert "No such file" in capsys.readouterr().err


def test_the_progress_bar_is_off_when_stderr_is_not_a_terminal(capsys):
    from gridnav.cli.carmen_command import ScanProgress

    progress = ScanProgress()
    progress(256, 910)
    progress.close()
    assert progress.bar.disable
    assert capsys.readouterr().err == ""
