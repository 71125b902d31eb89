// The footprint and its certified collision check: the footprints' shapes and refusals, exact pose
// and straight-motion checks against a brute-force separating-axis oracle, arcs and turns in place
// never optimistic (every densely sampled pose's footprint lies inside a tested polygon), and the
// hand-made cases a sampled check gets wrong.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/convex_polygon.hpp"
#include "gridnav/footprint.hpp"
#include "gridnav/footprint_check.hpp"
#include "gridnav/se2_curve.hpp"

using namespace gridnav;

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Closed convex sets meet exactly when no axis separates them; for two convex polygons the axes
// normal to their edges suffice. `points` is any finite set whose hull's edge directions are among
// `directions`; the square is [x0, x0 + side] x [y0, y0 + side].
bool meets_square(const std::vector<Vector2>& points, const std::vector<Vector2>& directions, double x0, double y0,
                  double side) {
    std::vector<Vector2> axes = {Vector2(1, 0), Vector2(0, 1)};
    for (const Vector2& d : directions) axes.emplace_back(-d.y(), d.x());
    const Vector2 corners[4] = {Vector2(x0, y0), Vector2(x0 + side, y0), Vector2(x0, y0 + side), Vector2(x0 + side, y0 + side)};
    for (const Vector2& axis : axes) {
        double p0 = INFINITY, p1 = -INFINITY, q0 = INFINITY, q1 = -INFINITY;
        for (const Vector2& p : points) p0 = std::min(p0, p.dot(axis)), p1 = std::max(p1, p.dot(axis));
        for (const Vector2& q : corners) q0 = std::min(q0, q.dot(axis)), q1 = std::max(q1, q.dot(axis));
        if (p1 < q0 || q1 < p0) return false;
    }
    return true;
}

// The oracle: every occupied cell tried, and the map's border.
bool oracle_free(const OccupancyGrid& grid, const std::vector<Vector2>& points, const std::vector<Vector2>& directions) {
    const GridGeometry& g = grid.geometry();
    const double res = g.resolution();
    for (const Vector2& p : points) {
        if (p.x() <= g.origin_x() || p.y() <= g.origin_y() || p.x() >= g.origin_x() + g.width() * res ||
            p.y() >= g.origin_y() + g.height() * res) {
            return false;
        }
    }
    for (int iy = 0; iy < g.height(); ++iy) {
        for (int ix = 0; ix < g.width(); ++ix) {
            if (grid.occupied(Cell{ix, iy}) &&
                meets_square(points, directions, g.origin_x() + ix * res, g.origin_y() + iy * res, res)) {
                return false;
            }
        }
    }
    return true;
}

std::vector<Vector2> edge_directions(const std::vector<Vector2>& polygon) {
    std::vector<Vector2> d;
    for (std::size_t i = 0; i < polygon.size(); ++i) d.push_back(polygon[(i + 1) % polygon.size()] - polygon[i]);
    return d;
}

std::vector<Vector2> placed(const Footprint& f, const Pose2& p) {
    std::vector<Vector2> out;
    place_footprint(f, p, out);
    return out;
}

bool inside_convex(const std::vector<Vector2>& ccw, const Vector2& p, double slack) {
    for (std::size_t i = 0; i < ccw.size(); ++i) {
        const Vector2 a = ccw[i], b = ccw[(i + 1) % ccw.size()];
        if (cross2(b - a, p - a) < -slack * (b - a).norm()) return false;
    }
    return true;
}

double distance_to_polygon(const std::vector<Vector2>& ccw, const Vector2& p) {
    if (inside_convex(ccw, p, 0.0)) return 0.0;
    double best = INFINITY;
    for (std::size_t i = 0; i < ccw.size(); ++i) {
        const Vector2 a = ccw[i], b = ccw[(i + 1) % ccw.size()];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * (b - a) - p).norm());
    }
    return best;
}

// A random convex footprint: the hull of a few random points around the reference point, or a
// rectangle or circle.
Footprint random_footprint(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    switch (rng() % 4) {
        case 0: return Footprint::rectangle(0.5 + 2.0 * std::abs(u(rng)), 0.3 + std::abs(u(rng)), 0.2 * std::abs(u(rng)));
        case 1: return Footprint::circle(0.2 + std::abs(u(rng)), 8 + static_cast<int>(rng() % 30));
        default: {
            std::vector<Vector2> pts;
            const int n = 3 + static_cast<int>(rng() % 8);
            for (int i = 0; i < n; ++i) pts.emplace_back(1.5 * u(rng) + 0.3, 0.8 * u(rng));
            std::vector<Vector2> hull = convex_hull(pts);
            if (hull.size() < 3) return Footprint::rectangle(1.0, 0.5);
            if (rng() % 2) std::reverse(hull.begin(), hull.end());
            return Footprint::polygon(hull);
        }
    }
}

OccupancyGrid random_grid(std::mt19937_64& rng, int w, int h, double res, double ox, double oy, double density) {
    OccupancyGrid g(GridGeometry(w, h, res, ox, oy));
    std::bernoulli_distribution occupied(density);
    for (int iy = 0; iy < h; ++iy)
        for (int ix = 0; ix < w; ++ix) g.set_occupied(Cell{ix, iy}, occupied(rng));
    return g;
}

CurveSegment random_segment(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double sign = u(rng) < 0 ? -1.0 : 1.0;
    switch (rng() % 4) {
        case 0: return CurveSegment{SegmentKind::Straight, sign * (0.1 + 4.0 * std::abs(u(rng))), 0.0};
        case 1: return CurveSegment{SegmentKind::TurnInPlace, 4.0 * u(rng), 0.0};
        default: {
            const double radius = 0.3 + 6.0 * std::abs(u(rng));
            return CurveSegment{rng() % 2 ? SegmentKind::Left : SegmentKind::Right, sign * (0.1 + 5.0 * std::abs(u(rng))), radius};
        }
    }
}

}  // namespace

TEST_CASE("Footprint: rectangle, circle and polygon shapes, reach and refusals") {
    const Footprint centred = Footprint::rectangle(4.0, 2.0);
    REQUIRE(centred.vertices().size() == 4);
    CHECK(centred.vertices()[0] == Vector2(-2.0, -1.0));
    CHECK(centred.vertices()[2] == Vector2(2.0, 1.0));
    CHECK(centred.reach() == doctest::Approx(std::sqrt(5.0)));
    const Footprint axle = Footprint::rectangle(4.0, 2.0, 0.5);  // reference point 0.5 ahead of the rear edge
    CHECK(axle.vertices()[0] == Vector2(-0.5, -1.0));
    CHECK(axle.vertices()[1] == Vector2(3.5, -1.0));
    CHECK(axle.reach() == doctest::Approx(std::hypot(3.5, 1.0)));

    // The circle's polygon: every edge at least `radius` from the centre and within the stated margin.
    for (int sides : {3, 8, 32, 100}) {
        const Footprint c = Footprint::circle(0.7, sides);
        REQUIRE(c.vertices().size() == static_cast<std::size_t>(sides));
        CHECK(c.circle_margin() == doctest::Approx(0.7 * (1.0 / std::cos(kPi / sides) - 1.0)).epsilon(1e-9));
        CHECK(c.reach() == doctest::Approx(0.7 + c.circle_margin()));
        for (int k = 0; k < sides; ++k) {
            const Vector2 a = c.vertices()[k], b = c.vertices()[(k + 1) % sides];
            CHECK(cross2(b - a, -a) / (b - a).norm() >= 0.7);  // the origin on the left, >= radius away
            CHECK(cross2(b - a, -a) / (b - a).norm() <= 0.7 * (1 + 1e-9));
        }
        // One edge's midpoint straight ahead.
        bool ahead = false;
        for (int k = 0; k < sides; ++k) {
            const Vector2 m = 0.5 * (c.vertices()[k] + c.vertices()[(k + 1) % sides]);
            ahead = ahead || (std::abs(m.y()) < 1e-12 && m.x() > 0);
        }
        CHECK(ahead);
    }

    // Clockwise input is stored counter-clockwise.
    const Footprint cw = Footprint::polygon({Vector2(0, 0), Vector2(0, 1), Vector2(1, 1), Vector2(1, 0)});
    CHECK(cross2(cw.vertices()[1] - cw.vertices()[0], cw.vertices()[2] - cw.vertices()[1]) > 0);

    auto refused = [](std::vector<Vector2> v, const std::string& reason) {
        try {
            Footprint::polygon(v);
        } catch (const std::invalid_argument& e) {
            CHECK_MESSAGE(std::string(e.what()).find(reason) != std::string::npos, e.what());
            return;
        }
        FAIL("accepted a polygon it should refuse: " << reason);
    };
    refused({Vector2(0, 0), Vector2(1, 0)}, "at least 3 vertices");
    refused({Vector2(0, 0), Vector2(1, 0), Vector2(NAN, 1)}, "not finite");
    refused({Vector2(0, 0), Vector2(1, 0), Vector2(1, 0), Vector2(0, 1)}, "same point");
    refused({Vector2(0, 0), Vector2(1, 0), Vector2(2, 0), Vector2(0, 1)}, "collinear");
    refused({Vector2(0, 0), Vector2(2, 0), Vector2(1, 0.5), Vector2(2, 2), Vector2(0, 2)}, "not convex");
    std::vector<Vector2> star;
    for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(4 * kPi * k / 5), std::sin(4 * kPi * k / 5));
    refused(star, "winds 2 times");
    CHECK_THROWS_AS(Footprint::circle(0.0), std::invalid_argument);
    CHECK_THROWS_AS(Footprint::circle(1.0, 2), std::invalid_argument);
    CHECK_THROWS_AS(Footprint::rectangle(1.0, -1.0), std::invalid_argument);
    CHECK_THROWS_AS(Footprint::rectangle(1.0, 1.0, 1.5), std::invalid_argument);
    CHECK_THROWS_AS(Footprint::rectangle(INFINITY, 1.0), std::invalid_argument);
}

