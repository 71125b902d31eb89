"""A CARMEN log as ScanBatch es: angles in gridnav's convention, misses as +inf (the no-return value
and readings beyond max range), bounded batches of one beam count, the survey and the grid sizing
rule, and the schema's defaults (OctoMap's sensor model)."""

import math
from pathlib import Path

import numpy as np
import pytest

import gridnav
from gridnav.config import CarmenMappingConfig, ConfigError
from gridnav.config.carmen import OCTOMAP_SENSOR_MODEL
from gridnav.config.planner_settings import validated
from gridnav.formats.carmen import read_carmen_log
from gridnav.sources.carmen_scans import (
    carmen_scans,
    log_grid_geometry,
    miss_as_infinity,
    survey_carmen_log,
)
from gridnav.sources.sensor import sensor_model
from test_carmen_reader import ACES, FREIBURG, INTEL, flaser_line, robotlaser_line, write_log


def test_intel_batches_are_bounded_and_complete():
    batches = list(carmen_scans(INTEL, max_range=30.0, no_return=50.0, batch_size=256))
    assert [len(b) for b in batches] == [256, 256, 256, 142]
    assert [b.first for b in batches] == [0, 256, 512, 768]
    for b in batches:
        s = len(b)
        assert b.origins.shape == (s, 2) and b.angles_deg.shape == (s, 180)
        assert b.ranges.shape == (s, 180) and b.poses.shape == (s, 3)
        assert b.ranges.dtype == b.angles_deg.dtype == np.float64


def test_intel_angles_in_gridnavs_convention():
    first = next(iter(carmen_scans(INTEL, 30.0, 50.0)))
    theta = -0.354665  # the first scan's heading, radians counter-clockwise
    np.testing.assert_array_equal(first.poses[0], [0.600266, -0.0320327, theta])
    np.testing.assert_array_equal(first.origins[0], [0.600266, -0.0320327])
    expected = math.degrees(theta) + np.array([-90.0, 0.0, 89.0])
    np.testing.assert_allclose(first.angles_deg[0, [0, 90, 179]], expected, atol=1e-9)


def test_the_no_return_value_is_a_miss_whatever_the_max_range():
    as_logged = np.concatenate([s.ranges for s in read_carmen_log(INTEL)])
    mapped = np.concatenate([b.ranges.ravel() for b in carmen_scans(INTEL, max_range=100.0, no_return=50.0)])
    sentinel = as_logged == 81.83
    assert sentinel.sum() == 4172
    assert np.all(np.isinf(mapped[sentinel]))
    np.testing.assert_array_equal(mapped[~sentinel], as_logged[~sentinel])  # every real reading is kept (<= 25.38)


def test_readings_beyond_max_range_are_misses():
    as_logged = np.concatenate([s.ranges for s in read_carmen_log(INTEL)])
    mapped = np.concatenate([b.ranges.ravel() for b in carmen_scans(INTEL, max_range=10.0, no_return=50.0)])
    np.testing.assert_array_equal(np.isinf(mapped), as_logged > 10.0)
    assert np.any((as_logged > 10.0) & (as_logged < 30.0))


@pytest.mark.parametrize("log, value, count", [(ACES, 50.0, 620), (FREIBURG, 81.91, 12550), (FREIBURG, 81.83, 5)])
def test_the_default_no_return_rule_catches_every_logs_value(log, value, count):
    no_return = CarmenMappingConfig().no_return
    as_logged = np.concatenate([s.ranges for s in read_carmen_log(log)])
    mapped = np.concatenate([b.ranges.ravel() for b in carmen_scans(log, max_range=100.0, no_return=no_return)])
    at = as_logged == value
    assert at.sum() == count
    assert np.all(np.isinf(mapped[at]))


def test_robotlaser1_uses_its_own_maximum_and_the_lasers_pose(tmp_path):
    log = write_log(tmp_path / "robot.log", [robotlaser_line([1.0, 2.0, 20.0, 25.0, 3.0], maximum_range=20.0)])
    (batch,) = carmen_scans(log, max_range=100.0, no_return=50.0)
    np.testing.assert_array_equal(batch.ranges[0], [1.0, 2.0, np.inf, np.inf, 3.0])
    np.testing.assert_array_equal(batch.origins[0], [1.0, 2.0])
    np.testing.assert_allclose(batch.angles_deg[0], np.degrees(0.3 + np.array([-0.5, -0.25, 0.0, 0.25, 0.5])))


def test_miss_as_infinity_takes_the_smaller_of_the_two_maxima(tmp_path):
    lines = [robotlaser_line([10.0, 40.0, 60.0, 80.0], maximum_range=80.0),
             robotlaser_line([10.0, 40.0, 60.0, 80.0], maximum_range=35.0)]
    wide, narrow = read_carmen_log(write_log(tmp_path / "robot.log", lines))
    np.testing.assert_array_equal(miss_as_infinity(wide, 100.0, 50.0), [10.0, 40.0, np.inf, np.inf])
    np.testing.assert_array_equal(miss_as_infinity(wide, 100.0, 90.0), [10.0, 40.0, 60.0, np.inf])
    np.testing.assert_array_equal(miss_as_infinity(narrow, 100.0, 50.0), [10.0, np.inf, np.inf, np.inf])
    np.testing.assert_array_equal(miss_as_infinity(wide, 30.0, 90.0), [10.0, np.inf, np.inf, np.inf])


