#include "gridnav/convex_polygon.hpp"

#include <algorithm>
#include <cmath>

namespace gridnav {

namespace {

double cross(const Vector2& o, const Vector2& a, const Vector2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The outward normal of the edge from a to b of a counter-clockwise polygon, of unit length.
Vector2 outward_normal(const Vector2& a, const Vector2& b) {
    const Vector2 e = b - a;
    return Vector2(e.y(), -e.x()) / e.norm();
}

// The point at distance d from both lines through `v` with unit normals n0 and n1 (on their outer
// sides): v + d (n0 + n1) / (1 + n0.n1). Only called with the normals at most 90 degrees apart, so
// that the denominator is >= 1.
Vector2 mitre(const Vector2& v, const Vector2& n0, const Vector2& n1, double d) {
    return v + d * (n0 + n1) / (1.0 + n0.dot(n1));
}

}  // namespace

void place_footprint(const Footprint& footprint, const Pose2& pose, std::vector<Vector2>& out) {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (const Vector2& v : footprint.vertices()) {
        out.emplace_back(pose.x + c * v.x() - s * v.y(), pose.y + s * v.x() + c * v.y());
    }
}

std::vector<Vector2> convex_hull(std::vector<Vector2> p) {
    std::sort(p.begin(), p.end(), [](const Vector2& a, const Vector2& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Vector2> hull(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
        while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
        hull[k++] = p[i];
    }
    hull.resize(k - 1);  // the last point is the first again
    return hull;
}

std::vector<Vector2> grown_polygon(const std::vector<Vector2>& ccw, double d) {
    const std::size_t n = ccw.size();
    if (d <= 0.0) return ccw;
    std::vector<Vector2> out;
    out.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& prev = ccw[(i + n - 1) % n];
        const Vector2& v = ccw[i];
        const Vector2& next = ccw[(i + 1) % n];
        const Vector2 n0 = outward_normal(prev, v), n1 = outward_normal(v, next);
        const double cos_turn = n0.dot(n1);
        if (cos_turn >= 0.0) {
            out.push_back(mitre(v, n0, n1, d));
        } else {
            // The bisecting normal: n0 turned toward n1 by half the turn (the polygon turns left,
            // by less than 180 degrees, so the turn is atan2's angle in (90, 180) degrees).
            const double half = 0.5 * std::atan2(n0.x() * n1.y() - n0.y() * n1.x(), cos_turn);
            const double c = std::cos(half), s = std::sin(half);
            const Vector2 b(c * n0.x() - s * n0.y(), s * n0.x() + c * n0.y());
            out.push_back(mitre(v, n0, b, d));
            out.push_back(mitre(v, b, n1, d));
        }
    }
    return out;
}

}  // namespace gridnav
