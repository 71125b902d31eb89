#pragma once
// RRT (LaValle 1998; Karaman & Frazzoli 2011, Alg. 3), as the assignment's pseudo-code gives it:
//   for i = 1..n: x_rand <- SampleFree; x_nearest <- Nearest(V, x_rand);
//                 x_new <- Steer(x_nearest, x_rand);
//                 if ObstacleFree(x_nearest, x_new): add vertex x_new and edge (x_nearest, x_new)
// SampleFree is goal-biased (the goal with probability goal_bias); a vertex within goal_radius of the
// goal whose motion to the goal is valid is a solution, and the path continues to the goal itself.
// With keep_running the tree grows on and each shorter connection is recorded.
#include <random>

#include "gridnav/planning_problem.hpp"

namespace gridnav {

// Runs RRT on `problem` with the call's generator; fills the result's iterations, stop reason,
// convergence, tree and, when solved, its path (status Solved; NoPath otherwise).
template <class Problem>
void rrt(const Problem& problem, std::mt19937_64& rng, PlannerResult& result);

extern template void rrt<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
struct PoseProblem;  // pose_planner.hpp
extern template void rrt<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav
