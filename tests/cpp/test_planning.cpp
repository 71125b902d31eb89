// RRT and RRT*: reproducibility, OMPL's GNAT against the linear oracle, budgets, statuses, and the
// exact edge check.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/segment_check.hpp"
#include "gridnav/traversal.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::check_solution;
using test::distance;
using test::kGoal;
using test::kStart;
using test::options;
using test::same_tree;

TEST_CASE("segment_is_free follows the exact traversal and its tie rule") {
    OccupancyGrid g(GridGeometry(4, 4, 1.0, 0.0, 0.0));
    // (0.5, 0.5) -> (1.5, 1.5) passes exactly through the corner (1, 1): y first, so it crosses
    // (0, 0), (0, 1), (1, 1) and not (1, 0).
    g.set_occupied(Cell{1, 0}, true);
    CHECK(segment_is_free(g, Vector2(0.5, 0.5), Vector2(1.5, 1.5)));
    g.set_occupied(Cell{1, 0}, false);
    g.set_occupied(Cell{0, 1}, true);
    CHECK_FALSE(segment_is_free(g, Vector2(0.5, 0.5), Vector2(1.5, 1.5)));
    // The end cell counts, a segment ending on a boundary ends in the cell it enters there, and an
    // end outside the grid is never free.
    CHECK_FALSE(segment_is_free(g, Vector2(0.5, 0.5), Vector2(0.5, 1.0)));
    CHECK(segment_is_free(g, Vector2(0.5, 0.5), Vector2(0.5, 0.999)));
    CHECK(segment_is_free(g, Vector2(2.5, 2.5), Vector2(2.5, 2.5)));
    CHECK_FALSE(segment_is_free(g, Vector2(2.5, 2.5), Vector2(4.5, 2.5)));
    CHECK_FALSE(segment_is_free(g, Vector2(2.5, 2.5), Vector2(std::nan(""), 2.5)));
}

TEST_CASE("segment_is_free agrees with cast_ray on random segments of the canonical world") {
    const OccupancyGrid world = test::canonical_world();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(200.0, 560.0);
    int blocked = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vector2 a(u(rng), u(rng));
        const Vector2 b = a + Vector2(u(rng) - 380.0, u(rng) - 380.0) * 0.2;
        if (!world.is_free_point(a.x(), a.y()) || !world.geometry().contains_point(b.x(), b.y())) continue;
        const double length = distance(a, b);
        if (length == 0.0) continue;
        const RayCells cells = cast_ray(world.geometry(), a, (b - a) / length, length, &world);
        const bool want = !cells.hit && world.is_free_point(b.x(), b.y());
        REQUIRE(segment_is_free(world, a, b) == want);
        blocked += want ? 0 : 1;
    }
    CHECK(blocked > 100);
}

TEST_CASE("RRT solves the canonical problem and the same seed gives the same tree, bit for bit") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar}) {
        const PlannerOptions o = options(type, 42);
        const PlannerResult a = plan(world, kStart, kGoal, o);
        const PlannerResult b = plan(world, kStart, kGoal, o);
        check_solution(world, a, kStart, kGoal);
        CHECK(same_tree(a, b));
        CHECK(test::improvements(a).size() == test::improvements(b).size());
        PlannerOptions other = o;
        other.seed = 43;
        const PlannerResult c = plan(world, kStart, kGoal, other);
        check_solution(world, c, kStart, kGoal);
        CHECK_FALSE(same_tree(a, c));
    }
}

// GNAT is built only once a tree outgrows the scan of its first vertices (detail::Tree::kScanUpTo):
// these trees cross that size, and Informed RRT*'s pruning shrinks them back across it.
TEST_CASE("GNAT and the linear scan give identical trees") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar, PlannerType::InformedRrtStar}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            PlannerOptions o = options(type, seed, 2500);
            o.keep_running = true;
            o.nearest = NearestNeighborsType::Linear;
            const PlannerResult linear = plan(world, kStart, kGoal, o);
            o.nearest = NearestNeighborsType::Gnat;
            const PlannerResult gnat = plan(world, kStart, kGoal, o);
            REQUIRE(linear.tree->nodes.rows() > 500);  // well past the scan
            CHECK(same_tree(linear, gnat));
        }
    }
    // SqrtApprox is approximate: it still plans, on its own deterministic answers.
    PlannerOptions o = options(PlannerType::Rrt, 5);
    o.nearest = NearestNeighborsType::SqrtApprox;
    const PlannerResult a = plan(world, kStart, kGoal, o);
    check_solution(world, a, kStart, kGoal);
    CHECK(same_tree(a, plan(world, kStart, kGoal, o)));
}

