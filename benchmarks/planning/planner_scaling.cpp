#include "planner_scaling.hpp"

#include <chrono>
#include <limits>

#include "bench_problem.hpp"

namespace gridnav::plan_bench {

std::vector<ScalingPoint> time_planner_scaling(const std::vector<long long>& iterations, int seeds) {
    const BenchProblem p = canonical_problem();
    std::vector<ScalingPoint> out;
    for (int seed = 1; seed <= seeds; ++seed) {
        for (const long long n : iterations) {
            for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar}) {
                PlannerOptions o;
                o.planner = type;
                o.step = p.step;
                o.goal_radius = p.goal_radius;
                o.max_iterations = n;
                o.time_limit_s = std::numeric_limits<double>::infinity();
                o.keep_running = true;
                o.seed = static_cast<std::uint64_t>(seed);
                const Planner planner(p.grid, o);
                const auto t0 = std::chrono::steady_clock::now();
                const PlannerResult r = planner.plan(p.start, p.goal);
                const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                out.push_back(ScalingPoint{type, n, static_cast<std::uint64_t>(seed), elapsed, r.tree->nodes.rows()});
            }
        }
    }
    return out;
}

}  // namespace gridnav::plan_bench
