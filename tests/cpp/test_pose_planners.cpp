// The planners for a robot with a heading: RRT, RRT*, Informed RRT*, RRT-Connect and Hybrid A* on the
// pose space of each motion model. Every path runs from exactly the start pose to exactly the goal
// pose, its segments rebuild its samples, its footprint is free at every densely sampled pose (an
// oracle apart from the checker: the polygon against every cell it could touch), its cost is the
// model's, runs are reproducible, and the registry keeps point planners and pose planners apart.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/convex_polygon.hpp"
#include "gridnav/footprint.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/pose_planner.hpp"

using namespace gridnav;

namespace {

constexpr double kPi = 3.14159265358979323846;

// 80 x 60 cells of 1: a wall across the middle with a gap of 14 cells at the top.
OccupancyGrid walled_grid() {
    OccupancyGrid grid(GridGeometry(80, 60, 1.0, 0.0, 0.0));
    grid.add_rectangle(38.5, 0.0, 41.5, 45.5);
    return grid;
}

Robot car(MotionKind kind) {
    Robot r{Footprint::rectangle(4.0, 2.0, 1.0), MotionModel{}, 0.05};
    r.motion.kind = kind;
    if (kind == MotionKind::PointTurn) {
        r.motion.rotation_cost = 1.0;
    } else {
        r.motion.turning_radius = 5.0;
    }
    return r;
}

PlannerOptions options(PlannerType type) {
    PlannerOptions o;
    o.planner = type;
    o.step = 8.0;
    o.goal_radius = 6.0;
    o.goal_bias = 0.1;
    // Hybrid A* expands up to 72 headings a cell: a point-turn robot needs 36,159 expansions below.
    o.max_iterations = type == PlannerType::HybridAStar ? 100000 : 20000;
    o.time_limit_s = INFINITY;
    o.keep_running = false;
    o.seed = 3;
    return o;
}

// The oracle: the footprint placed at the pose, its bounding cells each tested by separating axes
// (the polygon's edge normals and the square's), outside the map counting as occupied.
bool footprint_free_brute_force(const OccupancyGrid& grid, const Footprint& footprint, const Pose2& p) {
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    std::vector<Vector2> placed;
    for (const Vector2& v : footprint.vertices()) placed.emplace_back(p.x + c * v.x() - s * v.y(), p.y + s * v.x() + c * v.y());
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const Vector2& v : placed) {
        x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
    }
    const GridGeometry& g = grid.geometry();
    if (x0 < g.origin_x() || y0 < g.origin_y() || x1 > g.origin_x() + g.width() * g.resolution() ||
        y1 > g.origin_y() + g.height() * g.resolution()) {
        return false;
    }
    std::vector<Vector2> axes = {Vector2(1, 0), Vector2(0, 1)};
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const Vector2 e = placed[(i + 1) % placed.size()] - placed[i];
        axes.emplace_back(-e.y(), e.x());
    }
    for (int iy = static_cast<int>(std::floor(y0)) - 1; iy <= static_cast<int>(std::floor(y1)) + 1; ++iy) {
        for (int ix = static_cast<int>(std::floor(x0)) - 1; ix <= static_cast<int>(std::floor(x1)) + 1; ++ix) {
            const Cell cell{ix, iy};
            if (!g.contains(cell) || !grid.occupied_unchecked(cell)) continue;
            const Vector2 corners[4] = {Vector2(ix, iy), Vector2(ix + 1, iy), Vector2(ix, iy + 1), Vector2(ix + 1, iy + 1)};
            bool separated = false;
            for (const Vector2& a : axes) {
                double p0 = INFINITY, p1 = -INFINITY, q0 = INFINITY, q1 = -INFINITY;
                for (const Vector2& v : placed) p0 = std::min(p0, v.dot(a)), p1 = std::max(p1, v.dot(a));
                for (const Vector2& q : corners) q0 = std::min(q0, q.dot(a)), q1 = std::max(q1, q.dot(a));
                if (p1 < q0 || q1 < p0) {
                    separated = true;
                    break;
                }
            }
            if (!separated) return false;
        }
    }
    return true;
}

