#pragma once
// What the planner tests share: the canonical query, options whose iteration budget (not the clock)
// ends a run, the comparison of two results, the check of a solution, and the worlds that enclose the
// goal.
#include <doctest/doctest.h>

#include <limits>
#include <optional>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav::test {

inline const Vector2 kStart(70, 422);
inline const Vector2 kGoal(658, 435);

inline PlannerOptions options(PlannerType type, std::uint64_t seed, long long iterations = 3000) {
    PlannerOptions o;
    o.planner = type;
    o.seed = seed;
    o.max_iterations = iterations;
    o.time_limit_s = std::numeric_limits<double>::infinity();  // the iteration budget decides
    o.keep_running = planner_info(type).anytime;
    return o;
}

// The convergence of a sampling planner's run (each decrease of the best length); empty for a result
// without one (an exact search's, or a refused query's).
inline const std::vector<Improvement>& improvements(const PlannerResult& r) {
    static const std::vector<Improvement> none;
    return r.convergence ? *r.convergence : none;
}

inline bool same_arrays(const std::optional<TreeArrays>& a, const std::optional<TreeArrays>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || (a->nodes.rows() == b->nodes.rows() && a->nodes == b->nodes && a->parents == b->parents &&
                  a->costs == b->costs);
}

// The same trees, path and iteration count, bit for bit.
inline bool same_tree(const PlannerResult& a, const PlannerResult& b) {
    return same_arrays(a.tree, b.tree) && same_arrays(a.goal_tree, b.goal_tree) && a.path.rows() == b.path.rows() &&
           a.path == b.path && a.iterations == b.iterations;
}

inline double distance(const Vector2& a, const Vector2& b) { return (a - b).norm(); }

// The planner's own invariants: the ends exactly, every segment free in the direction travelled, the
// length, and the start tree's shape. The Python tests add an independent collision check.
inline void check_solution(const OccupancyGrid& world, const PlannerResult& r, const Vector2& start, const Vector2& goal) {
    REQUIRE(r.status == PlannerStatus::Solved);
    const Eigen::Index k = r.path.rows();
    REQUIRE(k >= 2);
    CHECK(Vector2(r.path.row(0).transpose()) == start);
    CHECK(Vector2(r.path.row(k - 1).transpose()) == goal);
    double length = 0.0;
    for (Eigen::Index i = 1; i < k; ++i) {
        const Vector2 a = r.path.row(i - 1).transpose();
        const Vector2 b = r.path.row(i).transpose();
        CHECK(segment_is_free(world, a, b));
        length += distance(a, b);
    }
    CHECK(r.path_length == doctest::Approx(length).epsilon(1e-12));
    CHECK(r.path_length >= distance(start, goal));
    if (!r.tree) return;  // "any-angle" grows no tree
    CHECK(r.tree->parents.size() == static_cast<std::size_t>(r.tree->nodes.rows()));
    CHECK(r.tree->parents[0] == -1);
    for (std::size_t i = 1; i < r.tree->parents.size(); ++i) {
        REQUIRE(r.tree->parents[i] >= 0);
        REQUIRE(r.tree->parents[i] < static_cast<long long>(r.tree->parents.size()));
    }
}

// The canonical world with a box of walls one cell thick around the goal.
inline OccupancyGrid goal_in_a_box() {
    OccupancyGrid world = canonical_world();
    world.add_rectangle(640, 420, 680, 420);
    world.add_rectangle(640, 450, 680, 450);
    world.add_rectangle(640, 420, 640, 450);
    world.add_rectangle(680, 420, 680, 450);
    return world;
}

// The canonical world with a diamond of cells around the goal that touch only at their corners: no
// straight segment passes between two of them (an exact corner crossing steps in y first), so a
// planner that let a path clip a corner would reach the goal.
inline OccupancyGrid goal_in_a_diamond() {
    OccupancyGrid world = canonical_world();
    const Cell g = world.geometry().world_to_cell(kGoal.x(), kGoal.y());
    constexpr int kRadius = 12;
    for (int t = 0; t < kRadius; ++t) {
        world.set_occupied(Cell{g.ix - kRadius + t, g.iy + t}, true);  // left to bottom
        world.set_occupied(Cell{g.ix + t, g.iy + kRadius - t}, true);  // bottom to right
        world.set_occupied(Cell{g.ix + kRadius - t, g.iy - t}, true);  // right to top
        world.set_occupied(Cell{g.ix - t, g.iy - kRadius + t}, true);  // top to left
    }
    return world;
}

}  // namespace gridnav::test
