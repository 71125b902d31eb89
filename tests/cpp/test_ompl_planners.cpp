// OMPL's planners on gridnav's exact checks (the adapter gridnav/ompl_exact_checks.hpp): the set-up
// checks states and edges exactly as gridnav does and gives OMPL the exact goal state, and OMPL's RRT
// then solves the problems gridnav's RRT solves, with paths that end exactly at the goal (nothing
// appended) and that gridnav's exact check accepts. So the planning benchmark compares like with like.
// OMPL's seed is set once, in test_main.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "canonical_world.hpp"
#include "gridnav/movingai.hpp"
#include "gridnav/ompl_exact_checks.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/segment_check.hpp"

using namespace gridnav;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct Problem {
    std::string name;
    OccupancyGrid grid;
    Vector2 start;
    Vector2 goal;
    double step;
    double goal_radius;
};

std::vector<Problem> problems() {
    std::vector<Problem> p;
    p.push_back({"canonical", test::canonical_world(), Vector2(70, 422), Vector2(658, 435), 25.0, 10.0});
    for (const char* map : {"arena.map", "den312d.map"}) {
        const MovingAIQuery q = read_movingai_scenario(test::movingai_file(std::string(map) + ".scen")).back();
        p.push_back({map, read_movingai_map(test::movingai_file(map)), q.start, q.goal, 10.0, 2.0});
    }
    return p;
}

// Ends after `n` evaluations: one per iteration of the RRT family, so no clock decides a test.
ob::PlannerTerminationCondition after_iterations(long long n) {
    return ob::PlannerTerminationCondition([count = 0LL, n]() mutable { return ++count > n; });
}

ob::State* state_at(const ob::SpaceInformationPtr& si, const Vector2& p) {
    ob::State* s = si->allocState();
    s->as<ob::RealVectorStateSpace::StateType>()->values[0] = p.x();
    s->as<ob::RealVectorStateSpace::StateType>()->values[1] = p.y();
    return s;
}

// A path that gridnav's planner could have returned: from the start to exactly the goal, through free
// points, every edge free under the directed exact check in the order it is travelled.
void check_path(const Problem& p, const Points2& path) {
    REQUIRE(path.rows() >= 2);
    CHECK(Vector2(path.row(0).transpose()) == p.start);
    CHECK(Vector2(path.row(path.rows() - 1).transpose()) == p.goal);
    for (Eigen::Index i = 0; i < path.rows(); ++i) REQUIRE(p.grid.is_free_point(path(i, 0), path(i, 1)));
    for (Eigen::Index i = 1; i < path.rows(); ++i) {
        REQUIRE(segment_is_free(p.grid, path.row(i - 1).transpose(), path.row(i).transpose()));
    }
}

}  // namespace

TEST_CASE("the exact motion validator is gridnav's segment check, in both directions") {
    // A corner passed exactly: from (0.5, 0.5) to (1.5, 1.5) the walker steps y first and misses the
    // occupied cell (1, 0); the other way round it steps into it.
    OccupancyGrid tie(GridGeometry(4, 4, 1.0, 0.0, 0.0));
    tie.set_occupied(Cell{1, 0}, true);
    REQUIRE(segment_is_free(tie, Vector2(0.5, 0.5), Vector2(1.5, 1.5)));
    REQUIRE_FALSE(segment_is_free(tie, Vector2(1.5, 1.5), Vector2(0.5, 0.5)));
    const ob::SpaceInformationPtr si = ompl_exact::make_space_information(tie);
    ob::State* a = state_at(si, Vector2(0.5, 0.5));
    ob::State* b = state_at(si, Vector2(1.5, 1.5));
    ob::State* c = state_at(si, Vector2(0.5, 3.5));
    CHECK_FALSE(si->checkMotion(a, b));
    CHECK_FALSE(si->checkMotion(b, a));
    CHECK(si->checkMotion(a, c));
    CHECK(si->checkMotion(c, a));
    CHECK(si->isValid(a));
    ob::State* blocked = state_at(si, Vector2(1.5, 0.5));
    CHECK_FALSE(si->isValid(blocked));
    ob::State* outside = state_at(si, Vector2(4.0, 0.5));  // the upper bound lies outside the half-open grid
    CHECK_FALSE(si->isValid(outside));

    // An edge that clips the canonical square's corner cell (249.5..250.5)^2 for 0.6 of a cell: shorter
    // than one step of OMPL's default sampled check (1% of the 1414-cell diagonal), and blocked.
    const OccupancyGrid world = test::canonical_world();
    const ob::SpaceInformationPtr wsi = ompl_exact::make_space_information(world);
    ob::State* p = state_at(wsi, Vector2(245.0, 254.6));
    ob::State* q = state_at(wsi, Vector2(254.6, 245.0));
    REQUIRE(wsi->isValid(p));
    REQUIRE(wsi->isValid(q));
    CHECK_FALSE(wsi->checkMotion(p, q));

    // The overload with the last valid state: a free prefix ending before the blocked cell.
    ob::State* last = wsi->allocState();
    std::pair<ob::State*, double> last_valid(last, -1.0);
    CHECK_FALSE(wsi->checkMotion(p, q, last_valid));
    CHECK(last_valid.second >= 0.0);
    CHECK(last_valid.second < 0.5);
    CHECK(wsi->isValid(last));
    CHECK(segment_is_free(world, ompl_exact::point_of(p), ompl_exact::point_of(last)));

    for (ob::State* s : {a, b, c, blocked, outside}) si->freeState(s);
    for (ob::State* s : {p, q, last}) wsi->freeState(s);
}