TEST_CASE("RRT stops at the first solution unless asked to keep running; RRT* improves") {
    const OccupancyGrid world = test::canonical_world();
    PlannerOptions o = options(PlannerType::Rrt, 7, 20000);
    const PlannerResult first = plan(world, kStart, kGoal, o);
    check_solution(world, first, kStart, kGoal);
    CHECK(first.stop_reason == StopReason::FirstSolution);
    CHECK(first.iterations == first.first_solution_iteration);
    CHECK(test::improvements(first).size() == 1);
    CHECK(test::improvements(first)[0].length == first.path_length);

    o = options(PlannerType::RrtStar, 7, 6000);
    const PlannerResult star = plan(world, kStart, kGoal, o);
    check_solution(world, star, kStart, kGoal);
    CHECK(star.stop_reason == StopReason::IterationBudget);
    CHECK(star.iterations == 6000);
    REQUIRE(test::improvements(star).size() >= 2);
    for (std::size_t i = 1; i < test::improvements(star).size(); ++i) {
        CHECK(test::improvements(star)[i].length < test::improvements(star)[i - 1].length);
        CHECK(test::improvements(star)[i].iteration > test::improvements(star)[i - 1].iteration);
    }
    CHECK(test::improvements(star).back().length == doctest::Approx(star.path_length).epsilon(1e-12));
    CHECK(star.path_length < first.path_length);
    // Every vertex's cost is its parent's plus the edge: rewiring kept the costs up to date.
    for (std::size_t i = 1; i < star.tree->parents.size(); ++i) {
        const std::size_t p = static_cast<std::size_t>(star.tree->parents[i]);
        const double edge = distance(star.tree->nodes.row(i).transpose(), star.tree->nodes.row(p).transpose());
        REQUIRE(star.tree->costs[i] == doctest::Approx(star.tree->costs[p] + edge).epsilon(1e-12));
    }
}

TEST_CASE("an enclosed goal gives no path within the budget") {
    const OccupancyGrid world = test::goal_in_a_box();
    for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar}) {
        const PlannerResult r = plan(world, kStart, kGoal, options(type, 3, 1500));
        CHECK(r.status == PlannerStatus::NoPath);
        CHECK(r.stop_reason == StopReason::IterationBudget);
        CHECK(r.iterations == 1500);
        CHECK(r.path.rows() == 0);
        CHECK(std::isnan(r.path_length));
        CHECK(std::isnan(r.time_to_first_solution_s));
        CHECK(test::improvements(r).empty());
    }
    // The clock ends a run whose iteration budget would take far too long.
    PlannerOptions o = options(PlannerType::Rrt, 3, 1000000000000LL);
    o.time_limit_s = 0.05;
    const PlannerResult r = plan(world, kStart, kGoal, o);
    CHECK(r.status == PlannerStatus::NoPath);
    CHECK(r.stop_reason == StopReason::TimeLimit);
}

