#pragma once
// What the three motion models' solvers share (motion_model.cpp, dubins_curves.cpp,
// reeds_shepp_curves.cpp, point_turn_curves.cpp): a word's segments in the unit frame of the start
// (lengths in turning radii) and their assembly into a tidy world curve. Private to the core.
#include <vector>

#include "gridnav/se2_curve.hpp"

namespace gridnav::detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// Segments at most this long (in turning radii, or of the scale for PointTurn) are rounding noise of
// a word whose segment is zero; so are coordinates this close to coinciding.
constexpr double kNegligible = 1e-12;
// Circles that miss touching by at most this (in turning radii) are taken as touching, and a word
// that needs them so admitted: its curve then misses the goal by as much, where the exact optimum
// would pay a detour of the order of its square root (1e-6) for it.
constexpr double kTouch = 1e-12;

// The goal in the start's frame, in turning radii: x ahead, y to the left, phi the heading change
// wrapped into [-pi, pi).
struct UnitGoal {
    double x = 0.0;
    double y = 0.0;
    double phi = 0.0;
};
UnitGoal unit_goal(const Pose2& from, const Pose2& to, double radius);

// A segment of a word in turning radii: arcs by their signed arc length (= angle), straights by their
// signed length; negative is reverse.
struct WordSegment {
    SegmentKind kind = SegmentKind::Straight;
    double length = 0.0;
};
using Word = std::vector<WordSegment>;

// The world curve of `word` from `from` at `radius`: segments of at most kNegligible dropped, then
// neighbours of the same kind and direction merged into one.
Curve curve_of_word(const Pose2& from, double radius, const Word& word);

// Appends `segment` to `curve` unless its |length| is at most `negligible`, merging it into the last
// segment when that has the same kind, direction and radius.
void append_tidy(Curve& curve, const CurveSegment& segment, double negligible);

// The candidates of each model, every one ending at `to`, in the fixed order of their words (not yet
// sorted by cost). The poses are not coincident (the caller handles that).
std::vector<Curve> dubins_curves(double radius, const Pose2& from, const Pose2& to);
std::vector<Curve> reeds_shepp_curves(double radius, const Pose2& from, const Pose2& to);
Curve point_turn_curve(const Pose2& from, const Pose2& to, double scale);

}  // namespace gridnav::detail
