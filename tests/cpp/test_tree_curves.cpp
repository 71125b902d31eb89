// The batch geometry behind the pictures of a pose plan: tree_curve_points (a whole tree's edges as
// one NaN-separated polyline of the motion model's curves) and Footprint::placed (the outline at many
// poses). Each edge's piece is the sampled cheapest curve from its parent to its child (or back), it
// starts and ends at the two vertices, and on the trees the pose planners grow it is the edge they
// charged: its cost is the difference of the two vertices' tree costs. The outlines are the
// collision check's placement, exact on a quarter turn, congruent to the footprint everywhere.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/convex_polygon.hpp"
#include "gridnav/footprint.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/pose_planner.hpp"

using namespace gridnav;

namespace {

constexpr double kPi = 3.14159265358979323846;

MotionModel reeds_shepp(double r) { return MotionModel{MotionKind::ReedsShepp, r, 1.0, 0.0, 0.0}; }
MotionModel dubins(double r) { return MotionModel{MotionKind::Dubins, r, 1.0, 0.0, 0.0}; }

// The polyline cut at its NaN rows.
std::vector<std::vector<Vector2>> pieces_of(const Points2& points) {
    std::vector<std::vector<Vector2>> pieces(points.rows() > 0 ? 1 : 0);
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        if (std::isnan(points(i, 0))) {
            CHECK(std::isnan(points(i, 1)));
            pieces.emplace_back();
        } else {
            pieces.back().emplace_back(points(i, 0), points(i, 1));
        }
    }
    return pieces;
}

double distance(const Vector2& a, const Pose2& p) { return std::hypot(a.x() - p.x, a.y() - p.y); }

struct LimitFor {
    explicit LimitFor(std::uint64_t bytes) { set_memory_limit(bytes); }
    ~LimitFor() { set_memory_limit(0); }
};

}  // namespace

TEST_CASE("tree_curve_points: each edge's sampled cheapest curve, in vertex order, NaN rows between them") {
    const std::vector<Pose2> nodes = {{0.0, 0.0, 0.0}, {5.0, 1.0, 0.5}, {3.0, -4.0, kPi}, {8.0, 3.0, -1.0}, {8.0, 3.5, 2.0}};
    const std::vector<long long> parents = {-1, 0, 0, 1, 3};
    const double spacing = 0.3;
    for (const MotionModel& model : {reeds_shepp(2.0), dubins(2.0)}) {
        for (bool back : {false, true}) {
            const std::string model_name = motion_kind_name(model.kind);
            CAPTURE(model_name);
            CAPTURE(back);
            const Points2 points = tree_curve_points(model, nodes, parents, spacing, back);
            const auto pieces = pieces_of(points);
            REQUIRE(pieces.size() == 4);
            for (std::size_t k = 0; k < pieces.size(); ++k) {
                const Pose2& child = nodes[k + 1];
                const Pose2& parent = nodes[static_cast<std::size_t>(parents[k + 1])];
                const Curve curve = back ? shortest_curve(model, child, parent) : shortest_curve(model, parent, child);
                const std::vector<CurvePoint> samples = sample_curve(curve, spacing);
                REQUIRE(pieces[k].size() == samples.size());
                for (std::size_t j = 0; j < samples.size(); ++j) {  // the same arithmetic: bit for bit
                    CHECK(pieces[k][j].x() == samples[j].pose.x);
                    CHECK(pieces[k][j].y() == samples[j].pose.y);
                }
                // From the parent to the child (or back), each step a chord of at most `spacing`.
                const Pose2& first = back ? child : parent;
                const Pose2& last = back ? parent : child;
                CHECK(distance(pieces[k].front(), first) == 0.0);
                CHECK(distance(pieces[k].back(), last) < 1e-9);
                double chords = 0.0;
                for (std::size_t j = 1; j < pieces[k].size(); ++j) {
                    const double step = (pieces[k][j] - pieces[k][j - 1]).norm();
                    CHECK(step <= spacing * (1.0 + 1e-12));
                    chords += step;
                }
                // Chords of arcs of radius 2 at most 0.3 long fall short of the arc by at most
                // 1 - sin(0.075) / 0.075 < 1e-3 of it.
                CHECK(chords <= curve.length() * (1.0 + 1e-12));
                CHECK(chords >= curve.length() * (1.0 - 1e-3));
            }
            // The rows: every sample of every edge, and the three separators.
            Eigen::Index rows = 3;
            for (const auto& piece : pieces) rows += static_cast<Eigen::Index>(piece.size());
            CHECK(points.rows() == rows);
        }
    }
    // Dubins curves are directed: the goal tree's direction gives other curves.
    const Points2 forward = tree_curve_points(dubins(2.0), nodes, parents, spacing, false);
    const Points2 backward = tree_curve_points(dubins(2.0), nodes, parents, spacing, true);
    CHECK(!(forward.rows() == backward.rows() && forward.isApprox(backward)));
}

