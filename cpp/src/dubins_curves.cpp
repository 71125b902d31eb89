// Dubins' six words, each solved from its circles in the start's unit frame (turning radius 1, start
// at the origin facing +x). A left circle of a pose (p, h) has its centre at p + (-sin h, cos h), a
// right one at p + (sin h, -cos h). A word is C S C (the straight is a tangent of its two circles) or
// C C C (the middle circle touches both): the tangent or the middle circle gives the headings where
// the segments meet, and each arc is the heading change it must make, turned its own way.
#include <algorithm>
#include <cmath>
#include <optional>

#include "curve_words.hpp"

namespace gridnav::detail {

namespace {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

double angle_of(const Point& v) { return std::atan2(v.y, v.x); }
double norm_of(const Point& v) { return std::hypot(v.x, v.y); }

// The angle turned to go from heading a to heading b (counter-clockwise), in [0, 2 pi). A result
// within rounding of a full turn is no turn: it comes from a zero arc computed as -epsilon.
double ccw(double a, double b) {
    double d = fmod_two_pi(b - a);
    if (d < 0.0) d += kTwoPi;
    return d >= kTwoPi - kNegligible ? 0.0 : d;
}
double cw(double a, double b) { return ccw(b, a); }

// Left circle centre of (0, 0, 0) is (0, 1); right (0, -1).
Point left_centre(double x, double y, double h) { return {x - std::sin(h), y + std::cos(h)}; }
Point right_centre(double x, double y, double h) { return {x + std::sin(h), y - std::cos(h)}; }
Point minus(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y}; }

// Same-side circles (LSL: side = +1, RSR: -1): the outer tangent runs parallel to the line of
// centres. Coincident centres leave the straight's heading free: the start heading makes the first
// arc zero, so the word is a single arc.
Word same_side(const UnitGoal& g, int side) {
    const Point c0 = side > 0 ? Point{0.0, 1.0} : Point{0.0, -1.0};
    const Point c1 = side > 0 ? left_centre(g.x, g.y, g.phi) : right_centre(g.x, g.y, g.phi);
    const Point v = minus(c1, c0);
    const double d = norm_of(v);
    const double psi = d > kNegligible ? angle_of(v) : 0.0;
    const SegmentKind turn = side > 0 ? SegmentKind::Left : SegmentKind::Right;
    if (side > 0) return {{turn, ccw(0.0, psi)}, {SegmentKind::Straight, d}, {turn, ccw(psi, g.phi)}};
    return {{turn, cw(0.0, psi)}, {SegmentKind::Straight, d}, {turn, cw(psi, g.phi)}};
}

// Opposite-side circles (LSR: first = +1, RSL: -1): the inner tangent, which exists when the
// centres are at least 2 apart. Seen along the straight (heading psi), the second centre lies at
// (p, -2 first) from the first, so the line of centres is at psi - first * atan2(2, p).
std::optional<Word> opposite_side(const UnitGoal& g, int first) {
    const Point c0 = first > 0 ? Point{0.0, 1.0} : Point{0.0, -1.0};
    const Point c1 = first > 0 ? right_centre(g.x, g.y, g.phi) : left_centre(g.x, g.y, g.phi);
    const Point v = minus(c1, c0);
    const double d2 = v.x * v.x + v.y * v.y;
    if (d2 < 4.0 - 4.0 * kTouch) return std::nullopt;
    const double p = std::sqrt(std::max(0.0, d2 - 4.0));
    const double psi = angle_of(v) + first * std::atan2(2.0, p);
    if (first > 0) return Word{{SegmentKind::Left, ccw(0.0, psi)}, {SegmentKind::Straight, p}, {SegmentKind::Right, cw(psi, g.phi)}};
    return Word{{SegmentKind::Right, cw(0.0, psi)}, {SegmentKind::Straight, p}, {SegmentKind::Left, ccw(psi, g.phi)}};
}

double word_length(const Word& w) {
    double total = 0.0;
    for (const WordSegment& s : w) total += std::abs(s.length);
    return total;
}

// Three arcs (RLR: outer = -1, LRL: +1): the middle circle's centre m is 2 from both end centres, at
// the angle +-alpha (cos alpha = d / 4) from the line of centres; of the two, the shorter curve. A
// junction lies halfway between two centres, and there the heading is perpendicular to the line
// joining them, turned toward the side of the circle being left.
std::optional<Word> three_arcs(const UnitGoal& g, int outer) {
    const Point c0 = outer > 0 ? Point{0.0, 1.0} : Point{0.0, -1.0};
    const Point c1 = outer > 0 ? left_centre(g.x, g.y, g.phi) : right_centre(g.x, g.y, g.phi);
    const Point v = minus(c1, c0);
    const double d = norm_of(v);
    if (d > 4.0 + kTouch) return std::nullopt;
    const double base = d > kNegligible ? angle_of(v) : 0.0;
    const double alpha = std::acos(std::min(1.0, d / 4.0));
    std::optional<Word> best;
    for (const double sign : {1.0, -1.0}) {
        const double gamma = base + sign * alpha;
        const Point m{c0.x + 2.0 * std::cos(gamma), c0.y + 2.0 * std::sin(gamma)};
        const double gamma2 = angle_of(minus(c1, m));
        Word w;
        if (outer > 0) {  // L (c0) R (m) L (c1)
            const double h1 = gamma + 0.5 * kPi, h2 = gamma2 - 0.5 * kPi;
            w = {{SegmentKind::Left, ccw(0.0, h1)}, {SegmentKind::Right, cw(h1, h2)}, {SegmentKind::Left, ccw(h2, g.phi)}};
        } else {  // R (c0) L (m) R (c1)
            const double h1 = gamma - 0.5 * kPi, h2 = gamma2 + 0.5 * kPi;
            w = {{SegmentKind::Right, cw(0.0, h1)}, {SegmentKind::Left, ccw(h1, h2)}, {SegmentKind::Right, cw(h2, g.phi)}};
        }
        if (!best || word_length(w) < word_length(*best)) best = w;
    }
    return best;
}

}  // namespace

std::size_t dubins_words(const UnitGoal& g, Word (&out)[kMaxDubinsWords]) {
    std::size_t n = 0;
    auto add = [&](const std::optional<Word>& w) {
        if (w) out[n++] = *w;
    };
    add(same_side(g, +1));      // LSL
    add(same_side(g, -1));      // RSR
    add(opposite_side(g, +1));  // LSR
    add(opposite_side(g, -1));  // RSL
    add(three_arcs(g, -1));     // RLR
    add(three_arcs(g, +1));     // LRL
    return n;
}

}  // namespace gridnav::detail
