#include "gridnav/motion_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "curve_words.hpp"
#include "gridnav/grid_geometry.hpp"

namespace gridnav {

namespace {

using detail::kNegligible;

[[noreturn]] void bad_field(const MotionModel& model, const char* field, const std::string& rule, double value) {
    throw std::invalid_argument(std::string("MotionModel: ") + field + " " + rule + " for " +
                                motion_kind_name(model.kind) + ", got " + format_number(value));
}

void require(bool ok, const MotionModel& model, const char* field, const char* rule, double value) {
    if (!ok) bad_field(model, field, rule, value);
}

// A field the kind does not read must keep its default, so that setting it is never ignored in silence.
void unread(double value, double default_value, const MotionModel& model, const char* field) {
    if (!(value == default_value)) {
        throw std::invalid_argument(std::string("MotionModel: ") + field + " is not read by " + motion_kind_name(model.kind) +
                                    " (leave it at " + format_number(default_value) + "), got " + format_number(value));
    }
}

bool car_like(const MotionModel& model) { return model.kind != MotionKind::PointTurn; }

// The length against which "coincident" and "negligible" are judged: the turning radius and the
// coordinates, whichever is largest (rounding of the coordinates is relative to them).
double scale_of(const MotionModel& model, const Pose2& from, const Pose2& to) {
    double s = std::max({std::abs(from.x), std::abs(from.y), std::abs(to.x), std::abs(to.y)});
    if (car_like(model)) s = std::max(s, model.turning_radius);
    return s;
}

void check_pose(const Pose2& p, const char* fn, const char* arg) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
        throw std::invalid_argument(std::string(fn) + ": " + arg + " must be finite, got (" + format_number(p.x) + ", " +
                                    format_number(p.y) + ", " + format_number(p.yaw) + ")");
    }
}

int direction_of(const CurveSegment& s) {
    if (s.kind == SegmentKind::TurnInPlace || s.length == 0.0) return 0;
    return s.length > 0.0 ? 1 : -1;
}

// The cost of one segment's every unit of `length` (distance, or radians for a turn in place).
double rate_of(const MotionModel& model, const CurveSegment& s) {
    if (s.kind == SegmentKind::TurnInPlace) return model.rotation_cost;
    return s.length < 0.0 ? model.reverse_cost : 1.0;
}

void check_drivable(const MotionModel& model, const Curve& curve) {
    for (std::size_t i = 0; i < curve.segments.size(); ++i) {
        const CurveSegment& s = curve.segments[i];
        const char* problem = nullptr;
        switch (model.kind) {
            case MotionKind::Dubins:
                if (s.kind == SegmentKind::TurnInPlace) problem = "a turn in place";
                else if (s.length < 0.0) problem = "a reverse segment";
                break;
            case MotionKind::ReedsShepp:
                if (s.kind == SegmentKind::TurnInPlace) problem = "a turn in place";
                break;
            case MotionKind::PointTurn:
                if (s.kind == SegmentKind::Left || s.kind == SegmentKind::Right) problem = "an arc";
                else if (s.kind == SegmentKind::Straight && s.length < 0.0) problem = "a reverse segment";
                break;
        }
        if (problem) {
            throw std::invalid_argument(std::string("curve_cost: ") + motion_kind_name(model.kind) + " cannot drive " +
                                        problem + " (segment " + std::to_string(i) + ")");
        }
    }
}

// Switches between forward and reverse along segments [first, last) (turns in place do not count).
int direction_changes_of(const CurveSegment* first, const CurveSegment* last) {
    int changes = 0, previous = 0;
    for (const CurveSegment* s = first; s != last; ++s) {
        const int d = direction_of(*s);
        if (d == 0) continue;
        if (previous != 0 && d != previous) ++changes;
        previous = d;
    }
    return changes;
}

// The cost of segments [first, last), in one order of additions, so that curve_cost of a curve and
// shortest_curve_cost of the same word's segments agree bit for bit.
double cost_of(const MotionModel& model, const CurveSegment* first, const CurveSegment* last) {
    double total = 0.0;
    for (const CurveSegment* s = first; s != last; ++s) total += std::abs(s->length) * rate_of(model, *s);
    return total + model.gear_change_cost * direction_changes_of(first, last);
}

double cost_of(const MotionModel& model, const detail::TidySegments& segments) {
    return cost_of(model, segments.begin(), segments.end());
}

