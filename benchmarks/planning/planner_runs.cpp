#include "planner_runs.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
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
#include <ompl/geometric/PathSimplifier.h>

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

// One of OMPL's RRT* family with the given range and goal bias (NaN: OMPL's defaults); `range_used`
// and `bias_used` are set to read what the planner ran with.
template <class Planner>
ob::PlannerPtr make_rrt_star_planner(const ob::SpaceInformationPtr& si, double range, double goal_bias,
                                     std::function<double()>& range_used, std::function<double()>& bias_used) {
    auto planner = std::make_shared<Planner>(si);
    if (!std::isnan(range)) planner->setRange(range);
    if (!std::isnan(goal_bias)) planner->setGoalBias(goal_bias);
    range_used = [planner]() { return planner->getRange(); };
    bias_used = [planner]() { return planner->getGoalBias(); };
    return planner;
}

// RRT-Connect grows a tree from the goal and the BIT* family samples the goal vertex: no goal bias.
bool has_goal_bias(BenchPlanner p) {
    return !(p == BenchPlanner::GridnavRrtConnect || p == BenchPlanner::OmplRrtConnect || is_batch_planner(p));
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
    std::string name = text.substr(0, at);
    const std::size_t plus = name.find('+');
    if (plus != std::string::npos) {
        const std::string post = name.substr(plus + 1);
        name = name.substr(0, plus);
        if (post == "shortcut") {
            c.post = PostProcess::Shortcut;
        } else if (post == "simplify") {
            c.post = PostProcess::Simplify;
        } else if (post == "simplify-converged") {
            c.post = PostProcess::SimplifyConverged;
        } else {
            throw std::invalid_argument("'" + text + "': after '+' comes 'shortcut' (gridnav), 'simplify' or " +
                                        "'simplify-converged' (OMPL)");
        }
    }
    c.planner = bench_planner_from_name(name);
    if ((c.post == PostProcess::Shortcut && !is_gridnav(c.planner)) ||
        (c.post != PostProcess::None && c.post != PostProcess::Shortcut && is_gridnav(c.planner))) {
        throw std::invalid_argument("'" + text + "': +shortcut is gridnav's, +simplify OMPL's");
    }
    if (at == std::string::npos) return c;
    const auto number = [&](const std::string& value) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v)) {
            throw std::invalid_argument("'" + text + "': '" + value + "' is no number");
        }
        return v;
    };
    const std::string rest = text.substr(at + 1);
    const std::size_t colon = rest.find(':');
    c.value = number(rest.substr(0, colon));
    if (c.value <= 0 || (is_batch_planner(c.planner) && c.value != std::floor(c.value))) {
        throw std::invalid_argument("'" + text + "': the value after '@' must be a positive number (an integer for " +
                                    "the samples per batch of the BIT* family)");
    }
    if (colon != std::string::npos) {
        if (!has_goal_bias(c.planner)) throw std::invalid_argument("'" + text + "': this planner has no goal bias");
        c.goal_bias = number(rest.substr(colon + 1));
        if (c.goal_bias < 0 || c.goal_bias > 1) {
            throw std::invalid_argument("'" + text + "': the goal bias after ':' must lie in [0, 1]");
        }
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
    o.goal_bias = std::isnan(config.goal_bias) ? 0.05 : config.goal_bias;
    o.shortcut = config.post == PostProcess::Shortcut;
    o.max_iterations = std::nullopt;  // the time limit (or the first solution) ends the run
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
    if (has_goal_bias(config.planner)) run.goal_bias = o.goal_bias;
    run.solved = r.status == PlannerStatus::Solved;
    run.iterations = r.iterations;
    run.vertices = (r.tree ? r.tree->nodes.rows() : 0) + (r.goal_tree ? r.goal_tree->nodes.rows() : 0);
    if (!run.solved) return run;
    run.final_length = r.path_length;
    run.planner_length = r.shortcut ? r.shortcut->length_before : r.path_length;
    run.post_s = r.shortcut ? r.shortcut->time_s : 0.0;
    run.path_valid = path_is_valid(problem_.grid, r.path);
    if (anytime) {
        for (const Improvement& i : *r.convergence) run.improvements.emplace_back(i.time_s, i.length);
        run.time_to_first_solution_s = r.time_to_first_solution_s;
        run.first_length = r.convergence->front().length;
    } else {
        run.time_to_first_solution_s = run.elapsed_s - run.post_s;
        run.first_length = run.planner_length;
    }
    return run;
}

