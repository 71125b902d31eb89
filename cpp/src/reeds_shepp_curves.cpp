// The Reeds-Shepp family (Reeds & Shepp 1990, section 8) in the start's unit frame (turning radius 1,
// start at the origin facing +x, goal (x, y, phi)). Eight base formulas, each derived here from the
// circles of its word: a left circle of a pose (p, h) is centred at p + e(h + pi/2), a right one at
// p + e(h - pi/2), where e(a) = (cos a, sin a); where an arc meets the next the two circles touch,
// their centres 2 apart along e(h -+ pi/2) at the heading h there. Summing those steps from the start
// circle to the goal's circle gives, per word, the vector between them as a function of the unknown
// lengths, which is solved in closed form below. Arc lengths are wrapped into [-pi, pi) and a word is
// admissible when its lengths have the signs it prescribes (within kNegligible) and its circles
// touch (within kTouch).
//
// The other words come from three symmetries of a solution for the goal (x, y, phi):
//   time-flip  (-x, y, -phi): every length negated (forward <-> reverse);
//   reflection (x, -y, -phi): left <-> right;
//   reversal   (x cos phi + y sin phi, x sin phi - y cos phi, phi): the segments in reverse order.
// Each of the eight goals these give has its two circle vectors (left to left, left to right) taken
// once and shared by every base formula that reads them.
#include <algorithm>
#include <cmath>
#include <optional>

#include "curve_words.hpp"

