#include "gridnav/any_angle_planner.hpp"

#include <cmath>
#include <vector>

#include "gridnav/any_angle_optimum.hpp"
#include "gridnav/path_shortcut.hpp"

namespace gridnav {

void any_angle_plan(const PointProblem& problem, std::mt19937_64& /*rng*/, PlannerResult& r) {
    const AnyAngleOptimum optimum = any_angle_optimum(problem.validity.grid(), problem.start, problem.goal.state);
    r.stop_reason = StopReason::SearchComplete;
    if (!std::isfinite(optimum.length)) {
        r.status = PlannerStatus::NoPath;
        return;
    }
    std::vector<Vector2> points;
    for (Eigen::Index i = 0; i < optimum.path.rows(); ++i) points.push_back(optimum.path.row(i).transpose());
    r.first_solution_iteration = 0;
    r.time_to_first_solution_s = problem.budget.seconds();
    set_solved_path(r, points);
}

}  // namespace gridnav
