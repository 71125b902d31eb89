#pragma once
// A planner of the registry (planner_registry.hpp) for a point robot on an OccupancyGrid: it builds the
// parts once (the grid planned on, obstacles inflated by the robot radius; the free cells; the point
// space and its exact validity checker) and answers any number of queries, each with the planner the
// options name, under the options' budgets, then the shortcut when asked.
//
// Reproducible: every random choice comes from one std::mt19937_64 seeded with options.seed, turned
// into doubles as (bits >> 11) * 2^-53 and into cell indices by multiplication, never through the
// standard library's distributions (portable_random.hpp); ties between equally near vertices go to the
// oldest one. So a seed gives the same tree and path bit for bit with any standard library, as long as
// the iteration budget (not the clock) ends the run.
#include <chrono>
#include <memory>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/planner_options.hpp"
#include "gridnav/planner_registry.hpp"
#include "gridnav/planner_result.hpp"
#include "gridnav/point_space.hpp"
#include "gridnav/point_validity.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

class Planner {
public:
    // With robot_radius 0 the planner keeps a reference to `grid`, not a copy: `grid` must outlive the
    // planner and not change while it is in use. With robot_radius > 0 it keeps its own inflated copy.
    // Reads the free cells once (FreeCellSampler). Throws std::invalid_argument for bad options (see
    // validate), and refuses (memory_budget.hpp) an iteration budget whose trees could outgrow the
    // memory limit when no finite time limit ends the run first.
    Planner(const OccupancyGrid& grid, const PlannerOptions& options)
        : Planner(grid, options, std::chrono::steady_clock::now()) {}
    // A temporary grid would not outlive the planner.
    Planner(OccupancyGrid&& grid, const PlannerOptions& options) = delete;
    // The parts point into the planner's own members.
    Planner(const Planner&) = delete;
    Planner& operator=(const Planner&) = delete;

    const PlannerOptions& options() const { return options_; }
    const PlannerInfo& info() const { return planner_info(options_.planner); }
    // The grid the planner plans on: the input, or its inflated copy.
    const OccupancyGrid& planning_grid() const { return *grid_; }
    // Seconds the construction took: the inflation (robot_radius > 0), the free cells.
    double setup_s() const { return setup_s_; }
    // Area of the free cells of planning_grid(), world units^2 (the measure of X_free).
    double free_area() const { return space_.free_measure(); }
    // The RRT* constant a run starts with: options.gamma when set, else default_rrt_star_gamma(free_area())
    // (0 when no cell is free).
    double gamma() const;
    // The RRT* neighbourhood radius with n vertices in the tree: min(gamma sqrt(log n / n), step);
    // 0 for n <= 1.
    double near_radius(std::size_t n) const;

    // Plans from `start` to `goal` (world units). Never throws for a bad start or goal (status
    // InvalidStart / InvalidGoal, with a message), and the planning never runs past its budgets (an
    // exact search has none: it runs to its end; the shortcut runs after the budgets, its time in
    // result.shortcut). The result holds the parts its planner's kind has (planner_result.hpp).
    PlannerResult plan(const Vector2& start, const Vector2& goal) const;

private:
    // `started`: when construction began, for setup_s.
    Planner(const OccupancyGrid& grid, const PlannerOptions& options, std::chrono::steady_clock::time_point started);

    std::unique_ptr<const OccupancyGrid> inflated_;  // the planner's own grid when robot_radius > 0
    const OccupancyGrid* grid_;                      // the grid planned on: the caller's or *inflated_
    PlannerOptions options_;
    FreeCellSampler free_cells_;
    PointSpace space_;
    PointValidity validity_;
    double setup_s_ = 0.0;
};

// Planner(grid, options).plan(start, goal).
PlannerResult plan(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal, const PlannerOptions& options);

}  // namespace gridnav
