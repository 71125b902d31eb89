// A differential drive's curve: turn in place toward the goal position, straight to it, turn in place
// to the goal heading; each turn the shorter way, a half turn clockwise (wrap_angle's [-pi, pi)).
#include <cmath>

#include "curve_words.hpp"

namespace gridnav::detail {

TidySegments point_turn_segments(const Pose2& from, const Pose2& to, double scale) {
    TidySegments tidy;
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double distance = std::hypot(dx, dy);
    if (distance > kNegligible * scale) {
        const double face = wrap_angle_fast(std::atan2(dy, dx) - from.yaw);
        tidy.append({SegmentKind::TurnInPlace, face, 0.0}, kNegligible);
        tidy.append({SegmentKind::Straight, distance, 0.0}, kNegligible * scale);
    }
    // The heading reached so far, as Curve::end() adds it up: the straight keeps it.
    double yaw = from.yaw;
    for (const CurveSegment& s : tidy) {
        if (s.kind == SegmentKind::TurnInPlace) yaw += s.length;
    }
    tidy.append({SegmentKind::TurnInPlace, wrap_angle_fast(to.yaw - yaw), 0.0}, kNegligible);
    return tidy;
}

}  // namespace gridnav::detail
