#pragma once
// What a planner is given for one query: a state space, a validity checker, the start, a goal, the
// budgets and the options. The planners (rrt.hpp, rrt_star.hpp, informed_rrt_star.hpp,
// rrt_connect.hpp) are templates over it, so that one RRT* serves every state space; PointProblem is
// the point robot's, planned on an occupancy grid.
#include "gridnav/planner_options.hpp"
#include "gridnav/planning_budget.hpp"
#include "gridnav/point_space.hpp"
#include "gridnav/point_validity.hpp"

namespace gridnav {

// Reached when a vertex within `radius` of `state` has a valid motion to it; the path then ends
// exactly at `state`.
template <class State>
struct StateGoal {
    State state;
    double radius = 0.0;
};

// References, valid for the call; the start and the goal are valid states.
template <class Space, class Validity>
struct PlanningProblem {
    using SpaceType = Space;
    using State = typename Space::State;

    const Space& space;
    const Validity& validity;
    State start;
    StateGoal<State> goal;
    PlanningBudget budget;
    const PlannerOptions& options;
};

struct PointProblem : PlanningProblem<PointSpace, PointValidity> {};

}  // namespace gridnav