TEST_CASE("pose_free: a rectangle touching an occupied cell collides, one a micrometre away does not") {
    OccupancyGrid g(GridGeometry(10, 10, 1.0, 0.0, 0.0));
    g.set_occupied(Cell{5, 5}, true);  // [5, 6] x [5, 6] as a closed set
    const FootprintChecker check(g, Footprint::rectangle(2.0, 1.0), 0.01);
    CHECK_FALSE(check.pose_free(Pose2{4.0, 5.5, 0.0}));         // x in [3, 5]: touches the cell's left side
    CHECK(check.pose_free(Pose2{4.0 - 1e-6, 5.5, 0.0}));
    CHECK_FALSE(check.pose_free(Pose2{4.0, 4.5, 0.0}));         // [3, 5] x [4, 5]: touches its corner only
    CHECK(check.pose_free(Pose2{4.0, 4.5 - 1e-6, 0.0}));
    CHECK(check.pose_free(Pose2{4.0 - 1e-6, 4.5, 0.0}));
    CHECK_FALSE(check.pose_free(Pose2{5.5, 5.5, 0.3}));         // on it
    // Turned a quarter: 1 along x, 2 along y.
    CHECK_FALSE(check.pose_free(Pose2{4.5, 4.0, kPi / 2}));     // [4, 5] x [3, 5]: touches the corner
    CHECK(check.pose_free(Pose2{4.5 - 1e-6, 4.0, kPi / 2}));
    // A square turned 45 degrees whose right vertex touches the cell's left side.
    const FootprintChecker diamond(g, Footprint::polygon({Vector2(1, 0), Vector2(0, 1), Vector2(-1, 0), Vector2(0, -1)}), 0.01);
    CHECK_FALSE(diamond.pose_free(Pose2{4.0, 5.5, 0.0}));
    CHECK(diamond.pose_free(Pose2{4.0 - 1e-6, 5.5, 0.0}));
    CHECK(diamond.pose_free(Pose2{4.0, 5.5, 0.1}));            // turned, the vertex leaves the side
}

