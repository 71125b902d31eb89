// The planner registry: one entry per planner, names and aliases that parse back, and a result whose
// parts match the planner's kind; the budget without an iteration count.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "gridnav/planner.hpp"
#include "gridnav/planner_registry.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

namespace {

// Every option of PlannerOptions, as Python spells it.
const std::set<std::string> kOptionNames = {"nearest",      "step",         "goal_bias", "goal_radius",
                                            "max_iterations", "time_limit", "keep_running", "gamma",
                                            "robot_radius", "seed",         "shortcut"};

}  // namespace

TEST_CASE("the registry: every planner once, in enumerator order, with names that parse back") {
    const std::vector<PlannerInfo>& planners = planner_registry();
    REQUIRE(planners.size() == 6);
    std::set<std::string> names;
    for (std::size_t i = 0; i < planners.size(); ++i) {
        const PlannerInfo& p = planners[i];
        CAPTURE(p.name);
        CHECK(static_cast<std::size_t>(p.type) == i);
        CHECK(&planner_info(p.type) == &p);
        CHECK(planner_type_from_name(p.name) == p.type);
        for (const std::string& alias : p.aliases) CHECK(planner_type_from_name(alias) == p.type);
        CHECK(names.insert(p.name).second);
        CHECK((p.run || p.run_poses));
        // Hybrid A* plans poses only, the any-angle search a point only, the RRT family both.
        CHECK(static_cast<bool>(p.run) == (p.type != PlannerType::HybridAStar));
        CHECK(static_cast<bool>(p.run_poses) == (p.type != PlannerType::AnyAngle));
        CHECK(std::string(p.title).size() > 0);
        for (const std::string& option : p.options) CHECK(kOptionNames.count(option) == 1);
        // Every planner shortcuts; every point planner may inflate (a footprint is the robot's shape).
        CHECK(uses_option(p.type, "robot_radius") == static_cast<bool>(p.run));
        CHECK(uses_option(p.type, "shortcut"));
        // The neighbourhood constant belongs to the anytime single-tree planners alone.
        CHECK(uses_option(p.type, "gamma") == (p.anytime && p.kind == PlannerKind::SingleTree));
        CHECK(uses_option(p.type, "goal_radius") == (p.kind == PlannerKind::SingleTree));
        CHECK(uses_option(p.type, "max_iterations") == (p.kind != PlannerKind::ExactSearch));
    }
    CHECK(planner_type_from_name("RRT_Star") == PlannerType::RrtStar);
    CHECK_THROWS_WITH_AS(planner_type_from_name("prm"),
                         "planner must be 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star', 'any-angle' or "
                         "'hybrid-a-star', got 'prm'",
                         std::invalid_argument);
}

TEST_CASE("a result holds the parts of its planner's kind, and nothing else") {
    const OccupancyGrid world = test::canonical_world();
    for (const PlannerInfo& p : planner_registry()) {
        CAPTURE(p.name);
        if (!p.run) continue;  // a pose planner: tests/cpp/test_pose_planners.cpp
        PlannerOptions o = test::options(p.type, 2, 1500);
        const PlannerResult plain = plan(world, kStart, kGoal, o);
        REQUIRE(plain.status == PlannerStatus::Solved);
        CHECK(plain.tree.has_value() == (p.kind != PlannerKind::ExactSearch));
        CHECK(plain.goal_tree.has_value() == (p.kind == PlannerKind::TwoTrees));
        CHECK(plain.convergence.has_value() == (p.kind != PlannerKind::ExactSearch));
        CHECK(plain.gamma.has_value() == uses_option(p.type, "gamma"));
        CHECK_FALSE(plain.shortcut.has_value());
        CHECK(plain.first_solution_iteration >= 0);
        CHECK(std::isfinite(plain.time_to_first_solution_s));
        o.shortcut = true;
        CHECK(plan(world, kStart, kGoal, o).shortcut.has_value());
    }
}

TEST_CASE("without an iteration budget a sampling planner runs until its time limit") {
    const OccupancyGrid world = test::goal_in_a_box();  // no path: only the clock can end the run
    for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtConnect, PlannerType::InformedRrtStar}) {
        CAPTURE(planner_type_name(type));
        PlannerOptions o = test::options(type, 5);
        o.max_iterations.reset();
        o.time_limit_s = 0.3;
        const PlannerResult r = plan(world, kStart, kGoal, o);
        CHECK(r.status == PlannerStatus::NoPath);
        CHECK(r.stop_reason == StopReason::TimeLimit);
        CHECK(r.iterations > 0);
        CHECK(r.elapsed_s >= 0.3);
        o.time_limit_s = std::numeric_limits<double>::infinity();  // then nothing would end it
        CHECK_THROWS_WITH_AS(Planner(world, o), doctest::Contains("needs a finite time_limit"), std::invalid_argument);
    }
    PlannerOptions exact = test::options(PlannerType::AnyAngle, 1);
    exact.max_iterations.reset();
    CHECK_NOTHROW(Planner(world, exact));  // an exact search has no budget to miss
}
