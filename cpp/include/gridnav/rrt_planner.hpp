#pragma once
// The sampling planners for a point robot without kinematic constraints on an OccupancyGrid, behind one
// class: straight-line edges, checked cell by cell with the exact traversal (segment_check.hpp), so no
// path clips a corner.
//
// RRT follows the pseudo-code of the assignment (LaValle 1998; Karaman & Frazzoli 2011, Alg. 3):
//   for i = 1..n: x_rand <- SampleFree; x_nearest <- Nearest(V, x_rand);
//                 x_new <- Steer(x_nearest, x_rand);
//                 if ObstacleFree(x_nearest, x_new): add vertex x_new and edge (x_nearest, x_new)
// RRT* (Karaman & Frazzoli 2011, Alg. 6) then picks the cheapest collision-free parent among the
// vertices within r(n) = min(gamma * sqrt(log n / n), step) of x_new (n = vertices in the tree) and
// rewires those neighbours through x_new where that shortens their path from the start.
// Informed RRT* (Gammell, Srinivasa & Barfoot 2014) is RRT* that, once it has a solution of length
// c_best, samples the ellipse with foci start and goal and transverse diameter c_best (direct sampling,
// informed_sampling.hpp) and prunes the vertices that cannot lie on a shorter path.
// RRT-Connect (Kuffner & LaValle 2000) grows a tree from the start and one from the goal (rrt_connect.hpp).
// "any-angle" is no sampling planner: the exact optimum (any_angle_optimum.hpp) as a PlannerResult.
// Every planner may shortcut its path afterwards (options.shortcut, path_shortcut.hpp).
//
// Reproducible: every random choice comes from one std::mt19937_64 seeded with options.seed, turned
// into doubles as (bits >> 11) * 2^-53 and into cell indices by multiplication, never through the
// standard library's distributions (portable_random.hpp); ties between equally near vertices go to the
// oldest one. So a seed gives the same tree and path bit for bit with any standard library, as long as
// the iteration budget (not the clock) ends the run.
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

enum class PlannerType { Rrt, RrtStar, RrtConnect, InformedRrtStar, AnyAngle };

// OMPL's nearest-neighbour structures. GNAT and Linear are exact (Linear is the brute-force
// oracle); SqrtApprox is approximate and may pick another vertex than the nearest.
enum class NearestNeighborsType { Gnat, SqrtApprox, Linear };

enum class PlannerStatus {
    Solved,        // a path from the start to exactly the goal point
    NoPath,        // the iteration or time budget ran out first
    InvalidStart,  // the start is non-finite, outside the grid or on an occupied (or inflated) cell
    InvalidGoal,   // the same for the goal
};

enum class StopReason {
    FirstSolution,    // keep_running is off and a solution was found
    IterationBudget,  // max_iterations samples drawn
    TimeLimit,        // time_limit_s elapsed
    InvalidInput,     // nothing was planned (invalid start or goal)
    SearchComplete,   // an exact search ("any-angle") ran to its end: the optimum, or proof that none exists
};

// Names as the CLI and Python spell them: "rrt", "rrt-star", "rrt-connect", "informed-rrt-star",
// "any-angle"; "gnat", "sqrt-approx", "linear"; "solved", "no_path", "invalid_start", "invalid_goal";
// "first_solution", "iteration_budget", "time_limit", "invalid_input", "search_complete". The parsers
// ignore case and also accept '_' for '-' (and "rrt*", "rrtstar", "rrtconnect", "informed-rrt*",
// "informedrrtstar", "anyangle", "sqrtapprox"), and throw std::invalid_argument naming the option
// ("planner", "nearest") and the canonical names for anything else. The *_name functions throw
// std::invalid_argument for a value that is no enumerator (cast from a bad integer).
PlannerType planner_type_from_name(const std::string& name);
NearestNeighborsType nearest_neighbors_from_name(const std::string& name);
const char* planner_type_name(PlannerType type);
const char* nearest_neighbors_name(NearestNeighborsType type);
// Every canonical name, in the order of the enumerators: {"rrt", "rrt-star", "rrt-connect",
// "informed-rrt-star", "any-angle"} and {"gnat", "sqrt-approx", "linear"}. The same table as the
// parsers and the names above.
std::vector<std::string> planner_type_names();
std::vector<std::string> nearest_neighbors_names();
const char* status_name(PlannerStatus status);
const char* stop_reason_name(StopReason reason);

