#pragma once
// One planner run on one SE(2) scene (se2_problems.hpp), for the peer comparison of gridnav's pose
// planners with OMPL's geometric planners on ReedsSheppStateSpace / DubinsStateSpace. Every run stops
// at its first solution (the anytime planners too: the termination condition ends them there), and
// only plan() or solve() is timed, on the wall clock, as in planner_runs.hpp.
//
// OMPL runs in one of two set-ups:
//   certified: gridnav's footprint check for states and motions (ompl_footprint_checks.hpp), so
//              every edge of a returned path is certified free, as gridnav's own are;
//   discrete:  what an OMPL user gets: the footprint checked at states (pose_free) and OMPL's default
//              DiscreteMotionValidator at its default resolution, which checks the states it
//              interpolates along each motion and nothing between them.
// Every returned path (gridnav's too) is checked afterwards: each edge's curve (gridnav's
// shortest_curve between the path's states, the curve OMPL interpolates) under the certified check
// (which is conservative along arcs by at most the robot's check tolerance), and sampled every
// 1/100 cell of travel with the exact pose check (a pose found colliding there is a collision).
#include <cstdint>
#include <limits>
#include <string>

#include "gridnav/motion_model.hpp"
#include "se2_problems.hpp"

namespace gridnav::plan_bench {

enum class Se2Planner {
    GridnavRrtConnect,
    GridnavRrt,
    GridnavHybridAStar,
    OmplRrtConnect,
    OmplRrtStar,
    OmplInformedRrtStar,
    OmplBitStar,
    OmplKpiece1,
    OmplSst,
};

// "gridnav-rrt-connect", "gridnav-rrt", "gridnav-hybrid-a-star", "ompl-rrtconnect", "ompl-rrtstar",
// "ompl-informed-rrtstar", "ompl-bitstar", "ompl-kpiece1", "ompl-sst"; std::invalid_argument otherwise.
Se2Planner se2_planner_from_name(const std::string& name);
const char* se2_planner_name(Se2Planner planner);
bool is_gridnav(Se2Planner planner);

enum class Se2Setup { Gridnav, Certified, Discrete };
const char* se2_setup_name(Se2Setup setup);  // "gridnav", "certified", "discrete"

struct Se2Run {
    bool solved = false;
    double time_to_first_solution_s = std::numeric_limits<double>::quiet_NaN();
    double first_length = std::numeric_limits<double>::quiet_NaN();  // travelled length of the path
    double setup_s = 0.0;
    double setting = std::numeric_limits<double>::quiet_NaN();  // steer distance (OMPL: its range), NaN without
    long long vertices = 0;
    long long edges = 0;                 // curves of the returned path
    long long motion_checks = 0;         // motions the planner checked (OMPL), or -1 where not counted
    bool certified_free = false;         // every edge free under FootprintChecker::curve_free
    bool sampled_free = false;           // no pose sampled every 1/100 cell along the path collides
    double resolution = std::numeric_limits<double>::quiet_NaN();  // discrete: the check's spacing, world units
    std::string error;                   // what a planner threw, if it did
};

// Runs planners on one scene; the scene must outlive the runner.
class Se2Runner {
public:
    explicit Se2Runner(const Se2Scene& scene);
    // `motion` Dubins or ReedsShepp; OMPL draws from its process-wide generator (seeded by the caller).
    Se2Run run(Se2Planner planner, MotionKind motion, Se2Setup setup, std::uint64_t seed, double time_limit_s) const;

private:
    Se2Run run_gridnav(Se2Planner planner, const Robot& robot, std::uint64_t seed, double time_limit_s) const;
    Se2Run run_ompl(Se2Planner planner, const Robot& robot, Se2Setup setup, double time_limit_s) const;

    const Se2Scene& scene_;
};

}  // namespace gridnav::plan_bench
