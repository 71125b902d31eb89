#include "planner_runs.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <functional>
#include <memory>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>

#include "gridnav/ompl_exact_checks.hpp"
#include "gridnav/planner.hpp"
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

// One of OMPL's RRT* family with gridnav's goal bias and the given range (NaN: OMPL's default);
// `best_goal_state` is set to read the planner's best goal vertex, `range` to read the range used.
template <class Planner>
ob::PlannerPtr make_rrt_star_planner(const ob::SpaceInformationPtr& si, double range,
                                     std::function<const ob::State*()>& best_goal_state,
                                     std::function<double()>& range_used) {
    auto planner = std::make_shared<BestGoalVisible<Planner>>(si);
    if (!std::isnan(range)) planner->setRange(range);
    planner->setGoalBias(0.05);
    best_goal_state = [planner]() { return planner->best_goal_state(); };
    range_used = [planner]() { return planner->getRange(); };
    return planner;
}

constexpr BenchPlanner kAllPlanners[] = {
    BenchPlanner::GridnavRrt,     BenchPlanner::GridnavRrtStar,      BenchPlanner::GridnavRrtConnect,
    BenchPlanner::GridnavInformedRrtStar, BenchPlanner::OmplRrt,     BenchPlanner::OmplRrtConnect,
    BenchPlanner::OmplRrtStar,    BenchPlanner::OmplInformedRrtStar, BenchPlanner::OmplSorrtStar,
    BenchPlanner::OmplBitStar,    BenchPlanner::OmplAbitStar,        BenchPlanner::OmplAitStar,
};

bool is_gridnav(BenchPlanner p) {
    return p == BenchPlanner::GridnavRrt || p == BenchPlanner::GridnavRrtStar || p == BenchPlanner::GridnavRrtConnect ||
           p == BenchPlanner::GridnavInformedRrtStar;
}

}  // namespace

BenchPlanner bench_planner_from_name(const std::string& name) {
    for (BenchPlanner p : kAllPlanners) {
        if (name == bench_planner_name(p)) return p;
    }
    throw std::invalid_argument("unknown planner '" + name + "'");
}

const char* bench_planner_name(BenchPlanner planner) {
    switch (planner) {
        case BenchPlanner::GridnavRrt: return "gridnav-rrt";
        case BenchPlanner::GridnavRrtStar: return "gridnav-rrt-star";
        case BenchPlanner::GridnavRrtConnect: return "gridnav-rrt-connect";
        case BenchPlanner::GridnavInformedRrtStar: return "gridnav-informed-rrt-star";
        case BenchPlanner::OmplRrt: return "ompl-rrt";
        case BenchPlanner::OmplRrtConnect: return "ompl-rrtconnect";
        case BenchPlanner::OmplRrtStar: return "ompl-rrtstar";
        case BenchPlanner::OmplInformedRrtStar: return "ompl-informed-rrtstar";
        case BenchPlanner::OmplSorrtStar: return "ompl-sorrtstar";
        case BenchPlanner::OmplBitStar: return "ompl-bitstar";
        case BenchPlanner::OmplAbitStar: return "ompl-abitstar";
        default: return "ompl-aitstar";
    }
}

bool is_anytime(BenchPlanner planner) {
    return !(planner == BenchPlanner::GridnavRrt || planner == BenchPlanner::GridnavRrtConnect ||
             planner == BenchPlanner::OmplRrt || planner == BenchPlanner::OmplRrtConnect);
}

bool is_batch_planner(BenchPlanner planner) {
    return planner == BenchPlanner::OmplBitStar || planner == BenchPlanner::OmplAbitStar ||
           planner == BenchPlanner::OmplAitStar;
}

PlannerConfig planner_config_from_text(const std::string& text) {
    PlannerConfig c;
    c.spelling = text;
    const std::size_t at = text.find('@');
    c.planner = bench_planner_from_name(text.substr(0, at));
    if (at == std::string::npos) return c;
    const std::string value = text.substr(at + 1);
    char* end = nullptr;
    c.value = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(c.value) || c.value <= 0 ||
        (is_batch_planner(c.planner) && c.value != std::floor(c.value))) {
        throw std::invalid_argument("'" + text + "': the value after '@' must be a positive number (an integer for " +
                                    "the samples per batch of the BIT* family)");
    }
    return c;
}

PlannerRunner::PlannerRunner(const BenchProblem& problem)
    : problem_(problem), si_(ompl_exact::make_space_information(problem.grid)) {}

PlannerRun PlannerRunner::run(const PlannerConfig& config, std::uint64_t seed, const RunLimits& limits) const {
    if (is_gridnav(config.planner)) return run_gridnav(config, seed, limits);
    return run_ompl(config, limits);
}

PlannerRun PlannerRunner::run_gridnav(const PlannerConfig& config, std::uint64_t seed, const RunLimits& limits) const {
    const bool anytime = is_anytime(config.planner);
    PlannerOptions o;
    switch (config.planner) {
        case BenchPlanner::GridnavRrtStar: o.planner = PlannerType::RrtStar; break;
        case BenchPlanner::GridnavRrtConnect: o.planner = PlannerType::RrtConnect; break;
        case BenchPlanner::GridnavInformedRrtStar: o.planner = PlannerType::InformedRrtStar; break;
        default: o.planner = PlannerType::Rrt; break;
    }
    o.nearest = NearestNeighborsType::Gnat;  // the same OMPL structure OMPL's planners use
    o.step = std::isnan(config.value) ? problem_.step : config.value;
    o.goal_radius = problem_.goal_radius;
    o.goal_bias = 0.05;
    o.max_iterations = std::numeric_limits<long long>::max();
    o.time_limit_s = anytime ? limits.anytime_budget_s : limits.first_solution_limit_s;
    o.keep_running = anytime;
    o.seed = seed;
    const Planner rrt(problem_.grid, o);

    const Clock::time_point t0 = Clock::now();
    const PlannerResult r = rrt.plan(problem_.start, problem_.goal);
    PlannerRun run;
    run.elapsed_s = seconds_since(t0);
    run.setup_s = rrt.setup_s();
    run.setting = o.step;
    run.solved = r.status == PlannerStatus::Solved;
    run.iterations = r.iterations;
    run.vertices = r.tree->nodes.rows() + r.goal_tree->nodes.rows();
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

PlannerRun PlannerRunner::run_ompl(const PlannerConfig& config, const RunLimits& limits) const {
    const BenchPlanner planner = config.planner;
    const bool anytime = is_anytime(planner);
    const ob::ProblemDefinitionPtr pdef =
        ompl_exact::make_problem(si_, problem_.grid, problem_.start, problem_.goal, problem_.goal_radius);

    // The setting swept (range, or samples per batch), goal bias 0.05 where a planner has one (OMPL's
    // default too); everything else OMPL's defaults (RRTstar: k-nearest neighbourhoods, rewire factor
    // 1.1, delayed collision checks; BIT*: k-nearest, pruning, 100 samples per batch).
    ob::PlannerPtr p;
    std::function<const ob::State*()> best_goal_state;  // the RRT* family's best goal vertex
    std::function<double()> best_cost;                  // BIT*'s and ABIT*'s best cost so far
    std::function<double()> setting;
    const double value = config.value;
    switch (planner) {
        case BenchPlanner::OmplRrt: {
            auto rrt = std::make_shared<og::RRT>(si_);
            if (!std::isnan(value)) rrt->setRange(value);
            rrt->setGoalBias(0.05);
            setting = [rrt]() { return rrt->getRange(); };
            p = rrt;
            break;
        }
        case BenchPlanner::OmplRrtConnect: {
            auto connect = std::make_shared<og::RRTConnect>(si_);
            if (!std::isnan(value)) connect->setRange(value);
            setting = [connect]() { return connect->getRange(); };
            p = connect;
            break;
        }
        case BenchPlanner::OmplRrtStar:
            p = make_rrt_star_planner<og::RRTstar>(si_, value, best_goal_state, setting);
            break;
        case BenchPlanner::OmplInformedRrtStar:
            p = make_rrt_star_planner<og::InformedRRTstar>(si_, value, best_goal_state, setting);
            break;
        case BenchPlanner::OmplSorrtStar:
            p = make_rrt_star_planner<og::SORRTstar>(si_, value, best_goal_state, setting);
            break;
        case BenchPlanner::OmplBitStar:
        case BenchPlanner::OmplAbitStar: {
            auto bit = planner == BenchPlanner::OmplBitStar ? std::make_shared<og::BITstar>(si_)
                                                            : std::make_shared<og::ABITstar>(si_);
            if (!std::isnan(value)) bit->setSamplesPerBatch(static_cast<unsigned int>(value));
            best_cost = [bit]() { return bit->bestCost().value(); };
            setting = [bit]() { return static_cast<double>(bit->getSamplesPerBatch()); };
            p = bit;
            break;
        }
        default: {
            auto ait = std::make_shared<og::AITstar>(si_);
            if (!std::isnan(value)) ait->setBatchSize(static_cast<std::size_t>(value));
            setting = [ait]() { return static_cast<double>(ait->getBatchSize()); };
            p = ait;
            break;
        }
    }
    p->setProblemDefinition(pdef);
    const Clock::time_point setup_started = Clock::now();
    p->setup();
    PlannerRun run;
    run.setup_s = seconds_since(setup_started);
    run.setting = setting();

    Clock::time_point t0;
    const Vector2 goal = problem_.goal;
    if (best_goal_state) {
        // The RRT* family reports the cost up to its best goal vertex, within the goal radius: add
        // the last edge to the goal point, which the returned path also has.
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
                const double t = seconds_since(t0);
                const ob::State* g = best_goal_state();
                const double last_edge = g ? (ompl_exact::point_of(g) - goal).norm() : 0.0;
                run.improvements.emplace_back(t, cost.value() + last_edge);
            });
    }
    const bool batch = is_batch_planner(planner);
    const double limit = anytime ? limits.anytime_budget_s : limits.first_solution_limit_s;
    long long evaluations = 0;
    Clock::time_point deadline;
    std::size_t solutions_seen = 0;
    // The BIT* family's improvements, read at every termination check (once per iteration of its
    // loop, which times each improvement to within one iteration); its paths end at the goal point
    // (the goal state it samples). BIT* and ABIT* keep their best cost, the length of a checked path.
    // AIT*'s bestCost() can run ahead of what it has checked (it dips below the optimum), so for AIT*
    // the exact solutions it adds to the problem definition as it goes are read instead (it also adds
    // approximate ones, which end elsewhere and are skipped).
    const ob::PlannerTerminationCondition ptc([&]() {
        ++evaluations;
        const Clock::time_point now = Clock::now();
        double length = std::numeric_limits<double>::infinity();
        if (best_cost) {
            length = best_cost();
        } else if (batch && pdef->getSolutionCount() != solutions_seen) {
            solutions_seen = pdef->getSolutionCount();
            for (const ob::PlannerSolution& solution : pdef->getSolutions()) {
                if (solution.approximate_) continue;
                length = std::min(length, ompl_exact::polyline_length(ompl_exact::solution_points(
                                              *solution.path_->as<og::PathGeometric>(), goal)));
            }
        }
        if (length < (run.improvements.empty() ? std::numeric_limits<double>::infinity()
                                                : run.improvements.back().second)) {
            run.improvements.emplace_back(std::chrono::duration<double>(now - t0).count(), length);
        }
        return now >= deadline;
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
    if (batch) {
        // An improvement made in the last iteration, after the last check, is the returned path.
        if (run.improvements.empty() || run.final_length < run.improvements.back().second - 1e-9) {
            run.improvements.emplace_back(run.elapsed_s, run.final_length);
        }
    }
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