TEST_CASE("tree_curve_points: no edge, no rows; refusals name the argument") {
    const MotionModel model = reeds_shepp(1.0);
    CHECK(tree_curve_points(model, {}, {}, 0.5, false).rows() == 0);
    CHECK(tree_curve_points(model, {{1.0, 2.0, 0.0}}, {-1}, 0.5, false).rows() == 0);
    // Two roots and one edge: one piece, no separator.
    const Points2 one = tree_curve_points(model, {{0, 0, 0}, {3, 0, 0}, {9, 9, 0}}, {-1, 0, -1}, 1.0, false);
    CHECK(one.rows() == 4);
    CHECK(one.allFinite());

    const std::vector<Pose2> nodes = {{0, 0, 0}, {3, 0, 0}};
    CHECK_THROWS_WITH_AS(tree_curve_points(model, nodes, {-1}, 0.5, false),
                         "tree_curve_points: nodes and parents must have the same length, got 2 and 1", std::invalid_argument);
    CHECK_THROWS_WITH_AS(tree_curve_points(model, nodes, {-1, 2}, 0.5, false),
                         "tree_curve_points: parents[1] must be -1 or the index of another vertex (0..1), got 2",
                         std::invalid_argument);
    CHECK_THROWS_AS(tree_curve_points(model, nodes, {-1, 1}, 0.5, false), std::invalid_argument);
    CHECK_THROWS_AS(tree_curve_points(model, nodes, {-2, 0}, 0.5, false), std::invalid_argument);
    for (double spacing : {0.0, -1.0, std::nan("")}) {
        CHECK_THROWS_AS(tree_curve_points(model, nodes, {-1, 0}, spacing, false), std::invalid_argument);
    }
    CHECK_THROWS_WITH_AS(tree_curve_points(model, {{0, 0, 0}, {3, NAN, 0}}, {-1, 0}, 0.5, false),
                         "tree_curve_points: nodes[1] must be finite, got (3, nan, 0)", std::invalid_argument);
    MotionModel bad = model;
    bad.turning_radius = -1.0;
    CHECK_THROWS_AS(tree_curve_points(bad, nodes, {-1, 0}, 0.5, false), std::invalid_argument);
    // 3 m sampled every micrometre: 3e6 rows, 48 MB, over a 1 MB limit.
    const LimitFor limit(1000000);
    CHECK_THROWS_AS(tree_curve_points(model, nodes, {-1, 0}, 1e-6, false), MemoryLimitError);
}