TEST_CASE("Outside the map counts as occupied, the border included") {
    OccupancyGrid g(GridGeometry(20, 10, 0.5, -3.0, 2.0));  // x in [-3, 7], y in [2, 7]
    const FootprintChecker check(g, Footprint::rectangle(1.0, 1.0), 0.01);
    CHECK(check.pose_free(Pose2{0.0, 4.0, 0.0}));
    CHECK(check.pose_free(Pose2{-2.5 + 1e-6, 4.0, 0.0}));
    CHECK_FALSE(check.pose_free(Pose2{-2.5, 4.0, 0.0}));        // touches x = -3
    CHECK_FALSE(check.pose_free(Pose2{6.6, 4.0, 0.0}));         // crosses x = 7
    CHECK_FALSE(check.pose_free(Pose2{0.0, 6.5, 0.0}));         // touches y = 7
    CHECK_FALSE(check.pose_free(Pose2{100.0, -50.0, 0.0}));     // wholly outside
    CHECK_FALSE(check.pose_free(Pose2{1e300, 0.0, 0.0}));
    CHECK_FALSE(check.pose_free(Pose2{NAN, 4.0, 0.0}));
    CHECK_FALSE(check.pose_free(Pose2{0.0, 4.0, INFINITY}));
    // A turn in place near the corner: free at both ends, out of the map in between.
    // (A 2 x 2 square 1.05 from both borders: its corners reach sqrt(2) from its centre at 45 degrees.)
    const FootprintChecker square(g, Footprint::rectangle(2.0, 2.0), 0.01);
    const Pose2 corner{-3.0 + 1.05, 2.0 + 1.05, 0.0};
    CHECK(square.pose_free(corner));
    CHECK(square.pose_free(Pose2{corner.x, corner.y, kPi / 2}));
    CHECK_FALSE(square.segment_free(corner, CurveSegment{SegmentKind::TurnInPlace, kPi / 2, 0.0}));
    CHECK(check.curve_free(Curve{Pose2{0.0, 4.0, 0.0}, {}}));
    CHECK_FALSE(check.curve_free(Curve{Pose2{-2.5, 4.0, 0.0}, {}}));
    // Driving straight out of the map.
    CHECK_FALSE(check.segment_free(Pose2{0.0, 4.0, 0.0}, CurveSegment{SegmentKind::Straight, 10.0, 0.0}));
    CHECK(check.segment_free(Pose2{0.0, 4.0, 0.0}, CurveSegment{SegmentKind::Straight, 6.0, 0.0}));
}

TEST_CASE("A straight motion whose ends are free but whose sweep clips a cell is refused") {
    OccupancyGrid g(GridGeometry(12, 12, 1.0, 0.0, 0.0));
    g.set_occupied(Cell{5, 5}, true);
    const FootprintChecker check(g, Footprint::rectangle(1.0, 1.0), 0.01);
    // Along x, the rectangle's top edge 0.05 into the cell's row.
    const Pose2 start{2.0, 4.55, 0.0};
    CHECK(check.pose_free(start));
    CHECK(check.pose_free(advance(start, CurveSegment{SegmentKind::Straight, 6.0, 0.0}, 6.0)));
    CHECK_FALSE(check.segment_free(start, CurveSegment{SegmentKind::Straight, 6.0, 0.0}));
    CHECK(check.segment_free(Pose2{2.0, 4.5 - 1e-6, 0.0}, CurveSegment{SegmentKind::Straight, 6.0, 0.0}));
    CHECK_FALSE(check.segment_free(Pose2{2.0, 4.5, 0.0}, CurveSegment{SegmentKind::Straight, 6.0, 0.0}));  // touches
    // Diagonally, along the heading: the square sweeps a band 1 wide at 45 degrees whose edge passes
    // 0.02 into the cell at its corner (6, 5) (the cell's corner farthest to the band's side), between
    // the poses 2 apart that a sampled check would test.
    const double yaw = kPi / 4;
    const Vector2 dir(std::cos(yaw), std::sin(yaw)), side(-std::sin(yaw), std::cos(yaw));
    const Vector2 corner(6.0, 5.0);
    const Vector2 centre0 = corner - 0.48 * side - 3.0 * dir;  // its left edge at corner + 0.02 side
    const Pose2 diag{centre0.x(), centre0.y(), yaw};
    const CurveSegment along{SegmentKind::Straight, 6.0, 0.0};
    CHECK(check.pose_free(diag));
    CHECK(check.pose_free(advance(diag, along, 6.0)));
    bool sampled_free = true;
    for (int i = 0; i <= 3; ++i) sampled_free = sampled_free && check.pose_free(advance(diag, along, i * 2.0));
    CHECK(sampled_free);
    CHECK_FALSE(check.segment_free(diag, along));
    const Vector2 clear = corner - 0.52 * side - 3.0 * dir;  // 0.02 short of the corner
    CHECK(check.segment_free(Pose2{clear.x(), clear.y(), yaw}, along));
}

