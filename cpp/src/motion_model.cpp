#include "gridnav/motion_model.hpp"

#include <algorithm>
#include <cmath>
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
    validate(model);
    check_pose(from, "shortest_curve", "from");
    check_pose(to, "shortest_curve", "to");
    const double scale = scale_of(model, from, to);
    const double near = kNegligible * scale;
    if (std::abs(to.x - from.x) <= near && std::abs(to.y - from.y) <= near &&
        std::abs(wrap_angle(to.yaw - from.yaw)) <= kNegligible) {
        return {Curve{from, {}}};
    }
    std::vector<Curve> curves;
    switch (model.kind) {
        case MotionKind::Dubins: curves = detail::dubins_curves(model.turning_radius, from, to); break;
        case MotionKind::ReedsShepp: curves = detail::reeds_shepp_curves(model.turning_radius, from, to); break;
        case MotionKind::PointTurn: curves = {detail::point_turn_curve(from, to, scale)}; break;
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

double curve_cost(const MotionModel& model, const Curve& curve) {
    check_drivable(model, curve);
    double total = 0.0;
    for (const CurveSegment& s : curve.segments) total += std::abs(s.length) * rate_of(model, s);
    return total + model.gear_change_cost * direction_changes(curve);
}

int direction_changes(const Curve& curve) {
    int changes = 0, last = 0;
    for (const CurveSegment& s : curve.segments) {
        const int d = direction_of(s);
        if (d == 0) continue;
        if (last != 0 && d != last) ++changes;
        last = d;
    }
    return changes;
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
