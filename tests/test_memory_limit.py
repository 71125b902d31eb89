"""The memory limit: what is refused before allocation, how the limit is set, and how the refusal
reaches the command line (one line, exit code 2)."""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
from importlib import resources

import numpy as np
import pytest

import gridnav
from gridnav.cli import main

LIMIT_TEXT = r"the limit is [0-9.]+ [kMGT]?B \(gridnav.set_memory_limit or GRIDNAV_MEMORY_LIMIT\)"


@pytest.fixture(autouse=True)
def default_limit():
    gridnav.set_memory_limit(None)
    yield
    gridnav.set_memory_limit(None)


def test_the_default_limit_is_half_the_physical_memory():
    if "GRIDNAV_MEMORY_LIMIT" not in os.environ:
        assert gridnav.memory_limit() == gridnav._core.physical_memory() // 2
    assert gridnav.memory_limit() > 0


def test_a_huge_grid_is_refused_with_what_it_needs_and_the_limit():
    with pytest.raises(ValueError, match="^LogOddsGrid: a 1000000 x 1000000 grid needs 4.00 TB of memory; " + LIMIT_TEXT):
        gridnav.LogOddsGrid(gridnav.GridGeometry(10**6, 10**6))
    with pytest.raises(ValueError, match="^OccupancyGrid: a 1000000 x 1000000 grid needs 1.00 TB of memory"):
        gridnav.OccupancyGrid(gridnav.GridGeometry(10**6, 10**6))


@pytest.mark.parametrize("width, message", [
    (2**31, "GridGeometry: width must be between 1 and 2147483647 cells, got 2147483648"),
    (0, "GridGeometry: width must be between 1 and 2147483647 cells, got 0"),
    (-5, "GridGeometry: width must be between 1 and 2147483647 cells, got -5"),
    (10**30, "GridGeometry: width must be between 1 and 2147483647 cells, got 1000000000000000000000000000000"),
])
def test_sizes_out_of_range_name_the_argument(width, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        gridnav.GridGeometry(width, 2)
    with pytest.raises(ValueError, match="height must be between"):
        gridnav.GridGeometry(2, width)


@pytest.mark.parametrize("width", [2.0, "3", None, True])
def test_sizes_that_are_not_integers_are_type_errors(width):
    with pytest.raises(TypeError, match="^GridGeometry: width must be an integer, got "):
        gridnav.GridGeometry(width, 2)


def test_numpy_integers_are_sizes():
    assert gridnav.GridGeometry(np.int64(7), np.uint16(3)).shape == (3, 7)


@pytest.mark.parametrize("limit, bytes_", [(12345, 12345), ("8GB", 8 * 10**9), ("512 MB", 512 * 10**6),
                                           ("1.5e9", 1_500_000_000)])
def test_the_limit_is_set_in_bytes_or_with_a_unit(limit, bytes_):
    gridnav.set_memory_limit(limit)
    assert gridnav.memory_limit() == bytes_
    gridnav.set_memory_limit(None)
    assert gridnav.memory_limit() != bytes_ or bytes_ == gridnav._core.physical_memory() // 2


@pytest.mark.parametrize("limit, error", [(0, ValueError), (-1, ValueError), ("lots", ValueError), ("8 GiB", ValueError),
                                          (1.5, TypeError), (True, TypeError)])
def test_bad_limits_are_refused(limit, error):
    with pytest.raises(error, match="set_memory_limit"):
        gridnav.set_memory_limit(limit)


def test_a_small_limit_refuses_scan_scratch_simulations_and_trees():
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(2000, 2000))
    world = gridnav.OccupancyGrid(gridnav.GridGeometry(100, 100))
    gridnav.set_memory_limit("1MB")
    model = gridnav.SensorModel()
    with pytest.raises(ValueError, match="^insert_scan: the working memory of a scan of 1 beams reaching 1000000 on a "
                                         "2000 x 2000 grid .* needs .* of memory"):
        gridnav.insert_scan(grid, model, (1000.5, 1000.5), [0.0], [5.0], 1e6)
    assert not np.any(grid.log_odds != 0.0)  # refused before the first update
    gridnav.insert_scan(grid, model, (1000.5, 1000.5), [0.0], [5.0], 1e6, mode="per-beam")  # no scratch
    assert np.count_nonzero(grid.log_odds) == 6
    fan = gridnav.BeamFan(13, 15.0, 10.0)
    with pytest.raises(ValueError, match="^BeamFan.simulate_many: the ranges of 20000 scans of 13 beams needs 2.08 MB"):
        fan.simulate_many(world, np.tile([50.5, 50.5, 0.0], (20000, 1)))
    with pytest.raises(ValueError, match="^Planner: a tree of max_iterations \\+ 1 = 1000001 vertices needs"):
        gridnav.Planner(world, max_iterations=10**6, time_limit=math.inf)
    assert gridnav.Planner(world, planner="any-angle", max_iterations=10**6, time_limit=math.inf).planner == "any-angle"
    # With a time limit the tree is checked as it grows instead.
    planner = gridnav.Planner(world, planner="rrt-star", max_iterations=10**6, time_limit=600.0, step=2.0)
    with pytest.raises(ValueError, match="^Planner.plan: growing a tree of 4096 vertices needs"):
        planner.plan((1.5, 1.5), (98.5, 98.5))
    with pytest.raises(ValueError, match="^distance_transform: the distance transform of a 1000 x 1000 grid"):
        gridnav._core.set_memory_limit("4MB") or gridnav.distance_transform(
            gridnav.OccupancyGrid(gridnav.GridGeometry(1000, 1000)))


