#pragma once
// How a planner runs, with gridnav's one set of defaults: the initial values below are what the C++
// API, the Python API, the CLI and the scenario files start from (the bindings export them as
// `_core.planner_defaults()`).
#include <cstdint>
#include <optional>

#include "gridnav/planner_registry.hpp"

namespace gridnav {

// Which planner reads which option: PlannerInfo::options (planner_registry.hpp).
struct PlannerOptions {
    PlannerType planner = PlannerType::Rrt;
    NearestNeighborsType nearest = NearestNeighborsType::Gnat;
    double step = 25.0;                 // maximum edge length (Steer), world units; > 0
    double goal_bias = 0.05;            // probability that a sample is the goal point; in [0, 1]
    double goal_radius = 10.0;          // a vertex within this distance of the goal may connect to it; >= 0
    // Samples drawn at most; >= 1. Unset: no iteration budget, the run ends when time_limit_s is up
    // (which must then be finite) or at the first solution; the memory limit still holds.
    std::optional<long long> max_iterations = 50000;
    double time_limit_s = 10.0;         // wall-clock budget of the planning in seconds; > 0 (+inf allowed)
    bool keep_running = false;          // keep sampling after the first solution, to shorten it
    std::optional<double> gamma;        // RRT* radius constant; > 0; unset = default_rrt_star_gamma(free area)
    double robot_radius = 0.0;          // obstacles are inflated by it (inflate_obstacles); >= 0
    std::uint64_t seed = 1;             // the generator's seed
    bool shortcut = false;              // shortcut the path after planning (path_shortcut.hpp)
};

// Throws std::invalid_argument for anything outside the ranges above, e.g. "Planner: step must be
// > 0, got -1": the option as Python spells it (time_limit_s is "time_limit"), the value as %g does.
// The one place the options are checked; the bindings add no checks of their own.
void validate(const PlannerOptions& options);

}  // namespace gridnav
