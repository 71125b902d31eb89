#pragma once
// A pose of the plane (x, y, yaw) and a path of a car-like or differential-drive robot as segments:
// arcs at a turning radius, straight pieces and turns in place, each driven forward or in reverse.
// The motion models (motion_model.hpp) produce curves; the footprint check (footprint_check.hpp)
// certifies them; the SE(2) planners steer along them. A curve is exact: anyone can rebuild every
// pose of it from its start and its segments.
//
// Angles are radians, counter-clockwise in the grid's coordinates (x along columns, y along rows):
// a heading yaw points along (cos yaw, sin yaw). "Left" turns counter-clockwise in those
// coordinates (yaw grows); on a picture drawn with y down, as the canonical scene is, it looks like
// a right turn. The Python layer converts compass degrees where a frame uses them.
#include <cstdint>
#include <vector>

namespace gridnav {

struct Pose2 {
    double x = 0.0;
    double y = 0.0;
    double yaw = 0.0;
};

enum class SegmentKind : std::uint8_t {
    Left,       // an arc of `radius` turning counter-clockwise
    Straight,   // a straight piece
    Right,      // an arc of `radius` turning clockwise
    TurnInPlace // a rotation about the reference point; `length` is the signed angle (rad, + = ccw)
};

const char* segment_kind_name(SegmentKind kind);  // "left", "straight", "right", "turn-in-place"

struct CurveSegment {
    SegmentKind kind = SegmentKind::Straight;
    // The signed distance the reference point travels: > 0 forward, < 0 in reverse. For TurnInPlace,
    // the signed angle turned instead (the reference point does not move).
    double length = 0.0;
    // The turning radius of Left and Right (> 0); 0 for Straight and TurnInPlace.
    double radius = 0.0;
};

// The pose reached from `from` after travelling `s` of `segment` (0 <= |s| <= |segment.length|, with
// the sign of segment.length; for TurnInPlace, an angle). Exact closed form, no integration.
Pose2 advance(const Pose2& from, const CurveSegment& segment, double s);

// The angle a segment turns the heading by (signed, rad): length / radius for arcs (sign by kind and
// direction), 0 for Straight, length itself for TurnInPlace.
double heading_change(const CurveSegment& segment);

// The distance the reference point travels along the segment (|length|; 0 for TurnInPlace).
double travelled(const CurveSegment& segment);

struct Curve {
    Pose2 start;
    std::vector<CurveSegment> segments;

    // The pose at the end of every segment, in order (segments.size() poses).
    std::vector<Pose2> segment_ends() const;
    Pose2 end() const;
    // Sum of travelled() over the segments: the length the reference point drives.
    double length() const;
};

// A pose of a curve and the direction it is driven in there: +1 forward, -1 reverse, 0 turning in place.
struct CurvePoint {
    Pose2 pose;
    int direction = 1;
};

// Poses along the curve, the first its start and the last its end, at most `spacing` of travelled
// length apart (and, along a turn in place, at most `spacing` radians apart), every segment's end
// included; each segment is cut into equal pieces. A pose carries the direction of the segment it
// lies on or ends (so a cusp carries the direction that arrives there); the start that of the first
// segment, 0 for an empty curve. Yaws are continuous along the curve (the start's plus the heading
// changes so far), not wrapped. std::invalid_argument when `spacing` is not > 0 or would need more
// than 10^7 poses.
std::vector<CurvePoint> sample_curve(const Curve& curve, double spacing);

// The number of poses sample_curve(curve, spacing) gives, `spacing` > 0 (without its limit), as a
// double so that it cannot overflow: for a caller that sizes a buffer for many curves.
double sample_count(const Curve& curve, double spacing);

// Whether two poses are the same up to `tolerance` in position and heading (the heading compared
// modulo 2 pi).
bool same_pose(const Pose2& a, const Pose2& b, double tolerance);

// yaw wrapped into [-pi, pi).
double wrap_angle(double yaw);

}  // namespace gridnav
