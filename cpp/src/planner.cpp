#include "gridnav/planner.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "gridnav/distance_transform.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/path_shortcut.hpp"
#include "gridnav/rrt_star.hpp"
#include "gridnav/segment_check.hpp"
#include "search_tree.hpp"

namespace gridnav {

namespace {

using Clock = std::chrono::steady_clock;

// endpoint_problem on the planning grid, whose occupied cells include the inflated ones.
std::string planner_endpoint_problem(const OccupancyGrid& grid, const Vector2& p, double robot_radius, const char* what) {
    std::string problem = endpoint_problem(grid, p, what);
    if (!problem.empty() && robot_radius > 0.0 && grid.geometry().contains_point(p.x(), p.y())) {
        problem += " or within robot_radius " + format_number(robot_radius) + " of one";
    }
    return problem;
}

// Refuses an iteration budget whose trees could outgrow the memory limit, before anything is built:
// every sample adds at most one vertex to a tree (two-tree planners: one to each, give or take the
// greedy steps of the connect). With a finite time limit the clock may end the run long before the
// iteration budget (a budget of 10^12 samples and 1 s is a way to run for a second), so the tree is
// then checked as it grows instead (Tree::add); so is a run with no iteration budget.
void require_tree_memory(const PlannerOptions& o) {
    const PlannerKind kind = planner_info(o.planner).kind;
    if (kind == PlannerKind::LatticeSearch) return;
    if (kind == PlannerKind::ExactSearch || std::isfinite(o.time_limit_s) || !o.max_iterations) return;
    const double trees = kind == PlannerKind::TwoTrees ? 2.0 : 1.0;
    const double vertices = trees * (static_cast<double>(*o.max_iterations) + 1.0);
    require_memory(vertices * detail::kVertexBytes<PointSpace::State>,
                   "a tree of max_iterations + 1 = " + format_number(static_cast<double>(*o.max_iterations) + 1.0) +
                       " vertices" + (trees > 1.0 ? " (two of them)" : ""),
                   "Planner");
}

// The planner's own grid: the inflated copy when robot_radius > 0, none otherwise. Validates first.
std::unique_ptr<const OccupancyGrid> inflated_copy(const OccupancyGrid& grid, const PlannerOptions& options) {
    validate(options);
    if (!planner_info(options.planner).run) {
        throw std::invalid_argument(std::string("Planner: planner '") + planner_type_name(options.planner) +
                                    "' plans for a robot with a heading: give it a robot (footprint and motion model)");
    }
    require_tree_memory(options);
    if (options.robot_radius == 0.0) return nullptr;
    return std::make_unique<const OccupancyGrid>(inflate_obstacles(grid, options.robot_radius));
}

}  // namespace

Planner::Planner(const OccupancyGrid& grid, const PlannerOptions& options, Clock::time_point started)
    : inflated_(inflated_copy(grid, options)),
      grid_(inflated_ ? inflated_.get() : &grid),
      options_(options),
      free_cells_(*grid_),
      space_(free_cells_),
      validity_(*grid_) {
    setup_s_ = std::chrono::duration<double>(Clock::now() - started).count();
}

double Planner::gamma() const { return resolved_rrt_star_gamma(options_, free_area()); }

double Planner::near_radius(std::size_t n) const { return rrt_star_radius(gamma(), n, options_.step); }

PlannerResult Planner::plan(const Vector2& start, const Vector2& goal) const {
    const Clock::time_point started = Clock::now();
    const PlannerOptions& o = options_;
    const PlanningBudget budget(o.max_iterations, o.time_limit_s, started);
    PlannerResult r;
    r.setup_s = setup_s_;
    r.path.resize(0, 2);

    if (refuse_query(r, planner_endpoint_problem(*grid_, start, o.robot_radius, "start"),
                     planner_endpoint_problem(*grid_, goal, o.robot_radius, "goal"))) {
        r.elapsed_s = budget.seconds();
        return r;
    }

    const PlannerInfo& planner = info();
    if (planner.kind != PlannerKind::ExactSearch) r.convergence.emplace();
    const PointProblem problem{{space_, validity_, start, StateGoal<Vector2>{goal, o.goal_radius}, budget, o}};
    std::mt19937_64 rng(o.seed);
    planner.run(problem, rng, r);
    // The shortcut draws from the same generator, after the planner: the planner's own result does not
    // depend on whether the shortcut is on.
    if (o.shortcut && r.status == PlannerStatus::Solved) {
        ShortcutReport report;
        report.path_before = r.path;
        report.length_before = r.path_length;
        const double t = budget.seconds();
        r.path = shortcut_path(*grid_, r.path, rng);
        r.path_length = polyline_length(r.path);
        report.time_s = budget.seconds() - t;
        r.shortcut = std::move(report);
    }
    r.elapsed_s = budget.seconds();
    return r;
}

PlannerResult plan(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal, const PlannerOptions& options) {
    return Planner(grid, options).plan(start, goal);
}

}  // namespace gridnav
