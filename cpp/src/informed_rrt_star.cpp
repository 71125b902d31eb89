#include "gridnav/informed_rrt_star.hpp"

#include "gridnav/pose_planner.hpp"

#include "rrt_star_search.hpp"

namespace gridnav {

template <class Problem>
void informed_rrt_star(const Problem& problem, std::mt19937_64& rng, PlannerResult& result) {
    detail::run_rrt_star<Problem, true>(problem, rng, result);
}

template void informed_rrt_star<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
template void informed_rrt_star<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav
