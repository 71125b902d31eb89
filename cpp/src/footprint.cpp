#include "gridnav/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "gridnav/convex_polygon.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/memory_budget.hpp"

namespace gridnav {

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string vertex_text(const std::vector<Vector2>& v, std::size_t i) {
    return std::to_string(i) + " " + format_point(v[i].x(), v[i].y());
}

}  // namespace

Footprint::Footprint(std::vector<Vector2> ccw_vertices, std::string description)
    : vertices_(std::move(ccw_vertices)), description_(std::move(description)) {
    for (const Vector2& v : vertices_) reach_ = std::max(reach_, v.norm());
}

Footprint Footprint::circle(double radius, int sides) {
    if (!std::isfinite(radius) || radius <= 0.0) {
        throw std::invalid_argument("Footprint.circle: radius must be finite and > 0, got " + format_number(radius));
    }
    if (sides < 3 || sides > 1024) {
        throw std::invalid_argument("Footprint.circle: sides must be between 3 and 1024, got " + std::to_string(sides));
    }
    // Vertices at half steps, so that the midpoint of one edge (where it touches the circle)
    // lies straight ahead; the circumradius radius / cos(pi / sides) puts every edge at `radius`.
    // The polygon's own rounding could leave an edge a few ulps inside the circle: one part in 10^12
    // more keeps it outside.
    const double step = 2.0 * kPi / sides;
    const double circumradius = radius / std::cos(kPi / sides) * (1.0 + 1e-12);
    std::vector<Vector2> v;
    v.reserve(static_cast<std::size_t>(sides));
    for (int k = 0; k < sides; ++k) {
        const double a = (k + 0.5) * step;
        v.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
    }
    Footprint f(std::move(v), "circle(radius=" + format_number(radius) + ", sides=" + std::to_string(sides) + ")");
    f.circle_radius_ = radius;
    f.circle_margin_ = circumradius - radius;
    return f;
}

Footprint Footprint::rectangle(double length, double width) { return rectangle(length, width, 0.5 * length); }

Footprint Footprint::rectangle(double length, double width, double rear_overhang) {
    const char* fn = "Footprint.rectangle";
    if (!std::isfinite(length) || length <= 0.0) {
        throw std::invalid_argument(std::string(fn) + ": length must be finite and > 0, got " + format_number(length));
    }
    if (!std::isfinite(width) || width <= 0.0) {
        throw std::invalid_argument(std::string(fn) + ": width must be finite and > 0, got " + format_number(width));
    }
    if (!std::isfinite(rear_overhang) || rear_overhang < 0.0 || rear_overhang > length) {
        throw std::invalid_argument(std::string(fn) + ": rear_overhang must lie between 0 and length (" +
                                    format_number(length) + "), got " + format_number(rear_overhang));
    }
    const double x0 = -rear_overhang, x1 = length - rear_overhang, h = 0.5 * width;
    return Footprint({Vector2(x0, -h), Vector2(x1, -h), Vector2(x1, h), Vector2(x0, h)},
                     "rectangle(length=" + format_number(length) + ", width=" + format_number(width) +
                         ", rear_overhang=" + format_number(rear_overhang) + ")");
}

Footprint Footprint::polygon(std::vector<Vector2> v) {
    const std::string fn = "Footprint.polygon: ";
    const std::size_t n = v.size();
    if (n < 3) throw std::invalid_argument(fn + "a polygon needs at least 3 vertices, got " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
        if (!v[i].allFinite()) throw std::invalid_argument(fn + "vertex " + vertex_text(v, i) + " is not finite");
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        if (v[i] == v[j]) {
            throw std::invalid_argument(fn + "vertices " + std::to_string(i) + " and " + std::to_string(j) +
                                        " are the same point " + format_point(v[i].x(), v[i].y()));
        }
    }
    // Every turn the same way, and the turns adding up to one full turn (a pentagram turns the same
    // way at every vertex but twice around).
    int left = -1, right = -1;
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2 a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
        const Vector2 e0 = b - a, e1 = c - b;
        const double z = cross(e0, e1);
        if (z == 0.0) {
            throw std::invalid_argument(fn + "vertices " + vertex_text(v, (i + n - 1) % n) + ", " + vertex_text(v, i) +
                                        " and " + vertex_text(v, (i + 1) % n) + " are collinear (the polygon is degenerate)");
        }
        if (z > 0.0 && left < 0) left = static_cast<int>(i);
        if (z < 0.0 && right < 0) right = static_cast<int>(i);
        turning += std::atan2(z, e0.dot(e1));
    }
    if (left >= 0 && right >= 0) {
        throw std::invalid_argument(fn + "the polygon is not convex: it turns left at vertex " + std::to_string(left) +
                                    " and right at vertex " + std::to_string(right));
    }
    const double windings = std::abs(turning) / (2.0 * kPi);
    if (windings > 1.5) {
        throw std::invalid_argument(fn + "the polygon is not simple: its boundary winds " +
                                    std::to_string(static_cast<int>(std::lround(windings))) + " times around");
    }
    if (right >= 0) std::reverse(v.begin(), v.end());
    return Footprint(std::move(v), "polygon(" + std::to_string(n) + " vertices)");
}

Points2 Footprint::placed(const std::vector<Pose2>& poses) const {
    constexpr const char* fn = "Footprint.placed";
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Pose2& p = poses[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
            throw std::invalid_argument(std::string(fn) + ": poses[" + std::to_string(i) + "] must be finite, got (" +
                                        format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.yaw) + ")");
        }
    }
    const std::size_t k = vertices_.size();
    require_memory(static_cast<double>(poses.size()) * static_cast<double>(k) * 2.0 * sizeof(double),
                   "the outlines at " + std::to_string(poses.size()) + " poses", fn);
    Points2 out(static_cast<Eigen::Index>(poses.size() * k), 2);
    std::vector<Vector2> outline;
    outline.reserve(k);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        outline.clear();
        place_footprint(*this, poses[i], outline);
        for (std::size_t j = 0; j < k; ++j) out.row(static_cast<Eigen::Index>(i * k + j)) = outline[j].transpose();
    }
    return out;
}

}  // namespace gridnav
