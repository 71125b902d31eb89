"""Mapping: scan insertion, the beam fan and ray casting over generated scans, valid and invalid. A
valid scan leaves log-odds within the clamp, probabilities in [0, 1] and known cells within reach of
the scan's origin; an invalid one raises ValueError/TypeError/IndexError and leaves the grid as it was."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import gridnav
from counting import INPUT_ERRORS, tried
from strategies import any_float, extreme_geometries, finite_float, geometries, not_a_number, occupancy_grids, point_in

MODEL = gridnav.SensorModel(0.9, -0.7)
MODES = st.one_of(st.sampled_from(["per-scan", "per-beam", "per_scan", "per_beam"]), st.text(max_size=9))
ranges_values = st.one_of(st.floats(0.0, 60.0), st.just(math.inf), any_float)


@st.composite
def scans(draw, valid_only: bool = False):
    """(geometry, origin, angles, ranges, max_range) of one polar scan."""
    g = draw(geometries())
    b = draw(st.integers(0, 12))
    if valid_only or draw(st.booleans()):
        origin = point_in(draw, g)
        angles = draw(st.lists(st.floats(-720.0, 720.0), min_size=b, max_size=b))
        ranges = draw(st.lists(st.one_of(st.floats(0.0, 80.0), st.just(math.inf)), min_size=b, max_size=b))
        max_range = draw(st.floats(0.01, 100.0))
    else:
        origin = draw(st.one_of(st.tuples(any_float, any_float), st.tuples(finite_float, finite_float), not_a_number))
        angles = draw(st.lists(any_float, min_size=b, max_size=b))
        ranges = draw(st.lists(ranges_values, min_size=draw(st.sampled_from([b, max(b - 1, 0), b + 1])),
                               max_size=b + 1))
        max_range = draw(st.one_of(any_float, not_a_number))
    return g, origin, angles, ranges, max_range


def check_invariants(grid: gridnav.LogOddsGrid, origins, max_range: float) -> None:
    lo = grid.log_odds
    assert np.all((lo >= grid.clamp_min) & (lo <= grid.clamp_max))
    p = grid.probabilities()
    assert np.all((p >= 0.0) & (p <= 1.0))
    g = grid.geometry
    iy, ix = np.nonzero(grid.known_mask())
    if len(ix) == 0:
        return
    centres = np.stack([g.origin[0] + (ix + 0.5) * g.resolution, g.origin[1] + (iy + 0.5) * g.resolution], axis=1)
    reach = max_range + math.sqrt(2.0) * g.resolution
    near = np.zeros(len(ix), dtype=bool)
    for o in np.asarray(origins, dtype=np.float64).reshape(-1, 2):
        near |= np.hypot(*(centres - o).T) <= reach
    assert near.all(), "a known cell lies beyond max range (+ a cell's diagonal) of every origin"


@settings(max_examples=500)
@given(scan=scans(), mode=MODES)
def test_one_scan_is_inserted_within_reach_or_refused(scan, mode):
    tried()
    g, origin, angles, ranges, max_range = scan
    grid = gridnav.LogOddsGrid(g)
    try:
        stats = gridnav.insert_scan(grid, MODEL, origin, angles, ranges, max_range, mode)
    except INPUT_ERRORS as exc:
        assert str(exc).startswith(("insert_scan", "ScanInserter")), str(exc)
        assert not grid.known_mask().any(), "a refused scan changed the grid"
        return
    check_invariants(grid, [origin], max_range)
    known = int(grid.known_mask().sum())
    updates = stats.free_updates + stats.occupied_updates
    if mode.replace("_", "-") == "per-scan":
        assert known == updates  # each cell once, and one update moves it off the prior
    else:
        assert known <= updates
    hits = sum(1 for r in ranges if r <= max_range)
    assert stats.occupied_updates <= hits


@settings(max_examples=150)
@given(g=geometries(), data=st.data(), mode=st.sampled_from(["per-scan", "per-beam"]))
def test_a_batch_equals_its_scans_one_by_one(g, data, mode):
    tried()
    s = data.draw(st.integers(0, 5))
    b = data.draw(st.integers(0, 6))
    origins = np.array([point_in(data.draw, g) for _ in range(s)], dtype=np.float64).reshape(s, 2)
    angles = np.array(data.draw(st.lists(st.floats(-360, 360), min_size=s * b, max_size=s * b))).reshape(s, b)
    ranges = np.array(data.draw(st.lists(st.one_of(st.floats(0, 50), st.just(math.inf)), min_size=s * b,
                                         max_size=s * b))).reshape(s, b)
    max_range = data.draw(st.floats(0.1, 40))
    batch = gridnav.LogOddsGrid(g)
    one = gridnav.LogOddsGrid(g)
    inserter = gridnav.ScanInserter(MODEL, mode)
    total = inserter.insert_scans(batch, origins, angles, ranges, max_range)
    free = occupied = 0
    for i in range(s):
        st_i = inserter.insert_scan(one, origins[i], angles[i], ranges[i], max_range)
        free += st_i.free_updates
        occupied += st_i.occupied_updates
    assert (total.free_updates, total.occupied_updates) == (free, occupied)
    np.testing.assert_array_equal(batch.log_odds, one.log_odds)
    check_invariants(batch, origins, max_range)


@settings(max_examples=300)
@given(g=geometries(), data=st.data())
def test_endpoint_batches_are_inserted_or_refused_whole(g, data):
    tried()
    s = data.draw(st.integers(0, 4))
    n = data.draw(st.integers(0, 10))
    valid = data.draw(st.booleans())
    origins = [point_in(data.draw, g) if valid or data.draw(st.booleans())
               else data.draw(st.tuples(any_float, any_float)) for _ in range(s)]
    span = (g.width + g.height) * g.resolution
    point = st.floats(-span, span) if valid else st.one_of(st.floats(-span, span), any_float)
    endpoints = [(g.origin[0] + data.draw(point), g.origin[1] + data.draw(point)) for _ in range(n)]
    cuts = sorted(data.draw(st.lists(st.integers(0, n), min_size=max(s - 1, 0), max_size=max(s - 1, 0))))
    offsets = [0, *cuts, n] if s > 0 else [0]
    if not valid and data.draw(st.booleans()):
        offsets = data.draw(st.lists(st.integers(-2, n + 2), min_size=0, max_size=s + 2))
    max_range = data.draw(st.floats(0.1, 60)) if valid else data.draw(st.one_of(st.floats(0.1, 60), any_float))
    grid = gridnav.LogOddsGrid(g)
    inserter = gridnav.ScanInserter(MODEL, data.draw(st.sampled_from(["per-scan", "per-beam"])))
    try:
        inserter.insert_endpoint_scans(grid, np.array(origins, dtype=np.float64).reshape(-1, 2),
                                       np.array(endpoints, dtype=np.float64).reshape(-1, 2),
                                       np.array(offsets, dtype=np.int64), max_range)
    except INPUT_ERRORS as exc:
        assert str(exc).startswith(("insert_endpoint_scans", "ScanInserter")), str(exc)
        assert not grid.known_mask().any()
        return
    one = gridnav.LogOddsGrid(g)
    for i in range(s):
        inserter.insert_scan_endpoints(one, origins[i], np.array(endpoints[offsets[i]:offsets[i + 1]]).reshape(-1, 2),
                                       max_range)
    np.testing.assert_array_equal(grid.log_odds, one.log_odds)
    if s:
        check_invariants(grid, origins, max_range)


@settings(max_examples=150)
@given(scan=scans(valid_only=True), layout=st.sampled_from(["F", "strided", "list", "float32", "int"]))
def test_any_array_layout_inserts_like_a_contiguous_float64_array(scan, layout):
    tried()
    g, origin, angles, ranges, max_range = scan
    a = np.array(angles, dtype=np.float64)
    r = np.array(ranges, dtype=np.float64)
    if layout == "strided":
        a2, r2 = np.repeat(a, 2)[::2], np.repeat(r, 2)[::2]
    elif layout == "F":
        a2, r2 = np.asfortranarray(a[None])[0], np.asfortranarray(r[None])[0]
    elif layout == "list":
        a2, r2 = list(a), list(r)
    elif layout == "float32":
        a, r = a.astype(np.float32).astype(np.float64), r.astype(np.float32).astype(np.float64)
        a2, r2 = a.astype(np.float32), r.astype(np.float32)
    else:
        a, r = np.round(a), np.where(np.isfinite(r), np.round(r), 10**6)
        a2, r2 = a.astype(np.int64), r.astype(np.int64)
    expected = gridnav.LogOddsGrid(g)
    gridnav.insert_scan(expected, MODEL, origin, a, r, max_range)
    grid = gridnav.LogOddsGrid(g)
    gridnav.insert_scan(grid, MODEL, origin, a2, r2, max_range)
    np.testing.assert_array_equal(grid.log_odds, expected.log_odds)


@settings(max_examples=250)
@given(world=occupancy_grids(), data=st.data())
def test_simulated_ranges_end_at_an_obstacle_within_max_range(world, data):
    tried()
    g = world.geometry
    beams = data.draw(st.integers(1, 13))
    fan = gridnav.BeamFan(beams, data.draw(st.floats(-30, 30)), data.draw(st.floats(0.1, 50)))
    poses = []
    for _ in range(data.draw(st.integers(0, 4))):
        if data.draw(st.integers(0, 9)) == 0:
            poses.append(data.draw(st.tuples(any_float, any_float, any_float)))
        else:
            poses.append((*point_in(data.draw, g), data.draw(st.floats(-400, 400))))
    try:
        ranges = fan.simulate_many(world, np.array(poses, dtype=np.float64).reshape(-1, 3))
    except INPUT_ERRORS as exc:
        assert "BeamFan.simulate_many" in str(exc)
        assert any(not all(map(math.isfinite, p)) or not g.contains_point(p[0], p[1]) for p in poses)
        return
    assert ranges.shape == (len(poses), beams)
    finite = np.isfinite(ranges)
    assert np.all(ranges[finite] >= 0.0) and np.all(ranges[finite] <= fan.max_range)
    assert np.all(ranges[~finite] == math.inf)
    for pose, row in zip(poses, ranges):
        np.testing.assert_array_equal(row, fan.simulate(world, *pose))
        for angle, r in zip(fan.angles_deg(pose[2]), row):
            # Independently: points short of the range lie on free cells inside the world.
            d = np.array(gridnav.direction_from_degrees(angle))
            if r == 0.0:  # the pose stands on an occupied cell
                assert world.occupied(*g.world_to_cell(*pose[:2]))
                continue
            stop = (r if math.isfinite(r) else fan.max_range) * (1.0 - 1e-9)
            t = np.linspace(0.0, stop, 40)
            pts = np.asarray(pose[:2]) + t[:, None] * d
            inside = [g.contains_point(x, y) for x, y in pts]
            cells = [world.occupied(*g.world_to_cell(x, y)) for (x, y), i in zip(pts, inside) if i]
            assert not any(cells), "a beam passed an occupied cell before its range"


@settings(max_examples=250)
@given(g=geometries(), origin=st.one_of(st.tuples(finite_float, finite_float), st.tuples(any_float, any_float)),
       angle=any_float, max_range=any_float)
def test_cast_ray_enters_cells_in_order_within_max_range(g, origin, angle, max_range):
    tried()
    try:
        direction = gridnav.direction_from_degrees(angle)
        cells, entry, hit = gridnav.cast_ray(g, origin, direction, max_range)
    except INPUT_ERRORS as exc:
        assert "cast_ray" in str(exc) or "direction" in str(exc) or "angle" in str(exc), str(exc)
        return
    assert not hit
    assert len(cells) == len(entry)
    if len(cells):
        assert np.all((cells[:, 0] >= 0) & (cells[:, 0] < g.width) & (cells[:, 1] >= 0) & (cells[:, 1] < g.height))
        assert np.all(np.diff(entry) >= 0.0) and entry[0] >= 0.0 and entry[-1] <= max_range
        steps = np.abs(np.diff(cells, axis=0)).sum(axis=1)
        assert np.all(steps == 1), "consecutive cells must be 4-neighbours"


@settings(max_examples=150)
@given(beams=st.one_of(st.integers(-5, 20), st.integers(2**20, 2**40), not_a_number),
       step=st.one_of(any_float, not_a_number), max_range=st.one_of(any_float, not_a_number))
def test_beam_fans_are_valid_or_refused(beams, step, max_range):
    tried()
    gridnav.set_memory_limit(10**8)
    try:
        fan = gridnav.BeamFan(beams, step, max_range)
    except INPUT_ERRORS:
        return
    assert fan.beam_count == beams >= 1 and fan.max_range > 0 and math.isfinite(fan.step_deg)
    assert len(fan.angles_deg(0.0)) == beams


@settings(max_examples=300)
@given(g=geometries(), data=st.data(), mode=st.sampled_from(["per-scan", "per-beam"]))
def test_a_bad_scan_anywhere_in_a_batch_leaves_the_grid_untouched(g, data, mode):
    tried()
    s = data.draw(st.integers(1, 4))
    b = data.draw(st.integers(0, 5))
    origins = [list(point_in(data.draw, g)) for _ in range(s)]
    angles = [[data.draw(st.floats(-360, 360)) for _ in range(b)] for _ in range(s)]
    ranges = [[data.draw(st.floats(0, 30)) for _ in range(b)] for _ in range(s)]
    # One defect somewhere: a value, a shape, a dtype or the max range.
    defect = data.draw(st.sampled_from(["origin", "angle", "range", "shape", "dtype", "max_range", "none"]))
    i = data.draw(st.integers(0, s - 1))
    if defect == "origin":
        origins[i] = [data.draw(st.one_of(any_float, st.floats(-1e9, 1e9))), data.draw(any_float)]
    elif defect == "angle" and b:
        angles[i][data.draw(st.integers(0, b - 1))] = data.draw(st.sampled_from([math.nan, math.inf, -math.inf]))
    elif defect == "range" and b:
        ranges[i][data.draw(st.integers(0, b - 1))] = data.draw(st.sampled_from([math.nan, -1.0, -math.inf, -1e-300]))
    elif defect == "shape":
        ranges = [row + [1.0] for row in ranges]
    max_range = data.draw(st.one_of(st.floats(0.1, 40), any_float)) if defect == "max_range" else 20.0
    o = np.array(origins, dtype=np.float64)
    a = np.array(angles, dtype=np.float64).reshape(s, b)
    r = np.array(ranges, dtype=np.float64).reshape(s, -1)
    if defect == "dtype":
        a = a.astype(str)
    grid = gridnav.LogOddsGrid(g)
    try:
        gridnav.ScanInserter(MODEL, mode).insert_scans(grid, o, a, r, max_range)
    except INPUT_ERRORS as exc:
        assert str(exc).startswith(("insert_scans", "ScanInserter")), str(exc)
        assert not grid.known_mask().any(), "a refused batch changed the grid"
        return
    check_invariants(grid, o, max_range)


@settings(max_examples=400)
@given(g=extreme_geometries(), data=st.data(), mode=st.sampled_from(["per-scan", "per-beam"]))
def test_scans_on_grids_anywhere_stay_inside_the_grid(g, data, mode):
    tried()
    if g is None:
        return
    origin = point_in(data.draw, g)
    b = data.draw(st.integers(1, 6))
    angles = data.draw(st.lists(st.floats(-1e6, 1e6), min_size=b, max_size=b))
    ranges = data.draw(st.lists(st.one_of(st.floats(0, 1e308), st.just(math.inf), st.just(0.0)), min_size=b, max_size=b))
    max_range = data.draw(st.floats(1e-300, 1e308))
    grid = gridnav.LogOddsGrid(g)
    gridnav.insert_scan(grid, MODEL, origin, angles, ranges, max_range, mode)
    lo = grid.log_odds
    assert np.all((lo >= grid.clamp_min) & (lo <= grid.clamp_max))
    ends = [(origin[0] + 0.5 * g.resolution, origin[1])] if g.contains_point(origin[0] + 0.5 * g.resolution, origin[1]) else []
    endpoints = np.array([*ends, *[(origin[0] + r * math.cos(a), origin[1] + r * math.sin(a))
                                   for a, r in zip(angles, ranges) if math.isfinite(r)]], dtype=np.float64).reshape(-1, 2)
    endpoints = endpoints[np.all(np.isfinite(endpoints), axis=1)]
    gridnav.insert_scan_endpoints(grid, MODEL, origin, endpoints, max_range, mode)
    cells, entry, _ = gridnav.cast_ray(g, origin, gridnav.direction_from_degrees(angles[0]), max_range)
    assert len(cells) <= g.width + g.height