// Which option means what to which planner: "rrt-connect" uses no goal_bias, goal_radius or gamma (its
// goal tree is rooted at the goal point itself, and it has no neighbourhood); "any-angle" uses only
// robot_radius, shortcut and, for the shortcut's draws, seed (its exact search has no samples or budgets).
struct PlannerOptions {
    PlannerType planner = PlannerType::Rrt;
    NearestNeighborsType nearest = NearestNeighborsType::Gnat;
    double step = 25.0;                 // maximum edge length (Steer), world units; > 0
    double goal_bias = 0.05;            // probability that a sample is the goal point; in [0, 1]
    double goal_radius = 10.0;          // a vertex within this distance of the goal may connect to it; >= 0
    long long max_iterations = 20000;   // samples drawn at most; >= 1
    double time_limit_s = 5.0;          // wall-clock budget of the planning in seconds; > 0 (+inf allowed)
    bool keep_running = false;          // keep sampling after the first solution, to shorten it
    std::optional<double> gamma;        // RRT* radius constant; > 0; unset = default_rrt_star_gamma(free area)
    double robot_radius = 0.0;          // obstacles are inflated by it (inflate_obstacles); >= 0
    std::uint64_t seed = 0;             // the generator's seed
    bool shortcut = false;              // shortcut the path after planning (path_shortcut.hpp)
};

// keep_running's usual choice: true for RRT* and Informed RRT*, which improve their path while they
// run; false for RRT and RRT-Connect, whose first solution is their answer (and for "any-angle", which
// has no samples). For front ends that let the user leave keep_running unset.
bool default_keep_running(PlannerType type);

// Throws std::invalid_argument for anything outside the ranges above, e.g. "RrtPlanner: step must be
// > 0, got -1": the option as Python spells it (time_limit_s is "time_limit"), the value as %g does.
// The one place the options are checked; the bindings add no checks of their own.
void validate(const PlannerOptions& options);

// The RRT* radius constant from the free area mu (world units^2): 1.1 times the bound
// gamma* = 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d) of Karaman & Frazzoli (IJRR 2011, Thm. 34 and 38),
// d = 2, zeta_2 = pi (the unit disc): 1.1 * sqrt(6 mu / pi). The theorems need gamma > gamma*; the
// factor 1.1 is OMPL's default rewire factor. It also exceeds the smaller (2 (1 + 1/d))^(1/d) form
// that OMPL's RRTstar uses, so it satisfies both readings. Throws std::invalid_argument for mu <= 0.
double default_rrt_star_gamma(double free_area);

// Why the best solution changed: after `iteration` samples (0 = before the first one), `time_s`
// seconds into the run, the best path became `length` long.
struct Improvement {
    long long iteration = 0;
    double time_s = 0.0;
    double length = 0.0;
};

