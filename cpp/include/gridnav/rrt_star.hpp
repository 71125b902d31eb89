#pragma once
// RRT* (Karaman & Frazzoli 2011, Alg. 6): RRT that picks the cheapest valid parent among the vertices
// within r(n) = min(gamma * sqrt(log n / n), step) of x_new (n = vertices in the tree) and rewires
// those neighbours through x_new where that shortens their path from the start. With keep_running
// (its default: it is an anytime planner) it shortens its path for as long as the budgets allow.
#include <cstddef>
#include <random>

#include "gridnav/planning_problem.hpp"

namespace gridnav {

template <class Problem>
void rrt_star(const Problem& problem, std::mt19937_64& rng, PlannerResult& result);

extern template void rrt_star<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
struct PoseProblem;  // pose_planner.hpp
extern template void rrt_star<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

// The RRT* radius constant from the free measure mu (world units^2): 1.1 times the bound
// gamma* = 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d) of Karaman & Frazzoli (IJRR 2011, Thm. 34 and 38),
// d = 2, zeta_2 = pi (the unit disc): 1.1 * sqrt(6 mu / pi). The theorems need gamma > gamma*; the
// factor 1.1 is OMPL's default rewire factor. It also exceeds the smaller (2 (1 + 1/d))^(1/d) form
// that OMPL's RRTstar uses, so it satisfies both readings. Throws std::invalid_argument for mu <= 0.
double default_rrt_star_gamma(double free_area);

// The constant a run starts with: options.gamma when set, else default_rrt_star_gamma(free_measure),
// 0 when nothing is free.
double resolved_rrt_star_gamma(const PlannerOptions& options, double free_measure);

// min(gamma sqrt(log n / n), step), 0 for n <= 1 (portable_log: the same bits with any math library).
double rrt_star_radius(double gamma, std::size_t n, double step);

// The same in `dimension` 2 or 3 (the pose space: x, y, yaw): gamma* = 2 (1 + 1/d)^(1/d)
// (mu / zeta_d)^(1/d) with zeta_3 = 4 pi / 3, times 1.1, and r = min(gamma (log n / n)^(1/d), step).
// Dimension 2 is the functions above, bit for bit.
double default_rrt_star_gamma(double measure, int dimension);
double resolved_rrt_star_gamma(const PlannerOptions& options, double free_measure, int dimension);
double rrt_star_radius(double gamma, std::size_t n, double step, int dimension);

}  // namespace gridnav
