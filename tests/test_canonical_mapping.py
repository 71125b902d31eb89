"""The canonical scenario's maps, checked against values worked out by hand.

Cells are named by the assignment's indices (x, y); the arrays are indexed [step, y - 1, x - 1].
The constant model stores float32 values: one free update is float32(-0.7), one hit float32(0.9).
"""

import numpy as np
import pytest

import gridnav

FREE = np.float32(-0.7)
HIT = np.float32(0.9)


def cell(log_odds, step, x, y):
    return log_odds[step - 1, y - 1, x - 1]


def test_shapes(canonical_run):
    assert canonical_run.log_odds.shape == (10, 1000, 1000)
    assert canonical_run.log_odds.dtype == np.float32
    np.testing.assert_array_equal(canonical_run.poses[0], [210, 300, 90])
    np.testing.assert_array_equal(canonical_run.poses[9], [540, 540, 315])


def test_step1_central_beam(canonical_run):
    # From (210, 300) facing east the beam crosses cells 210..249 and enters the face x = 249.5 of
    # cell 250 at distance 39.5 <= 50: 40 free cells, one hit, nothing behind it.
    lo = canonical_run.log_odds
    assert canonical_run.ranges[0, 6] == 39.5
    for x in range(210, 250):
        assert cell(lo, 1, x, 300) == FREE
    assert cell(lo, 1, 250, 300) == HIT
    assert cell(lo, 1, 251, 300) == 0.0
    assert cell(lo, 1, 209, 300) == 0.0


def test_step1_slanted_hits(canonical_run):
    # Beam at 90 +- 15 degrees reaches x = 249.5 at y = 300 +- 39.5 tan 15 = 300 +- 10.58 (range
    # 39.5 / cos 15 = 40.9 <= 50); +- 30 degrees at y = 300 +- 22.81 (range 45.6).
    lo = canonical_run.log_odds
    assert canonical_run.ranges[0, 7] == pytest.approx(39.5 / np.cos(np.radians(15)))
    for y in (311, 289, 323, 277):
        assert cell(lo, 1, 250, y) == HIT, y
    assert np.count_nonzero(lo[0] > 0) == 5  # +-45 degrees and beyond miss: 39.5 / cos 45 = 55.9 > 50


def test_step1_diagonal_miss_and_tie_rule(canonical_run):
    # The beam at compass 135 (south-east) from a cell centre runs through cell corners. It misses
    # (55.9 > 50); the point at distance 50, (245.36, 335.36), lies in cell (245, 335): not updated.
    # At each corner the walk steps in y first, so it visits (210+k, 301+k) and never (211+k, 300+k).
    lo = canonical_run.log_odds
    assert np.isinf(canonical_run.ranges[0, 9])
    assert cell(lo, 1, 245, 335) == 0.0
    assert cell(lo, 1, 244, 335) == FREE
    assert cell(lo, 1, 244, 334) == FREE
    assert cell(lo, 1, 245, 334) == 0.0
    assert cell(lo, 1, 230, 321) == FREE
    assert cell(lo, 1, 231, 320) == 0.0


def test_step9_central_beam_hits_the_corner(canonical_run):
    # From (215, 215) at compass 135 the diagonal reaches the corner cell (250, 250) at
    # distance 34.5 * sqrt(2) = 48.79 <= 50. By the tie rule the side cell (249, 250) is crossed
    # (free, not an obstacle cell) and (250, 249) is not; (251, 251) lies behind the hit.
    lo = canonical_run.log_odds
    assert canonical_run.ranges[8, 6] == pytest.approx(34.5 * np.sqrt(2))
    assert cell(lo, 8, 250, 250) == 0.0
    assert cell(lo, 9, 250, 250) == HIT
    assert cell(lo, 9, 249, 250) == FREE
    assert cell(lo, 9, 250, 249) == 0.0
    assert cell(lo, 9, 251, 251) == 0.0


def test_step10_overlaps_step6(canonical_run):
    # Step 6 at (540, 450) facing west: its south beam frees x = 540, y = 450..499 (the point at
    # distance 50 lies in cell 500). Step 10 at (540, 540) facing north-west: its north beam frees
    # y = 540 down to 491 (the point at 50 lies in cell 490). Both: y = 491..499 -> -1.4.
    lo = canonical_run.log_odds
    for y in range(491, 500):
        assert cell(lo, 9, 540, y) == FREE
        assert cell(lo, 10, 540, y) == FREE + FREE
    assert cell(lo, 10, 540, 500) == FREE
    assert cell(lo, 10, 540, 490) == FREE
    assert cell(lo, 9, 540, 500) == 0.0


def test_values_only_from_whole_updates(canonical_run):
    lo = canonical_run.log_odds[-1]
    seen = set(np.unique(lo).tolist())
    allowed = {0.0, float(FREE), float(HIT), float(FREE + FREE), float(FREE + HIT), float(HIT + HIT)}
    assert seen <= allowed, seen - allowed
    assert float(FREE + FREE) in seen


def test_nothing_behind_the_faces(canonical_run):
    # The obstacle is 250..500 in x and y. Its interior is never measured, and no obstacle cell is
    # ever measured free.
    lo = canonical_run.log_odds
    assert not lo[:, 250:499, 250:499].any()
    obstacle = lo[:, 249:500, 249:500]
    assert (obstacle >= 0).all()
    faces = np.count_nonzero(lo[-1, 249:500, 249:500] > 0)
    assert faces == np.count_nonzero(lo[-1] > 0)


def test_nothing_beyond_sensor_range(canonical_run):
    # A cell is crossed only if some part of it lies within 50 of a pose; its centre then lies
    # within 50 + sqrt(2)/2.
    ys, xs = np.mgrid[1:1001, 1:1001]
    known = canonical_run.log_odds[-1] != 0
    near = np.zeros_like(known)
    for x, y, _ in canonical_run.poses:  # ten poses
        near |= np.hypot(xs - x, ys - y) <= 50 + np.sqrt(0.5)
    assert known.any()
    assert not (known & ~near).any()


def test_each_step_changes_only_cells_near_its_pose(canonical_run):
    ys, xs = np.mgrid[1:1001, 1:1001]
    previous = np.zeros((1000, 1000), dtype=np.float32)
    for step in range(10):
        changed = canonical_run.log_odds[step] != previous
        x, y, _ = canonical_run.poses[step]
        assert changed.any()
        assert not (changed & (np.hypot(xs - x, ys - y) > 50 + np.sqrt(0.5))).any()
        previous = canonical_run.log_odds[step]


def test_faces_appear_step_by_step(canonical_run):
    lo = canonical_run.log_odds
    occupied = [np.count_nonzero(lo[s] > 0) for s in range(10)]
    assert occupied == sorted(occupied)
    assert occupied[0] > 0
    # Steps 1-2 see the west face (x = 250), 3-4 the north face (y = 250), 5-6 east (x = 500), 7-8 south.
    assert lo[1, 249:500, 249].max() > 0 and lo[1, 249, 250:500].max() == 0
    assert lo[3, 249, 249:500].max() > 0
    assert lo[5, 249:500, 499].max() > 0
    assert lo[7, 499, 249:500].max() > 0


def test_per_beam_mode_counts_every_beam(canonical):
    run = gridnav.run_mapping(canonical.with_mapping(mode="per-beam"))
    # All 13 beams start in the robot's cell: 13 free updates in float32.
    want = np.float32(0)
    for _ in range(13):
        want += FREE
    assert cell(run.log_odds, 1, 210, 300) == want
    assert cell(run.log_odds, 1, 250, 300) == HIT


def test_runs_are_identical(canonical):
    a = gridnav.run_mapping(canonical)
    b = gridnav.run_mapping(canonical)
    np.testing.assert_array_equal(a.log_odds, b.log_odds)