void check_path(const PosePlanner& planner, const PlannerResult& r, const Pose2& start, const Pose2& goal) {
    CAPTURE(r.iterations);
    const std::string stop = stop_reason_name(r.stop_reason);
    CAPTURE(stop);
    REQUIRE(r.status == PlannerStatus::Solved);
    REQUIRE(r.poses.has_value());
    const PosePath& path = *r.poses;
    CHECK(same_pose(path.curve.start, start, 0.0));
    CHECK(same_pose(path.curve.end(), goal, 1e-9));
    CHECK(same_pose(path.samples.front().pose, start, 0.0));
    CHECK(same_pose(path.samples.back().pose, goal, 1e-9));
    CHECK(r.path.rows() == static_cast<Eigen::Index>(path.samples.size()));
    CHECK(r.path_length == doctest::Approx(curve_cost(planner.robot().motion, path.curve)).epsilon(1e-12));
    CHECK(path.travelled == doctest::Approx(path.curve.length()).epsilon(1e-12));
    CHECK(planner.checker().curve_free(path.curve));
    // The oracle, every 2 cm of the curve rebuilt from its segments.
    int checked = 0;
    for (const CurvePoint& p : sample_curve(path.curve, 0.02)) {
        REQUIRE(footprint_free_brute_force(planner.grid(), planner.robot().footprint, p.pose));
        ++checked;
    }
    CHECK(checked > 100);
    // Forward-only models never reverse.
    if (planner.robot().motion.kind == MotionKind::Dubins) {
        for (const CurvePoint& p : path.samples) CHECK(p.direction >= 0);
    }
}

}  // namespace

TEST_CASE("Every pose planner crosses the wall through its gap, certified for the footprint at every pose") {
    const OccupancyGrid grid = walled_grid();
    const Pose2 start{10.0, 10.0, 0.0};
    const Pose2 goal{70.0, 10.0, kPi};
    for (MotionKind kind : {MotionKind::Dubins, MotionKind::ReedsShepp, MotionKind::PointTurn}) {
        for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar, PlannerType::InformedRrtStar,
                                 PlannerType::RrtConnect, PlannerType::HybridAStar}) {
            CAPTURE(static_cast<int>(kind));
            const std::string name = planner_type_name(type);
            CAPTURE(name);
            const PosePlanner planner(grid, car(kind), options(type));
            const PlannerResult r = planner.plan(start, goal);
            check_path(planner, r, start, goal);
            // Above the wall: the straight line is blocked.
            double highest = -INFINITY;
            for (const CurvePoint& p : r.poses->samples) highest = std::max(highest, p.pose.y);
            CHECK(highest > 45.5);
            // The same seed, the same path (Hybrid A* is deterministic whatever the seed).
            const PlannerResult again = planner.plan(start, goal);
            CHECK(again.path_length == r.path_length);
            CHECK(again.poses->curve.segments.size() == r.poses->curve.segments.size());
        }
    }
}

TEST_CASE("RRT* on poses shortens its first path when it keeps running") {
    const OccupancyGrid grid = walled_grid();
    PlannerOptions o = options(PlannerType::RrtStar);
    o.keep_running = true;
    o.max_iterations = 3000;
    const PosePlanner planner(grid, car(MotionKind::ReedsShepp), o);
    const PlannerResult r = planner.plan({10.0, 10.0, 0.0}, {70.0, 10.0, kPi});
    check_path(planner, r, {10.0, 10.0, 0.0}, {70.0, 10.0, kPi});
    REQUIRE(r.convergence.has_value());
    CHECK(r.convergence->size() >= 2);
    CHECK(r.convergence->back().length < r.convergence->front().length);
    CHECK(r.tree->nodes.cols() == 3);
}

TEST_CASE("Hybrid A* reports its expansions, and ends exactly at the goal by the analytic curve") {
    const OccupancyGrid grid = walled_grid();
    const PosePlanner planner(grid, car(MotionKind::ReedsShepp), options(PlannerType::HybridAStar));
    const PlannerResult r = planner.plan({10.0, 10.0, 0.0}, {70.0, 10.0, kPi});
    check_path(planner, r, {10.0, 10.0, 0.0}, {70.0, 10.0, kPi});
    REQUIRE(r.expanded.has_value());
    CHECK(r.expanded->rows() == r.iterations);
    CHECK(r.iterations > 0);
    CHECK(r.stop_reason == StopReason::FirstSolution);
}