namespace gridnav::detail {

namespace {

constexpr SegmentKind L = SegmentKind::Left;
constexpr SegmentKind R = SegmentKind::Right;
constexpr SegmentKind S = SegmentKind::Straight;
constexpr double kHalfPi = 0.5 * kPi;

bool at_least_zero(double v) { return v >= -kNegligible; }
bool at_most_zero(double v) { return v <= kNegligible; }

// (rho, theta): the polar form of (x, y).
struct Polar {
    double rho = 0.0;
    double theta = 0.0;
};
Polar polar(double x, double y) { return {std::hypot(x, y), std::atan2(y, x)}; }

// A goal and its circles: the goal's left circle centre seen from the start's left circle (0, 1), and
// its right circle centre seen from there.
struct GoalCircles {
    UnitGoal g;
    Polar left_left;
    Polar left_right;
};
// `s` and `c` are the sine and cosine of g.phi.
GoalCircles circles_of(const UnitGoal& g, double s, double c) {
    return {g, polar(g.x - s, g.y - 1.0 + c), polar(g.x + s, g.y - 1.0 - c)};
}

// CSC, L+ S+ L+: the straight leaves the start circle at heading t along the line of centres.
std::optional<Word> lp_sp_lp(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_left;
    const double t = c.theta, u = c.rho;
    if (!at_least_zero(t)) return std::nullopt;
    const double v = wrap_angle_fast(g.phi - t);
    if (!at_least_zero(v)) return std::nullopt;
    return Word{{L, t}, {S, u}, {L, v}};
}

// CSC, L+ S+ R+: seen along the straight (heading t), the right centre lies at (u, -2) from the left
// one, so rho^2 = u^2 + 4 and theta = t - atan2(2, u).
std::optional<Word> lp_sp_rp(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_right;
    if (c.rho * c.rho < 4.0 - 4.0 * kTouch) return std::nullopt;
    const double u = std::sqrt(std::max(0.0, c.rho * c.rho - 4.0));
    const double t = wrap_angle_fast(c.theta + std::atan2(2.0, u));
    if (!at_least_zero(t)) return std::nullopt;
    const double v = wrap_angle_fast(t - g.phi);
    if (!at_least_zero(v)) return std::nullopt;
    return Word{{L, t}, {S, u}, {R, v}};
}

// C|C|C and C|CC, L+ R- L+-: the middle (right) circle, centred 2 e(t - pi/2) from the start circle,
// touches the goal's left circle: an isosceles triangle of sides 2, 2, rho, whose angle at the start
// circle is acos(rho / 4) = pi/2 - asin(rho / 4). The middle arc is u = -2 asin(rho / 4) (reverse).
std::optional<Word> lp_rm_l(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_left;
    if (c.rho > 4.0 + kTouch) return std::nullopt;
    const double u = -2.0 * std::asin(std::min(1.0, c.rho / 4.0));
    const double t = wrap_angle_fast(c.theta + 0.5 * u + kPi);
    if (!at_least_zero(t) || !at_most_zero(u)) return std::nullopt;
    const double v = wrap_angle_fast(g.phi - t + u);
    return Word{{L, t}, {R, u}, {L, v}};
}

// CCu|CuC, L+ R+u L-u R-: with headings t, t - u, t - 2u at the three junctions the goal's right
// centre lies 2 (e(t) - e(t - u) + e(t - 2u)) turned by -pi/2 from the start circle, that is
// 2 (2 cos u - 1) e(t - u - pi/2): so cos u = (2 + rho) / 4.
std::optional<Word> lp_rup_lum_rm(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_right;
    const double cos_u = (2.0 + c.rho) / 4.0;
    if (cos_u > 1.0 + kTouch) return std::nullopt;
    const double u = std::acos(std::min(1.0, cos_u));
    const double t = wrap_angle_fast(c.theta + u + kHalfPi);
    const double v = wrap_angle_fast(t - 2.0 * u - g.phi);
    if (!at_least_zero(t) || !at_most_zero(v)) return std::nullopt;
    return Word{{L, t}, {R, u}, {L, -u}, {R, v}};
}

// C|CuCu|C, L+ R-u L-u R+: the junction headings are t, t + u, t, so the goal's right centre lies
// 2 (2 e(t) - e(t + u)) turned by -pi/2, of length 2 sqrt(5 - 4 cos u) and at the angle
// t - pi/2 + atan2(-sin u, 2 - cos u). The paper takes u in [0, pi/2].
std::optional<Word> lp_rmu_lmu_rp(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_right;
    const double cos_u = (20.0 - c.rho * c.rho) / 16.0;
    if (cos_u < 0.0 || cos_u > 1.0 + kTouch) return std::nullopt;
    const double u = std::acos(std::min(1.0, cos_u));
    const double t = wrap_angle_fast(c.theta + kHalfPi - std::atan2(-std::sin(u), 2.0 - cos_u));
    const double v = wrap_angle_fast(t - g.phi);
    if (!at_least_zero(t) || !at_least_zero(v)) return std::nullopt;
    return Word{{L, t}, {R, -u}, {L, -u}, {R, v}};
}

// C|C(pi/2)SC, L+ R-(pi/2) S- L-: after the quarter turn in reverse the heading is t + pi/2, and the
// goal's left centre lies at (-2, u - 2) from the start circle in the frame turned by t: so
// u = 2 - sqrt(rho^2 - 4), the root with the straight in reverse.
std::optional<Word> lp_rm_sm_lm(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_left;
    if (c.rho * c.rho < 4.0 - 4.0 * kTouch) return std::nullopt;
    const double r = std::sqrt(std::max(0.0, c.rho * c.rho - 4.0));
    const double u = 2.0 - r;
    const double t = wrap_angle_fast(c.theta - std::atan2(-r, -2.0));
    const double v = wrap_angle_fast(g.phi - t - kHalfPi);
    if (!at_least_zero(t) || !at_most_zero(u) || !at_most_zero(v)) return std::nullopt;
    return Word{{L, t}, {R, -kHalfPi}, {S, u}, {L, v}};
}

// C|C(pi/2)SC, L+ R-(pi/2) S- R-: the goal's right centre lies at (0, u - 2) in the frame turned by
// t, so u = 2 - rho and t = theta + pi/2.
std::optional<Word> lp_rm_sm_rm(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_right;
    if (c.rho < 2.0 - kTouch) return std::nullopt;
    const double u = 2.0 - c.rho;
    const double t = wrap_angle_fast(c.theta + kHalfPi);
    const double v = wrap_angle_fast(t + kHalfPi - g.phi);
    if (!at_least_zero(t) || !at_most_zero(u) || !at_most_zero(v)) return std::nullopt;
    return Word{{L, t}, {R, -kHalfPi}, {S, u}, {R, v}};
}

// C|C(pi/2)SC(pi/2)|C, L+ R-(pi/2) S- L-(pi/2) R+: the goal's right centre lies at (-2, u - 4) in the
// frame turned by t, so u = 4 - sqrt(rho^2 - 4).
std::optional<Word> lp_rm_s_lm_rp(const GoalCircles& goal) {
    const UnitGoal& g = goal.g;
    const Polar& c = goal.left_right;
    if (c.rho * c.rho < 4.0 - 4.0 * kTouch) return std::nullopt;
    const double r = std::sqrt(std::max(0.0, c.rho * c.rho - 4.0));
    const double u = 4.0 - r;
    const double t = wrap_angle_fast(c.theta - std::atan2(-r, -2.0));
    const double v = wrap_angle_fast(t - g.phi);
    if (!at_least_zero(t) || !at_most_zero(u) || !at_least_zero(v)) return std::nullopt;
    return Word{{L, t}, {R, -kHalfPi}, {S, u}, {L, -kHalfPi}, {R, v}};
}

using BaseFormula = std::optional<Word> (*)(const GoalCircles&);

UnitGoal time_flipped(const UnitGoal& g) { return {-g.x, g.y, -g.phi}; }
UnitGoal reflected(const UnitGoal& g) { return {g.x, -g.y, -g.phi}; }
// `s` and `c` are the sine and cosine of g.phi.
UnitGoal reversed(const UnitGoal& g, double s, double c) { return {g.x * c + g.y * s, g.x * s - g.y * c, g.phi}; }

SegmentKind mirror(SegmentKind k) { return k == L ? R : k == R ? L : k; }

// The eight goals of the symmetries, indexed [reversal][time-flip][reflection]. Their headings are
// phi (reversal keeps it; time-flip and reflection together negate it twice) or -phi, so two sines and
// cosines serve all eight.
struct SymmetricGoals {
    GoalCircles goal[2][2][2];
};
SymmetricGoals symmetric_goals(const UnitGoal& goal) {
    const double s = std::sin(goal.phi), c = std::cos(goal.phi);
    const double s_negated = std::sin(-goal.phi), c_negated = std::cos(-goal.phi);
    SymmetricGoals out;
    for (int backwards = 0; backwards <= 1; ++backwards) {
        const UnitGoal g = backwards ? reversed(goal, s, c) : goal;
        for (int flip = 0; flip <= 1; ++flip) {
            for (int reflect = 0; reflect <= 1; ++reflect) {
                UnitGoal h = g;
                if (flip) h = time_flipped(h);
                if (reflect) h = reflected(h);
                const bool same_heading = flip == reflect;
                out.goal[backwards][flip][reflect] =
                    circles_of(h, same_heading ? s : s_negated, same_heading ? c : c_negated);
            }
        }
    }
    return out;
}

// The four words of a base formula by time-flip and reflection (in that fixed order); with
// `reverse`, of the reversed words too. Appended to `out` from `n` on.
void add_symmetries(BaseFormula base, const SymmetricGoals& goals, bool reverse, Word* out, std::size_t& n) {
    for (int backwards = 0; backwards <= (reverse ? 1 : 0); ++backwards) {
        for (int flip = 0; flip <= 1; ++flip) {
            for (int reflect = 0; reflect <= 1; ++reflect) {
                std::optional<Word> w = base(goals.goal[backwards][flip][reflect]);
                if (!w) continue;
                for (WordSegment& s : *w) {
                    if (flip) s.length = -s.length;
                    if (reflect) s.kind = mirror(s.kind);
                }
                if (backwards) w->reverse();
                out[n++] = *w;
            }
        }
    }
}

}  // namespace

std::size_t reeds_shepp_words(const UnitGoal& g, Word (&out)[kMaxReedsSheppWords]) {
    const SymmetricGoals goals = symmetric_goals(g);
    std::size_t n = 0;
    add_symmetries(lp_sp_lp, goals, false, out, n);       // CSC: 4
    add_symmetries(lp_sp_rp, goals, false, out, n);       // CSC: 4
    add_symmetries(lp_rm_l, goals, true, out, n);         // C|C|C, C|CC, CC|C: 12 words from 8
    add_symmetries(lp_rup_lum_rm, goals, false, out, n);  // CCu|CuC: 4
    add_symmetries(lp_rmu_lmu_rp, goals, false, out, n);  // C|CuCu|C: 4
    add_symmetries(lp_rm_sm_lm, goals, true, out, n);     // C|C(pi/2)SC and CSC(pi/2)|C: 8
    add_symmetries(lp_rm_sm_rm, goals, true, out, n);     // the same with the other last turn: 8
    add_symmetries(lp_rm_s_lm_rp, goals, false, out, n);  // C|C(pi/2)SC(pi/2)|C: 4
    return n;
}

}  // namespace gridnav::detail