TEST_CASE("OMPL is given the exact goal state, as SimpleSetup gives it") {
    const OccupancyGrid world = test::canonical_world();
    const ob::SpaceInformationPtr si = ompl_exact::make_space_information(world);
    const ob::ProblemDefinitionPtr pdef = ompl_exact::make_problem(si, Vector2(70, 422), Vector2(658, 435));
    const auto goal = std::dynamic_pointer_cast<ob::GoalState>(pdef->getGoal());
    REQUIRE(goal != nullptr);
    CHECK(goal->getThreshold() == std::numeric_limits<double>::epsilon());
    CHECK(ompl_exact::point_of(goal->getState()) == Vector2(658, 435));
    // No goal region: a state a hundredth of a cell from the goal, with a free edge to it, is no goal.
    ob::State* at = state_at(si, Vector2(658, 435));
    ob::State* near = state_at(si, Vector2(658.01, 435));
    CHECK(goal->isSatisfied(at));
    CHECK_FALSE(goal->isSatisfied(near));
    // Goal sampling (goal bias, RRTConnect's goal tree) gives the goal state itself.
    ob::State* sampled = si->allocState();
    goal->sampleGoal(sampled);
    CHECK(ompl_exact::point_of(sampled) == Vector2(658, 435));
    for (ob::State* s : {at, near, sampled}) si->freeState(s);
}

TEST_CASE("OMPL's RRT on gridnav's exact checks solves the problems gridnav's RRT solves") {
    for (const Problem& p : problems()) {
        CAPTURE(p.name);
        const ob::SpaceInformationPtr si = ompl_exact::make_space_information(p.grid);
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            CAPTURE(seed);
            PlannerOptions o;
            o.step = p.step;
            o.goal_radius = p.goal_radius;
            o.seed = seed;
            o.max_iterations = 20000;
            o.time_limit_s = std::numeric_limits<double>::infinity();  // the iteration budget decides
            const PlannerResult mine = plan(p.grid, p.start, p.goal, o);
            REQUIRE(mine.status == PlannerStatus::Solved);
            check_path(p, mine.path);

            // OMPL's RRT and RRTConnect with the same steer distance and goal bias, to the exact goal. Each
            // run draws fresh seeds from OMPL's seeded generator.
            std::vector<ob::PlannerPtr> planners;
            auto rrt = std::make_shared<og::RRT>(si);
            rrt->setRange(p.step);
            rrt->setGoalBias(o.goal_bias);
            planners.push_back(rrt);
            auto connect = std::make_shared<og::RRTConnect>(si);
            connect->setRange(p.step);
            planners.push_back(connect);
            for (const ob::PlannerPtr& planner : planners) {
                CAPTURE(planner->getName());
                const ob::ProblemDefinitionPtr pdef = ompl_exact::make_problem(si, p.start, p.goal);
                planner->setProblemDefinition(pdef);
                planner->setup();
                REQUIRE(planner->solve(after_iterations(*o.max_iterations)) == ob::PlannerStatus::EXACT_SOLUTION);
                const auto& returned = *pdef->getSolutionPath()->as<og::PathGeometric>();
                const Points2 path = ompl_exact::solution_points(returned);
                // OMPL's own path, nothing appended: it ends at the goal by itself.
                CHECK(path.rows() == static_cast<Eigen::Index>(returned.getStateCount()));
                check_path(p, path);
            }
        }
    }
}

TEST_CASE("OMPL's RRT* family on gridnav's exact checks ends at the goal and reports its own path's length") {
    const std::vector<Problem> all = problems();
    const Problem& p = all.front();  // the canonical problem
    const ob::SpaceInformationPtr si = ompl_exact::make_space_information(p.grid);
    std::vector<std::shared_ptr<og::RRTstar>> planners{std::make_shared<og::RRTstar>(si),
                                                       std::make_shared<og::InformedRRTstar>(si)};
    for (const auto& planner : planners) {
        CAPTURE(planner->getName());
        planner->setRange(p.step);
        planner->setGoalBias(0.05);
        const ob::ProblemDefinitionPtr pdef = ompl_exact::make_problem(si, p.start, p.goal);
        std::vector<double> reported;
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
                reported.push_back(cost.value());
            });
        planner->setProblemDefinition(pdef);
        planner->setup();
        REQUIRE(planner->solve(after_iterations(3000)) == ob::PlannerStatus::EXACT_SOLUTION);
        const auto& returned = *pdef->getSolutionPath()->as<og::PathGeometric>();
        const Points2 path = ompl_exact::solution_points(returned);
        CHECK(path.rows() == static_cast<Eigen::Index>(returned.getStateCount()));
        check_path(p, path);
        // The length the benchmark reads (the last improvement OMPL reported, the returned path's
        // length) is that of the polyline OMPL returned: no last segment it did not optimise.
        const double length = ompl_exact::polyline_length(path);
        REQUIRE_FALSE(reported.empty());
        CHECK(reported.back() == doctest::Approx(length).epsilon(1e-12));
        CHECK(returned.length() == doctest::Approx(length).epsilon(1e-12));
        CHECK(length >= (p.goal - p.start).norm());

        // OMPL's path simplifier, on the same exact motion check, as SimpleSetup::simplifySolution()
        // runs it: the path still ends at the goal, passes the exact check and is no longer.
        og::PathGeometric simplified(returned);
        og::PathSimplifier(si, pdef->getGoal(), pdef->getOptimizationObjective()).simplifyMax(simplified);
        const Points2 short_path = ompl_exact::solution_points(simplified);
        check_path(p, short_path);
        CHECK(ompl_exact::polyline_length(short_path) <= length + 1e-9);
    }
}