def test_kept_maps_count_against_the_limit(canonical):
    gridnav.set_memory_limit("20MB")  # the grid fits, its ten snapshots do not
    with pytest.raises(ValueError, match="^map_scans: keeping 10 maps of a 1000 x 1000 grid needs 36.0 MB"):
        gridnav.run_mapping(canonical)


def test_the_environment_sets_the_limit_and_a_bad_value_is_named():
    code = "import gridnav; print(gridnav.memory_limit()); gridnav.LogOddsGrid(gridnav.GridGeometry(1000, 1000))"
    env = {**os.environ, "GRIDNAV_MEMORY_LIMIT": "2MB"}
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert r.stdout.splitlines()[0] == "2000000"
    assert "LogOddsGrid: a 1000 x 1000 grid needs 4.00 MB of memory; the limit is 2.00 MB" in r.stderr
    env["GRIDNAV_MEMORY_LIMIT"] = "plenty"
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert "ValueError: GRIDNAV_MEMORY_LIMIT must be a positive number of bytes" in r.stderr and "'plenty'" in r.stderr


@pytest.mark.parametrize("command", ["map", "plan", "run"])
def test_the_cli_refuses_a_huge_world_in_one_line(tmp_path, capsys, command):
    text = resources.files("gridnav").joinpath("data/canonical.toml").read_text()
    text = re.sub(r"(?m)^width = 1000$", "width = 1000000", re.sub(r"(?m)^height = 1000$", "height = 1000000", text))
    scenario = tmp_path / "huge.toml"
    scenario.write_text(text)
    assert main([command, "--scenario", str(scenario), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert re.fullmatch(rf"gridnav {command}: error: (Log|Occupancy)\w*Grid: a 1000000 x 1000000 grid needs [0-9.]+ TB of memory; "
                        + LIMIT_TEXT, err[0]), err[0]


@pytest.mark.parametrize("side, message", [
    (100_000, r"image: .*m.pgm is too large for Pillow to read"),
    (12_000, r"the 12000 x 12000 pixel image .*m.pgm needs 2.30 GB of memory; the limit is 1.00 GB"),
])
def test_a_map_image_beyond_the_limit_is_refused_from_its_header(tmp_path, side, message):
    """A PGM header claiming a huge image (the file holds three bytes): refused before any pixel is
    read, by the memory limit or, beyond what Pillow opens at all, by Pillow, both as ValueError."""
    (tmp_path / "m.pgm").write_bytes(f"P5\n{side} {side}\n255\n".encode() + b"abc")
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    gridnav.set_memory_limit("1GB")
    with pytest.raises(ValueError, match=message) as info:
        gridnav.read_ros_map(tmp_path / "m.yaml")
    assert str(info.value).startswith(str(tmp_path / "m.yaml"))
