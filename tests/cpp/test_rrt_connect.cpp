// RRT-Connect: two trees rooted at the start and at the goal, edges checked in the direction the path
// travels them, GNAT equal to the linear oracle, and the options it does not use.
#include <doctest/doctest.h>

#include "gridnav/planner.hpp"
#include "gridnav/segment_check.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

namespace {

// Every vertex's parent is a valid index, its cost is the parent's plus the edge, and the edge is free
// in the direction given: parent -> child (the start tree) or child -> parent (the goal tree).
void check_tree(const OccupancyGrid& world, const Points2& nodes, const std::vector<long long>& parents,
                const std::vector<double>& costs, bool toward_root) {
    REQUIRE(parents.size() == static_cast<std::size_t>(nodes.rows()));
    REQUIRE(costs.size() == parents.size());
    REQUIRE(parents[0] == -1);
    CHECK(costs[0] == 0.0);
    for (std::size_t i = 1; i < parents.size(); ++i) {
        REQUIRE(parents[i] >= 0);
        REQUIRE(parents[i] < static_cast<long long>(i));  // no rewiring: a parent is always older
        const Vector2 child = nodes.row(static_cast<Eigen::Index>(i)).transpose();
        const Vector2 parent = nodes.row(parents[i]).transpose();
        const double via_parent = costs[static_cast<std::size_t>(parents[i])] + (child - parent).norm();
        CHECK(costs[i] == doctest::Approx(via_parent).epsilon(1e-12));
        CHECK((child - parent).norm() <= 25.0 * (1 + 1e-12));
        CHECK((toward_root ? segment_is_free(world, child, parent) : segment_is_free(world, parent, child)));
    }
}

}  // namespace

TEST_CASE("RRT-Connect solves the canonical problem with a start tree and a goal tree") {
    const OccupancyGrid world = test::canonical_world();
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        const PlannerResult r = plan(world, kStart, kGoal, test::options(PlannerType::RrtConnect, seed));
        test::check_solution(world, r, kStart, kGoal);
        CHECK(r.stop_reason == StopReason::FirstSolution);
        CHECK(r.iterations == r.first_solution_iteration);
        CHECK(test::improvements(r).size() == 1);
        CHECK(test::improvements(r)[0].length == doctest::Approx(r.path_length).epsilon(1e-12));
        CHECK_FALSE(r.gamma.has_value());
        REQUIRE(r.goal_tree->nodes.rows() >= 1);
        CHECK(Vector2(r.tree->nodes.row(0).transpose()) == kStart);
        CHECK(Vector2(r.goal_tree->nodes.row(0).transpose()) == kGoal);
        check_tree(world, r.tree->nodes, r.tree->parents, r.tree->costs, false);
        check_tree(world, r.goal_tree->nodes, r.goal_tree->parents, r.goal_tree->costs, true);
        // The path is made of tree vertices, the junction once: the start tree's path to it, then the
        // goal tree's from it; every edge at most a step.
        CHECK(r.path.rows() <= r.tree->nodes.rows() + r.goal_tree->nodes.rows() - 1);
        for (Eigen::Index i = 1; i < r.path.rows(); ++i) {
            CHECK((r.path.row(i) - r.path.row(i - 1)).norm() <= 25.0 * (1 + 1e-12));
            CHECK(r.path.row(i) != r.path.row(i - 1));
        }
    }
}

TEST_CASE("RRT-Connect: GNAT equals the linear oracle, and goal_bias, goal_radius and gamma are unused") {
    const OccupancyGrid world = test::canonical_world();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        PlannerOptions o = test::options(PlannerType::RrtConnect, seed, 3000);
        o.keep_running = true;
        o.nearest = NearestNeighborsType::Linear;
        const PlannerResult linear = plan(world, kStart, kGoal, o);
        o.nearest = NearestNeighborsType::Gnat;
        const PlannerResult gnat = plan(world, kStart, kGoal, o);
        CHECK(test::same_tree(linear, gnat));
        o.goal_bias = 0.5;
        o.goal_radius = 100.0;
        o.gamma = 7.0;
        CHECK(test::same_tree(gnat, plan(world, kStart, kGoal, o)));
    }
}

TEST_CASE("RRT-Connect keeps connecting when it keeps running, and each connection is a path") {
    const OccupancyGrid world = test::canonical_world();
    PlannerOptions o = test::options(PlannerType::RrtConnect, 2, 4000);
    o.keep_running = true;
    const PlannerResult r = plan(world, kStart, kGoal, o);
    test::check_solution(world, r, kStart, kGoal);
    CHECK(r.iterations == 4000);
    REQUIRE(test::improvements(r).size() >= 2);
    const PlannerResult first = plan(world, kStart, kGoal, test::options(PlannerType::RrtConnect, 2, 4000));
    CHECK(test::improvements(r)[0].length == first.path_length);
    CHECK(test::improvements(r)[0].iteration == first.first_solution_iteration);
    CHECK(r.path_length < first.path_length);
}

TEST_CASE("RRT-Connect: a start that is the goal is solved before the first sample; statuses as RRT's") {
    const OccupancyGrid world = test::canonical_world();
    const PlannerResult same = plan(world, kStart, kStart, test::options(PlannerType::RrtConnect, 1, 100));
    CHECK(same.status == PlannerStatus::Solved);
    CHECK(same.first_solution_iteration == 0);
    CHECK(same.path.rows() == 1);
    CHECK(same.path_length == 0.0);
    const PlannerOptions o = test::options(PlannerType::RrtConnect, 1);
    CHECK(plan(world, Vector2(300, 300), kGoal, o).status == PlannerStatus::InvalidStart);
    CHECK(plan(world, kStart, Vector2(400, 400), o).status == PlannerStatus::InvalidGoal);
    // In plain sight: the goal tree reaches the first extension of the start tree.
    const Vector2 near_goal(120, 430);
    const PlannerResult quick = plan(world, kStart, near_goal, o);
    test::check_solution(world, quick, kStart, near_goal);
}
