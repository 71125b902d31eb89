#pragma once
// What RrtPlanner::plan hands to each planner's loop, and the two ways a loop reports back: a new best
// length, and the final path.
#include <chrono>
#include <random>
#include <vector>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/rrt_planner.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// One plan() call: a valid start and goal (free cells of `grid`), the planner's options and the clock
// its time budget runs on. References, valid for the call.
struct PlanningQuery {
    const OccupancyGrid& grid;          // the grid planned on (obstacles inflated)
    const FreeCellSampler& free_cells;  // SampleFree on `grid`
    const PlannerOptions& options;
    Vector2 start;
    Vector2 goal;
    std::chrono::steady_clock::time_point started;  // when plan() was called

    // Seconds since `started`.
    double seconds() const;
    // True once the time budget options.time_limit_s is used up.
    bool out_of_time() const { return seconds() >= options.time_limit_s; }
};

// Records a best length of `length` found after `iteration` samples, `time_s` seconds into the call:
// appended to result.improvements when it is shorter than the last one; the first one also sets
// first_solution_iteration and time_to_first_solution_s.
void record_improvement(PlannerResult& result, long long iteration, double time_s, double length);

// Sets status Solved, the path (the points in order, from the start to exactly the goal) and its
// length, the sum of its segment lengths.
void set_solved_path(PlannerResult& result, const std::vector<Vector2>& points);

}  // namespace gridnav
