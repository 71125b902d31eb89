#include "gridnav/planner_result.hpp"

#include <cmath>

namespace gridnav {

const char* status_name(PlannerStatus status) {
    switch (status) {
        case PlannerStatus::Solved: return "solved";
        case PlannerStatus::NoPath: return "no_path";
        case PlannerStatus::InvalidStart: return "invalid_start";
        default: return "invalid_goal";
    }
}

const char* stop_reason_name(StopReason reason) {
    switch (reason) {
        case StopReason::FirstSolution: return "first_solution";
        case StopReason::IterationBudget: return "iteration_budget";
        case StopReason::TimeLimit: return "time_limit";
        case StopReason::SearchComplete: return "search_complete";
        default: return "invalid_input";
    }
}

void record_improvement(PlannerResult& r, long long iteration, double time_s, double length) {
    if (!r.convergence) r.convergence.emplace();
    std::vector<Improvement>& c = *r.convergence;
    if (!c.empty() && !(length < c.back().length)) return;
    if (c.empty()) {
        r.first_solution_iteration = iteration;
        r.time_to_first_solution_s = time_s;
    }
    c.push_back(Improvement{iteration, time_s, length});
}

bool refuse_query(PlannerResult& r, const std::string& start_problem, const std::string& goal_problem) {
    if (!start_problem.empty()) {
        r.status = PlannerStatus::InvalidStart;
        r.message = start_problem;
    } else if (!goal_problem.empty()) {
        r.status = PlannerStatus::InvalidGoal;
        r.message = goal_problem;
    }
    return !r.message.empty();
}

void set_solved_path(PlannerResult& r, const std::vector<Vector2>& points) {
    r.status = PlannerStatus::Solved;
    r.path.resize(static_cast<Eigen::Index>(points.size()), 2);
    for (std::size_t i = 0; i < points.size(); ++i) r.path.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    r.path_length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double dx = points[i].x() - points[i - 1].x();
        const double dy = points[i].y() - points[i - 1].y();
        r.path_length += std::sqrt(dx * dx + dy * dy);
    }
}

}  // namespace gridnav
