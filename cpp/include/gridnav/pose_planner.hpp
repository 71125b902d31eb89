#pragma once
// A planner of the registry for a robot with a heading, a footprint and a motion model (robot.hpp) on
// an OccupancyGrid: the parts are built once (the free cells, the pose space of the motion model, the
// certified footprint check) and any number of queries answered, each with the planner the options
// name, under the options' budgets. The same RRT, RRT*, Informed RRT* and RRT-Connect as the point
// robot's (rrt.hpp ...), on the pose space; every path certified collision-free for the footprint
// along its continuous motion (footprint_check.hpp). Seeded and reproducible as Planner is.
// GNAT needs a symmetric metric: for a motion model whose cost is not symmetric (symmetric() of
// motion_model.hpp false), nearest = Gnat is answered by the linear search, exact for any distance
// (options() says so).
#include <chrono>
#include <vector>

#include "gridnav/footprint_check.hpp"
#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/planner_options.hpp"
#include "gridnav/planner_registry.hpp"
#include "gridnav/planner_result.hpp"
#include "gridnav/planning_problem.hpp"
#include "gridnav/robot.hpp"
#include "gridnav/se2_space.hpp"
#include "gridnav/se2_validity.hpp"

namespace gridnav {

struct PoseProblem : PlanningProblem<Se2Space, Se2Validity> {};

class PosePlanner {
public:
    // Keeps a reference to `grid` (occupied cells as the robot must avoid them: unknown already
    // resolved), which must outlive the planner and not change while it is in use. Throws
    // std::invalid_argument for bad options, a bad robot, or a planner that does not plan poses
    // (the any-angle search is for a point).
    PosePlanner(const OccupancyGrid& grid, const Robot& robot, const PlannerOptions& options)
        : PosePlanner(grid, robot, options, std::chrono::steady_clock::now()) {}
    PosePlanner(OccupancyGrid&& grid, const Robot& robot, const PlannerOptions& options) = delete;
    PosePlanner(const PosePlanner&) = delete;
    PosePlanner& operator=(const PosePlanner&) = delete;

    const PlannerOptions& options() const { return options_; }
    const Robot& robot() const { return robot_; }
    const PlannerInfo& info() const { return planner_info(options_.planner); }
    double setup_s() const { return setup_s_; }
    const FootprintChecker& checker() const { return checker_; }
    const Se2Space& space() const { return space_; }
    const OccupancyGrid& grid() const { return *grid_; }

    // Plans from `start` to `goal`. Never throws for a bad start or goal (status InvalidStart /
    // InvalidGoal with a message: outside the map, or the footprint on an occupied cell there).
    PlannerResult plan(const Pose2& start, const Pose2& goal) const;

private:
    // The shortcut (options.shortcut): waypoints dropped where the model's cheapest curve between two
    // non-adjacent ones is cheaper than the path between them and certified free.
    std::vector<Pose2> shortcut_waypoints(std::vector<Pose2> waypoints) const;

    // `started`: when construction began, for setup_s.
    PosePlanner(const OccupancyGrid& grid, const Robot& robot, const PlannerOptions& options,
                std::chrono::steady_clock::time_point started);

    const OccupancyGrid* grid_;
    Robot robot_;
    PlannerOptions options_;
    FreeCellSampler free_cells_;
    Se2Space space_;
    FootprintChecker checker_;
    Se2Validity validity_;
    double setup_s_ = 0.0;
};

}  // namespace gridnav
