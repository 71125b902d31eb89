#pragma once
// The exact any-angle optimum (any_angle_optimum.hpp) as a planner of the registry: no samples, no
// tree, no budget; its search runs to its end and gives the shortest path or proves that none exists.
#include <random>

#include "gridnav/planning_problem.hpp"

namespace gridnav {

// Fills the result's status, stop reason (SearchComplete), path and time to the solution. `rng` is
// not used (the shortcut after it draws from it).
void any_angle_plan(const PointProblem& problem, std::mt19937_64& rng, PlannerResult& result);

}  // namespace gridnav