// Validates the model and the poses (std::invalid_argument naming `fn`) and tells whether they
// coincide, in which case the cheapest curve is the empty one; `scale` is set either way.
bool checked_coincident(const MotionModel& model, const Pose2& from, const Pose2& to, const char* fn, double& scale) {
    validate(model);
    check_pose(from, fn, "from");
    check_pose(to, fn, "to");
    scale = scale_of(model, from, to);
    const double near = kNegligible * scale;
    return std::abs(to.x - from.x) <= near && std::abs(to.y - from.y) <= near &&
           std::abs(detail::wrap_angle_fast(to.yaw - from.yaw)) <= kNegligible;
}

// Calls `visit` with every admissible word of the car-like model from `from` to `to` (not
// coincident), in the fixed order of the words. Words stay on the stack.
template <class Visit>
void for_each_word(const MotionModel& model, const Pose2& from, const Pose2& to, Visit&& visit) {
    const double r = model.turning_radius;
    if (model.kind == MotionKind::Dubins) {
        detail::Word words[detail::kMaxDubinsWords];
        const std::size_t n = detail::dubins_words(detail::unit_goal(from, to, r), words);
        for (std::size_t i = 0; i < n; ++i) visit(words[i]);
    } else {
        detail::Word words[detail::kMaxReedsSheppWords];
        const std::size_t n = detail::reeds_shepp_words(detail::unit_goal(from, to, r), words);
        for (std::size_t i = 0; i < n; ++i) visit(words[i]);
    }
}

// A lower bound of the cost of `word`'s tidy segments at `radius`, for any cost factors: its length
// (every rate is at least 1 and a gear change costs at least 0), less what tidying can take off: the
// dropped segments (at most kNegligible radii each) and the rounding of the products and sums
// (a few units of 1e-16 relative), here with a wide margin of 1e-9.
double cost_bound(const detail::Word& word, double radius) {
    double length = 0.0;
    for (const detail::WordSegment& s : word) length += std::abs(s.length);
    return (length * (1.0 - 1e-9) - 2.0 * detail::kMaxWordSegments * kNegligible) * radius;
}

}  // namespace

const char* motion_kind_name(MotionKind kind) {
    switch (kind) {
        case MotionKind::Dubins: return "dubins";
        case MotionKind::ReedsShepp: return "reeds-shepp";
        case MotionKind::PointTurn: return "point-turn";
    }
    return "?";
}

MotionKind motion_kind_from_name(const std::string& name) {
    for (MotionKind k : {MotionKind::Dubins, MotionKind::ReedsShepp, MotionKind::PointTurn}) {
        if (name == motion_kind_name(k)) return k;
    }
    throw std::invalid_argument("motion model kind must be 'dubins', 'reeds-shepp' or 'point-turn', got '" + name + "'");
}

void validate(const MotionModel& model) {
    const MotionModel defaults;
    switch (model.kind) {
        case MotionKind::Dubins:
        case MotionKind::ReedsShepp:
            require(std::isfinite(model.turning_radius) && model.turning_radius > 0.0, model, "turning_radius",
                    "must be finite and > 0", model.turning_radius);
            unread(model.rotation_cost, defaults.rotation_cost, model, "rotation_cost");
            break;
        case MotionKind::PointTurn:
            unread(model.turning_radius, defaults.turning_radius, model, "turning_radius");
            require(std::isfinite(model.rotation_cost) && model.rotation_cost >= 0.0, model, "rotation_cost",
                    "must be finite and >= 0", model.rotation_cost);
            break;
        default:
            throw std::invalid_argument("MotionModel: kind " + std::to_string(static_cast<int>(model.kind)) + " is not a motion kind");
    }
    if (model.kind == MotionKind::ReedsShepp) {
        require(std::isfinite(model.reverse_cost) && model.reverse_cost >= 1.0, model, "reverse_cost",
                "must be finite and >= 1", model.reverse_cost);
        require(std::isfinite(model.gear_change_cost) && model.gear_change_cost >= 0.0, model, "gear_change_cost",
                "must be finite and >= 0", model.gear_change_cost);
    } else {
        unread(model.reverse_cost, defaults.reverse_cost, model, "reverse_cost");
        unread(model.gear_change_cost, defaults.gear_change_cost, model, "gear_change_cost");
    }
}

