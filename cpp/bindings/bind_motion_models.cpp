// Bindings of the motion models and their curves (motion_model.hpp, se2_curve.hpp): MotionModel,
// Curve, shortest_curve, candidate_curves and the batch curve_costs. Poses are (x, y, yaw) with yaw in
// radians, counter-clockwise in the grid's coordinates; the checks of values are the core's validate().
// tree_curve_points samples a whole tree's edges in one call.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav::bindings {

namespace {

// The fields of Curve.segments, in the docstrings (a literal, so that it joins them at compile time).
#define GRIDNAV_SEGMENT_FIELDS "kind (str: 'left', 'straight', 'right' or 'turn-in-place'), length (float64) and radius (float64)"

py::tuple pose_tuple(const Pose2& p) { return py::make_tuple(p.x, p.y, p.yaw); }

MotionModel make_model(const std::string& kind, py::handle turning_radius, py::handle reverse_cost,
                       py::handle gear_change_cost, py::handle rotation_cost) {
    constexpr const char* fn = "MotionModel";
    MotionModel m;
    try {
        m.kind = motion_kind_from_name(kind);
    } catch (const std::invalid_argument& e) {
        throw py::value_error(std::string(fn) + ": " + e.what());
    }
    if (m.kind == MotionKind::PointTurn) {
        if (!turning_radius.is_none()) {
            throw py::value_error(std::string(fn) + ": turning_radius is not read by point-turn (leave it out), got " +
                                  std::string(py::str(turning_radius)));
        }
    } else {
        if (turning_radius.is_none()) throw py::value_error(std::string(fn) + ": turning_radius is required for " + kind);
        m.turning_radius = real_number(turning_radius, fn, "turning_radius");
    }
    m.reverse_cost = real_number(reverse_cost, fn, "reverse_cost");
    m.gear_change_cost = real_number(gear_change_cost, fn, "gear_change_cost");
    m.rotation_cost = real_number(rotation_cost, fn, "rotation_cost");
    validate(m);
    return m;
}

SegmentKind segment_kind_from_name(const std::string& name, const char* fn) {
    for (SegmentKind k : {SegmentKind::Left, SegmentKind::Straight, SegmentKind::Right, SegmentKind::TurnInPlace}) {
        if (name == segment_kind_name(k)) return k;
    }
    throw py::value_error(std::string(fn) + ": a segment's kind must be 'left', 'straight', 'right' or 'turn-in-place', got '" +
                          name + "'");
}

// A curve from Python: a start pose and segments, each (kind, length, radius) as the `segments`
// property returns them. Arcs need a finite radius > 0, the other kinds radius 0; lengths finite.
Curve make_curve(py::handle start, py::handle segments) {
    constexpr const char* fn = "Curve";
    Curve c{pose3(start, fn, "start"), {}};
    py::ssize_t i = 0;
    for (py::handle item : py::iter(segments)) {
        const std::string at = "segments[" + std::to_string(i++) + "]";
        if (!PySequence_Check(item.ptr()) || py::isinstance<py::str>(item) || PySequence_Size(item.ptr()) != 3) {
            PyErr_Clear();
            throw py::type_error(std::string(fn) + ": " + at + " must be (kind, length, radius)");
        }
        const auto seq = py::reinterpret_borrow<py::sequence>(item);
        if (!py::isinstance<py::str>(seq[0])) throw py::type_error(std::string(fn) + ": " + at + " kind must be a str");
        CurveSegment s;
        s.kind = segment_kind_from_name(seq[0].cast<std::string>(), fn);
        s.length = finite_number(real_number(seq[1], fn, (at + " length").c_str()), fn, (at + " length").c_str());
        s.radius = real_number(seq[2], fn, (at + " radius").c_str());
        const bool arc = s.kind == SegmentKind::Left || s.kind == SegmentKind::Right;
        if (arc ? !(std::isfinite(s.radius) && s.radius > 0.0) : s.radius != 0.0) {
            throw py::value_error(std::string(fn) + ": " + at + " radius must be " +
                                  (arc ? "finite and > 0 for an arc" : "0 for a straight or a turn in place") + ", got " +
                                  format_number(s.radius));
        }
        c.segments.push_back(s);
    }
    return c;
}

py::array segments_array(const Curve& c) {
    py::module_ np = py::module_::import("numpy");
    py::list fields;
    fields.append(py::make_tuple("kind", "U13"));
    fields.append(py::make_tuple("length", "f8"));
    fields.append(py::make_tuple("radius", "f8"));
    py::list rows;
    for (const CurveSegment& s : c.segments) rows.append(py::make_tuple(segment_kind_name(s.kind), s.length, s.radius));
    return np.attr("array")(rows, py::arg("dtype") = np.attr("dtype")(fields));
}

py::tuple sample_arrays(const Curve& c, double spacing) {
    std::vector<CurvePoint> points;
    {
        py::gil_scoped_release release;
        points = sample_curve(c, spacing);
    }
    const auto n = static_cast<py::ssize_t>(points.size());
    py::array_t<double> poses({n, static_cast<py::ssize_t>(3)});
    py::array_t<std::int8_t> directions(n);
    double* p = poses.mutable_data();
    std::int8_t* d = directions.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) {
        p[3 * i] = points[i].pose.x;
        p[3 * i + 1] = points[i].pose.y;
        p[3 * i + 2] = points[i].pose.yaw;
        d[i] = static_cast<std::int8_t>(points[i].direction);
    }
    return py::make_tuple(poses, directions);
}

