#include "gridnav/se2_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/grid_geometry.hpp"

namespace gridnav {

namespace {
constexpr double kPi = 3.14159265358979323846;
// sample_curve refuses a spacing that would need more poses than this (32 bytes each).
constexpr double kMaxSamples = 1e7;

int direction_of(const CurveSegment& s) {
    if (s.kind == SegmentKind::TurnInPlace) return 0;
    return s.length < 0.0 ? -1 : 1;
}

// The number of equal pieces a segment is cut into so that none is longer than `spacing`.
double pieces_of(const CurveSegment& s, double spacing) {
    return std::max(1.0, std::ceil(std::abs(s.length) / spacing));
}
}  // namespace

const char* segment_kind_name(SegmentKind kind) {
    switch (kind) {
        case SegmentKind::Left: return "left";
        case SegmentKind::Straight: return "straight";
        case SegmentKind::Right: return "right";
        case SegmentKind::TurnInPlace: return "turn-in-place";
    }
    return "?";
}

double heading_change(const CurveSegment& segment) {
    switch (segment.kind) {
        case SegmentKind::Left: return segment.length / segment.radius;
        case SegmentKind::Right: return -segment.length / segment.radius;
        case SegmentKind::TurnInPlace: return segment.length;
        case SegmentKind::Straight: break;
    }
    return 0.0;
}

double travelled(const CurveSegment& segment) {
    return segment.kind == SegmentKind::TurnInPlace ? 0.0 : std::abs(segment.length);
}

Pose2 advance(const Pose2& from, const CurveSegment& segment, double s) {
    const double c = std::cos(from.yaw), sn = std::sin(from.yaw);
    switch (segment.kind) {
        case SegmentKind::Straight:
            return {from.x + s * c, from.y + s * sn, from.yaw};
        case SegmentKind::TurnInPlace:
            return {from.x, from.y, from.yaw + s};
        case SegmentKind::Left:
        case SegmentKind::Right: {
            // The centre of the turn lies `radius` to the left (right) of the heading; the pose
            // rotates about it by phi = +-s / radius. The sine/cosine of phi are taken once, and the
            // displacement written as radius * (sin phi, 1 - cos phi) in the pose's frame, which keeps
            // full precision for small phi (1 - cos phi = 2 sin^2(phi / 2)).
            const double r = segment.radius;
            const double side = segment.kind == SegmentKind::Left ? 1.0 : -1.0;
            const double phi = side * s / r;
            const double forward = r * std::sin(phi) * side;
            const double half = std::sin(0.5 * phi);
            const double lateral = 2.0 * r * half * half * side;
            return {from.x + forward * c - lateral * sn, from.y + forward * sn + lateral * c, from.yaw + phi};
        }
    }
    return from;
}

std::vector<Pose2> Curve::segment_ends() const {
    std::vector<Pose2> ends;
    ends.reserve(segments.size());
    Pose2 p = start;
    for (const CurveSegment& seg : segments) {
        p = advance(p, seg, seg.length);
        ends.push_back(p);
    }
    return ends;
}

Pose2 Curve::end() const {
    Pose2 p = start;
    for (const CurveSegment& seg : segments) p = advance(p, seg, seg.length);
    return p;
}

double Curve::length() const {
    double total = 0.0;
    for (const CurveSegment& seg : segments) total += travelled(seg);
    return total;
}

double sample_count(const Curve& curve, double spacing) {
    double count = 1.0;
    for (const CurveSegment& s : curve.segments) count += pieces_of(s, spacing);
    return count;
}

std::vector<CurvePoint> sample_curve(const Curve& curve, double spacing) {
    if (!(spacing > 0.0)) throw std::invalid_argument("sample_curve: spacing must be > 0, got " + format_number(spacing));
    const double count = sample_count(curve, spacing);
    if (!(count <= kMaxSamples)) {
        throw std::invalid_argument("sample_curve: spacing " + format_number(spacing) + " would give " + format_number(count) +
                                    " poses along a curve of length " + format_number(curve.length()) + ", more than " +
                                    format_number(kMaxSamples));
    }
    std::vector<CurvePoint> points;
    points.reserve(static_cast<std::size_t>(count));
    points.push_back({curve.start, curve.segments.empty() ? 0 : direction_of(curve.segments.front())});
    Pose2 at = curve.start;
    for (const CurveSegment& s : curve.segments) {
        const int n = static_cast<int>(pieces_of(s, spacing));
        const int direction = direction_of(s);
        // Every pose from the segment's start in one closed form, so that no error accumulates; the
        // last is the segment's end exactly as segment_ends() computes it.
        for (int k = 1; k < n; ++k) points.push_back({advance(at, s, s.length * (static_cast<double>(k) / n)), direction});
        at = advance(at, s, s.length);
        points.push_back({at, direction});
    }
    return points;
}

double wrap_angle(double yaw) {
    double a = std::fmod(yaw + kPi, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    return a - kPi;
}

bool same_pose(const Pose2& a, const Pose2& b, double tolerance) {
    return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance &&
           std::abs(wrap_angle(a.yaw - b.yaw)) <= tolerance;
}

}  // namespace gridnav
