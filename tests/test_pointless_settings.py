"""Settings that make a run pointless are not refused (they can be deliberate) but warned about, with
why: a goal bias of 1 when the straight line to the goal is blocked, a step below the cell size."""

import warnings

import pytest

import gridnav
from gridnav.cli import main


@pytest.fixture(scope="module")
def world(canonical):
    return gridnav.build_world(canonical.world)


def _no_warning(fn):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return fn()


def test_goal_bias_one_toward_a_blocked_line_warns_and_finds_nothing(world, canonical):
    start, goal = canonical.planning.start, canonical.planning.goal
    with pytest.warns(gridnav.PointlessSettingWarning,
                      match=r"goal_bias 1 samples only the goal, and the straight line from \(70, 422\) to "
                            r"\(658, 435\) is blocked"):
        result = gridnav.plan(world, start, goal, goal_bias=1.0, max_iterations=2000)
    assert not result.solved  # what the warning announced


@pytest.mark.parametrize("planner", ["rrt", "rrt-star", "informed-rrt-star"])
def test_goal_bias_one_on_a_clear_line_is_not_warned(world, planner):
    result = _no_warning(lambda: gridnav.plan(world, (100, 100), (200, 120), planner=planner, goal_bias=1.0,
                                              max_iterations=500))
    assert result.solved


def test_planners_without_a_goal_bias_are_not_warned(world, canonical):
    start, goal = canonical.planning.start, canonical.planning.goal
    result = _no_warning(lambda: gridnav.plan(world, start, goal, planner="rrt-connect", goal_bias=1.0))
    assert result.solved


def test_a_step_below_the_cell_size_warns_with_the_factor(world):
    with pytest.warns(gridnav.PointlessSettingWarning, match=r"step 0.25 is below the cell size 1: .* about 4x"):
        gridnav.Planner(world, step=0.25)
    _no_warning(lambda: gridnav.Planner(world, step=1.0))
    _no_warning(lambda: gridnav.Planner(world, step=0.25, planner="any-angle"))  # no steps at all


def test_a_bad_query_raises_the_planners_own_error_not_a_warning(world):
    with pytest.raises(ValueError, match="outside"):
        _no_warning(lambda: gridnav.plan(world, (5000, 5000), (200, 120), goal_bias=1.0))


def test_the_command_line_prints_the_warning_as_one_line(tmp_path, capsys):
    assert main(["plan", "--out", str(tmp_path / "out"), "--goal-bias", "1", "--max-iterations", "500"]) == 1
    err = capsys.readouterr().err.splitlines()
    warned = [line for line in err if "warning" in line]
    assert len(warned) == 1 and warned[0].startswith("gridnav: warning: Planner: goal_bias 1 samples only the goal")
