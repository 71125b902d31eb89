// A differential drive's curve: turn in place toward the goal position, straight to it, turn in place
// to the goal heading; each turn the shorter way, a half turn clockwise (wrap_angle's [-pi, pi)).
#include <cmath>

#include "curve_words.hpp"

namespace gridnav::detail {

Curve point_turn_curve(const Pose2& from, const Pose2& to, double scale) {
    Curve curve{from, {}};
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double distance = std::hypot(dx, dy);
    if (distance > kNegligible * scale) {
        const double face = wrap_angle(std::atan2(dy, dx) - from.yaw);
        append_tidy(curve, {SegmentKind::TurnInPlace, face, 0.0}, kNegligible);
        append_tidy(curve, {SegmentKind::Straight, distance, 0.0}, kNegligible * scale);
    }
    append_tidy(curve, {SegmentKind::TurnInPlace, wrap_angle(to.yaw - curve.end().yaw), 0.0}, kNegligible);
    return curve;
}

}  // namespace gridnav::detail
