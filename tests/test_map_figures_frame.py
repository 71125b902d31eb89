"""The figures' two frames: the canonical one (y downward, cells) unchanged by default, and y upward
in metres for metric maps (robot logs, ROS maps)."""

import numpy as np
from matplotlib.figure import Figure

import gridnav
from gridnav.viz.map_figures import grid_extent, plot_log_odds, plot_occupancy


def _geometry():
    return gridnav.GridGeometry(40, 20, resolution=0.05, origin=(-1.0, 2.0))


def test_default_extent_is_the_canonical_y_downward_one():
    canonical = gridnav.GridGeometry(1000, 1000, 1.0, (0.5, 0.5))
    assert grid_extent(canonical) == (0.5, 1000.5, 1000.5, 0.5)
    assert grid_extent(_geometry()) == (-1.0, 1.0, 3.0, 2.0)


def test_y_up_extent_has_the_bottom_at_the_origin():
    assert grid_extent(_geometry(), y_up=True) == (-1.0, 1.0, 2.0, 3.0)


def test_plot_log_odds_default_draws_row_zero_at_the_top_in_cells():
    ax = Figure().subplots()
    plot_log_odds(ax, np.zeros((20, 40), np.float32), _geometry())
    image = ax.get_images()[0]
    assert image.origin == "upper"
    assert tuple(image.get_extent()) == (-1.0, 1.0, 3.0, 2.0)
    assert ax.get_xlabel() == "x (cells)" and ax.get_ylabel() == "y (cells, downward)"
    assert ax.get_ylim()[0] > ax.get_ylim()[1]  # y grows downward on the screen


def test_plot_log_odds_y_up_draws_row_zero_at_the_bottom_in_metres():
    log_odds = np.zeros((20, 40), np.float32)
    log_odds[0, 0] = 2.0  # the cell at the origin's corner
    ax = Figure().subplots()
    plot_log_odds(ax, log_odds, _geometry(), y_up=True)
    image = ax.get_images()[0]
    assert image.origin == "lower"
    assert tuple(image.get_extent()) == (-1.0, 1.0, 2.0, 3.0)
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    bottom, top = ax.get_ylim()
    assert bottom < top
    # the occupied marker sits at the centre of cell (0, 0), near the bottom-left corner
    marker = ax.collections[0].get_offsets()
    np.testing.assert_allclose(np.asarray(marker), [[-0.975, 2.025]])


def test_plot_occupancy_y_up():
    ax = Figure().subplots()
    plot_occupancy(ax, np.zeros((20, 40), np.uint8), _geometry(), y_up=True)
    assert ax.get_images()[0].origin == "lower"
    assert ax.get_ylabel() == "y (m)"
    ax = Figure().subplots()
    plot_occupancy(ax, np.zeros((20, 40), np.uint8), _geometry())
    assert ax.get_images()[0].origin == "upper"
    assert ax.get_ylabel() == "y (cells, downward)"
