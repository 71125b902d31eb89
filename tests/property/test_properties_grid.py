"""Grids: GridGeometry, LogOddsGrid, OccupancyGrid and the probability conversions, over generated
arguments. A valid call meets its invariants; an invalid one raises ValueError, TypeError or
IndexError naming the argument."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import gridnav
from counting import INPUT_ERRORS, tried
from strategies import any_float, any_int, extreme_geometries, geometries, not_a_number

sizes = st.one_of(any_int, not_a_number, st.floats(allow_nan=True), st.booleans())


@settings(max_examples=400)
@given(width=sizes, height=sizes, resolution=st.one_of(any_float, st.just(1.0)),
       origin=st.one_of(st.tuples(any_float, any_float), st.tuples(st.just(0.0), st.just(0.0)), not_a_number))
def test_geometry_is_valid_or_refused_naming_the_argument(width, height, resolution, origin):
    tried()
    try:
        g = gridnav.GridGeometry(width, height, resolution, origin)
    except INPUT_ERRORS as exc:
        message = str(exc)
        assert message.startswith("GridGeometry"), message
        if isinstance(width, int) and not isinstance(width, bool) and not 1 <= width < 2**31:
            assert "width" in message and str(width) in message
        return
    assert isinstance(width, int) and 1 <= width < 2**31 and 1 <= height < 2**31
    assert g.shape == (height, width)
    assert g.resolution == resolution > 0 and math.isfinite(resolution)


@settings(max_examples=300)
@given(g=geometries(), ix=st.integers(-3, 30), iy=st.integers(-3, 30))
def test_cell_centres_map_back_to_their_cell(g, ix, iy):
    tried()
    x, y = g.cell_center(ix, iy)
    assert g.world_to_cell(x, y) == (ix, iy)
    inside = 0 <= ix < g.width and 0 <= iy < g.height
    assert g.contains_point(x, y) == inside


@settings(max_examples=300)
@given(g=geometries(), box=st.tuples(any_float, any_float, any_float, any_float))
def test_cells_in_box_are_inside_the_grid_and_cover_the_box(g, box):
    tried()
    try:
        cells = g.cells_in_box(*box)
    except INPUT_ERRORS as exc:
        assert "GridGeometry.cells_in_box" in str(exc)
        assert not all(map(math.isfinite, box)) or box[0] > box[2] or box[1] > box[3]
        return
    if cells is None:
        return
    ix0, iy0, ix1, iy1 = cells
    assert 0 <= ix0 <= ix1 < g.width and 0 <= iy0 <= iy1 < g.height
    for ix, iy in ((ix0, iy0), (ix1, iy1)):  # their centres lie in the closed box
        cx, cy = g.cell_center(ix, iy)
        assert box[0] <= cx <= box[2] and box[1] <= cy <= box[3]


@settings(max_examples=300)
@given(g=geometries(8), prior=any_float, lo=any_float, hi=any_float)
def test_log_odds_grid_is_valid_or_refused(g, prior, lo, hi):
    tried()
    try:
        grid = gridnav.LogOddsGrid(g, prior, lo, hi)
    except INPUT_ERRORS as exc:
        assert "LogOddsGrid" in str(exc)
        with np.errstate(over="ignore"):
            p, a, b = (np.float32(v) for v in (prior, lo, hi))
            overflows = any(math.isfinite(v) and np.isinf(np.float32(v)) for v in (prior, lo, hi))
        assert overflows or not (np.isfinite(p) and a <= p <= b)
        if overflows:
            assert "beyond the float32 range" in str(exc)
        return
    assert grid.clamp_min <= grid.prior_log_odds <= grid.clamp_max
    assert not grid.known_mask().any()
    p = grid.probabilities()
    assert np.all((p >= 0.0) & (p <= 1.0))


@settings(max_examples=400)
@given(g=geometries(8), ix=any_int, iy=any_int, value=st.one_of(any_float, not_a_number))
def test_cell_access_round_trips_or_is_refused(g, ix, iy, value):
    tried()
    grid = gridnav.LogOddsGrid(g)
    try:
        grid.set_log_odds(ix, iy, value)
    except INPUT_ERRORS as exc:
        assert str(exc).startswith("LogOddsGrid.set_log_odds"), str(exc)
        assert not grid.known_mask().any()  # nothing written
        return
    assert 0 <= ix < g.width and 0 <= iy < g.height
    assert grid.get_log_odds(ix, iy) == np.float32(value)
    p = grid.probability(ix, iy)
    assert 0.0 <= p <= 1.0


@settings(max_examples=300)
@given(a=st.one_of(
    hnp.arrays(st.sampled_from([np.uint8, np.int64, np.float64, np.float32, np.bool_]),
               hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=9)),
    hnp.arrays(np.float64, st.tuples(st.integers(0, 6), st.integers(0, 6))),
    hnp.arrays(np.dtype("U3"), st.tuples(st.integers(1, 3), st.integers(1, 3))),
    not_a_number),
    layout=st.sampled_from(["C", "F", "strided"]), resolution=st.one_of(st.just(1.0), any_float))
def test_occupancy_from_array_matches_the_array_in_any_layout(a, layout, resolution):
    tried()
    if isinstance(a, np.ndarray) and a.ndim == 2:
        a = np.asfortranarray(a) if layout == "F" else (np.repeat(a, 2, axis=1)[:, ::2] if layout == "strided" else a)
    try:
        grid = gridnav.OccupancyGrid.from_array(a, resolution)
    except INPUT_ERRORS as exc:
        assert "OccupancyGrid.from_array" in str(exc) or "GridGeometry" in str(exc)
        return
    arr = np.asarray(a)
    assert arr.ndim == 2 and arr.size > 0
    np.testing.assert_array_equal(grid.cells, (arr != 0).astype(np.uint8))
    assert grid.occupied_count == int(np.count_nonzero(arr))


@settings(max_examples=300)
@given(v=st.one_of(any_float, not_a_number))
def test_probability_conversions_stay_in_range(v):
    tried()
    try:
        p = gridnav.log_odds_to_probability(v)
    except INPUT_ERRORS:
        assert not isinstance(v, float)
    else:
        assert 0.0 <= p <= 1.0 or math.isnan(v)
    try:
        lo = gridnav.probability_to_log_odds(v)
    except INPUT_ERRORS:
        assert not (isinstance(v, float) and 0.0 < v < 1.0)
    else:
        assert 0.0 < v < 1.0 and math.isfinite(lo)
        assert gridnav.log_odds_to_probability(lo) == pytest.approx(v, rel=1e-9, abs=1e-12)


@settings(max_examples=200)
@given(g=geometries(8), threshold=any_float, unknown=st.one_of(st.sampled_from(["free", "occupied"]), st.text(max_size=8)))
def test_thresholding_obeys_the_threshold_and_the_unknown_policy(g, threshold, unknown):
    tried()
    grid = gridnav.LogOddsGrid(g)
    rng = np.random.default_rng(g.width * 31 + g.height)
    values = rng.choice(np.array([-3.0, -0.1, 0.0, 0.2, 4.0], dtype=np.float32), size=g.shape)
    grid.log_odds[...] = values
    try:
        occ = gridnav.OccupancyGrid.from_log_odds(grid, threshold, unknown)
    except INPUT_ERRORS as exc:
        assert "occupied_above" in str(exc) or "unknown" in str(exc)
        assert not (0.0 < threshold < 1.0) or unknown not in ("free", "occupied")
        return
    p = grid.probabilities()
    expected = np.where(values == 0.0, unknown == "occupied", p > threshold)
    np.testing.assert_array_equal(occ.cells, expected.astype(np.uint8))


@settings(max_examples=100)
@given(width=st.integers(1, 2**31 - 1), height=st.integers(1, 2**31 - 1), limit=st.integers(10**3, 10**8))
def test_grids_beyond_the_memory_limit_are_refused_before_allocation(width, height, limit):
    tried()
    gridnav.set_memory_limit(limit)
    assert gridnav.memory_limit() == limit
    g = gridnav.GridGeometry(width, height)
    for make, per_cell in ((gridnav.LogOddsGrid, 4), (gridnav.OccupancyGrid, 1)):
        need = width * height * per_cell
        if need > limit:
            with pytest.raises(ValueError, match=rf"a {width} x {height} grid needs .* of memory; the limit is"):
                make(g)
        else:
            assert make(g).geometry == g


@settings(max_examples=300)
@given(g=extreme_geometries(), data=st.data())
def test_grids_anywhere_keep_their_cells_apart(g, data):
    tried()
    if g is None:
        return
    ox, oy = g.origin
    largest = max(abs(ox), abs(oy), abs(ox + g.width * g.resolution), abs(oy + g.height * g.resolution))
    if g.resolution < largest * 2.0**-32:  # coordinates that do not resolve the cells (GridGeometry::precise)
        return
    ix = data.draw(st.integers(0, g.width - 1))
    iy = data.draw(st.integers(0, g.height - 1))
    x, y = g.cell_center(ix, iy)
    assert g.world_to_cell(x, y) == (ix, iy)
    assert g.contains_point(x, y)
