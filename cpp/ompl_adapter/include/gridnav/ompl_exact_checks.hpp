#pragma once
// OMPL's geometric planners on gridnav's planning problems, with gridnav's own exact checks: the
// optional adapter library gridnav_ompl_adapter, built only with the tests or the benchmarks. It lets
// the benchmarks run OMPL's RRT, RRTConnect, RRT* and Informed RRT* as peers of gridnav's planners
// and the tests check that OMPL solves what gridnav solves, comparing like with like: OMPL's default
// motion check samples the edge at a fraction of the space's extent and lets paths clip obstacle
// corners, which gridnav's check never does. The core library and its headers (gridnav/*.hpp under
// cpp/include) do not depend on it; only this adapter exposes OMPL types.
//
//   states:  RealVectorStateSpace(2) bounded by the grid's extent;
//   a state is valid when it lies on a free cell of the grid (OccupancyGrid::is_free_point);
//   an edge is valid when segment_is_free holds both ways, so that it is valid under gridnav's
//           directed check in whichever direction a planner's path traverses it (RRTConnect's goal
//           tree is traversed against the direction it was grown in);
//   the goal is gridnav's: the goal point, reached from any state within the goal radius whose edge
//           to the goal point is free (ExactGoal); solution_points appends that last edge.
//
// The grid must outlive every object built on it here.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include <utility>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav::ompl_exact {

// The point of a state of the RealVectorStateSpace(2) built here.
Vector2 point_of(const ompl::base::State* s);

// gridnav's exact edge check in place of OMPL's sampled one (DiscreteMotionValidator): free both ways.
class ExactMotionValidator : public ompl::base::MotionValidator {
public:
    ExactMotionValidator(const ompl::base::SpaceInformationPtr& si, const OccupancyGrid& grid);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;

    // The longest free prefix, found by bisection on the exact check: no planner compared here calls
    // this overload, but OMPL requires it, and it must return a valid state.
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& last_valid) const override;

private:
    bool free_both_ways(const Vector2& a, const Vector2& b) const;

    const OccupancyGrid& grid_;
};

// gridnav's goal: within `radius` of the goal point (inclusive, as gridnav's planner) and with a free
// edge to it. Sampling the goal (goal bias, RRTConnect's goal tree) gives the goal point itself.
class ExactGoal : public ompl::base::GoalState {
public:
    ExactGoal(const ompl::base::SpaceInformationPtr& si, const OccupancyGrid& grid, const Vector2& goal, double radius);

    bool isSatisfied(const ompl::base::State* st) const override;
    // distance: set to the Euclidean distance to the goal point when not null.
    bool isSatisfied(const ompl::base::State* st, double* distance) const override;

private:
    const OccupancyGrid& grid_;
    Vector2 goal_;
};

// The plane of the grid's extent with gridnav's validity checks; set up.
ompl::base::SpaceInformationPtr make_space_information(const OccupancyGrid& grid);

// One query (world units): the start state, gridnav's goal, and the path-length objective of the
// RRT* family.
ompl::base::ProblemDefinitionPtr make_problem(const ompl::base::SpaceInformationPtr& si, const OccupancyGrid& grid,
                                              const Vector2& start, const Vector2& goal, double goal_radius);

// (K, 2): the path's states, then the goal point unless the path already ends there: the path
// gridnav's planner would return for the same tree.
Points2 solution_points(const ompl::geometric::PathGeometric& path, const Vector2& goal);

// Sum of the segment lengths of a (K, 2) polyline; 0 for K < 2.
double polyline_length(const Points2& p);

}  // namespace gridnav::ompl_exact