TEST_CASE("A turn in place that meets a cell only mid-turn is refused") {
    OccupancyGrid g(GridGeometry(20, 20, 1.0, 0.0, 0.0));
    g.set_occupied(Cell{11, 11}, true);  // [11, 12]^2, at 45 degrees from (10, 10)
    const FootprintChecker check(g, Footprint::rectangle(4.0, 0.2), 0.01);
    const Pose2 start{10.0, 10.0, 0.0};
    const CurveSegment quarter{SegmentKind::TurnInPlace, kPi / 2, 0.0};
    CHECK(check.pose_free(start));
    CHECK(check.pose_free(advance(start, quarter, kPi / 2)));
    CHECK_FALSE(check.segment_free(start, quarter));
    CHECK_FALSE(check.segment_free(advance(start, quarter, kPi / 2), CurveSegment{SegmentKind::TurnInPlace, -kPi / 2, 0.0}));
    // Turning the other way, the stick sweeps the cells at 135 degrees: free.
    CHECK(check.segment_free(start, CurveSegment{SegmentKind::TurnInPlace, -kPi / 2, 0.0}));
    FootprintCheckCost cost;
    CHECK(check.segment_free(start, CurveSegment{SegmentKind::TurnInPlace, -kPi / 2, 0.0}, &cost));
    CHECK(cost.polygons == check.pieces(quarter).pieces);
    CHECK(cost.rows >= cost.polygons);
}

TEST_CASE("pieces: the growth stays within the tolerance, and a second turn around adds nothing") {
    OccupancyGrid g(GridGeometry(10, 10, 1.0, 0.0, 0.0));
    const Footprint f = Footprint::rectangle(2.0, 1.0, 0.3);
    for (double tol : {1e-1, 1e-2, 1e-4, 1e-7}) {
        const FootprintChecker check(g, f, tol);
        for (const CurveSegment& s : {CurveSegment{SegmentKind::Left, 3.0, 0.5}, CurveSegment{SegmentKind::Right, -7.0, 4.0},
                                      CurveSegment{SegmentKind::TurnInPlace, -2.5, 0.0}}) {
            const FootprintChecker::Pieces p = check.pieces(s);
            CHECK(p.growth <= tol);
            CHECK(p.piece_turn <= kPi / 2);
            CHECK(p.piece_turn * p.pieces == doctest::Approx(std::min(std::abs(heading_change(s)), 2 * kPi)));
            // Minimal: one piece fewer would grow beyond the tolerance (unless the quarter-turn cap is
            // what sets the count).
            const Vector2 centre(0, s.kind == SegmentKind::Left ? s.radius : s.kind == SegmentKind::Right ? -s.radius : 0.0);
            double far = 0;
            for (const Vector2& v : f.vertices()) far = std::max(far, (v - centre).norm());
            CHECK(p.growth == doctest::Approx(far * (1 - std::cos(p.piece_turn / 2))));
            if (p.pieces > 1 && far * (1 - std::cos(kPi / 4)) > tol) {
                const double wider = std::min(std::abs(heading_change(s)), 2 * kPi) / (p.pieces - 1);
                CHECK(far * (1 - std::cos(wider / 2)) > tol);
            }
        }
        const FootprintChecker::Pieces once = check.pieces(CurveSegment{SegmentKind::TurnInPlace, 2 * kPi, 0.0});
        const FootprintChecker::Pieces thrice = check.pieces(CurveSegment{SegmentKind::TurnInPlace, -6 * kPi - 1, 0.0});
        CHECK(once.pieces == thrice.pieces);
        CHECK(check.pieces(CurveSegment{SegmentKind::Straight, 5.0, 0.0}).pieces == 1);
        CHECK(check.pieces(CurveSegment{SegmentKind::Straight, 5.0, 0.0}).growth == 0.0);
    }
    const FootprintChecker check(g, f, 0.01);
    CHECK_THROWS_AS(check.segment_free(Pose2{5, 5, 0}, CurveSegment{SegmentKind::Left, 1.0, 0.0}), std::invalid_argument);
    CHECK_THROWS_AS(check.segment_free(Pose2{5, 5, 0}, CurveSegment{SegmentKind::Right, 1.0, -2.0}), std::invalid_argument);
    CHECK_THROWS_AS(check.segment_free(Pose2{5, 5, 0}, CurveSegment{SegmentKind::Straight, NAN, 0.0}), std::invalid_argument);
    CHECK_FALSE(check.segment_free(Pose2{NAN, 5, 0}, CurveSegment{SegmentKind::Straight, 1.0, 0.0}));
    CHECK_THROWS_AS(FootprintChecker(g, f, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(FootprintChecker(g, f, NAN), std::invalid_argument);
}

TEST_CASE("grown_polygon contains the polygon grown by d and reaches at most sqrt(2) d beyond it") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<Vector2> pts;
        const int n = 3 + static_cast<int>(rng() % 12);
        for (int i = 0; i < n; ++i) pts.emplace_back(u(rng) * (trial % 3 == 0 ? 0.05 : 1.0), u(rng));
        const std::vector<Vector2> hull = convex_hull(pts);
        if (hull.size() < 3) continue;
        const double d = 0.001 + 0.3 * std::abs(u(rng));
        const std::vector<Vector2> grown = grown_polygon(hull, d);
        for (const Vector2& v : grown) CHECK(distance_to_polygon(hull, v) <= std::sqrt(2.0) * d * (1 + 1e-12));
        // Points at distance d in every direction from every hull vertex, and from the edges' middles.
        for (const Vector2& v : hull) {
            for (int k = 0; k < 64; ++k) {
                const Vector2 p = v + d * Vector2(std::cos(2 * kPi * k / 64), std::sin(2 * kPi * k / 64));
                CHECK(inside_convex(grown, p, 1e-12));
            }
        }
    }
}