TEST_CASE("A goal the footprint cannot stand on, and planners of the wrong kind, are refused") {
    const OccupancyGrid grid = walled_grid();
    const PosePlanner planner(grid, car(MotionKind::Dubins), options(PlannerType::Rrt));
    const PlannerResult on_wall = planner.plan({10.0, 10.0, 0.0}, {40.0, 10.0, 0.0});
    CHECK(on_wall.status == PlannerStatus::InvalidGoal);
    CHECK(on_wall.message.find("footprint") != std::string::npos);
    // Near the wall the centre is free but the rectangle is not.
    CHECK(planner.plan({36.5, 10.0, 0.0}, {70.0, 10.0, 0.0}).status == PlannerStatus::InvalidStart);
    CHECK_THROWS_AS(PosePlanner(grid, car(MotionKind::Dubins), options(PlannerType::AnyAngle)), std::invalid_argument);
    CHECK_THROWS_AS(Planner(grid, options(PlannerType::HybridAStar)), std::invalid_argument);
}

TEST_CASE("A walled-in goal: Hybrid A* proves its lattice holds no path") {
    OccupancyGrid grid(GridGeometry(60, 40, 1.0, 0.0, 0.0));
    grid.add_rectangle(30.0, 0.0, 32.0, 40.0);  // a wall from bottom to top
    const PosePlanner planner(grid, car(MotionKind::ReedsShepp), options(PlannerType::HybridAStar));
    const PlannerResult r = planner.plan({10.0, 20.0, 0.0}, {50.0, 20.0, 0.0});
    CHECK(r.status == PlannerStatus::NoPath);
    CHECK(r.stop_reason == StopReason::SearchComplete);
}

TEST_CASE("GNAT is answered by the linear search where the model's cost is not symmetric") {
    const OccupancyGrid grid = walled_grid();
    CHECK(PosePlanner(grid, car(MotionKind::Dubins), options(PlannerType::Rrt)).options().nearest ==
          NearestNeighborsType::Linear);
    CHECK(PosePlanner(grid, car(MotionKind::PointTurn), options(PlannerType::Rrt)).options().nearest ==
          NearestNeighborsType::Linear);  // rotation_cost 1
    CHECK(PosePlanner(grid, car(MotionKind::ReedsShepp), options(PlannerType::Rrt)).options().nearest ==
          NearestNeighborsType::Gnat);
    Robot costly = car(MotionKind::ReedsShepp);
    costly.motion.reverse_cost = 2.0;
    CHECK(PosePlanner(grid, costly, options(PlannerType::Rrt)).options().nearest == NearestNeighborsType::Linear);
    PlannerOptions sqrt_approx = options(PlannerType::Rrt);
    sqrt_approx.nearest = NearestNeighborsType::SqrtApprox;
    CHECK(PosePlanner(grid, car(MotionKind::Dubins), sqrt_approx).options().nearest == NearestNeighborsType::SqrtApprox);
}

TEST_CASE("Hybrid A* turns in place as far round as it needs, whatever the start's heading") {
    // Facing a wall, with a second wall between the start and the goal, so that no analytic curve
    // from the start is free: the robot must turn in place well beyond +-35 degrees before it drives.
    // (Heading bins bounded by the headings it reaches let rounding put two of them into one bin, and
    // the turn stopped there.)
    OccupancyGrid grid(GridGeometry(60, 40, 1.0, 0.0, 0.0));
    grid.add_rectangle(26.0, 0.0, 28.0, 40.0);
    grid.add_rectangle(0.0, 27.0, 15.0, 29.0);
    const PosePlanner planner(grid, car(MotionKind::PointTurn), options(PlannerType::HybridAStar));
    for (const double yaw : {0.0, 0.3, -2.0}) {
        CAPTURE(yaw);
        const Pose2 start{20.0, 20.0, yaw};
        const Pose2 goal{5.0, 35.0, 0.0};
        check_path(planner, planner.plan(start, goal), start, goal);
    }
}
