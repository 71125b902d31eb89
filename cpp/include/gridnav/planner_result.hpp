#pragma once
// What one planning call gives: a core every planner fills (status, stop reason, path, length,
// iterations, timings) and parts that exist only where they apply: the trees of the sampling
// planners, the convergence of the ones that sample, the shortcut when it ran, the RRT* constant.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

enum class PlannerStatus {
    Solved,        // a path from the start to exactly the goal point
    NoPath,        // the iteration or time budget ran out first, or (an exact search) none exists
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

// "solved", "no_path", "invalid_start", "invalid_goal"; "first_solution", "iteration_budget",
// "time_limit", "invalid_input", "search_complete".
const char* status_name(PlannerStatus status);
const char* stop_reason_name(StopReason reason);

// Why the best solution changed: after `iteration` samples (0 = before the first one), `time_s`
// seconds into the run, the best path became `length` long.
struct Improvement {
    long long iteration = 0;
    double time_s = 0.0;
    double length = 0.0;
};

// A search tree as arrays, one row a vertex; row 0 is the root.
struct TreeArrays {
    StateRows nodes;                // (N, D) the vertices' states (D = 2 for a point: x, y)
    std::vector<long long> parents; // (N,) index of each vertex's parent, -1 for the root
    std::vector<double> costs;      // (N,) length of the tree path between the root and each vertex
};

// The path as the planner found it, before the shortcut (path_shortcut.hpp) replaced it.
struct ShortcutReport {
    Points2 path_before;
    double length_before = std::numeric_limits<double>::quiet_NaN();
    double time_s = 0.0;  // seconds the shortcut took, included in elapsed_s
};

// The path of a robot with a heading (the pose planners, se2_space.hpp) as it drives it. `curve` is
// exact: its start and segments rebuild every pose (se2_curve.hpp); `samples` are poses along it for
// pictures and checks, at most `spacing` apart (in length; in radians along a turn in place).
struct PosePath {
    Curve curve;
    // The poses the curve joins by the model's cheapest curves (a tree's vertices; Hybrid A*'s nodes
    // and the goal): what the shortcut joins anew.
    std::vector<Pose2> waypoints;
    std::vector<CurvePoint> samples;
    double spacing = 0.0;
    double travelled = 0.0;      // the distance the reference point drives; the result's path_length is the cost
    int direction_changes = 0;   // forward <-> reverse
};

// Times are seconds from the start of plan() unless said otherwise; setup_s adds the planner's
// construction, so the time to a first solution including the set-up is setup_s + time_to_first_solution_s.
struct PlannerResult {
    PlannerStatus status = PlannerStatus::NoPath;
    StopReason stop_reason = StopReason::InvalidInput;
    std::string message;  // why the start or goal is invalid; empty otherwise
    Points2 path;         // (K, 2) from the start point to exactly the goal point; empty unless solved
    double path_length = std::numeric_limits<double>::quiet_NaN();  // sum of the path's segment lengths; NaN unless solved
    long long iterations = 0;  // samples drawn
    long long first_solution_iteration = -1;
    double time_to_first_solution_s = std::numeric_limits<double>::quiet_NaN();  // NaN without a solution
    double elapsed_s = 0.0;  // the whole call, the shortcut included
    double setup_s = 0.0;    // seconds the planner's construction took (Planner::setup_s)

    // The parts that apply to some planners only.
    std::optional<TreeArrays> tree;       // the sampling planners: the tree grown from the start
    std::optional<TreeArrays> goal_tree;  // the two-tree planners: the tree grown from the goal (costs to the goal)
    // The sampling planners: each decrease of the best length, the first solution first.
    std::optional<std::vector<Improvement>> convergence;
    std::optional<double> gamma;              // RRT* and Informed RRT*: the radius constant used last
    std::optional<ShortcutReport> shortcut;   // when options.shortcut is on and a path was found
    // The pose planners: the path as curves; `path` then holds the positions of its samples, and
    // path_length its cost under the motion model (its length, for the models without cost factors).
    std::optional<PosePath> poses;
    // Hybrid A*: the poses it expanded, in the order it expanded them (N, 3).
    std::optional<StateRows> expanded;
};

// Records a best length of `length` found after `iteration` samples, `time_s` seconds into the call:
// appended to result.convergence when it is shorter than the last one (the first one creates it and
// sets first_solution_iteration and time_to_first_solution_s).
void record_improvement(PlannerResult& result, long long iteration, double time_s, double length);

// Why a query cannot be planned: the start's problem (status InvalidStart) or else the goal's
// (InvalidGoal), each empty when there is none. Returns true, with the status and message set, when
// one is not empty.
bool refuse_query(PlannerResult& result, const std::string& start_problem, const std::string& goal_problem);

// Sets status Solved, the path (the points in order, from the start to exactly the goal) and its
// length, the sum of its segment lengths.
void set_solved_path(PlannerResult& result, const std::vector<Vector2>& points);

}  // namespace gridnav
