#pragma once
// What the three motion models' solvers share (motion_model.cpp, dubins_curves.cpp,
// reeds_shepp_curves.cpp, point_turn_curves.cpp): a word's segments in the unit frame of the start
// (lengths in turning radii) and their tidying into world segments. Words and tidy segments live on
// the stack, so that the cost of the cheapest word (shortest_curve_cost) is found without building
// any Curve; a Curve is made only of the words a caller asks curves of. Private to the core.
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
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
// The most segments of any word (Reeds-Shepp's C|C(pi/2)SC(pi/2)|C).
constexpr std::size_t kMaxWordSegments = 5;
// The most words a model's solver admits: Dubins one per word, Reeds-Shepp one per base formula and
// symmetry.
constexpr std::size_t kMaxDubinsWords = 6;
constexpr std::size_t kMaxReedsSheppWords = 44;

// std::fmod(a, kTwoPi) bit for bit, without the call for |a| < 4 pi (nearly every angle the solvers
// reduce): fmod's result is exact and has the sign of `a`; below 2 pi it is `a` itself, below 4 pi
// |a| - 2 pi, a difference that is exact too (Sterbenz: the two lie within a factor 2 of each other).
inline double fmod_two_pi(double a) {
    const double m = std::abs(a);
    if (m < kTwoPi) return a;
    if (m < 2.0 * kTwoPi) return std::copysign(m - kTwoPi, a);
    return std::fmod(a, kTwoPi);
}

// wrap_angle(yaw), bit for bit (the same additions around the same remainder), cheaper.
inline double wrap_angle_fast(double yaw) {
    double a = fmod_two_pi(yaw + kPi);
    if (a < 0.0) a += kTwoPi;
    return a - kPi;
}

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

// A word's segments in order, at most kMaxWordSegments.
class Word {
public:
    Word() = default;
    // Inline, so that the size check of every word written in the solvers folds away.
    Word(std::initializer_list<WordSegment> segments) {
        if (segments.size() > kMaxWordSegments) throw std::logic_error("Word: more segments than any word has");
        for (const WordSegment& s : segments) segments_[size_++] = s;
    }
    const WordSegment* begin() const { return segments_; }
    const WordSegment* end() const { return segments_ + size_; }
    WordSegment* begin() { return segments_; }
    WordSegment* end() { return segments_ + size_; }
    void reverse();

private:
    WordSegment segments_[kMaxWordSegments];
    std::size_t size_ = 0;
};

// World segments with the tidy rule of every curve: a segment of |length| at most `negligible` is
// dropped, one of the same kind, direction and radius as the last is merged into it. At most
// kMaxWordSegments (a word tidies into no more segments than it has).
class TidySegments {
public:
    void append(const CurveSegment& segment, double negligible);
    const CurveSegment* begin() const { return segments_; }
    const CurveSegment* end() const { return segments_ + size_; }
    std::size_t size() const { return size_; }
    Curve curve(const Pose2& from) const { return Curve{from, std::vector<CurveSegment>(begin(), end())}; }

private:
    CurveSegment segments_[kMaxWordSegments];
    std::size_t size_ = 0;
};

// The world segments of `word` at `radius`: segments of at most kNegligible radii dropped, then
// neighbours of the same kind and direction merged into one.
TidySegments segments_of_word(double radius, const Word& word);

// The admissible words of each model for the goal `g`, written to `out` in the fixed order of the
// words; returns how many. The poses are not coincident (the caller handles that).
std::size_t dubins_words(const UnitGoal& g, Word (&out)[kMaxDubinsWords]);
std::size_t reeds_shepp_words(const UnitGoal& g, Word (&out)[kMaxReedsSheppWords]);
// The differential drive's one curve's segments (turn, straight, turn; negligible ones dropped), with
// `scale` the length against which a straight is negligible.
TidySegments point_turn_segments(const Pose2& from, const Pose2& to, double scale);

}  // namespace gridnav::detail
