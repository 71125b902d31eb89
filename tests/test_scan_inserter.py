"""The reusable ScanInserter, the batch calls, and the endpoint boundary rule, through Python."""

import threading

import numpy as np
import pytest

from gridnav import _core

MAX_RANGE = 30.0


def random_world(geometry, rng, obstacles=60):
    world = _core.OccupancyGrid(geometry)
    (ox, oy), res = geometry.origin, geometry.resolution
    for _ in range(obstacles):
        x, y = ox + rng.uniform(0, geometry.width) * res, oy + rng.uniform(0, geometry.height) * res
        w, h = rng.uniform(1, 10, size=2) * res
        world.add_rectangle(x, y, x + w, y + h)
    return world


def random_scans(world, rng, scans=25, beams=36):
    """Simulated polar scans from free points, some ranges replaced by misses and short returns."""
    g = world.geometry
    (ox, oy), res = g.origin, g.resolution
    fan = _core.BeamFan(beams, 360.0 / beams, MAX_RANGE)
    poses = []
    while len(poses) < scans:
        x, y = ox + rng.uniform(0, g.width) * res, oy + rng.uniform(0, g.height) * res
        if world.is_free_point(x, y):
            poses.append((x, y, rng.uniform(0, 360)))
    poses = np.array(poses)
    ranges = fan.simulate_many(world, poses)
    angles = np.stack([fan.angles_deg(h) for h in poses[:, 2]])
    u = rng.uniform(size=ranges.shape)
    ranges = np.where(u < 0.1, rng.uniform(0, MAX_RANGE, size=ranges.shape), ranges)
    ranges = np.where((u >= 0.1) & (u < 0.15), 2 * MAX_RANGE, ranges)
    return poses[:, :2].copy(), angles, ranges


def as_endpoints(origins, angles, ranges, rng):
    """The beams as endpoints (a simulated hit lies on the boundary of the cell it enters), ragged:
    each scan keeps a random number of its beams, some none."""
    rad = np.radians(angles)
    length = np.where(np.isfinite(ranges), ranges, 2 * MAX_RANGE)
    ends = origins[:, None, :] + length[..., None] * np.stack([np.cos(rad), np.sin(rad)], axis=-1)
    keep = rng.integers(0, angles.shape[1] + 1, size=len(origins))
    keep[::6] = 0
    endpoints = np.concatenate([ends[i, : keep[i]] for i in range(len(origins))]).reshape(-1, 2)
    offsets = np.concatenate([[0], np.cumsum(keep)]).astype(np.int64)
    return endpoints, offsets


@pytest.fixture(scope="module")
def scene():
    rng = np.random.default_rng(2024)
    geometry = _core.GridGeometry(160, 120, 0.37, (0.3, -1.7))
    world = random_world(geometry, rng)
    origins, angles, ranges = random_scans(world, rng)
    endpoints, offsets = as_endpoints(origins, angles, ranges, rng)
    return geometry, origins, angles, ranges, endpoints, offsets


def stats(s):
    return (s.free_updates, s.occupied_updates)


@pytest.mark.parametrize("mode", ["per-scan", "per-beam"])
def test_reused_inserter_equals_the_batch_call_polar(scene, mode):
    geometry, origins, angles, ranges, _, _ = scene
    model = _core.SensorModel()
    inserter = _core.ScanInserter(model, mode)
    reused, batch, method = (_core.LogOddsGrid(geometry) for _ in range(3))
    total = np.zeros(2, dtype=np.int64)
    for i in range(len(origins)):
        total += stats(inserter.insert_scan(reused, origins[i], angles[i], ranges[i], MAX_RANGE))
    s_batch = _core.insert_scans(batch, model, origins, angles, ranges, MAX_RANGE, mode=mode)
    s_method = _core.ScanInserter(model, mode).insert_scans(method, origins, angles, ranges, MAX_RANGE)
    np.testing.assert_array_equal(reused.log_odds, batch.log_odds)
    np.testing.assert_array_equal(method.log_odds, batch.log_odds)
    assert tuple(total) == stats(s_batch) == stats(s_method)
    assert s_batch.occupied_updates > 50 and s_batch.free_updates > 10 * s_batch.occupied_updates
    assert inserter.scratch_bytes > 0 or mode == "per-beam"