PlannerRun PlannerRunner::run_ompl(const PlannerConfig& config, const RunLimits& limits) const {
    const BenchPlanner planner = config.planner;
    const bool anytime = is_anytime(planner);
    const ob::ProblemDefinitionPtr pdef = ompl_exact::make_problem(si_, problem_.start, problem_.goal);

    // The setting swept (range, or samples per batch) and the goal bias where a planner has one;
    // everything else OMPL's defaults (RRTstar: k-nearest neighbourhoods, rewire factor 1.1, delayed
    // collision checks; BIT*: k-nearest, pruning, 100 samples per batch).
    ob::PlannerPtr p;
    std::function<double()> best_cost;  // BIT*'s and ABIT*'s best cost so far
    std::function<double()> setting;
    std::function<double()> bias;
    const double value = config.value;
    switch (planner) {
        case BenchPlanner::OmplRrt: {
            auto rrt = std::make_shared<og::RRT>(si_);
            if (!std::isnan(value)) rrt->setRange(value);
            if (!std::isnan(config.goal_bias)) rrt->setGoalBias(config.goal_bias);
            setting = [rrt]() { return rrt->getRange(); };
            bias = [rrt]() { return rrt->getGoalBias(); };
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
            p = make_rrt_star_planner<og::RRTstar>(si_, value, config.goal_bias, setting, bias);
            break;
        case BenchPlanner::OmplInformedRrtStar:
            p = make_rrt_star_planner<og::InformedRRTstar>(si_, value, config.goal_bias, setting, bias);
            break;
        case BenchPlanner::OmplSorrtStar:
            p = make_rrt_star_planner<og::SORRTstar>(si_, value, config.goal_bias, setting, bias);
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
    if (bias) run.goal_bias = bias();

    Clock::time_point t0;
    const bool batch = is_batch_planner(planner);
    if (anytime && !batch) {
        // The RRT* family reports each improvement with the cost of its best path, which ends at the
        // goal state: the length of the path it would return.
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
                run.improvements.emplace_back(seconds_since(t0), cost.value());
            });
    }
    const double limit = anytime ? limits.anytime_budget_s : limits.first_solution_limit_s;
    long long evaluations = 0;
    Clock::time_point deadline;
    std::size_t solutions_seen = 0;
    // The BIT* family's improvements, read at every termination check (once per iteration of its
    // loop, which times each improvement to within one iteration). BIT* and ABIT* keep their best
    // cost, the length of a checked path. AIT*'s bestCost() can run ahead of what it has checked (it
    // dips below the optimum), so for AIT* the exact solutions it adds to the problem definition as
    // it goes are read instead (it also adds approximate ones, which end elsewhere and are skipped).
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
                length = std::min(length, solution.path_->as<og::PathGeometric>()->length());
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
    const double planner_s = seconds_since(t0);
    run.iterations = evaluations;
    run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    og::PathGeometric path(si_);
    if (run.solved) {
        path = *pdef->getSolutionPath()->as<og::PathGeometric>();
        run.planner_length = path.length();
        if (config.post == PostProcess::Simplify || config.post == PostProcess::SimplifyConverged) {
            // As SimpleSetup::simplifySolution() does with its default duration, with the problem's
            // goal and objective; repeated for simplify-converged.
            const Clock::time_point simplify_started = Clock::now();
            og::PathSimplifier simplifier(si_, pdef->getGoal(), pdef->getOptimizationObjective());
            simplifier.simplifyMax(path);
            for (int call = 1; config.post == PostProcess::SimplifyConverged && call < 32; ++call) {
                const double before = path.length();
                simplifier.simplifyMax(path);
                if (path.length() > before * (1.0 - 1e-9)) break;
            }
            run.post_s = seconds_since(simplify_started);
        }
    }
    run.elapsed_s = planner_s + run.post_s;

    ob::PlannerData data(si_);
    p->getPlannerData(data);
    run.vertices = data.numVertices();
    if (!run.solved) return run;
    const Points2 points = ompl_exact::solution_points(path);
    // The goal is the goal state itself: OMPL's path ends exactly there, or the set-up is wrong.
    if (points.rows() < 2 || Vector2(points.row(points.rows() - 1).transpose()) != problem_.goal) {
        throw std::logic_error(std::string(bench_planner_name(planner)) + "'s path does not end at the goal state");
    }
    run.final_length = path.length();
    run.path_valid = path_is_valid(problem_.grid, points);
    if (batch) {
        // An improvement made in the last iteration, after the last check, is the returned path.
        if (run.improvements.empty() || run.planner_length < run.improvements.back().second - 1e-9) {
            run.improvements.emplace_back(planner_s, run.planner_length);
        }
    }
    if (anytime && !run.improvements.empty()) {
        run.time_to_first_solution_s = run.improvements.front().first;
        run.first_length = run.improvements.front().second;
    } else {
        run.time_to_first_solution_s = planner_s;
        run.first_length = run.planner_length;
    }
    return run;
}

}  // namespace gridnav::plan_bench