std::vector<Curve> candidate_curves(const MotionModel& model, const Pose2& from, const Pose2& to) {
    double scale = 0.0;
    if (checked_coincident(model, from, to, "shortest_curve", scale)) return {Curve{from, {}}};
    std::vector<Curve> curves;
    if (model.kind == MotionKind::PointTurn) {
        curves.push_back(detail::point_turn_segments(from, to, scale).curve(from));
    } else {
        curves.reserve(model.kind == MotionKind::ReedsShepp ? detail::kMaxReedsSheppWords : detail::kMaxDubinsWords);
        for_each_word(model, from, to, [&](const detail::Word& word) {
            curves.push_back(detail::segments_of_word(model.turning_radius, word).curve(from));
        });
    }
    std::vector<std::pair<double, std::size_t>> order;
    order.reserve(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i) order.emplace_back(curve_cost(model, curves[i]), i);
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Curve> sorted;
    sorted.reserve(curves.size());
    for (const auto& entry : order) sorted.push_back(std::move(curves[entry.second]));
    return sorted;
}

Curve shortest_curve(const MotionModel& model, const Pose2& from, const Pose2& to) {
    std::vector<Curve> curves = candidate_curves(model, from, to);
    // Dubins always has LSL and RSR, Reeds-Shepp always a CSC word, PointTurn its one curve.
    if (curves.empty()) throw std::logic_error("shortest_curve: no word admitted the goal");
    return std::move(curves.front());
}

double shortest_curve_cost(const MotionModel& model, const Pose2& from, const Pose2& to) {
    double scale = 0.0;
    if (checked_coincident(model, from, to, "shortest_curve_cost", scale)) return 0.0;
    if (model.kind == MotionKind::PointTurn) return cost_of(model, detail::point_turn_segments(from, to, scale));
    // The least of the costs candidate_curves sorts by, each from the same segments. A cost is never
    // NaN (a NaN length is dropped as negligible), so the least is the first of the sorted; a word
    // whose bound exceeds the least so far costs more than it and is not tidied.
    const double r = model.turning_radius;
    double best = std::numeric_limits<double>::infinity();
    bool any = false;
    for_each_word(model, from, to, [&](const detail::Word& word) {
        any = true;
        if (cost_bound(word, r) > best) return;
        best = std::min(best, cost_of(model, detail::segments_of_word(r, word)));
    });
    if (!any) throw std::logic_error("shortest_curve_cost: no word admitted the goal");
    return best;
}

double curve_cost(const MotionModel& model, const Curve& curve) {
    check_drivable(model, curve);
    return cost_of(model, curve.segments.data(), curve.segments.data() + curve.segments.size());
}

int direction_changes(const Curve& curve) {
    return direction_changes_of(curve.segments.data(), curve.segments.data() + curve.segments.size());
}

Curve truncate_by_cost(const MotionModel& model, const Curve& curve, double cost) {
    if (!(cost >= 0.0)) throw std::invalid_argument("truncate_by_cost: cost must be >= 0, got " + format_number(cost));
    if (cost >= curve_cost(model, curve)) return curve;
    Curve prefix{curve.start, {}};
    double remaining = cost;
    int last = 0;
    for (const CurveSegment& s : curve.segments) {
        if (remaining <= 0.0) break;
        const int d = direction_of(s);
        if (d != 0 && last != 0 && d != last) {
            if (remaining <= model.gear_change_cost) break;  // the prefix ends at the cusp
            remaining -= model.gear_change_cost;
        }
        if (d != 0) last = d;
        const double rate = rate_of(model, s);
        const double whole = std::abs(s.length) * rate;
        if (whole <= remaining) {
            prefix.segments.push_back(s);
            remaining -= whole;
            continue;
        }
        // rate > 0 here: a segment of zero rate costs nothing and was taken whole.
        const double part = std::copysign(remaining / rate, s.length);
        if (part != 0.0) prefix.segments.push_back(CurveSegment{s.kind, part, s.radius});
        break;
    }
    return prefix;
}

bool symmetric(const MotionModel& model) {
    validate(model);
    switch (model.kind) {
        case MotionKind::Dubins: return false;
        case MotionKind::ReedsShepp: return model.reverse_cost == 1.0;
        case MotionKind::PointTurn: return model.rotation_cost == 0.0;
    }
    return false;
}

}  // namespace gridnav
