// The any-angle optimum: lengths worked out by hand on small maps and on the canonical world, no path
// to an enclosed goal, and bad ends refused.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "canonical_world.hpp"
#include "gridnav/any_angle_optimum.hpp"
#include "gridnav/segment_check.hpp"

using namespace gridnav;

namespace {

// 10 x 5 cells of size 1 from the origin; a wall in column 5 except for a gap in row 2.
OccupancyGrid wall_with_gap() {
    OccupancyGrid g(GridGeometry(10, 5, 1.0, 0.0, 0.0));
    for (int iy = 0; iy < 5; ++iy) {
        if (iy != 2) g.set_occupied(Cell{5, iy}, true);
    }
    return g;
}

void check_path(const OccupancyGrid& grid, const AnyAngleOptimum& a, const Vector2& start, const Vector2& goal) {
    REQUIRE(a.path.rows() >= 2);
    CHECK(Vector2(a.path.row(0).transpose()) == start);
    CHECK(Vector2(a.path.row(a.path.rows() - 1).transpose()) == goal);
    double length = 0.0;
    for (Eigen::Index i = 1; i < a.path.rows(); ++i) {
        REQUIRE(segment_is_free(grid, a.path.row(i - 1).transpose(), a.path.row(i).transpose()));
        length += (a.path.row(i) - a.path.row(i - 1)).norm();
    }
    CHECK(length == doctest::Approx(a.length).epsilon(1e-14));
}

}  // namespace

TEST_CASE("any_angle_optimum: through the gap of a wall, bending at the gap's two upper corners") {
    const OccupancyGrid g = wall_with_gap();
    const Vector2 start(1.5, 0.5), goal(8.5, 0.5);
    const AnyAngleOptimum a = any_angle_optimum(g, start, goal);
    check_path(g, a, start, goal);
    // (1.5, 0.5) -> (5, 2) -> (6, 2) -> (8.5, 0.5): sqrt(3.5^2 + 1.5^2) + 1 + sqrt(2.5^2 + 1.5^2).
    const double want = std::sqrt(14.5) + 1.0 + std::sqrt(8.5);
    CHECK(a.length >= want);
    CHECK(a.length == doctest::Approx(want).epsilon(1e-6));
    REQUIRE(a.path.rows() == 4);
    CHECK(a.path(1, 0) == doctest::Approx(5.0).epsilon(1e-6));
    CHECK(a.path(1, 1) == doctest::Approx(2.0).epsilon(1e-6));
    CHECK(a.path(2, 0) == doctest::Approx(6.0).epsilon(1e-6));
    CHECK(a.path(2, 1) == doctest::Approx(2.0).epsilon(1e-6));
    // The wall's ends at the gap and the map's border: the four corners at the gap are convex.
    CHECK(a.corners == 4);
    CHECK(a.segment_checks > 0);

    // In plain sight: the straight segment, no corner.
    const AnyAngleOptimum straight = any_angle_optimum(g, Vector2(0.5, 0.5), Vector2(4.5, 4.5));
    CHECK(straight.path.rows() == 2);
    CHECK(straight.length == doctest::Approx(std::sqrt(32.0)).epsilon(1e-15));
}

TEST_CASE("any_angle_optimum: an enclosed goal is unreachable, bad ends throw") {
    OccupancyGrid g = wall_with_gap();
    g.set_occupied(Cell{5, 2}, true);  // the gap closed: the right half is cut off
    const AnyAngleOptimum a = any_angle_optimum(g, Vector2(1.5, 0.5), Vector2(8.5, 0.5));
    CHECK(a.length == std::numeric_limits<double>::infinity());
    CHECK(a.path.rows() == 0);
    CHECK(a.path.cols() == 2);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH_AS(any_angle_optimum(g, Vector2(5.5, 0.5), Vector2(8.5, 0.5)),
                         "any_angle_optimum: start (5.5, 0.5) lies on an occupied cell", std::invalid_argument);
    CHECK_THROWS_WITH_AS(any_angle_optimum(g, Vector2(1.5, 0.5), Vector2(10.5, 0.5)),
                         "any_angle_optimum: goal (10.5, 0.5) lies outside the map (10 x 5 cells)",
                         std::invalid_argument);
    CHECK_THROWS_WITH_AS(any_angle_optimum(g, Vector2(nan, 0.5), Vector2(8.5, 0.5)),
                         "any_angle_optimum: start must be finite, got (nan, 0.5)", std::invalid_argument);
}

TEST_CASE("any_angle_optimum: the canonical problem passes the square's two corners at y = 500.5") {
    const OccupancyGrid world = test::canonical_world();
    const Vector2 start(70, 422), goal(658, 435);
    const AnyAngleOptimum a = any_angle_optimum(world, start, goal);
    check_path(world, a, start, goal);
    // The square covers (249.5 .. 500.5)^2.
    const double want = std::hypot(179.5, 78.5) + 251.0 + std::hypot(157.5, 65.5);
    CHECK(a.length >= want);
    CHECK(a.length - want < 1e-5);
    CHECK(std::round(a.length * 100.0) / 100.0 == 617.49);
    REQUIRE(a.path.rows() == 4);
    CHECK(a.path(1, 0) == doctest::Approx(249.5));
    CHECK(a.path(2, 0) == doctest::Approx(500.5));
    CHECK(a.path(1, 1) == doctest::Approx(500.5));
    CHECK(a.corners == 4);
}
