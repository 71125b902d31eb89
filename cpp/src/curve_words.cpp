#include "curve_words.hpp"

#include <algorithm>
#include <cmath>

namespace gridnav::detail {

UnitGoal unit_goal(const Pose2& from, const Pose2& to, double radius) {
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double c = std::cos(from.yaw), s = std::sin(from.yaw);
    return {(c * dx + s * dy) / radius, (-s * dx + c * dy) / radius, wrap_angle_fast(to.yaw - from.yaw)};
}

void Word::reverse() { std::reverse(begin(), end()); }

void TidySegments::append(const CurveSegment& segment, double negligible) {
    if (!(std::abs(segment.length) > negligible)) return;
    if (size_ > 0) {
        CurveSegment& last = segments_[size_ - 1];
        if (last.kind == segment.kind && last.radius == segment.radius &&
            std::signbit(last.length) == std::signbit(segment.length)) {
            last.length += segment.length;
            return;
        }
    }
    segments_[size_++] = segment;
}

TidySegments segments_of_word(double radius, const Word& word) {
    TidySegments tidy;
    for (const WordSegment& w : word) {
        const bool arc = w.kind == SegmentKind::Left || w.kind == SegmentKind::Right;
        tidy.append(CurveSegment{w.kind, w.length * radius, arc ? radius : 0.0}, kNegligible * radius);
    }
    return tidy;
}

}  // namespace gridnav::detail
