#pragma once
// The shape of a robot in its own frame: x forward, y to the left, the reference point (the point a
// Pose2 places, e.g. the rear axle's centre) at the origin. Every footprint is a convex polygon, so
// that the collision check (footprint_check.hpp) can test it, and the hull of two of its copies,
// exactly; a circle is its circumscribed regular polygon, which contains it.
#include <string>
#include <vector>

#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

class Footprint {
public:
    // The sides of a circle's polygon unless told: the polygon reaches at most
    // radius * (1 / cos(pi / 32) - 1) = 0.48 % of the radius beyond the circle.
    static constexpr int kDefaultCircleSides = 32;

    // A disc of `radius` centred on the reference point, as the regular polygon of `sides` sides
    // circumscribed about it (its edges touch the circle at their midpoints, the first one straight
    // ahead of the robot). Throws std::invalid_argument unless radius is finite and > 0 and
    // 3 <= sides <= 1024.
    static Footprint circle(double radius, int sides = kDefaultCircleSides);
    // A rectangle `length` along x and `width` along y, centred on the x axis, whose rear edge lies
    // `rear_overhang` behind the reference point (x from -rear_overhang to length - rear_overhang).
    // Without rear_overhang, length / 2: the reference point is the rectangle's centre. Throws
    // std::invalid_argument unless length and width are finite and > 0 and 0 <= rear_overhang <= length.
    static Footprint rectangle(double length, double width);
    static Footprint rectangle(double length, double width, double rear_overhang);
    // A convex polygon given by its vertices in order, counter-clockwise or clockwise (stored
    // counter-clockwise). Throws std::invalid_argument, saying why, for fewer than 3 vertices, a
    // non-finite coordinate, two consecutive equal vertices, three consecutive collinear vertices,
    // a turn against the others (non-convex) or a boundary that winds more than once around.
    static Footprint polygon(std::vector<Vector2> vertices);

    // The vertices, counter-clockwise, in the robot's frame (world units).
    const std::vector<Vector2>& vertices() const { return vertices_; }
    // The largest distance of a point of the footprint (of its polygon, for a circle) from the
    // reference point.
    double reach() const { return reach_; }
    // For a circle: its radius and how far its polygon reaches beyond it at most,
    // radius * (1 / cos(pi / sides) - 1). 0 and 0 for the other footprints.
    double circle_radius() const { return circle_radius_; }
    double circle_margin() const { return circle_margin_; }
    // "circle(radius=0.3, sides=32)", "rectangle(length=..., width=..., rear_overhang=...)", "polygon(5 vertices)".
    const std::string& describe() const { return description_; }
    // The outline at each of `poses`, for pictures: poses.size() * K points (K = vertices().size()),
    // pose i's at rows [i K, (i + 1) K), counter-clockwise, each vertex rotated by the yaw and then
    // moved to (x, y) as the collision check places it (convex_polygon.hpp). Throws
    // std::invalid_argument naming the first pose that is not finite, or when the points would exceed
    // the memory limit (memory_budget.hpp).
    Points2 placed(const std::vector<Pose2>& poses) const;

private:
    Footprint(std::vector<Vector2> ccw_vertices, std::string description);

    std::vector<Vector2> vertices_;
    double reach_ = 0.0;
    double circle_radius_ = 0.0;
    double circle_margin_ = 0.0;
    std::string description_;
};

}  // namespace gridnav