TEST_CASE("pose_free and straight segments equal the brute-force oracle on random grids and footprints") {
    std::mt19937_64 rng(20260101);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int poses_blocked = 0, poses_free = 0, straight_blocked = 0, straight_free = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const double res = trial % 3 == 0 ? 1.0 : 0.25 + u(rng);
        const double ox = 10.0 * (u(rng) - 0.5), oy = 10.0 * (u(rng) - 0.5);
        const OccupancyGrid grid = random_grid(rng, 24, 18, res, ox, oy, 0.04 + 0.1 * u(rng));
        const Footprint f = random_footprint(rng);
        const FootprintChecker check(grid, f, 0.01);
        for (int i = 0; i < 150; ++i) {
            const Pose2 p{ox + u(rng) * 24 * res, oy + u(rng) * 18 * res, 2 * kPi * u(rng)};
            const std::vector<Vector2> at = placed(f, p);
            const bool want = oracle_free(grid, at, edge_directions(at));
            REQUIRE(check.pose_free(p) == want);
            (want ? poses_free : poses_blocked)++;
            const CurveSegment s{SegmentKind::Straight, (u(rng) - 0.5) * 8 * res, 0.0};
            std::vector<Vector2> both = at;
            const std::vector<Vector2> end = placed(f, advance(p, s, s.length));
            both.insert(both.end(), end.begin(), end.end());
            std::vector<Vector2> directions = edge_directions(at);
            directions.push_back(end[0] - at[0]);
            const bool want_straight = oracle_free(grid, both, directions);
            REQUIRE(check.segment_free(p, s) == want_straight);
            (want_straight ? straight_free : straight_blocked)++;
        }
    }
    // Both answers occur often enough for the comparison to mean something.
    CHECK(poses_free > 200);
    CHECK(poses_blocked > 200);
    CHECK(straight_free > 100);
    CHECK(straight_blocked > 200);
    // The batch is the same check.
    const OccupancyGrid grid = random_grid(rng, 30, 30, 1.0, 0.0, 0.0, 0.05);
    const FootprintChecker check(grid, Footprint::rectangle(2.0, 1.0, 0.4), 0.01);
    std::vector<double> rows;
    for (int i = 0; i < 500; ++i) rows.insert(rows.end(), {u(rng) * 30, u(rng) * 30, 2 * kPi * u(rng)});
    std::unique_ptr<bool[]> flags(new bool[500]);
    FootprintCheckCost cost;
    check.poses_free(rows.data(), 500, flags.get(), &cost);
    for (int i = 0; i < 500; ++i) CHECK(flags[i] == check.pose_free(Pose2{rows[3 * i], rows[3 * i + 1], rows[3 * i + 2]}));
    CHECK(cost.polygons == 500);
}