std::string model_repr(const MotionModel& m) {
    std::string s = std::string("MotionModel('") + motion_kind_name(m.kind) + "'";
    if (m.kind != MotionKind::PointTurn) s += ", turning_radius=" + format_number(m.turning_radius);
    if (m.kind == MotionKind::ReedsShepp) {
        s += ", reverse_cost=" + format_number(m.reverse_cost) + ", gear_change_cost=" + format_number(m.gear_change_cost);
    }
    if (m.kind == MotionKind::PointTurn) s += ", rotation_cost=" + format_number(m.rotation_cost);
    return s + ")";
}

}  // namespace

void bind_motion_models(py::module_& m) {
    py::class_<MotionModel>(m, "MotionModel",
                            "How a robot moves between two poses (x, y, yaw; yaw in radians, counter-clockwise in the\n"
                            "grid's coordinates) and what that costs. kind: 'dubins' (forward only, arcs of at least\n"
                            "turning_radius), 'reeds-shepp' (forward and reverse) or 'point-turn' (a differential drive:\n"
                            "turn in place, straight, turn in place). turning_radius (world units, finite, > 0): required\n"
                            "for 'dubins' and 'reeds-shepp', refused for 'point-turn'. reverse_cost (>= 1, per unit length\n"
                            "driven in reverse) and gear_change_cost (>= 0, world units per change of direction): only\n"
                            "'reeds-shepp'. rotation_cost (>= 0, world units per radian turned in place): only 'point-turn'.\n"
                            "A factor another kind does not read must keep its default. Raises ValueError naming the\n"
                            "argument, TypeError for a value that is not a number.")
        .def(py::init(&make_model), py::arg("kind"), py::arg("turning_radius") = py::none(),
             py::arg("reverse_cost") = 1.0, py::arg("gear_change_cost") = 0.0, py::arg("rotation_cost") = 0.0)
        .def_property_readonly("kind", [](const MotionModel& mm) { return std::string(motion_kind_name(mm.kind)); },
                               "'dubins', 'reeds-shepp' or 'point-turn'.")
        .def_property_readonly(
            "turning_radius",
            [](const MotionModel& mm) -> py::object {
                if (mm.kind == MotionKind::PointTurn) return py::none();
                return py::float_(mm.turning_radius);
            },
            "The turning radius (world units); None for 'point-turn'.")
        .def_property_readonly("reverse_cost", [](const MotionModel& mm) { return mm.reverse_cost; },
                               "Cost per unit length driven in reverse (1 unless 'reeds-shepp' sets it).")
        .def_property_readonly("gear_change_cost", [](const MotionModel& mm) { return mm.gear_change_cost; },
                               "Cost of each change between forward and reverse (world units).")
        .def_property_readonly("rotation_cost", [](const MotionModel& mm) { return mm.rotation_cost; },
                               "Cost per radian turned in place (world units / rad).")
        .def_property_readonly("symmetric", [](const MotionModel& mm) { return symmetric(mm); },
                               "Whether the cost from a to b always equals the cost from b to a: never for 'dubins', for\n"
                               "'reeds-shepp' when reverse_cost is 1, for 'point-turn' when rotation_cost is 0.")
        .def("__repr__", &model_repr);

    py::class_<Curve>(m, "Curve",
                      "A path of the plane as segments from a start pose, exact: every pose is rebuilt in closed form.\n"
                      "Curve(start, segments): start (x, y, yaw); segments an iterable of (kind, length, radius), as the\n"
                      "`segments` property gives them. `segments` is a numpy structured array of shape (K,) with the\n"
                      "fields " GRIDNAV_SEGMENT_FIELDS ": length is the signed distance driven (< 0 in\n"
                      "reverse) or, for 'turn-in-place', the signed angle turned (rad, > 0 counter-clockwise); radius\n"
                      "is the arc's radius, 0 for the other kinds. 'left' turns counter-clockwise (yaw grows).")
        .def(py::init(&make_curve), py::arg("start"), py::arg("segments"))
        .def_property_readonly("start", [](const Curve& c) { return pose_tuple(c.start); }, "The start pose (x, y, yaw).")
        .def_property_readonly("end", [](const Curve& c) { return pose_tuple(c.end()); },
                               "The end pose (x, y, yaw); yaw is the start's plus the heading changes, not wrapped.")
        .def_property_readonly("segments", &segments_array,
                               "A fresh structured array (K,): " GRIDNAV_SEGMENT_FIELDS ".")
        .def_property_readonly("length", &Curve::length,
                               "The distance the reference point drives (world units; turns in place add nothing).")
        .def_property_readonly("direction_changes", &direction_changes,
                               "The number of switches between forward and reverse (turns in place do not count).")
        .def("cost", [](const Curve& c, const MotionModel& model) { return curve_cost(model, c); }, py::arg("model"),
             "The cost under `model`: forward length + reverse length x reverse_cost + gear changes x\n"
             "gear_change_cost + radians turned in place x rotation_cost. ValueError when the model cannot drive\n"
             "a segment of the curve (reverse or a turn in place for 'dubins', ...).")
        .def(
            "truncated",
            [](const Curve& c, const MotionModel& model, py::handle cost) {
                return truncate_by_cost(model, c, real_number(cost, "Curve.truncated", "cost"));
            },
            py::arg("model"), py::arg("cost"),
             "The prefix of cost `cost` (>= 0) under `model`: the whole curve when cost >= its cost; a prefix\n"
             "never ends inside a gear change (it stops at the cusp, below the cost asked).")
        .def(
            "sample", [](const Curve& c, py::handle spacing) { return sample_arrays(c, real_number(spacing, "Curve.sample", "spacing")); },
            py::arg("spacing"),
             "Poses along the curve at most `spacing` apart (world units of travel, radians along a turn in\n"
             "place), the start, the end and every segment's end included: (poses (N, 3) float64 of x, y, yaw\n"
             "with yaw continuous, directions (N,) int8: +1 forward, -1 reverse, 0 turning in place, the\n"
             "direction of the segment a pose lies on or ends; the start's is the first segment's). ValueError\n"
             "for spacing not > 0 or more than 10^7 poses.")
        .def("__len__", [](const Curve& c) { return c.segments.size(); }, "The number of segments.")
        .def("__repr__", [](const Curve& c) {
            return "Curve(start=" + std::string(py::repr(pose_tuple(c.start))) + ", " + std::to_string(c.segments.size()) +
                   " segments, length=" + format_number(c.length()) + ")";
        });

    m.def(
        "shortest_curve",
        [](const MotionModel& model, py::handle start, py::handle goal) {
            return shortest_curve(model, pose3(start, "shortest_curve", "start"), pose3(goal, "shortest_curve", "goal"));
        },
        py::arg("model"), py::arg("start"), py::arg("goal"),
        "The minimum-cost curve of `model` from `start` to `goal` (each (x, y, yaw), finite). Exact for\n"
        "'dubins', for 'reeds-shepp' at unit costs (with other factors, the cheapest Reeds-Shepp word) and for\n"
        "'point-turn'; coincident poses give the empty curve.");
    m.def(
        "candidate_curves",
        [](const MotionModel& model, py::handle start, py::handle goal) {
            return candidate_curves(model, pose3(start, "candidate_curves", "start"), pose3(goal, "candidate_curves", "goal"));
        },
        py::arg("model"), py::arg("start"), py::arg("goal"),
        "Every admissible word's curve from `start` to `goal`, cheapest first (at most 6 for 'dubins', 44 for\n"
        "'reeds-shepp', which cover its 48 words, 1 for 'point-turn'; the same curve may come from two words).");
    m.def(
        "curve_costs",
        [](const MotionModel& model, py::handle starts, py::handle goals) {
            constexpr const char* fn = "curve_costs";
            CArray<double> a = numeric_array<double>(starts, fn, "starts");
            CArray<double> b = numeric_array<double>(goals, fn, "goals");
            check_shape(a, {-1, 3}, fn, "starts");
            check_shape(b, {-1, 3}, fn, "goals");
            if (a.shape(0) != b.shape(0)) {
                throw py::value_error(std::string(fn) + ": starts and goals must have the same length, got " +
                                      std::to_string(a.shape(0)) + " and " + std::to_string(b.shape(0)));
            }
            check_finite(a, fn, "starts");
            check_finite(b, fn, "goals");
            const py::ssize_t n = a.shape(0);
            py::array_t<double> out(n);
            const double* pa = a.data();
            const double* pb = b.data();
            double* po = out.mutable_data();
            {
                py::gil_scoped_release release;
                for (py::ssize_t i = 0; i < n; ++i) {
                    const Pose2 from{pa[3 * i], pa[3 * i + 1], pa[3 * i + 2]};
                    const Pose2 to{pb[3 * i], pb[3 * i + 1], pb[3 * i + 2]};
                    po[i] = curve_cost(model, shortest_curve(model, from, to));
                }
            }
            return out;
        },
        py::arg("model"), py::arg("starts"), py::arg("goals"),
        "The cost of the shortest curve from each start to its goal: starts and goals (N, 3) arrays of finite\n"
        "(x, y, yaw); returns (N,) float64. Releases the GIL.");
    m.def(
        "tree_curve_points",
        [](const MotionModel& model, py::handle nodes, py::handle parents, py::handle spacing, bool child_to_parent) {
            constexpr const char* fn = "tree_curve_points";
            CArray<double> a = numeric_array<double>(nodes, fn, "nodes");
            CArray<long long> p = integer_array<long long>(parents, fn, "parents");
            check_shape(a, {-1, 3}, fn, "nodes");
            check_shape(p, {a.shape(0)}, fn, "parents");
            check_finite(a, fn, "nodes");
            const double step = real_number(spacing, fn, "spacing");
            const auto n = static_cast<std::size_t>(a.shape(0));
            std::vector<Pose2> poses(n);
            const double* pa = a.data();
            for (std::size_t i = 0; i < n; ++i) poses[i] = Pose2{pa[3 * i], pa[3 * i + 1], pa[3 * i + 2]};
            const std::vector<long long> up(p.data(), p.data() + n);
            Points2 points;
            {
                py::gil_scoped_release release;
                points = tree_curve_points(model, poses, up, step, child_to_parent);
            }
            py::array_t<double> out({static_cast<py::ssize_t>(points.rows()), static_cast<py::ssize_t>(2)});
            std::copy(points.data(), points.data() + points.size(), out.mutable_data());
            return out;
        },
        py::arg("model"), py::arg("nodes"), py::arg("parents"), py::arg("spacing"), py::arg("child_to_parent") = false,
        "The edges of a search tree as `model` drives them, for a picture: nodes (N, 3) finite (x, y, yaw),\n"
        "parents (N,) integers (-1 for a root, else another vertex's index). For each vertex with a parent,\n"
        "in order, the positions along the model's cheapest curve from its parent to it (child_to_parent:\n"
        "from it to its parent, as RRT-Connect's goal tree drives them), at most `spacing` (> 0) apart as\n"
        "Curve.sample gives them, a row of NaN between two edges: float64 (M, 2), one polyline whose NaN\n"
        "rows split it into the edges; (0, 2) when no vertex has a parent. Raises ValueError naming the\n"
        "argument (a bad parent index, spacing, or more points than the memory limit). Releases the GIL.");
}

}  // namespace gridnav::bindings