TEST_CASE("tree_curve_points on the pose planners' trees: every edge is the curve the planner charged") {
    OccupancyGrid grid(GridGeometry(80, 60, 1.0, 0.0, 0.0));
    grid.add_rectangle(38.5, 0.0, 41.5, 45.5);
    const Pose2 start{10.0, 10.0, 0.0};
    const Pose2 goal{70.0, 10.0, kPi};
    for (MotionKind kind : {MotionKind::ReedsShepp, MotionKind::Dubins, MotionKind::PointTurn}) {
        Robot robot{Footprint::rectangle(4.0, 2.0, 1.0), MotionModel{}, 0.05};
        robot.motion.kind = kind;
        if (kind == MotionKind::PointTurn) {
            robot.motion.rotation_cost = 1.0;
        } else {
            robot.motion.turning_radius = 5.0;
        }
        for (PlannerType type : {PlannerType::Rrt, PlannerType::RrtStar, PlannerType::RrtConnect, PlannerType::HybridAStar}) {
            const std::string model_name = motion_kind_name(kind), planner_name = planner_type_name(type);
            CAPTURE(model_name);
            CAPTURE(planner_name);
            PlannerOptions o;
            o.planner = type;
            o.step = 8.0;
            o.goal_radius = 6.0;
            o.goal_bias = 0.1;
            o.max_iterations = type == PlannerType::RrtStar ? 1500 : type == PlannerType::HybridAStar ? 200000 : 20000;
            o.time_limit_s = INFINITY;
            o.keep_running = type == PlannerType::RrtStar;
            o.seed = 3;
            const PosePlanner planner(grid, robot, o);
            const PlannerResult r = planner.plan(start, goal);
            REQUIRE(r.status == PlannerStatus::Solved);
            std::vector<std::pair<const TreeArrays*, bool>> trees = {{&*r.tree, false}};
            if (r.goal_tree) trees.emplace_back(&*r.goal_tree, true);
            for (const auto& [tree, back] : trees) {
                const Eigen::Index n = tree->nodes.rows();
                std::vector<Pose2> nodes;
                for (Eigen::Index i = 0; i < n; ++i) nodes.push_back({tree->nodes(i, 0), tree->nodes(i, 1), tree->nodes(i, 2)});
                const auto pieces = pieces_of(tree_curve_points(robot.motion, nodes, tree->parents, 0.5, back));
                REQUIRE(static_cast<Eigen::Index>(pieces.size()) == n - 1);
                std::size_t k = 0;
                for (Eigen::Index i = 1; i < n; ++i, ++k) {  // the root is row 0, every other vertex has a parent
                    const auto p = static_cast<std::size_t>(tree->parents[static_cast<std::size_t>(i)]);
                    const Pose2& child = nodes[static_cast<std::size_t>(i)];
                    const Curve curve = back ? shortest_curve(robot.motion, child, nodes[p]) : shortest_curve(robot.motion, nodes[p], child);
                    // The tree's cost of the edge is the cost of the curve drawn (goal tree: costs to the goal).
                    const double edge = tree->costs[static_cast<std::size_t>(i)] - tree->costs[p];
                    CHECK(edge == doctest::Approx(curve_cost(robot.motion, curve)).epsilon(1e-9).scale(1.0));
                    CHECK(distance(pieces[k].front(), back ? child : nodes[p]) == 0.0);
                    CHECK(distance(pieces[k].back(), back ? nodes[p] : child) < 1e-9);
                }
            }
        }
    }
}

TEST_CASE("Footprint::placed: the collision check's placement at every pose, congruent and counter-clockwise") {
    const Footprint car = Footprint::rectangle(4.0, 2.0, 1.0);
    // A quarter turn is exact: (x, y) -> (-y, x), then moved.
    const Points2 turned = car.placed({{10.0, 20.0, kPi / 2}});
    REQUIRE(turned.rows() == 4);
    const double want[4][2] = {{11.0, 19.0}, {11.0, 23.0}, {9.0, 23.0}, {9.0, 19.0}};
    for (int j = 0; j < 4; ++j) {
        CHECK(turned(j, 0) == doctest::Approx(want[j][0]).epsilon(1e-15).scale(1.0));
        CHECK(turned(j, 1) == doctest::Approx(want[j][1]).epsilon(1e-15).scale(1.0));
    }
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    for (const Footprint& f : {car, Footprint::circle(1.5, 12), Footprint::polygon({{0, 0}, {2, -1}, {3, 1}, {1, 2}})}) {
        std::vector<Pose2> poses;
        for (int i = 0; i < 50; ++i) poses.push_back({u(rng), u(rng), u(rng)});
        const Points2 out = f.placed(poses);
        const std::size_t k = f.vertices().size();
        REQUIRE(out.rows() == static_cast<Eigen::Index>(poses.size() * k));
        for (std::size_t i = 0; i < poses.size(); ++i) {
            std::vector<Vector2> one;
            place_footprint(f, poses[i], one);
            double area = 0.0, body_area = 0.0;
            for (std::size_t j = 0; j < k; ++j) {
                const Vector2 v = out.row(static_cast<Eigen::Index>(i * k + j)).transpose();
                CHECK(v == one[j]);
                const Vector2 w = out.row(static_cast<Eigen::Index>(i * k + (j + 1) % k)).transpose();
                const Vector2 &a = f.vertices()[j], &b = f.vertices()[(j + 1) % k];
                CHECK((w - v).norm() == doctest::Approx((b - a).norm()).epsilon(1e-12));
                area += v.x() * w.y() - v.y() * w.x();
                body_area += a.x() * b.y() - a.y() * b.x();
            }
            CHECK(area > 0.0);  // counter-clockwise, as the footprint
            CHECK(area == doctest::Approx(body_area).epsilon(1e-9));
        }
    }
    CHECK(car.placed({}).rows() == 0);
    CHECK_THROWS_WITH_AS(car.placed({{0, 0, 0}, {1, 2, INFINITY}}), "Footprint.placed: poses[1] must be finite, got (1, 2, inf)",
                         std::invalid_argument);
    const LimitFor limit(1000);
    CHECK_THROWS_AS(car.placed(std::vector<Pose2>(100)), MemoryLimitError);
}
