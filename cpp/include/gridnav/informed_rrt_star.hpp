#pragma once
// Informed RRT* (Gammell, Srinivasa & Barfoot, IROS 2014): RRT* (rrt_star.hpp) that, once it has a
// solution of length c_best, samples the informed set directly (for the point space the ellipse with
// foci start and goal and transverse diameter c_best, informed_sampling.hpp) and prunes the vertices
// that cannot lie on a shorter path; its radius constant then follows the informed set's measure.
#include <random>

#include "gridnav/planning_problem.hpp"

namespace gridnav {

template <class Problem>
void informed_rrt_star(const Problem& problem, std::mt19937_64& rng, PlannerResult& result);

extern template void informed_rrt_star<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
struct PoseProblem;  // pose_planner.hpp
extern template void informed_rrt_star<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav
