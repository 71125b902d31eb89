#pragma once
// One planner run on one benchmark problem, timed the same way for gridnav's planners and OMPL's:
// the planner and the problem are set up first (gridnav's Planner constructor; OMPL's planner
// construction, problem definition and setup()), then only plan() or solve() is timed, on the wall
// clock, in this process, and with it the path's post-processing when the run is a pipeline:
// gridnav's exact shortcut (PlannerOptions::shortcut, inside plan()) or OMPL's PathSimplifier
// (simplifyMax, what SimpleSetup::simplifySolution() runs, on the same exact motion check).
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "bench_problem.hpp"

namespace gridnav::plan_bench {

enum class BenchPlanner {
    GridnavRrt,
    GridnavRrtStar,
    GridnavRrtConnect,
    GridnavInformedRrtStar,
    OmplRrt,
    OmplRrtConnect,
    OmplRrtStar,
    OmplInformedRrtStar,
    OmplSorrtStar,
    OmplBitStar,
    OmplAbitStar,
    OmplAitStar,
};

// "gridnav-rrt", "gridnav-rrt-star", "gridnav-rrt-connect", "gridnav-informed-rrt-star", "ompl-rrt",
// "ompl-rrtconnect", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-sorrtstar", "ompl-bitstar",
// "ompl-abitstar", "ompl-aitstar"; the parser throws std::invalid_argument for anything else.
BenchPlanner bench_planner_from_name(const std::string& name);
const char* bench_planner_name(BenchPlanner planner);

// The RRT* family and the BIT* family run for their whole budget, improving their path; RRT and
// RRT-Connect stop at the first solution.
bool is_anytime(BenchPlanner planner);

// BIT*, ABIT* and AIT* have no steer distance: their setting is the samples per batch.
bool is_batch_planner(BenchPlanner planner);

// What follows the planner in a pipeline: nothing, gridnav's exact shortcut (gridnav's planners
// only) or OMPL's path simplifier (OMPL's planners only): "simplify" is one simplifyMax call, what
// SimpleSetup::simplifySolution() runs by default; "simplify-converged" repeats it until a call
// shortens the path by less than a billionth (at most 32 calls, as gridnav's shortcut runs at most
// 32 rounds until a round shortens nothing), for the user who wants the shortest path it gives.
enum class PostProcess { None, Shortcut, Simplify, SimplifyConverged };

// One planner at one setting, spelt PLANNER[+shortcut|+simplify|+simplify-converged][@VALUE[:BIAS]] (e.g.
// "ompl-rrtconnect@141.4", "ompl-rrtconnect+simplify@70.7", "gridnav-informed-rrt-star@28.3:0.2",
// "ompl-bitstar@400"). VALUE is the steer distance (OMPL's range) in world units, or the samples per
// batch of the BIT* family; BIAS the goal bias (planners that have one: not RRT-Connect, not the BIT*
// family). Without them the planner runs at its default: the problem's step and goal bias 0.05 for
// gridnav's planners, OMPL's own defaults for OMPL's (its range is 0.2 of the space's diagonal, set in
// setup(); goal bias 0.05; 100 samples per batch). The parser throws std::invalid_argument for
// anything else.
struct PlannerConfig {
    BenchPlanner planner = BenchPlanner::GridnavRrt;
    PostProcess post = PostProcess::None;
    double value = std::numeric_limits<double>::quiet_NaN();      // NaN: the default
    double goal_bias = std::numeric_limits<double>::quiet_NaN();  // NaN: the default
    std::string spelling;  // as given, echoed in every run line so that a driver can group by it
};
PlannerConfig planner_config_from_text(const std::string& text);

struct RunLimits {
    double first_solution_limit_s = 1.0;  // planners that stop at the first solution fail after this
    double anytime_budget_s = 1.0;        // the RRT* family runs this long
};

struct PlannerRun {
    bool solved = false;
    // Wall time to the first solution: the whole plan()/solve() call for the planners that stop there,
    // the first improvement for the RRT* family.
    double time_to_first_solution_s = std::numeric_limits<double>::quiet_NaN();
    double first_length = std::numeric_limits<double>::quiet_NaN();
    double final_length = std::numeric_limits<double>::quiet_NaN();   // after the post-processing
    double planner_length = std::numeric_limits<double>::quiet_NaN(); // the planner's own path, before it
    double post_s = 0.0;  // the shortcut's or the simplifier's time (0 without), included in elapsed_s
    // (seconds into the run, path length) at each improvement of an anytime planner, before any
    // post-processing.
    std::vector<std::pair<double, double>> improvements;
    long long iterations = 0;  // samples drawn (gridnav) or termination checks, one per iteration (OMPL)
    long long vertices = 0;    // in the tree (both trees for RRTConnect)
    double elapsed_s = 0.0;    // the timed call, the post-processing included
    double setup_s = 0.0;      // the untimed set-up before it (Planner's construction; OMPL's setup())
    // The setting the planner ran at: its steer distance (for OMPL at its default, the range its
    // setup() chose) or its samples per batch.
    double setting = std::numeric_limits<double>::quiet_NaN();
    double goal_bias = std::numeric_limits<double>::quiet_NaN();  // NaN for planners without one
    bool path_valid = false;   // every edge of the returned path free under gridnav's directed exact check
};

// Runs planners on one problem; OMPL's space information (with gridnav's exact checks) is built once.
// The problem must outlive the runner.
class PlannerRunner {
public:
    explicit PlannerRunner(const BenchProblem& problem);
    // gridnav's planners take `seed`; OMPL's draw their seeds from OMPL's process-wide generator (seeded
    // once by the caller), so the same sequence of runs is the same in every process.
    PlannerRun run(const PlannerConfig& config, std::uint64_t seed, const RunLimits& limits) const;

private:
    PlannerRun run_gridnav(const PlannerConfig& config, std::uint64_t seed, const RunLimits& limits) const;
    PlannerRun run_ompl(const PlannerConfig& config, const RunLimits& limits) const;

    const BenchProblem& problem_;
    ompl::base::SpaceInformationPtr si_;
};

}  // namespace gridnav::plan_bench
