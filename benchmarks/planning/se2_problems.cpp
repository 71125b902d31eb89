#include "se2_problems.hpp"

#include <cmath>
#include <stdexcept>

#include "gridnav/footprint.hpp"
#include "gridnav/motion_model.hpp"

namespace gridnav::plan_bench {

namespace {

constexpr double kPi = 3.14159265358979323846;

double yaw_of_compass(double heading_deg) { return (heading_deg - 90.0) * kPi / 180.0; }

Robot reeds_shepp_car(double length, double width, double rear_overhang, double turning_radius,
                      double resolution) {
    MotionModel motion;
    motion.kind = MotionKind::ReedsShepp;
    motion.turning_radius = turning_radius;
    return Robot{Footprint::rectangle(length, width, rear_overhang), motion, resolution / 20.0};
}

}  // namespace

Se2Scene canonical_car_scene() {
    OccupancyGrid grid(GridGeometry(1000, 1000, 1.0, 0.5, 0.5));
    grid.add_rectangle(250, 250, 500, 500);
    // The scenario sets neither step nor goal radius: PlannerOptions' defaults, 25 and 10.
    return Se2Scene{"canonical-car", grid, reeds_shepp_car(20.0, 10.0, 4.0, 30.0, 1.0),
                    Pose2{70, 422, yaw_of_compass(90)}, Pose2{658, 435, yaw_of_compass(90)}, 25.0, 10.0, true};
}

Se2Scene parking_scene() {
    OccupancyGrid grid(GridGeometry(200, 80, 0.1, 0.0, 0.0));
    grid.add_rectangle(0.0, 7.2, 20.0, 8.0);   // the kerb
    grid.add_rectangle(1.5, 5.1, 6.2, 6.9);    // the parked car behind the gap
    grid.add_rectangle(12.4, 5.1, 17.0, 6.9);  // the parked car ahead of it
    return Se2Scene{"parking", grid, reeds_shepp_car(4.0, 1.8, 0.9, 4.5, 0.1), Pose2{13.5, 3.2, yaw_of_compass(90)},
                    Pose2{7.6, 6.0, yaw_of_compass(90)}, 1.0, 0.5, false};
}

Se2Scene se2_scene_from_name(const std::string& name) {
    if (name == "canonical-car") return canonical_car_scene();
    if (name == "parking") return parking_scene();
    throw std::invalid_argument("unknown SE(2) scene '" + name + "' (canonical-car, parking)");
}

}  // namespace gridnav::plan_bench
