#include "gridnav/pose_planner.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "gridnav/grid_geometry.hpp"

namespace gridnav {

namespace {

using Clock = std::chrono::steady_clock;

const OccupancyGrid& checked(const OccupancyGrid& grid, const Robot& robot, const PlannerOptions& options) {
    validate(options);
    validate(robot.motion);
    if (!planner_info(options.planner).run_poses) {
        throw std::invalid_argument(std::string("PosePlanner: planner '") + planner_type_name(options.planner) +
                                    "' plans for a point robot only, not for a robot with a heading");
    }
    if (!(robot.check_tolerance > 0.0) || !std::isfinite(robot.check_tolerance)) {
        throw std::invalid_argument("PosePlanner: check_tolerance must be finite and > 0, got " +
                                    format_number(robot.check_tolerance));
    }
    return grid;
}

// Why a pose cannot be planned from or to; empty when it can.
std::string pose_problem(const OccupancyGrid& grid, const FootprintChecker& checker, const Pose2& p, const char* what) {
    const std::string at = std::string(what) + " (" + format_number(p.x) + ", " + format_number(p.y) + ", yaw " +
                           format_number(p.yaw) + ")";
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return at + " is not finite";
    if (!grid.geometry().contains_point(p.x, p.y)) return at + " lies outside the map";
    if (!checker.pose_free(p)) return at + ": the footprint there overlaps an occupied cell or leaves the map";
    return "";
}

// GNAT prunes by the triangle inequality of a symmetric metric. The cost of a model that is not
// symmetric (Dubins; Reeds-Shepp with reverse_cost != 1; point-turn with rotation_cost > 0) is not
// one, so GNAT missed nearest vertices: RRT with Dubins on the canonical map found no path in 10 s,
// where the linear search found one in 0.04 s. The linear search is exact for any distance.
PlannerOptions exact_nearest(PlannerOptions options, const MotionModel& motion) {
    if (options.nearest == NearestNeighborsType::Gnat && !symmetric(motion)) options.nearest = NearestNeighborsType::Linear;
    return options;
}

}  // namespace

PosePlanner::PosePlanner(const OccupancyGrid& grid, const Robot& robot, const PlannerOptions& options,
                         Clock::time_point started)
    : grid_(&checked(grid, robot, options)),
      robot_(robot),
      options_(exact_nearest(options, robot.motion)),
      free_cells_(grid),
      space_(free_cells_, robot_.motion),
      checker_(grid, robot_.footprint, robot_.check_tolerance),
      validity_(space_, checker_) {
    setup_s_ = std::chrono::duration<double>(Clock::now() - started).count();
}

PlannerResult PosePlanner::plan(const Pose2& start, const Pose2& goal) const {
    const Clock::time_point started = Clock::now();
    const PlannerOptions& o = options_;
    const PlanningBudget budget(o.max_iterations, o.time_limit_s, started);
    PlannerResult r;
    r.setup_s = setup_s_;
    r.path.resize(0, 2);
    if (refuse_query(r, pose_problem(*grid_, checker_, start, "start"), pose_problem(*grid_, checker_, goal, "goal"))) {
        r.elapsed_s = budget.seconds();
        return r;
    }
    const PlannerInfo& planner = info();
    if (planner.kind != PlannerKind::ExactSearch) r.convergence.emplace();
    const PoseProblem problem{{space_, validity_, start, StateGoal<Pose2>{goal, o.goal_radius}, budget, o}};
    std::mt19937_64 rng(o.seed);
    planner.run_poses(problem, rng, r);
    if (o.shortcut && r.status == PlannerStatus::Solved && r.poses) {
        const double t = budget.seconds();
        ShortcutReport report;
        report.path_before = r.path;
        report.length_before = r.path_length;
        if (r.poses->waypoints.size() > 2) {
            std::vector<Pose2> shortened = shortcut_waypoints(r.poses->waypoints);
            if (shortened.size() < r.poses->waypoints.size()) space_.set_path(r, shortened);
        }
        report.time_s = budget.seconds() - t;
        r.shortcut = std::move(report);
    }
    r.elapsed_s = budget.seconds();
    return r;
}

std::vector<Pose2> PosePlanner::shortcut_waypoints(std::vector<Pose2> w) const {
    // Greedy rounds: from each kept pose, the farthest of the next kShortcutWindow poses that the
    // model's cheapest curve reaches more cheaply than the path does, with a certified free curve.
    constexpr std::size_t kShortcutWindow = 48;
    constexpr int kRounds = 8;
    for (int round = 0; round < kRounds && w.size() > 2; ++round) {
        std::vector<double> along(w.size(), 0.0);  // the path's cost from w[0] to each pose
        for (std::size_t k = 1; k < w.size(); ++k) along[k] = along[k - 1] + space_.distance(w[k - 1], w[k]);
        std::vector<Pose2> kept{w.front()};
        std::size_t i = 0;
        bool changed = false;
        while (i + 1 < w.size()) {
            std::size_t next = i + 1;
            for (std::size_t j = std::min(w.size() - 1, i + kShortcutWindow); j > i + 1; --j) {
                const Curve c = space_.curve(w[i], w[j]);
                if (curve_cost(robot_.motion, c) < along[j] - along[i] - 1e-9 && checker_.curve_free(c)) {
                    next = j;
                    changed = true;
                    break;
                }
            }
            kept.push_back(w[next]);
            i = next;
        }
        w.swap(kept);
        if (!changed) break;
    }
    return w;
}

}  // namespace gridnav
