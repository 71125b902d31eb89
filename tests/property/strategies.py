"""Generators shared by the property tests: numbers as users pass them (including the ones they
should not), small grids and the points on them."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

import gridnav

# Any float a user might pass: ordinary values, huge ones, zero, negatives, inf and nan.
any_float = st.floats(allow_nan=True, allow_infinity=True, width=64)
finite_float = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
# Integers far beyond int32 and below zero, for sizes and indices.
any_int = st.one_of(st.integers(-5, 40), st.integers(-(2**70), 2**70), st.sampled_from([2**31 - 1, 2**31, -(2**31)]))
# What is not a number at all.
not_a_number = st.one_of(st.none(), st.text(max_size=5), st.lists(st.integers(), max_size=3),
                         st.just(object()), st.just(1 + 2j))

resolutions = st.sampled_from([0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 3.0])


@st.composite
def geometries(draw, max_side: int = 24):
    w = draw(st.integers(1, max_side))
    h = draw(st.integers(1, max_side))
    res = draw(resolutions)
    origin = (draw(st.floats(-50, 50, allow_nan=False)), draw(st.floats(-50, 50, allow_nan=False)))
    return gridnav.GridGeometry(w, h, res, origin)


@st.composite
def occupancy_grids(draw, max_side: int = 24, max_boxes: int = 5):
    """A grid with a few rectangles of occupied cells."""
    g = draw(geometries(max_side))
    cells = np.zeros(g.shape, dtype=np.uint8)
    for _ in range(draw(st.integers(0, max_boxes))):
        x0 = draw(st.integers(0, g.width - 1))
        y0 = draw(st.integers(0, g.height - 1))
        cells[y0:y0 + draw(st.integers(1, max(1, g.height // 2))), x0:x0 + draw(st.integers(1, max(1, g.width // 2)))] = 1
    return gridnav.OccupancyGrid.from_array(cells, g.resolution, g.origin)


def point_in(draw, g: gridnav.GridGeometry) -> tuple[float, float]:
    """A point inside the grid's half-open extent."""
    fx = draw(st.floats(0.0, 1.0, exclude_max=True))
    fy = draw(st.floats(0.0, 1.0, exclude_max=True))
    x = g.origin[0] + fx * g.width * g.resolution
    y = g.origin[1] + fy * g.height * g.resolution
    if not g.contains_point(x, y):  # rounding at the far edge
        x, y = g.cell_center(g.width - 1, g.height - 1)
    return x, y


def free_point(draw, grid: gridnav.OccupancyGrid):
    """A point on a free cell (inside a free cell, away from its edges), or None when none is free."""
    free = np.argwhere(grid.cells == 0)
    if len(free) == 0:
        return None
    iy, ix = free[draw(st.integers(0, len(free) - 1))]
    g = grid.geometry
    fx = draw(st.floats(0.05, 0.95))
    fy = draw(st.floats(0.05, 0.95))
    return g.origin[0] + (ix + fx) * g.resolution, g.origin[1] + (iy + fy) * g.resolution


@st.composite
def extreme_geometries(draw, max_side: int = 12):
    """Grids anywhere and of any cell size a double can hold: most are refused (cells too fine for
    their coordinates), the rest must work like any other."""
    w = draw(st.integers(1, max_side))
    h = draw(st.integers(1, max_side))
    res = draw(st.floats(1e-300, 1e300))
    origin = (draw(st.floats(-1e300, 1e300)), draw(st.floats(-1e300, 1e300)))
    try:
        return gridnav.GridGeometry(w, h, res, origin)
    except ValueError:
        return None
