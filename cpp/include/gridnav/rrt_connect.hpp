#pragma once
// RRT-Connect (Kuffner & LaValle, ICRA 2000): a tree grown from the start and one from the goal.
//
//   for k = 1..n: x_rand <- SampleFree
//                 if Extend(T_a, x_rand) added x_new: if Connect(T_b, x_new) reached it: a solution
//                 Swap(T_a, T_b)
// Extend steers from the nearest vertex toward the sample by at most `step` and adds the new vertex
// when its motion is valid; Connect repeats that toward x_new until it reaches x_new (a solution: the
// path runs start tree -> x_new -> goal tree) or a motion is invalid. After Connect's first step its
// newest vertex is the nearest to x_new (it is `step` closer than every other), so Connect steps on
// from it without asking the nearest-neighbour structure again: the same vertices as the textbook's.
//
// Every motion is checked in the direction the path travels it: parent -> child in the start tree,
// child -> parent in the goal tree. goal_bias, goal_radius and gamma are not used: the goal tree's
// root is the goal itself. With keep_running the trees grow on after the first connection until a
// budget ends the run, and each shorter connection is recorded as an improvement.
#include <random>

#include "gridnav/planning_problem.hpp"

namespace gridnav {

// Runs RRT-Connect on `problem` with the call's generator: fills the result's iterations, stop reason,
// convergence, both trees (tree from the start; goal_tree, with costs to the goal) and, when solved,
// its path and length (status Solved; NoPath otherwise).
template <class Problem>
void rrt_connect(const Problem& problem, std::mt19937_64& rng, PlannerResult& result);

extern template void rrt_connect<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
struct PoseProblem;  // pose_planner.hpp
extern template void rrt_connect<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav
