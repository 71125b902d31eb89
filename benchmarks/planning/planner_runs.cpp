#include "planner_runs.hpp"

#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "gridnav/ompl_exact_checks.hpp"
#include "gridnav/rrt_planner.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav::plan_bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool path_is_valid(const OccupancyGrid& grid, const Points2& path) {
    for (Eigen::Index i = 1; i < path.rows(); ++i) {
        if (!segment_is_free(grid, path.row(i - 1).transpose(), path.row(i).transpose())) return false;
    }
    return path.rows() >= 1;
}

// OMPL's RRT* family reports each improvement with the cost of the best goal vertex, the path up to
// the goal region; the state of that vertex, needed to add the last edge to the goal point, is the
// planner's protected bestGoalMotion_.
template <class Base>
class BestGoalVisible : public Base {
public:
    using Base::Base;
    const ob::State* best_goal_state() const { return this->bestGoalMotion_ ? this->bestGoalMotion_->state : nullptr; }
};

// One of OMPL's RRT* family with gridnav's steer distance and goal bias; `best_goal_state` is set to
// read the planner's best goal vertex.
template <class Planner>
ob::PlannerPtr make_anytime_planner(const ob::SpaceInformationPtr& si, double step,
                                    std::function<const ob::State*()>& best_goal_state) {
    auto planner = std::make_shared<BestGoalVisible<Planner>>(si);
    planner->setRange(step);
    planner->setGoalBias(0.05);
    best_goal_state = [planner]() { return planner->best_goal_state(); };
    return planner;
}

}  // namespace

BenchPlanner bench_planner_from_name(const std::string& name) {
    for (BenchPlanner p : {BenchPlanner::GridnavRrt, BenchPlanner::GridnavRrtStar,
                           BenchPlanner::OmplRrt, BenchPlanner::OmplRrtConnect, BenchPlanner::OmplRrtStar,
                           BenchPlanner::OmplInformedRrtStar}) {
        if (name == bench_planner_name(p)) return p;
    }
    throw std::invalid_argument("unknown planner '" + name + "'");
}

const char* bench_planner_name(BenchPlanner planner) {
    switch (planner) {
        case BenchPlanner::GridnavRrt: return "gridnav-rrt";
        case BenchPlanner::GridnavRrtStar: return "gridnav-rrt-star";
        case BenchPlanner::OmplRrt: return "ompl-rrt";
        case BenchPlanner::OmplRrtConnect: return "ompl-rrtconnect";
        case BenchPlanner::OmplRrtStar: return "ompl-rrtstar";
        default: return "ompl-informed-rrtstar";
    }
}

bool is_anytime(BenchPlanner planner) {
    return planner == BenchPlanner::GridnavRrtStar || planner == BenchPlanner::OmplRrtStar ||
           planner == BenchPlanner::OmplInformedRrtStar;
}

PlannerRunner::PlannerRunner(const BenchProblem& problem)
    : problem_(problem), si_(ompl_exact::make_space_information(problem.grid)) {}

PlannerRun PlannerRunner::run(BenchPlanner planner, std::uint64_t seed, const RunLimits& limits) const {
    if (planner == BenchPlanner::GridnavRrt || planner == BenchPlanner::GridnavRrtStar) {
        return run_gridnav(planner, seed, limits);
    }
    return run_ompl(planner, limits);
}

PlannerRun PlannerRunner::run_gridnav(BenchPlanner planner, std::uint64_t seed, const RunLimits& limits) const {
    const bool anytime = is_anytime(planner);
    PlannerOptions o;
    o.planner = anytime ? PlannerType::RrtStar : PlannerType::Rrt;
    o.nearest = NearestNeighborsType::Gnat;  // the same OMPL structure OMPL's planners use
    o.step = problem_.step;
    o.goal_radius = problem_.goal_radius;
    o.goal_bias = 0.05;
    o.max_iterations = std::numeric_limits<long long>::max();
    o.time_limit_s = anytime ? limits.anytime_budget_s : limits.first_solution_limit_s;
    o.keep_running = anytime;
    o.seed = seed;
    const RrtPlanner rrt(problem_.grid, o);

    const Clock::time_point t0 = Clock::now();
    const PlannerResult r = rrt.plan(problem_.start, problem_.goal);
    PlannerRun run;
    run.elapsed_s = seconds_since(t0);
    run.solved = r.status == PlannerStatus::Solved;
    run.iterations = r.iterations;
    run.vertices = r.nodes.rows();
    if (!run.solved) return run;
    run.final_length = r.path_length;
    run.path_valid = path_is_valid(problem_.grid, r.path);
    if (anytime) {
        for (const Improvement& i : r.improvements) run.improvements.emplace_back(i.time_s, i.length);
        run.time_to_first_solution_s = r.time_to_first_solution_s;
        run.first_length = r.improvements.front().length;
    } else {
        run.time_to_first_solution_s = run.elapsed_s;
        run.first_length = r.path_length;
    }
    return run;
}

PlannerRun PlannerRunner::run_ompl(BenchPlanner planner, const RunLimits& limits) const {
    const bool anytime = is_anytime(planner);
    const ob::ProblemDefinitionPtr pdef =
        ompl_exact::make_problem(si_, problem_.grid, problem_.start, problem_.goal, problem_.goal_radius);

    // The same steer distance and goal bias as gridnav's planners; everything else OMPL's defaults
    // (RRTstar: k-nearest neighbourhoods, rewire factor 1.1, delayed collision checks).
    ob::PlannerPtr p;
    std::function<const ob::State*()> best_goal_state;
    switch (planner) {
        case BenchPlanner::OmplRrt: {
            auto rrt = std::make_shared<og::RRT>(si_);
            rrt->setRange(problem_.step);
            rrt->setGoalBias(0.05);
            p = rrt;
            break;
        }
        case BenchPlanner::OmplRrtConnect: {
            auto connect = std::make_shared<og::RRTConnect>(si_);
            connect->setRange(problem_.step);
            p = connect;
            break;
        }
        case BenchPlanner::OmplRrtStar:
            p = make_anytime_planner<og::RRTstar>(si_, problem_.step, best_goal_state);
            break;
        default:
            p = make_anytime_planner<og::InformedRRTstar>(si_, problem_.step, best_goal_state);
            break;
    }
    p->setProblemDefinition(pdef);
    p->setup();

    PlannerRun run;
    Clock::time_point t0;
    const Vector2 goal = problem_.goal;
    if (anytime) {
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
                const double t = seconds_since(t0);
                const ob::State* g = best_goal_state();
                const double last_edge = g ? (ompl_exact::point_of(g) - goal).norm() : 0.0;
                run.improvements.emplace_back(t, cost.value() + last_edge);
            });
    }
    const double limit = anytime ? limits.anytime_budget_s : limits.first_solution_limit_s;
    long long evaluations = 0;
    Clock::time_point deadline;
    const ob::PlannerTerminationCondition ptc([&]() {
        ++evaluations;
        return Clock::now() >= deadline;
    });

    t0 = Clock::now();
    deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
    const ob::PlannerStatus status = p->solve(ptc);
    run.elapsed_s = seconds_since(t0);

    run.iterations = evaluations;
    ob::PlannerData data(si_);
    p->getPlannerData(data);
    run.vertices = data.numVertices();
    run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (!run.solved) return run;
    const Points2 path = ompl_exact::solution_points(*pdef->getSolutionPath()->as<og::PathGeometric>(), goal);
    run.final_length = ompl_exact::polyline_length(path);
    run.path_valid = path_is_valid(problem_.grid, path);
    if (anytime && !run.improvements.empty()) {
        run.time_to_first_solution_s = run.improvements.front().first;
        run.first_length = run.improvements.front().second;
    } else {
        run.time_to_first_solution_s = run.elapsed_s;
        run.first_length = run.final_length;
    }
    return run;
}

}  // namespace gridnav::plan_bench
