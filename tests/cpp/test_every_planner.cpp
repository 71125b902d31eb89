// What every planner name promises: the same seed gives the same result, no path clips a corner (an
// independent dense check as well as the exact one), the iteration and time budgets hold, and an
// enclosed goal gives no path within the budget.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "gridnav/planner.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

namespace {

const PlannerType kAll[] = {PlannerType::Rrt, PlannerType::RrtStar, PlannerType::RrtConnect,
                            PlannerType::InformedRrtStar, PlannerType::AnyAngle};

bool samples_budget(PlannerType type) { return type != PlannerType::AnyAngle; }

// Independent of the traversal: points every 0.01 cells along each segment, and the cells they fall in.
bool dense_samples_free(const OccupancyGrid& grid, const Points2& path) {
    const GridGeometry& g = grid.geometry();
    for (Eigen::Index i = 1; i < path.rows(); ++i) {
        const Vector2 a = path.row(i - 1).transpose();
        const Vector2 b = path.row(i).transpose();
        const int n = static_cast<int>(std::ceil((b - a).norm() / (0.01 * g.resolution()))) + 1;
        for (int k = 0; k <= n; ++k) {
            const Vector2 p = a + (b - a) * (static_cast<double>(k) / n);
            if (!grid.is_free_point(p.x(), p.y())) return false;
        }
    }
    return true;
}

}  // namespace

TEST_CASE("every planner: the same seed gives the same result, and every path is free") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : kAll) {
        CAPTURE(planner_type_name(type));
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const PlannerOptions o = test::options(type, seed, 1500);
            const PlannerResult a = plan(world, kStart, kGoal, o);
            const PlannerResult b = plan(world, kStart, kGoal, o);
            test::check_solution(world, a, kStart, kGoal);
            CHECK(test::same_tree(a, b));
            CHECK(a.path_length == b.path_length);
            CHECK(dense_samples_free(world, a.path));
        }
    }
}

TEST_CASE("every planner: an enclosed goal gives no path within the budget, behind walls or corners") {
    for (const OccupancyGrid& world : {test::goal_in_a_box(), test::goal_in_a_diamond()}) {
        for (PlannerType type : kAll) {
            CAPTURE(planner_type_name(type));
            PlannerOptions o = test::options(type, 3, 1200);
            o.shortcut = true;  // nothing to shortcut
            const PlannerResult r = plan(world, kStart, kGoal, o);
            CHECK(r.status == PlannerStatus::NoPath);
            CHECK(r.path.rows() == 0);
            CHECK(std::isnan(r.path_length));
            CHECK(test::improvements(r).empty());
            CHECK(std::isnan(r.time_to_first_solution_s));
            if (samples_budget(type)) {
                CHECK(r.stop_reason == StopReason::IterationBudget);
                CHECK(r.iterations == 1200);
            } else {
                CHECK(r.stop_reason == StopReason::SearchComplete);
            }
        }
    }
}

TEST_CASE("every sampling planner: the clock ends a run whose iteration budget would take too long") {
    const OccupancyGrid world = test::goal_in_a_box();
    for (PlannerType type : kAll) {
        if (!samples_budget(type)) continue;
        CAPTURE(planner_type_name(type));
        PlannerOptions o = test::options(type, 3, 1000000000000LL);
        o.time_limit_s = 0.05;
        const PlannerResult r = plan(world, kStart, kGoal, o);
        CHECK(r.status == PlannerStatus::NoPath);
        CHECK(r.stop_reason == StopReason::TimeLimit);
        CHECK(r.iterations > 0);
        CHECK(r.elapsed_s >= 0.05);
        CHECK(r.elapsed_s < 0.05 + 0.1);  // one iteration past the limit at most, on a busy machine
    }
}

TEST_CASE("every sampling planner that keeps running uses its whole iteration budget") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : kAll) {
        if (!samples_budget(type)) continue;
        CAPTURE(planner_type_name(type));
        PlannerOptions o = test::options(type, 5, 2500);
        o.keep_running = true;
        const PlannerResult r = plan(world, kStart, kGoal, o);
        test::check_solution(world, r, kStart, kGoal);
        CHECK(r.stop_reason == StopReason::IterationBudget);
        CHECK(r.iterations == 2500);
        REQUIRE_FALSE(test::improvements(r).empty());
        for (std::size_t i = 1; i < test::improvements(r).size(); ++i) {
            CHECK(test::improvements(r)[i].length < test::improvements(r)[i - 1].length);
        }
        CHECK(test::improvements(r).back().length == doctest::Approx(r.path_length).epsilon(1e-12));
    }
}

TEST_CASE("every planner answers many queries from one object, and reports its set-up apart") {
    const OccupancyGrid world = test::canonical_world();
    for (PlannerType type : kAll) {
        CAPTURE(planner_type_name(type));
        const Planner planner(world, test::options(type, 9, 2000));
        CHECK(planner.setup_s() > 0.0);
        for (const Vector2& goal : {kGoal, Vector2(900, 100), Vector2(400, 700)}) {
            const PlannerResult r = planner.plan(kStart, goal);
            test::check_solution(world, r, kStart, goal);
            CHECK(r.setup_s == planner.setup_s());
            CHECK(r.time_to_first_solution_s <= r.elapsed_s);
        }
    }
}
