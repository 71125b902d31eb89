"""The plan pictures: what each planner's figure draws, read back from the figure's artists (two trees
for RRT-Connect, a faint dense tree under a bold path, the goal radius only where a planner uses one,
the exact optimum's corners and no tree, the path before and after the shortcut)."""

import math

import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba
from matplotlib.patches import Circle

import gridnav
from gridnav.config import POINT_PLANNERS as PLANNERS  # a pose plan's picture: tests/test_pose_figures.py
from gridnav.io.planning_files import run_figure, write_planning_files
from gridnav.viz.plan_figures import SPARSE_STYLE, tree_junctions, tree_style

PNG = b"\x89PNG\r\n\x1a\n"
FAST = dict(time_limit=math.inf)  # the iteration budget decides, so the trees are reproducible


def planned(canonical, planner, **options):
    spec = canonical.with_planning(planner=planner, **{"max_iterations": 3000, **FAST, **options}).planning
    return gridnav.run_planning(canonical, spec)


def trees(ax):
    return [c for c in ax.collections if isinstance(c, LineCollection)]


def line(ax, prefix):
    found = [ln for ln in ax.get_lines() if ln.get_label().startswith(prefix)]
    assert len(found) == 1, [ln.get_label() for ln in ax.get_lines()]
    return found[0]


def legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def goal_circles(ax):
    return [p for p in ax.patches if isinstance(p, Circle)]


@pytest.fixture(scope="module")
def runs(canonical):
    return {p: planned(canonical, p) for p in PLANNERS}


def test_rrt_connect_draws_two_trees_in_two_colours(runs):
    run = runs["rrt-connect"]
    r = run.result
    ax = run_figure(run).axes[0]
    start_tree, goal_tree = trees(ax)
    assert len(start_tree.get_segments()) == len(r.tree.nodes) - 1 and len(goal_tree.get_segments()) == len(r.goal_tree.nodes) - 1
    np.testing.assert_array_equal(np.asarray(goal_tree.get_segments())[:, 0], r.goal_tree.nodes[r.goal_tree.parents[1:]])
    assert to_rgba(start_tree.get_edgecolor()[0]) != to_rgba(goal_tree.get_edgecolor()[0])
    texts = legend_texts(ax)
    assert f"start tree ({len(r.tree.nodes)} vertices)" in texts and f"goal tree ({len(r.goal_tree.nodes)} vertices)" in texts
    # Where the trees met: a vertex of the path in both trees, marked.
    joined = tree_junctions(r.path, r.tree.nodes, r.goal_tree.nodes)
    assert len(joined) == 1
    np.testing.assert_array_equal(np.column_stack(line(ax, "where the trees met").get_data()), joined)
    assert not goal_circles(ax)  # the goal tree is rooted at the goal: no goal radius


@pytest.mark.parametrize("planner", ["rrt", "rrt-star", "informed-rrt-star"])
def test_one_tree_and_the_goal_radius_for_the_planners_that_use_it(runs, planner):
    run = runs[planner]
    ax = run_figure(run).axes[0]
    (tree,) = trees(ax)
    assert len(tree.get_segments()) == run.result.tree.size - 1
    (circle,) = goal_circles(ax)
    assert circle.get_radius() == run.spec.goal_radius and tuple(circle.center) == run.spec.goal
    assert circle.zorder > tree.zorder  # drawn over the tree
    assert f"goal radius {run.spec.goal_radius:g}" in legend_texts(ax)


def test_a_dense_tree_is_faint_and_thin_under_a_bold_path(canonical, runs):
    run = planned(canonical, "rrt-star", max_iterations=30_000)
    assert run.result.tree.size > 25_000
    ax = run_figure(run).axes[0]
    (tree,) = trees(ax)
    path = line(ax, "path")
    assert tree.get_alpha() <= 0.25 and max(tree.get_linewidths()) <= 0.3
    assert path.get_linewidth() >= 2.5 and path.get_alpha() in (None, 1.0) and path.zorder > tree.zorder
    np.testing.assert_array_equal(np.column_stack(path.get_data()), run.result.path)
    # Its legend entry shows the tree's colour in full.
    handle = ax.get_legend().legend_handles[legend_texts(ax).index(f"tree ({run.result.tree.size} vertices)")]
    assert handle.get_alpha() == 1.0
    # A sparse tree keeps the plain style; the style only fades as the tree grows.
    sparse = run_figure(runs["rrt"]).axes[0]
    assert trees(sparse)[0].get_alpha() == SPARSE_STYLE[1]
    styles = [tree_style(n) for n in (10, 2000, 5000, 20_000, 50_000, 10**6)]
    assert all(a >= b for a, b in zip(styles, styles[1:])) and min(styles) > (0, 0)


def test_any_angle_draws_the_path_and_its_corners_and_no_tree(runs):
    run = runs["any-angle"]
    r = run.result
    ax = run_figure(run).axes[0]
    assert not trees(ax) and not goal_circles(ax)
    np.testing.assert_array_equal(np.column_stack(line(ax, "exact shortest path").get_data()), r.path)
    corners = np.column_stack(line(ax, "corners it bends at").get_data())
    np.testing.assert_array_equal(corners, r.path[1:-1])
    # On the canonical problem, the square's two lower corners (nudged 1e-6 into the free side).
    np.testing.assert_allclose(corners, [(249.5, 500.5), (500.5, 500.5)], atol=1e-5)
    assert "no tree" in ax.get_title() and "2 corners" in ax.get_title()


@pytest.mark.parametrize("planner", ["rrt", "rrt-connect", "any-angle"])
def test_the_shortcut_draws_the_path_before_dashed_and_after_bold(canonical, planner):
    run = planned(canonical, planner, shortcut=True)
    r = run.result
    ax = run_figure(run).axes[0]
    before, after = line(ax, "before the shortcut"), line(ax, "after the shortcut")
    np.testing.assert_array_equal(np.column_stack(before.get_data()), r.shortcut.path_before)
    np.testing.assert_array_equal(np.column_stack(after.get_data()), r.path)
    assert before.get_linestyle() == "--" and after.get_linestyle() == "-"
    assert after.get_linewidth() > before.get_linewidth() and after.zorder > before.zorder
    assert f"({r.shortcut.length_before:.2f} long)" in before.get_label()
    assert "after the shortcut" in ax.get_title()


def test_the_files_of_each_planner(tmp_path, runs):
    for planner, run in runs.items():
        stem = planner.replace("-", "_")
        written = {p.name for p in write_planning_files(run, tmp_path, stem, optimum=617.49)}
        anytime = planner in ("rrt-star", "informed-rrt-star")
        assert written == {f"{stem}.png", f"{stem}.json"} | ({f"{stem}_convergence.png"} if anytime else set())
        for name in written - {f"{stem}.json"}:
            assert (tmp_path / name).read_bytes()[:8] == PNG


def test_the_convergence_plot_of_informed_rrt_star(runs):
    from gridnav.viz.plan_figures import convergence_figure

    r = runs["informed-rrt-star"].result
    fig = convergence_figure(r.convergence, r.iterations, r.elapsed_s, 617.49, "Informed RRT*: best path length")
    by_iteration, by_time = fig.axes
    best = by_iteration.get_lines()[0]
    np.testing.assert_array_equal(np.asarray(best.get_ydata())[:-1], r.convergence[:, 2])
    assert by_time.get_xscale() == "log" and any("optimum 617.49" in t.get_text()
                                                   for t in by_iteration.get_legend().get_texts())
