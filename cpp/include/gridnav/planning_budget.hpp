#pragma once
// The budgets of one planning call, and the loop every sampling planner runs under them: an iteration
// budget (optional), a time limit, and the first solution when the planner is not asked to go on.
#include <chrono>
#include <optional>

#include "gridnav/planner_result.hpp"

namespace gridnav {

class PlanningBudget {
public:
    using Clock = std::chrono::steady_clock;

    // `max_iterations` unset: no iteration budget (the time limit ends the run).
    PlanningBudget(std::optional<long long> max_iterations, double time_limit_s, Clock::time_point started)
        : max_iterations_(max_iterations), time_limit_s_(time_limit_s), started_(started) {}

    // Seconds since the call started.
    double seconds() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }
    bool out_of_time() const { return seconds() >= time_limit_s_; }
    // Whether iteration `it` (from 1) is within the iteration budget.
    bool allows(long long it) const { return !max_iterations_ || it <= *max_iterations_; }

private:
    std::optional<long long> max_iterations_;
    double time_limit_s_;
    Clock::time_point started_;
};

// The loop of a sampling planner: iteration 1, 2, ... until a budget ends it or, without
// keep_running, the first solution. `search` has `bool solved() const` and `void iterate(long long)`.
// Sets result.iterations and result.stop_reason.
template <class Search>
void run_iterations(const PlanningBudget& budget, bool keep_running, Search& search, PlannerResult& result) {
    result.stop_reason = StopReason::IterationBudget;
    if (search.solved() && !keep_running) {
        result.stop_reason = StopReason::FirstSolution;
        return;
    }
    for (long long it = 1; budget.allows(it); ++it) {
        if (budget.out_of_time()) {
            result.stop_reason = StopReason::TimeLimit;
            return;
        }
        result.iterations = it;
        search.iterate(it);
        if (search.solved() && !keep_running) {
            result.stop_reason = StopReason::FirstSolution;
            return;
        }
    }
}

}  // namespace gridnav