TEST_CASE("invalid starts and goals are statuses, bad options throw") {
    const OccupancyGrid world = test::canonical_world();
    const PlannerOptions o = options(PlannerType::Rrt, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(plan(world, Vector2(300, 300), kGoal, o).status == PlannerStatus::InvalidStart);
    CHECK(plan(world, Vector2(-5, 300), kGoal, o).status == PlannerStatus::InvalidStart);
    CHECK(plan(world, Vector2(nan, 300), kGoal, o).status == PlannerStatus::InvalidStart);
    CHECK(plan(world, kStart, Vector2(400, 400), o).status == PlannerStatus::InvalidGoal);
    CHECK(plan(world, kStart, Vector2(658, 1000.5), o).status == PlannerStatus::InvalidGoal);
    const PlannerResult r = plan(world, kStart, Vector2(1e300, 1), o);
    CHECK(r.status == PlannerStatus::InvalidGoal);
    CHECK(r.message.find("outside") != std::string::npos);
    // With a robot radius the inflated cells are occupied too.
    PlannerOptions wide = o;
    wide.robot_radius = 5.0;
    CHECK(plan(world, Vector2(246, 300), kGoal, wide).status == PlannerStatus::InvalidStart);
    CHECK(plan(world, Vector2(246, 300), kGoal, o).status == PlannerStatus::Solved);

    auto bad = [&](auto change) {
        PlannerOptions b = o;
        change(b);
        CHECK_THROWS_AS(Planner(world, b), std::invalid_argument);
    };
    bad([](PlannerOptions& b) { b.step = 0.0; });
    bad([](PlannerOptions& b) { b.step = -1.0; });
    bad([&](PlannerOptions& b) { b.step = nan; });
    bad([](PlannerOptions& b) { b.goal_bias = 1.5; });
    bad([](PlannerOptions& b) { b.goal_bias = -0.1; });
    bad([](PlannerOptions& b) { b.goal_radius = -1.0; });
    bad([](PlannerOptions& b) { b.max_iterations = 0; });
    bad([](PlannerOptions& b) { b.time_limit_s = 0.0; });
    bad([](PlannerOptions& b) { b.robot_radius = -2.0; });
    bad([](PlannerOptions& b) { b.gamma = -1.0; });
    bad([](PlannerOptions& b) { b.gamma = 0.0; });  // unset, not 0, asks for the default
    CHECK_THROWS_AS(planner_type_from_name("prm"), std::invalid_argument);
    CHECK(planner_type_from_name("RRT_star") == PlannerType::RrtStar);
    CHECK(nearest_neighbors_from_name("sqrt_approx") == NearestNeighborsType::SqrtApprox);
}

TEST_CASE("validate names the option as Python spells it and the value as %g does") {
    const OccupancyGrid world = test::canonical_world();
    auto message = [&](auto change) {
        PlannerOptions o = options(PlannerType::Rrt, 1);
        change(o);
        try {
            validate(o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("valid");
    };
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(message([](PlannerOptions&) {}) == "valid");
    CHECK(message([](PlannerOptions& o) { o.step = -1.0; }) == "Planner: step must be > 0, got -1");
    CHECK(message([&](PlannerOptions& o) { o.step = inf; }) == "Planner: step must be finite, got inf");
    CHECK(message([](PlannerOptions& o) { o.goal_bias = 1.5; }) == "Planner: goal_bias must lie in [0, 1], got 1.5");
    CHECK(message([](PlannerOptions& o) { o.goal_radius = -0.25; }) == "Planner: goal_radius must be >= 0, got -0.25");
    CHECK(message([](PlannerOptions& o) { o.max_iterations = 0; }) == "Planner: max_iterations must be >= 1, got 0");
    CHECK(message([](PlannerOptions& o) { o.time_limit_s = 0.0; }) == "Planner: time_limit must be > 0 (seconds), got 0");
    CHECK(message([&](PlannerOptions& o) { o.time_limit_s = inf; }) == "valid");
    CHECK(message([](PlannerOptions& o) { o.gamma = 0.0; }) == "Planner: gamma must be > 0 when given, got 0");
    CHECK(message([&](PlannerOptions& o) { o.gamma = inf; }) == "Planner: gamma must be finite, got inf");
    CHECK(message([](PlannerOptions& o) { o.gamma = 1000.0; }) == "valid");
    CHECK(message([](PlannerOptions& o) { o.robot_radius = -2.0; }) == "Planner: robot_radius must be >= 0, got -2");
    // An explicit gamma is used as given; unset is the free-area default.
    PlannerOptions o = options(PlannerType::RrtStar, 1);
    o.gamma = 123.5;
    CHECK(Planner(world, o).gamma() == 123.5);
}

TEST_CASE("one name table per option: parsing, naming and the list of canonical names agree") {
    CHECK(planner_type_names() ==
          std::vector<std::string>{"rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle", "hybrid-a-star"});
    CHECK(nearest_neighbors_names() == std::vector<std::string>{"gnat", "sqrt-approx", "linear"});
    for (const std::string& name : planner_type_names()) CHECK(planner_type_name(planner_type_from_name(name)) == name);
    for (const std::string& name : nearest_neighbors_names()) {
        CHECK(nearest_neighbors_name(nearest_neighbors_from_name(name)) == name);
    }
    CHECK(planner_type_from_name("rrt*") == PlannerType::RrtStar);
    CHECK(nearest_neighbors_from_name("SqrtApprox") == NearestNeighborsType::SqrtApprox);
    CHECK(planner_type_from_name("RRT_Connect") == PlannerType::RrtConnect);
    CHECK(planner_type_from_name("informed-rrt*") == PlannerType::InformedRrtStar);
    CHECK(planner_type_from_name("any_angle") == PlannerType::AnyAngle);
    CHECK_THROWS_WITH_AS(planner_type_from_name("prm"),
                         "planner must be 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star', 'any-angle' or 'hybrid-a-star', got 'prm'",
                         std::invalid_argument);
    CHECK_THROWS_WITH_AS(nearest_neighbors_from_name("kd"), "nearest must be 'gnat', 'sqrt-approx' or 'linear', got 'kd'",
                         std::invalid_argument);
    CHECK(planner_info(PlannerType::RrtStar).anytime);
    CHECK(planner_info(PlannerType::InformedRrtStar).anytime);
    CHECK_FALSE(planner_info(PlannerType::Rrt).anytime);
    CHECK_FALSE(planner_info(PlannerType::RrtConnect).anytime);
    CHECK_FALSE(planner_info(PlannerType::AnyAngle).anytime);
}

TEST_CASE("endpoint_problem says why a point cannot end a path, and the planner's message adds the radius") {
    const OccupancyGrid world = test::canonical_world();
    CHECK(endpoint_problem(world, kStart, "start").empty());
    CHECK(endpoint_problem(world, Vector2(300, 300), "goal") == "goal (300, 300) lies on an occupied cell");
    CHECK(endpoint_problem(world, Vector2(0.25, 5), "start") == "start (0.25, 5) lies outside the map (1000 x 1000 cells)");
    CHECK(endpoint_problem(world, Vector2(std::nan(""), 5), "start") == "start must be finite, got (nan, 5)");
    PlannerOptions o = options(PlannerType::Rrt, 1);
    o.robot_radius = 5.0;
    CHECK(plan(world, Vector2(246, 300), kGoal, o).message ==
          "start (246, 300) lies on an occupied cell or within robot_radius 5 of one");
    CHECK(plan(world, Vector2(-1, 300), kGoal, o).message == "start (-1, 300) lies outside the map (1000 x 1000 cells)");
}

TEST_CASE("a goal within the goal radius of the start is solved before the first sample") {
    const OccupancyGrid world = test::canonical_world();
    const PlannerResult r = plan(world, kStart, Vector2(75, 428), options(PlannerType::RrtStar, 1, 100));
    check_solution(world, r, kStart, Vector2(75, 428));
    CHECK(r.path.rows() == 2);
    CHECK(r.first_solution_iteration == 0);
    const PlannerResult same = plan(world, kStart, kStart, options(PlannerType::Rrt, 1, 100));
    CHECK(same.status == PlannerStatus::Solved);
    CHECK(same.path.rows() == 1);
    CHECK(same.path_length == 0.0);
}

TEST_CASE("the RRT* radius: Karaman & Frazzoli's gamma, capped by the step") {
    const OccupancyGrid world = test::canonical_world();  // the planner keeps a reference to it
    const Planner p(world, options(PlannerType::RrtStar, 1));
    const double free_area = 1000.0 * 1000.0 - 251.0 * 251.0;
    CHECK(p.free_area() == free_area);
    CHECK(p.gamma() == doctest::Approx(1.1 * std::sqrt(6.0 * free_area / 3.14159265358979323846)).epsilon(1e-15));
    CHECK(p.near_radius(1) == 0.0);
    CHECK(p.near_radius(100) == 25.0);
    for (std::size_t n : {50000u, 123457u, 1000000u}) {
        const double want = p.gamma() * std::sqrt(std::log(double(n)) / double(n));
        CHECK(want < 25.0);
        CHECK(p.near_radius(n) == doctest::Approx(want).epsilon(1e-14));
    }
}

TEST_CASE("planning far from the origin, where a cell holds only a few representable points") {
    // Near x = 1e15 doubles are 0.125 apart: some cells of 0.1 hold no representable point at all, and
    // samples drawn in them round into a neighbour.
    OccupancyGrid g(GridGeometry(40, 40, 0.1, 1e15, 0.0));
    g.add_rectangle(1e15 + 1.9, 0.0, 1e15 + 2.1, 3.0);
    PlannerOptions o = options(PlannerType::RrtStar, 1, 3000);
    o.step = 0.5;
    o.goal_radius = 0.2;
    const Vector2 start(1e15 + 0.25, 0.25), goal(1e15 + 3.5, 0.75);
    const PlannerResult r = plan(g, start, goal, o);
    check_solution(g, r, start, goal);
    CHECK(r.iterations == 3000);
}
