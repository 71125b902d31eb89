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
//   the goal is the goal state itself, as an OMPL user plans to a point (SimpleSetup's
//           setStartAndGoalStates with its default threshold, machine epsilon): the planners reach it
//           by sampling it (goal bias, RRTConnect's goal tree, the BIT* family's goal vertex), so
//           their paths end exactly at the goal and they optimise the whole path, as gridnav's
//           planners do. No segment is appended afterwards: the length of the path OMPL returns is
//           the length compared.
//
// The grid must outlive every object built on it here.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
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

// The plane of the grid's extent with gridnav's validity checks; set up.
ompl::base::SpaceInformationPtr make_space_information(const OccupancyGrid& grid);

// The goal threshold: SimpleSetup::setStartAndGoalStates' default, so a state satisfies the goal
// only when it is the goal state.
double exact_goal_threshold();

// One query (world units): the start state, the exact goal state (an ompl::base::GoalState with
// exact_goal_threshold()), and the path-length objective of the RRT* family.
ompl::base::ProblemDefinitionPtr make_problem(const ompl::base::SpaceInformationPtr& si, const Vector2& start,
                                              const Vector2& goal);

// (K, 2): the path's states as OMPL returns them, nothing added.
Points2 solution_points(const ompl::geometric::PathGeometric& path);

// Sum of the segment lengths of a (K, 2) polyline; 0 for K < 2.
double polyline_length(const Points2& p);

}  // namespace gridnav::ompl_exact