TEST_CASE("Arcs and turns in place: every densely sampled footprint lies inside a tested polygon") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    OccupancyGrid g(GridGeometry(10, 10, 1.0, 0.0, 0.0));
    double worst_excess = 0.0;
    for (int trial = 0; trial < 400; ++trial) {
        const Footprint f = random_footprint(rng);
        const double tol = std::pow(10.0, -1.0 - 3.0 * u(rng));
        const FootprintChecker check(g, f, tol);
        const CurveSegment s = random_segment(rng);
        const Pose2 from{20 * u(rng) - 10, 20 * u(rng) - 10, 2 * kPi * u(rng)};
        const std::vector<std::vector<Vector2>> polygons = check.segment_polygons(from, s);
        const FootprintChecker::Pieces p = check.pieces(s);
        REQUIRE(polygons.size() == static_cast<std::size_t>(p.pieces));
        const double total = std::abs(heading_change(s)) <= 2 * kPi ? s.length
                             : std::copysign(2 * kPi * (s.kind == SegmentKind::TurnInPlace ? 1.0 : s.radius), s.length);
        const int samples = 40 * p.pieces;
        for (int i = 0; i <= samples; ++i) {
            const double t = static_cast<double>(i) / samples;
            const int piece = std::min(p.pieces - 1, static_cast<int>(t * p.pieces));
            const std::vector<Vector2> at = placed(f, advance(from, s, t * total));
            for (const Vector2& v : at) REQUIRE(inside_convex(polygons[piece], v, 1e-9));
        }
        // How far the tested polygons reach beyond the two end copies' hull: at most sqrt(2) growth.
        for (int k = 0; k < p.pieces; ++k) {
            std::vector<Vector2> both = placed(f, advance(from, s, total * k / p.pieces));
            const std::vector<Vector2> b = placed(f, advance(from, s, total * (k + 1) / p.pieces));
            both.insert(both.end(), b.begin(), b.end());
            const std::vector<Vector2> hull = convex_hull(both);
            for (const Vector2& v : polygons[k]) {
                const double excess = distance_to_polygon(hull, v);
                CHECK(excess <= std::sqrt(2.0) * p.growth + 1e-9);
                worst_excess = std::max(worst_excess, excess / tol);
            }
        }
    }
    CHECK(worst_excess > 0.0);
    CHECK(worst_excess <= std::sqrt(2.0) + 1e-6);
}

TEST_CASE("Curves on random grids: whatever a dense check of poses finds blocked, curve_free refuses") {
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int blocked = 0, free_both = 0, refused_free = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const OccupancyGrid grid = random_grid(rng, 40, 40, 0.5, 0.0, 0.0, 0.01 + 0.03 * u(rng));
        const Footprint f = random_footprint(rng);
        const FootprintChecker check(grid, f, 0.01);
        Curve c;
        c.start = Pose2{5 + 10 * u(rng), 5 + 10 * u(rng), 2 * kPi * u(rng)};
        const int n = 1 + static_cast<int>(rng() % 3);
        for (int i = 0; i < n; ++i) c.segments.push_back(random_segment(rng));
        bool dense_free = check.pose_free(c.start);
        Pose2 p = c.start;
        for (const CurveSegment& s : c.segments) {
            const double span = std::abs(s.length);
            const int steps = std::max(1, static_cast<int>(std::ceil(span / 1e-2)));
            for (int i = 1; i <= steps && dense_free; ++i) dense_free = check.pose_free(advance(p, s, s.length * i / steps));
            p = advance(p, s, s.length);
        }
        FootprintCheckCost cost;
        const bool certified = check.curve_free(c, &cost);
        if (!dense_free) REQUIRE_FALSE(certified);
        if (!dense_free) ++blocked;
        else if (certified) ++free_both;
        else ++refused_free;
        CHECK(cost.polygons >= 1);
    }
    CHECK(blocked > 50);
    CHECK(free_both > 20);
    MESSAGE("curves blocked by the dense check: " << blocked << ", free for both: " << free_both
                                                  << ", refused though the dense check at 0.01 found them free: " << refused_free);
}