@pytest.mark.parametrize("mode", ["per-scan", "per-beam"])
def test_reused_inserter_equals_the_batch_call_endpoints(scene, mode):
    geometry, origins, _, _, endpoints, offsets = scene
    model = _core.SensorModel()
    inserter = _core.ScanInserter(model, mode)
    reused, batch, method = (_core.LogOddsGrid(geometry) for _ in range(3))
    total = np.zeros(2, dtype=np.int64)
    for i in range(len(origins)):
        scan = endpoints[offsets[i] : offsets[i + 1]]
        total += stats(inserter.insert_scan_endpoints(reused, origins[i], scan, MAX_RANGE))
    s_batch = _core.insert_endpoint_scans(batch, model, origins, endpoints, offsets, MAX_RANGE, mode=mode)
    s_method = _core.ScanInserter(model, mode).insert_endpoint_scans(method, origins, endpoints, offsets, MAX_RANGE)
    np.testing.assert_array_equal(reused.log_odds, batch.log_odds)
    np.testing.assert_array_equal(method.log_odds, batch.log_odds)
    assert tuple(total) == stats(s_batch) == stats(s_method)
    assert s_batch.occupied_updates > 50


def test_per_scan_and_per_beam_differ_where_beams_share_cells(scene):
    geometry, origins, angles, ranges, _, _ = scene
    a, b = _core.LogOddsGrid(geometry), _core.LogOddsGrid(geometry)
    _core.ScanInserter(_core.SensorModel(), "per-scan").insert_scans(a, origins, angles, ranges, MAX_RANGE)
    _core.ScanInserter(_core.SensorModel(), "per-beam").insert_scans(b, origins, angles, ranges, MAX_RANGE)
    # Every beam of a scan starts in its origin's cell: per-beam frees it many times, per-scan once.
    assert (a.log_odds != b.log_odds).sum() > len(origins)
    np.testing.assert_array_equal(a.known_mask(), b.known_mask())


# --- the endpoint boundary rule ---


def boundary(origin, resolution, k):
    """A float64 coordinate whose grid coordinate (v - origin) / resolution is exactly k, as the grid
    computes it, or None: some boundaries have no double on them."""
    up = down = origin + k * resolution
    for _ in range(200):
        for c in (up, down):
            if (c - origin) / resolution == k:
                return float(c)
        up, down = np.nextafter(up, np.inf), np.nextafter(down, -np.inf)
    return None


def boundary_endpoints(geometry, rng, count):
    """(origin, endpoint, axis) triples with the endpoint exactly on a vertical (axis 0) or
    horizontal (axis 1) cell boundary, the other coordinate well inside a cell."""
    (ox, oy), res = geometry.origin, geometry.resolution
    out = []
    while len(out) < count:
        o = np.array([ox, oy]) + (rng.uniform(20, 60, size=2) + 0.5) * res
        o += rng.uniform(-0.4, 0.4, size=2) * res
        cell = np.floor((o - (ox, oy)) / res).astype(int)
        axis = int(rng.integers(0, 2))
        k = cell[axis] + int(rng.integers(-15, 17))
        b = boundary((ox, oy)[axis], res, k)
        if b is None:
            continue
        e = o + rng.uniform(-15, 15, size=2) * res
        frac = (e[1 - axis] - (ox, oy)[1 - axis]) / res % 1.0
        if not 0.01 < frac < 0.99:
            continue
        e[axis] = b
        out.append((o, e, axis))
    return out


def test_endpoint_on_a_boundary_ends_in_the_cell_the_beam_enters():
    geometry = _core.GridGeometry(90, 90, 0.37, (0.3, -1.7))
    model = _core.SensorModel()
    rng = np.random.default_rng(7)
    (ox, oy), res = geometry.origin, geometry.resolution
    signs = {-1: 0, 1: 0}
    for o, e, axis in boundary_endpoints(geometry, rng, 150):
        for mode in _core.INSERT_MODES:
            grid = _core.LogOddsGrid(geometry)
            s = _core.insert_scan_endpoints(grid, model, o, e[None, :], 100.0, mode=mode)
            assert s.occupied_updates == 1
            occupied = np.argwhere(grid.log_odds == model.l_occ)
            assert len(occupied) == 1
            iy, ix = occupied[0]
            # The cell the beam enters at e: that of a point a millionth of a cell beyond it.
            beyond = e + np.sign(e - o) * 1e-6 * res
            assert (ix, iy) == geometry.world_to_cell(*beyond)
            # The free cells are the traversal's cells before it: |E - o|_1 of them.
            steps = sum(abs(np.array((ix, iy)) - geometry.world_to_cell(*o)))
            cells, _, _ = _core.cast_ray(geometry, o, e - o, float(np.hypot(*(e - o))) + 2 * res)
            want = {(int(c[0]), int(c[1])) for c in cells[:steps]}
            got = {(int(c[1]), int(c[0])) for c in np.argwhere(grid.log_odds == model.l_free)}
            assert got == want and s.free_updates == steps
        signs[int(np.sign(e[axis] - o[axis]))] += 1
    assert signs[-1] > 30 and signs[1] > 30


