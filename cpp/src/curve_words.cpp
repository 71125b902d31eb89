#include "curve_words.hpp"

#include <cmath>

namespace gridnav::detail {

UnitGoal unit_goal(const Pose2& from, const Pose2& to, double radius) {
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double c = std::cos(from.yaw), s = std::sin(from.yaw);
    return {(c * dx + s * dy) / radius, (-s * dx + c * dy) / radius, wrap_angle(to.yaw - from.yaw)};
}

void append_tidy(Curve& curve, const CurveSegment& segment, double negligible) {
    if (!(std::abs(segment.length) > negligible)) return;
    if (!curve.segments.empty()) {
        CurveSegment& last = curve.segments.back();
        if (last.kind == segment.kind && last.radius == segment.radius &&
            std::signbit(last.length) == std::signbit(segment.length)) {
            last.length += segment.length;
            return;
        }
    }
    curve.segments.push_back(segment);
}

Curve curve_of_word(const Pose2& from, double radius, const Word& word) {
    Curve curve{from, {}};
    for (const WordSegment& w : word) {
        const bool arc = w.kind == SegmentKind::Left || w.kind == SegmentKind::Right;
        append_tidy(curve, CurveSegment{w.kind, w.length * radius, arc ? radius : 0.0}, kNegligible * radius);
    }
    return curve;
}

}  // namespace gridnav::detail
