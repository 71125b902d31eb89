#pragma once
// gridnav's RRT and RRT* on the canonical problem for a fixed number of iterations (no clock, and
// running on past the first solution), to measure how their time grows with the iterations.
#include <cstdint>
#include <vector>

#include "gridnav/planner.hpp"

namespace gridnav::plan_bench {

struct ScalingPoint {
    PlannerType planner = PlannerType::Rrt;
    long long iterations = 0;
    std::uint64_t seed = 0;
    double elapsed_s = 0.0;  // the plan() call
    long long vertices = 0;
};

// Every (seed, iteration count, planner), RRT and RRT* interleaved.
std::vector<ScalingPoint> time_planner_scaling(const std::vector<long long>& iterations, int seeds);

}  // namespace gridnav::plan_bench