def test_endpoint_on_a_corner_ends_in_the_diagonal_cell():
    geometry = _core.GridGeometry(40, 40, 1.0, (0.5, 0.5))
    model = _core.SensorModel()
    for sx in (-1, 1):
        for sy in (-1, 1):
            grid = _core.LogOddsGrid(geometry)
            o = np.array([20.0, 20.0])
            e = o + (4.5 * sx, 4.5 * sy)  # a corner: both coordinates on boundaries
            _core.insert_scan_endpoints(grid, model, o, [e], 50.0)
            want = (19 + 5 * sx, 19 + 5 * sy)
            assert grid.get_log_odds(*want) == pytest.approx(model.l_occ)
            assert (grid.log_odds == model.l_occ).sum() == 1
            # Ties step in y first: the cell beside E in y is freed, the one beside it in x is not.
            assert grid.get_log_odds(want[0] - sx, want[1]) == pytest.approx(model.l_free)
            assert grid.get_log_odds(want[0], want[1] - sy) == 0.0


# --- errors: ValueError or TypeError naming the argument, the grid untouched ---


@pytest.fixture
def small():
    geometry = _core.GridGeometry(50, 40, 1.0, (0.0, 0.0))
    origins = np.array([[5.0, 5.0], [20.0, 20.0], [30.0, 10.0]])
    endpoints = np.array([[9.0, 5.0], [5.0, 1.5], [20.0, 28.0], [25.0, 10.0], [30.0, 2.0]])
    return _core.LogOddsGrid(geometry), origins, endpoints


@pytest.mark.parametrize(
    "offsets, match",
    [
        ([0, 2, 5], r"offsets has 3 values, need one per scan and one more: 4"),
        ([0, 2, 3, 4, 5], r"offsets has 5 values"),
        ([1, 2, 3, 5], r"offsets\[0\] = 1 must be 0"),
        ([0, 3, 2, 5], r"offsets\[2\] = 2 < offsets\[1\] = 3"),
        ([0, 2, 3, 4], r"offsets\[3\] = 4 must equal the number of endpoints, 5"),
        ([0, 2, 3, 7], r"offsets\[3\] = 7 must equal"),
        ([[0, 2, 3, 5]], r"offsets must have shape \(N\)"),
    ],
)
def test_insert_endpoint_scans_rejects_bad_offsets(small, offsets, match):
    grid, origins, endpoints = small
    with pytest.raises(ValueError, match=r"^insert_endpoint_scans: " + match):
        _core.insert_endpoint_scans(grid, _core.SensorModel(), origins, endpoints, offsets, 10.0)
    with pytest.raises(ValueError, match=match):
        _core.ScanInserter(_core.SensorModel()).insert_endpoint_scans(grid, origins, endpoints, offsets, 10.0)
    assert not grid.known_mask().any()


def test_insert_endpoint_scans_rejects_bad_arrays(small):
    grid, origins, endpoints = small
    model, offsets = _core.SensorModel(), np.array([0, 2, 3, 5])
    call = _core.insert_endpoint_scans
    with pytest.raises(TypeError, match="offsets must be an integer array"):
        call(grid, model, origins, endpoints, offsets.astype(float), 10.0)
    with pytest.raises(ValueError, match="endpoints must have shape"):
        call(grid, model, origins, endpoints[:, :1], offsets, 10.0)
    bad = endpoints.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"endpoints must be finite, got endpoints\[3, 1\] = nan"):
        call(grid, model, origins, bad, offsets, 10.0)
    outside = origins.copy()
    outside[1] = (1200, 5)
    with pytest.raises(ValueError, match=r"origins\[1\] = \(1200, 5\) lies outside the 50 x 40 grid"):
        call(grid, model, outside, endpoints, offsets, 10.0)
    with pytest.raises(ValueError, match="max_range must be > 0, got -1"):
        call(grid, model, origins, endpoints, offsets, -1.0)
    with pytest.raises(ValueError, match="mode"):
        call(grid, model, origins, endpoints, offsets, 10.0, mode="sideways")
    assert not grid.known_mask().any()
    # The same arrays, valid: all five beams are hits in distinct cells.
    assert call(grid, model, origins, endpoints, offsets, 10.0).occupied_updates == 5


def test_insert_scans_names_the_bad_scan_and_value(small):
    grid, origins, _ = small
    angles = np.zeros((3, 4))
    ranges = np.ones((3, 4))
    ranges[2, 1] = -0.5
    with pytest.raises(ValueError, match=r"^insert_scans: ranges\[2, 1\] = -0.5 must be >= 0"):
        _core.ScanInserter(_core.SensorModel(), "per_beam").insert_scans(grid, origins, angles, ranges, 10.0)
    assert not grid.known_mask().any()


