// The exact shortcut: never longer, never through an occupied cell (the exact check and an independent
// brute-force one), the ends kept, deterministic, and the planner's own result unchanged by it.
#include <doctest/doctest.h>

#include <random>

#include "gridnav/path_shortcut.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/segment_check.hpp"
#include "gridnav/traversal.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

namespace {

Points2 points(std::initializer_list<Vector2> list) {
    Points2 p(static_cast<Eigen::Index>(list.size()), 2);
    Eigen::Index i = 0;
    for (const Vector2& v : list) p.row(i++) = v.transpose();
    return p;
}

// Brute force, independent of the traversal: every occupied cell's open square against each segment
// (Liang-Barsky clipping of the segment to the square).
bool segment_enters_occupied(const OccupancyGrid& grid, const Vector2& a, const Vector2& b) {
    const GridGeometry& g = grid.geometry();
    for (int iy = 0; iy < g.height(); ++iy) {
        for (int ix = 0; ix < g.width(); ++ix) {
            if (!grid.occupied_unchecked(Cell{ix, iy})) continue;
            const double lo[2] = {g.origin_x() + ix * g.resolution(), g.origin_y() + iy * g.resolution()};
            double t0 = 0.0, t1 = 1.0;
            bool inside = true;
            for (int k = 0; k < 2 && inside; ++k) {
                const double d = b[k] - a[k];
                const double hi = lo[k] + g.resolution();
                if (d == 0.0) {
                    inside = a[k] > lo[k] && a[k] < hi;
                } else {
                    const double u = (lo[k] - a[k]) / d, v = (hi - a[k]) / d;
                    t0 = std::max(t0, std::min(u, v));
                    t1 = std::min(t1, std::max(u, v));
                }
            }
            if (inside && t0 < t1) return true;
        }
    }
    return false;
}

}  // namespace

TEST_CASE("shortcut_path straightens a zigzag in free space and bends only where a wall makes it") {
    OccupancyGrid g(GridGeometry(20, 20, 1.0, 0.0, 0.0));
    std::mt19937_64 rng(1);
    const Points2 zigzag = points({{1.5, 1.5}, {4, 8}, {6, 2}, {9, 9}, {12.5, 3.5}});
    const Points2 straight = shortcut_path(g, zigzag, rng);
    REQUIRE(straight.rows() == 2);
    CHECK(Vector2(straight.row(0).transpose()) == Vector2(1.5, 1.5));
    CHECK(Vector2(straight.row(1).transpose()) == Vector2(12.5, 3.5));
    // A wall x = 10, y in [0, 15): the way round passes its end at (10..11, 15).
    g.add_rectangle(10, 0, 10, 14);
    const Points2 around = points({{2.5, 2.5}, {2.5, 18.5}, {18.5, 18.5}, {18.5, 2.5}});
    const Points2 shorter = shortcut_path(g, around, rng);
    CHECK(polyline_length(shorter) < polyline_length(around) - 10.0);
    for (Eigen::Index i = 1; i < shorter.rows(); ++i) {
        CHECK(segment_is_free(g, shorter.row(i - 1).transpose(), shorter.row(i).transpose()));
        CHECK_FALSE(segment_enters_occupied(g, shorter.row(i - 1).transpose(), shorter.row(i).transpose()));
    }
    // Two points or one: nothing to do.
    CHECK(shortcut_path(g, points({{2.5, 2.5}, {2.5, 9.5}}), rng).rows() == 2);
    CHECK(shortcut_path(g, points({{2.5, 2.5}}), rng).rows() == 1);
}

TEST_CASE("the planners' shortcut: never longer, always free, reported apart, the planner's result unchanged") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar, PlannerType::RrtConnect,
                             PlannerType::InformedRrtStar, PlannerType::AnyAngle}) {
        for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
            CAPTURE(planner_type_name(type));
            CAPTURE(seed);
            PlannerOptions o = test::options(type, seed, 1500);
            const PlannerResult plain = plan(world, kStart, kGoal, o);
            CHECK_FALSE(plain.shortcut.has_value());  // no shortcut, no report of one
            o.shortcut = true;
            const PlannerResult cut = plan(world, kStart, kGoal, o);
            test::check_solution(world, cut, kStart, kGoal);
            REQUIRE(cut.shortcut.has_value());
            CHECK(cut.shortcut->path_before == plain.path);
            CHECK(cut.shortcut->length_before == plain.path_length);
            CHECK(cut.path_length <= plain.path_length);
            CHECK(cut.path_length >= 617.4914852);  // never below the optimum
            CHECK(cut.shortcut->time_s > 0.0);
            CHECK(test::improvements(cut).size() == test::improvements(plain).size());
            CHECK(test::same_arrays(cut.tree, plain.tree));  // the tree is the planner's alone
            for (Eigen::Index i = 1; i < cut.path.rows(); ++i) {
                CHECK_FALSE(segment_enters_occupied(world, cut.path.row(i - 1).transpose(), cut.path.row(i).transpose()));
            }
            const PlannerResult again = plan(world, kStart, kGoal, o);
            CHECK(again.path == cut.path);
            if (type != PlannerType::AnyAngle) CHECK(cut.path_length < plain.path_length);
        }
    }
}