def test_a_batch_holds_one_beam_count(tmp_path):
    lines = [flaser_line([1.0] * 180)] * 3 + [robotlaser_line([1.0] * 5)] * 2 + [flaser_line([1.0] * 180)]
    log = write_log(tmp_path / "mixed.log", lines)
    batches = list(carmen_scans(log, 30.0, 50.0, batch_size=2))
    assert [(b.first, len(b), b.ranges.shape[1]) for b in batches] == [(0, 2, 180), (2, 1, 180), (3, 2, 5), (5, 1, 180)]


@pytest.mark.parametrize("size", [0, -1, 2.5, True])
def test_batch_size_must_be_a_positive_integer(size):
    with pytest.raises(ValueError, match="batch_size"):
        next(iter(carmen_scans(INTEL, 30.0, 50.0, batch_size=size)))


def test_the_survey_of_intel():
    survey = survey_carmen_log(INTEL)
    assert survey.scans == 910
    assert survey.beam_counts == (180,)
    assert survey.pose_min == (-9.22668, -22.1254)
    assert survey.pose_max == (16.545, 3.89881)


def test_a_log_without_laser_scans_is_an_error(tmp_path):
    log = write_log(tmp_path / "odom.log", ["ODOM 0 0 0 0 0 0 0.2 pippo 0.2\n"])
    with pytest.raises(ValueError, match=r"odom\.log: no laser scan .*2 ODOM"):
        survey_carmen_log(log)


def test_the_grid_sizing_rule_on_intel():
    geometry = log_grid_geometry(survey_carmen_log(INTEL), resolution=0.05, max_range=30.0, margin=1.0)
    # origin: the poses' lower-left corner less max range and margin; size: rounded up to whole cells
    ox, oy = geometry.origin
    assert ox == pytest.approx(-9.22668 - 31.0) and oy == pytest.approx(-22.1254 - 31.0)
    assert geometry.width == math.ceil((16.545 + 9.22668 + 62.0) / 0.05) == 1756
    assert geometry.height == math.ceil((3.89881 + 22.1254 + 62.0) / 0.05) == 1761
    assert geometry.resolution == 0.05


def test_the_grid_reaches_every_cell_a_beam_can(tmp_path):
    log = write_log(tmp_path / "one.log", [flaser_line([1.0] * 180, pose=(0.0, 0.0, 0.0))])
    geometry = log_grid_geometry(survey_carmen_log(log), resolution=0.1, max_range=2.0, margin=0.5)
    assert geometry.origin == pytest.approx((-2.5, -2.5))
    assert (geometry.width, geometry.height) == (50, 50)


@pytest.mark.parametrize("name, value", [("resolution", 0.0), ("max_range", -1.0), ("margin", -0.1),
                                         ("resolution", math.nan)])
def test_the_grid_sizing_rule_refuses_bad_values(name, value):
    options = {"resolution": 0.05, "max_range": 30.0, "margin": 1.0, name: value}
    with pytest.raises(ValueError, match=name):
        log_grid_geometry(survey_carmen_log(INTEL), **options)


def test_a_grid_too_large_is_refused_with_the_size():
    with pytest.raises(ValueError, match=r"1755\d+ x 1760\d+ cells at 5e-06 m .* needs .* of memory; the limit is "
                                         r".*coarser --resolution"):
        log_grid_geometry(survey_carmen_log(INTEL), resolution=5e-6, max_range=30.0, margin=1.0)


def test_the_schema_defaults_are_octomaps():
    config = CarmenMappingConfig()
    assert (config.resolution, config.max_range, config.no_return, config.mode, config.margin) == (
        0.05, 30.0, 50.0, "per-scan", 1.0)
    model = sensor_model(config.sensor_model)
    assert model.l_occ == pytest.approx(0.8473, abs=1e-4)  # OctoMap's prob_hit 0.7
    assert model.l_free == pytest.approx(-0.4055, abs=1e-4)  # prob_miss 0.4
    assert config.sensor_model.clamp_min == pytest.approx(gridnav.probability_to_log_odds(0.12))
    assert config.sensor_model.clamp_max == pytest.approx(gridnav.probability_to_log_odds(0.97))
    assert config.sensor_model is OCTOMAP_SENSOR_MODEL


def test_the_forward_form_of_octomaps_model_gives_the_same_numbers():
    # docs/conventions.md: l_occ = log(p(z=1|m=1) / p(z=1|m=0)), l_free = -log(p(z=0|m=0) / p(z=0|m=1))
    forward = gridnav.SensorModel.from_probabilities(7 / 15, 1 / 5)
    model = sensor_model(OCTOMAP_SENSOR_MODEL)
    assert forward.l_occ == pytest.approx(model.l_occ, rel=1e-6)
    assert forward.l_free == pytest.approx(model.l_free, rel=1e-6)


@pytest.mark.parametrize("changes, message", [
    ({"resolution": 0}, "resolution must be > 0"),
    ({"max_range": "30"}, "max_range must be a number"),
    ({"mode": "per_cell"}, "mode must be one of"),
    ({"skip_bad_lines": 1}, "skip_bad_lines must be"),
    ({"max_rnage": 3.0}, "did you mean max_range"),
    ({"sensor_model": {"l_occ": 1.0}}, "give either l_occ and l_free"),
])
def test_the_schema_is_strict(changes, message):
    with pytest.raises(ConfigError, match=message):
        validated(CarmenMappingConfig, changes, "test")


def test_a_sensor_model_from_probabilities_is_accepted():
    config = validated(CarmenMappingConfig, {"sensor_model": {"p_hit_given_occupied": 0.9, "p_hit_given_free": 0.2}},
                       "test")
    assert sensor_model(config.sensor_model).l_occ == pytest.approx(math.log(0.9 / 0.2))