def test_modes_and_properties():
    assert _core.INSERT_MODES == ("per-scan", "per-beam")
    model = _core.SensorModel(1.25, -0.5)
    for spelling, canonical in [("per-scan", "per-scan"), ("per_scan", "per-scan"), ("per_beam", "per-beam")]:
        inserter = _core.ScanInserter(model, spelling)
        assert inserter.mode == canonical
        assert (inserter.model.l_occ, inserter.model.l_free) == (1.25, -0.5)
    assert _core.ScanInserter(model).mode == "per-scan"
    with pytest.raises(ValueError, match=r"mode must be 'per-scan' or 'per-beam', got 'sideways'"):
        _core.ScanInserter(model, "sideways")
    # The module functions accept both spellings and agree.
    g = _core.GridGeometry(30, 30)
    a, b = _core.LogOddsGrid(g), _core.LogOddsGrid(g)
    args = ((10.5, 10.5), np.array([0.0, 45.0, 90.0]), np.array([5.0, np.inf, 3.0]), 8.0)
    assert stats(_core.insert_scan(a, model, *args, mode="per-scan")) == stats(_core.insert_scan(b, model, *args))
    np.testing.assert_array_equal(a.log_odds, b.log_odds)


def test_one_inserter_shared_by_threads_gives_the_sequential_result(scene):
    geometry, origins, angles, ranges, _, _ = scene
    inserter = _core.ScanInserter(_core.SensorModel(), "per-scan")
    reference = _core.LogOddsGrid(geometry)
    for _ in range(3):
        _core.insert_scans(reference, _core.SensorModel(), origins, angles, ranges, MAX_RANGE)
    grids = [_core.LogOddsGrid(geometry) for _ in range(4)]

    def work(grid):
        for _ in range(3):
            for i in range(len(origins)):
                inserter.insert_scan(grid, origins[i], angles[i], ranges[i], MAX_RANGE)

    threads = [threading.Thread(target=work, args=(g,)) for g in grids]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for g in grids:
        np.testing.assert_array_equal(g.log_odds, reference.log_odds)


# --- one rounding for rectangles, one rule for "known" ---


def test_cells_in_box_matches_the_centre_rule_and_add_rectangle():
    rng = np.random.default_rng(5)
    g = _core.GridGeometry(40, 30, 0.37, (0.3, -1.7))
    (ox, oy), res = g.origin, g.resolution
    centres_x = ox + (np.arange(g.width) + 0.5) * res
    centres_y = oy + (np.arange(g.height) + 0.5) * res
    empty = 0
    for _ in range(300):
        x0, y0 = rng.uniform(-2, 16), rng.uniform(-4, 10)
        x1, y1 = x0 + rng.uniform(0, 5), y0 + rng.uniform(0, 5)
        cols = np.flatnonzero((centres_x >= x0) & (centres_x <= x1))
        rows = np.flatnonzero((centres_y >= y0) & (centres_y <= y1))
        box, covered = g.cells_in_box(x0, y0, x1, y1), g.covered_box(x0, y0, x1, y1)
        world = _core.OccupancyGrid(g)
        count = world.add_rectangle(x0, y0, x1, y1)
        if len(cols) == 0 or len(rows) == 0:
            assert box is None and covered is None and count == 0
            empty += 1
            continue
        assert box == (cols[0], rows[0], cols[-1], rows[-1])
        assert count == len(cols) * len(rows) == world.cells.sum()
        assert world.cells[rows[0] : rows[-1] + 1, cols[0] : cols[-1] + 1].all()
        assert covered == pytest.approx((ox + cols[0] * res, oy + rows[0] * res,
                                         ox + (cols[-1] + 1) * res, oy + (rows[-1] + 1) * res))
    assert 0 < empty < 150
    with pytest.raises(ValueError, match="GridGeometry.cells_in_box: need x_min <= x_max"):
        g.cells_in_box(3, 0, 2, 1)
    with pytest.raises(ValueError, match="GridGeometry.covered_box: bounds must be finite"):
        g.covered_box(0, 0, np.inf, 1)


def test_known_mask_and_probabilities_follow_the_prior():
    g = _core.GridGeometry(20, 10)
    grid = _core.LogOddsGrid(g, prior_log_odds=0.25)
    grid.set_log_odds(3, 4, 1.0)
    grid.set_log_odds(5, 6, float(np.nextafter(np.float32(0.25), np.float32(1))))
    grid.set_log_odds(7, 8, 0.25)
    mask = grid.known_mask()
    np.testing.assert_array_equal(mask, grid.log_odds != np.float32(0.25))
    assert mask.sum() == 2 and mask[4, 3] and mask[6, 5] and not mask[8, 7]
    np.testing.assert_allclose(grid.probabilities(), 1 / (1 + np.exp(-grid.log_odds.astype(np.float64))), rtol=1e-15)
