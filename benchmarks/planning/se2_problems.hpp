#pragma once
// The scenes of the SE(2) benchmark, built in C++ exactly as the shipped scenarios define them
// (python/gridnav/data/canonical-car.toml and parallel-parking.toml): the map, the car (footprint,
// Reeds-Shepp turning radius, the footprint check's tolerance of a twentieth of a cell, as the Python
// layer defaults it), the query, and the step and goal radius gridnav's sampling planners run with.
// The scenarios' compass headings (0 toward smaller y, clockwise) are converted as gridnav converts
// them: yaw = radians(heading - 90), counter-clockwise in the grid's coordinates.
#include <string>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/robot.hpp"
#include "gridnav/se2_curve.hpp"

namespace gridnav::plan_bench {

struct Se2Scene {
    std::string name;     // "canonical-car" or "parking"
    OccupancyGrid grid;
    Robot robot;          // Reeds-Shepp; a run on Dubins swaps the model's kind only
    Pose2 start;
    Pose2 goal;
    double step;          // gridnav's steer distance (the scenario's, else PlannerOptions' default)
    double goal_radius;   // gridnav's goal radius (likewise)
    // Whether a forward-only car can solve the scene at all: the parking gap is entered in reverse
    // (the pose-planner tests show Hybrid A* exhausting its lattice there with Dubins).
    bool dubins_applies;
};

// The canonical map (1000 x 1000 cells, origin 0.5, the square [250, 500]^2 by cell centres) with a
// 20 x 10 car whose reference point is 4 cells from its rear edge, R = 30, (70, 422) -> (658, 435),
// both facing east (yaw 0).
Se2Scene canonical_car_scene();

// The street of parallel-parking.toml (20 x 8 m at 0.1 m, the kerb and two parked cars), a 4 x 1.8 m
// car (rear axle 0.9 m from its rear), R = 4.5 m, (13.5, 3.2) -> (7.6, 6.0), both facing east.
Se2Scene parking_scene();

// "canonical-car" or "parking"; std::invalid_argument otherwise.
Se2Scene se2_scene_from_name(const std::string& name);

}  // namespace gridnav::plan_bench