// Times are seconds from the start of plan() unless said otherwise; setup_s adds the planner's
// construction, so the time to a first solution including the set-up is setup_s + time_to_first_solution_s.
struct PlannerResult {
    PlannerStatus status = PlannerStatus::NoPath;
    StopReason stop_reason = StopReason::InvalidInput;
    std::string message;                  // why the start or goal is invalid; empty otherwise
    Points2 path;                         // (K, 2) from the start point to exactly the goal point; empty unless solved
    double path_length = std::numeric_limits<double>::quiet_NaN();  // sum of the path's segment lengths; NaN unless solved
    // The tree grown from the start (RRT-Connect's start tree; empty for "any-angle").
    Points2 nodes;                        // (N, 2) the tree's vertices; row 0 is the start
    std::vector<long long> parents;       // (N,) index of each vertex's parent, -1 for the root
    std::vector<double> costs;            // (N,) length of the tree path from the start to each vertex
    // RRT-Connect's tree grown from the goal; empty for the other planners.
    Points2 goal_nodes;                   // (M, 2) its vertices; row 0 is the goal
    std::vector<long long> goal_parents;  // (M,) index of each vertex's parent in goal_nodes, -1 for the root
    std::vector<double> goal_costs;       // (M,) length of the tree path from each vertex to the goal
    long long iterations = 0;             // samples drawn
    long long first_solution_iteration = -1;
    double time_to_first_solution_s = std::numeric_limits<double>::quiet_NaN();  // NaN without a solution
    double elapsed_s = 0.0;               // the whole call, the shortcut included
    std::vector<Improvement> improvements;  // each decrease of the planner's best length, the first solution first
    double gamma = std::numeric_limits<double>::quiet_NaN();  // the RRT* constant used last; NaN for the others
    // The path as the planner found it, before options.shortcut; equal to path and path_length when the
    // shortcut is off or nothing was solved.
    Points2 path_before_shortcut;
    double length_before_shortcut = std::numeric_limits<double>::quiet_NaN();
    double shortcut_time_s = 0.0;         // seconds the shortcut took (0 when off)
    double setup_s = 0.0;                 // seconds the planner's construction took (RrtPlanner::setup_s)
};

// Every planner by name (options.planner). One planner answers any number of queries (plan()).
class RrtPlanner {
public:
    // With robot_radius 0 the planner keeps a reference to `grid`, not a copy: `grid` must outlive the
    // planner and not change while it is in use. With robot_radius > 0 it keeps its own inflated copy.
    // Reads the free cells once (FreeCellSampler). Throws std::invalid_argument for bad options (see
    // validate).
    RrtPlanner(const OccupancyGrid& grid, const PlannerOptions& options)
        : RrtPlanner(grid, options, std::chrono::steady_clock::now()) {}
    // A temporary grid would not outlive the planner.
    RrtPlanner(OccupancyGrid&& grid, const PlannerOptions& options) = delete;

    const PlannerOptions& options() const { return options_; }
    // The grid the planner plans on: the input, or its inflated copy.
    const OccupancyGrid& planning_grid() const { return *grid_; }
    // Seconds the construction took: the inflation (robot_radius > 0), the free cells, gamma.
    double setup_s() const { return setup_s_; }
    // Area of the free cells of planning_grid(), world units^2 (the measure of X_free).
    double free_area() const;
    // The RRT* constant plan() uses: options.gamma when set, else default_rrt_star_gamma(free_area())
    // (0 when no cell is free).
    double gamma() const { return gamma_; }
    // The RRT* neighbourhood radius with n vertices in the tree: min(gamma sqrt(log n / n), step);
    // 0 for n <= 1.
    double near_radius(std::size_t n) const;

    // Plans from `start` to `goal` (world units). SampleFree draws uniformly from the free cells'
    // area; with probability goal_bias the sample is the goal point instead. RRT, RRT*, Informed RRT*:
    // a vertex within goal_radius of the goal whose edge to the goal is free is a solution: the path
    // continues to the goal point. RRT-Connect: a solution is a connection of its two trees. The best
    // solution (shortest path) is returned, then shortcut when options.shortcut is set. Never throws
    // for a bad start or goal (status InvalidStart / InvalidGoal), and the planning never runs past its
    // budgets ("any-angle" has none: its search runs to its end; the shortcut runs after the budgets,
    // its time in shortcut_time_s).
    PlannerResult plan(const Vector2& start, const Vector2& goal) const;

private:
    // `started`: when construction began, for setup_s.
    RrtPlanner(const OccupancyGrid& grid, const PlannerOptions& options, std::chrono::steady_clock::time_point started);

    std::shared_ptr<const OccupancyGrid> inflated_;  // the planner's own grid when robot_radius > 0
    const OccupancyGrid* grid_;                      // the grid planned on: the caller's or *inflated_
    PlannerOptions options_;
    FreeCellSampler free_cells_;
    double gamma_ = 0.0;
    double setup_s_ = 0.0;
};

// RrtPlanner(grid, options).plan(start, goal).
PlannerResult plan(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal,
                   const PlannerOptions& options);

}  // namespace gridnav
