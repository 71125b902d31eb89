// Bindings of Footprint and FootprintChecker. Poses are (x, y, yaw) sequences and curves plain arrays
// (a start pose, the segments' kinds by name, their lengths and radii), so that these bindings need
// no Python type of their own for poses or segments.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "gridnav/footprint.hpp"
#include "gridnav/footprint_check.hpp"
#include "gridnav/se2_curve.hpp"

namespace gridnav::bindings {

namespace {

constexpr SegmentKind kKinds[] = {SegmentKind::Left, SegmentKind::Straight, SegmentKind::Right, SegmentKind::TurnInPlace};

std::string kind_choices() {
    std::string out;
    for (std::size_t i = 0; i < std::size(kKinds); ++i) {
        out += (i == 0 ? "'" : i + 1 == std::size(kKinds) ? " or '" : ", '") + std::string(segment_kind_name(kKinds[i])) + "'";
    }
    return out;
}

SegmentKind parse_kind(py::handle obj, const char* fn, const std::string& arg) {
    if (!py::isinstance<py::str>(obj)) {
        throw py::type_error(std::string(fn) + ": " + arg + " must be a string (" + kind_choices() + "), got " +
                             std::string(py::repr(obj)));
    }
    const std::string name = obj.cast<std::string>();
    for (SegmentKind k : kKinds) {
        if (name == segment_kind_name(k)) return k;
    }
    throw py::value_error(std::string(fn) + ": " + arg + " must be " + kind_choices() + ", got '" + name + "'");
}

Pose2 pose_arg(py::handle obj, const char* fn, const char* arg) {
    CArray<double> a = numeric_array<double>(obj, fn, arg);
    check_shape(a, {3}, fn, arg);
    check_finite(a, fn, arg);
    return Pose2{a.data()[0], a.data()[1], a.data()[2]};
}

// A segment's length and radius as the core reads them, checked here so that the message names the
// argument: finite lengths; finite radii, > 0 for arcs.
CurveSegment segment_arg(SegmentKind kind, double length, double radius, const char* fn, const std::string& length_arg,
                         const std::string& radius_arg) {
    if (!std::isfinite(length)) {
        throw py::value_error(std::string(fn) + ": " + length_arg + " must be finite, got " + format_number(length));
    }
    const bool arc = kind == SegmentKind::Left || kind == SegmentKind::Right;
    if (!std::isfinite(radius) || (arc && radius <= 0.0)) {
        throw py::value_error(std::string(fn) + ": " + radius_arg + " must be finite" + (arc ? " and > 0 for a '" : " for a '") +
                              segment_kind_name(kind) + "' segment, got " + format_number(radius));
    }
    return CurveSegment{kind, length, radius};
}

Curve curve_arg(py::handle start, py::handle kinds, py::handle lengths, py::handle radii, const char* fn) {
    Curve c;
    c.start = pose_arg(start, fn, "start");
    if (py::isinstance<py::str>(kinds) || !py::isinstance<py::sequence>(kinds)) {
        throw py::type_error(std::string(fn) + ": kinds must be a sequence of strings (" + kind_choices() + "), got " +
                             std::string(py::repr(kinds)));
    }
    const py::sequence names = py::reinterpret_borrow<py::sequence>(kinds);
    const py::ssize_t k = static_cast<py::ssize_t>(py::len(names));
    CArray<double> l = numeric_array<double>(lengths, fn, "lengths");
    CArray<double> r = numeric_array<double>(radii, fn, "radii");
    check_shape(l, {k}, fn, "lengths");
    check_shape(r, {k}, fn, "radii");
    c.segments.reserve(static_cast<std::size_t>(k));
    for (py::ssize_t i = 0; i < k; ++i) {
        const std::string at = "[" + std::to_string(i) + "]";
        const SegmentKind kind = parse_kind(names[static_cast<std::size_t>(i)], fn, "kinds" + at);
        c.segments.push_back(segment_arg(kind, l.data()[i], r.data()[i], fn, "lengths" + at, "radii" + at));
    }
    return c;
}

py::array_t<double> points_array(const std::vector<Vector2>& v) {
    py::array_t<double> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(2)});
    double* o = out.mutable_data();
    for (std::size_t i = 0; i < v.size(); ++i) o[2 * i] = v[i].x(), o[2 * i + 1] = v[i].y();
    return out;
}

py::dict cost_dict(bool free, const FootprintCheckCost& cost) {
    py::dict d;
    d["free"] = free;
    d["polygons"] = cost.polygons;
    d["rows"] = cost.rows;
    return d;
}

constexpr const char* kSegmentArgsDoc =
    "kind: 'left', 'straight', 'right' or 'turn-in-place'. length: the signed distance the reference point\n"
    "travels (> 0 forward, < 0 in reverse), or for 'turn-in-place' the signed angle turned (rad, + = counter-\n"
    "clockwise). radius: the turning radius of 'left' and 'right' (> 0), unused otherwise.";

constexpr const char* kCurveArgsDoc =
    "start: (x, y, yaw), yaw in radians from +x toward +y. kinds: a sequence of K names ('left', 'straight',\n"
    "'right', 'turn-in-place'); lengths (K,): signed distances (angles for 'turn-in-place'); radii (K,): the\n"
    "turning radius of each arc (> 0), unused for the other kinds. The segments follow each other from start.\n"
    "Raises ValueError naming the argument and index for a bad value, TypeError for a kind that is not a string.";

}  // namespace

void bind_footprint(py::module_& m) {
    py::class_<Footprint>(m, "Footprint",
                          "A robot's shape in its own frame (x forward, y left, the reference point at the origin): a\n"
                          "convex polygon. A circle is its circumscribed regular polygon.")
        .def_static(
            "circle",
            [](py::handle radius, py::handle sides) {
                const char* fn = "Footprint.circle";
                return Footprint::circle(real_number(radius, fn, "radius"),
                                         static_cast<int>(integer_in(sides, 3, 1024, "", fn, "sides")));
            },
            py::arg("radius"), py::arg("sides") = Footprint::kDefaultCircleSides,
            "A disc of radius (world units, > 0) about the reference point, as the regular polygon of `sides`\n"
            "(3..1024) sides circumscribed about it: it reaches at most radius * (1 / cos(pi / sides) - 1)\n"
            "beyond the disc (0.48 % of the radius at the default 32). Raises ValueError for a bad value.")
        .def_static(
            "rectangle",
            [](py::handle length, py::handle width, py::handle rear_overhang) {
                const char* fn = "Footprint.rectangle";
                const double l = real_number(length, fn, "length"), w = real_number(width, fn, "width");
                if (rear_overhang.is_none()) return Footprint::rectangle(l, w);
                return Footprint::rectangle(l, w, real_number(rear_overhang, fn, "rear_overhang"));
            },
            py::arg("length"), py::arg("width"), py::arg("rear_overhang") = py::none(),
            "A rectangle `length` along x and `width` along y (world units, > 0), centred on the x axis, its rear\n"
            "edge `rear_overhang` (0..length) behind the reference point; None: length / 2, the reference point\n"
            "at its centre. Raises ValueError for a bad value.")
        .def_static(
            "polygon",
            [](py::handle vertices) {
                CArray<double> v = numeric_array<double>(vertices, "Footprint.polygon", "vertices");
                check_shape(v, {-1, 2}, "Footprint.polygon", "vertices");
                std::vector<Vector2> points;
                for (py::ssize_t i = 0; i < v.shape(0); ++i) points.emplace_back(v.data()[2 * i], v.data()[2 * i + 1]);
                return Footprint::polygon(std::move(points));
            },
            py::arg("vertices"),
            "A convex polygon from its vertices (K, 2) in order, counter-clockwise or clockwise (stored\n"
            "counter-clockwise). Raises ValueError, saying why, for fewer than 3 vertices, a non-finite value,\n"
            "repeated or collinear consecutive vertices, or a polygon that is not convex or not simple.")
        .def_property_readonly("vertices", [](const Footprint& f) { return points_array(f.vertices()); },
                               "A new float64 array (K, 2): the vertices, counter-clockwise, in the robot's frame.")
        .def_property_readonly("reach", &Footprint::reach,
                               "The largest distance of a point of the footprint (of its polygon) from the reference point.")
        .def_property_readonly("circle_radius", &Footprint::circle_radius, "A circle's radius; 0 for the other shapes.")
        .def_property_readonly("circle_margin", &Footprint::circle_margin,
                               "How far a circle's polygon reaches beyond the circle at most; 0 for the other shapes.")
        .def("placed",
             [](const Footprint& f, py::handle poses) {
                 constexpr const char* fn = "Footprint.placed";
                 CArray<double> p = numeric_array<double>(poses, fn, "poses");
                 check_shape(p, {-1, 3}, fn, "poses");
                 check_finite(p, fn, "poses");
                 const auto n = static_cast<std::size_t>(p.shape(0));
                 std::vector<Pose2> at(n);
                 const double* in = p.data();
                 for (std::size_t i = 0; i < n; ++i) at[i] = Pose2{in[3 * i], in[3 * i + 1], in[3 * i + 2]};
                 Points2 points;
                 {
                     py::gil_scoped_release release;
                     points = f.placed(at);
                 }
                 const auto k = static_cast<py::ssize_t>(f.vertices().size());
                 py::array_t<double> out({static_cast<py::ssize_t>(n), k, static_cast<py::ssize_t>(2)});
                 std::copy(points.data(), points.data() + points.size(), out.mutable_data());
                 return out;
             },
             py::arg("poses"),
             "The outline at each pose: poses (N, 3) finite (x, y, yaw; yaw in radians from +x toward +y) ->\n"
             "float64 (N, K, 2), pose i's K vertices counter-clockwise in world units, rotated by the yaw and\n"
             "moved to (x, y) as the collision check places them. Raises ValueError for a bad pose or more\n"
             "points than the memory limit. Releases the GIL.")
        .def("__repr__", [](const Footprint& f) { return "Footprint." + f.describe(); }, "Footprint.rectangle(...), ...");

    py::class_<FootprintChecker>(
        m, "FootprintChecker",
        "The certified collision check of a footprint on an OccupancyGrid: never optimistic. A pose and a\n"
        "straight motion are tested exactly; an arc or a turn in place on pieces that contain its swept area and\n"
        "reach at most sqrt(2) * tolerance beyond the hull of each piece's two end copies (docs/footprint-check.md).\n"
        "Closed sets: touching an occupied cell or the map's border is a collision; outside the map is occupied.\n"
        "The grid is read once, at construction. Any number of threads may use one checker at once.")
        .def(py::init([](const OccupancyGrid& grid, const Footprint& footprint, py::handle tolerance) {
                 return FootprintChecker(grid, footprint, real_number(tolerance, "FootprintChecker", "tolerance"));
             }),
             py::arg("grid"), py::arg("footprint"), py::arg("tolerance"),
             "grid: an OccupancyGrid (read now; later changes are not seen). tolerance: how far (world units, > 0)\n"
             "the region tested for a piece of an arc or a turn in place may bulge beyond the hull of the footprint\n"
             "at the piece's ends. Raises ValueError for a bad tolerance or a grid beyond the memory limit.")
        .def_property_readonly("footprint", &FootprintChecker::footprint, "The Footprint checked.")
        .def_property_readonly("tolerance", &FootprintChecker::tolerance, "The tolerance of arcs and turns (world units).")
        .def_property_readonly("geometry", &FootprintChecker::geometry, "The GridGeometry of the grid read.")
        .def("pose_free",
             [](const FootprintChecker& c, py::handle pose) { return c.pose_free(pose_arg(pose, "FootprintChecker.pose_free", "pose")); },
             py::arg("pose"),
             "pose: (x, y, yaw), yaw in radians from +x toward +y. Exact: True when the footprint placed there\n"
             "meets no occupied cell (touching counts) and stays inside the map. Raises ValueError for a non-finite pose.")
        .def("poses_free",
             [](const FootprintChecker& c, py::handle poses) {
                 const char* fn = "FootprintChecker.poses_free";
                 CArray<double> p = numeric_array<double>(poses, fn, "poses");
                 check_shape(p, {-1, 3}, fn, "poses");
                 check_finite(p, fn, "poses");
                 const py::ssize_t n = p.shape(0);
                 py::array_t<bool> out(n);
                 bool* o = out.mutable_data();
                 const double* in = p.data();
                 {
                     py::gil_scoped_release release;
                     c.poses_free(in, static_cast<std::size_t>(n), o);
                 }
                 return out;
             },
             py::arg("poses"), "poses (N, 3) float (x, y, yaw) -> (N,) bool: pose_free of each. Releases the GIL.")
        .def("segment_free",
             [](const FootprintChecker& c, py::handle start, py::handle kind, double length, double radius) {
                 const char* fn = "FootprintChecker.segment_free";
                 const Pose2 from = pose_arg(start, fn, "start");
                 const CurveSegment s = segment_arg(parse_kind(kind, fn, "kind"), length, radius, fn, "length", "radius");
                 py::gil_scoped_release release;
                 return c.segment_free(from, s);
             },
             py::arg("start"), py::arg("kind"), py::arg("length"), py::arg("radius") = 0.0,
             (std::string("True when the footprint driven along one segment from start, (x, y, yaw), meets no occupied\n"
                          "cell. ") + kSegmentArgsDoc).c_str())
        .def("curve_free",
             [](const FootprintChecker& c, py::handle start, py::handle kinds, py::handle lengths, py::handle radii) {
                 const Curve curve = curve_arg(start, kinds, lengths, radii, "FootprintChecker.curve_free");
                 py::gil_scoped_release release;
                 return c.curve_free(curve);
             },
             py::arg("start"), py::arg("kinds"), py::arg("lengths"), py::arg("radii"),
             (std::string("True when the footprint driven along the whole curve meets no occupied cell (stops at the\n"
                          "first collision); a curve of no segment is its start pose. Releases the GIL.\n") + kCurveArgsDoc).c_str())
        .def("curve_check",
             [](const FootprintChecker& c, py::handle start, py::handle kinds, py::handle lengths, py::handle radii) {
                 const Curve curve = curve_arg(start, kinds, lengths, radii, "FootprintChecker.curve_check");
                 FootprintCheckCost cost;
                 bool free = false;
                 {
                     py::gil_scoped_release release;
                     free = c.curve_free(curve, &cost);
                 }
                 return cost_dict(free, cost);
             },
             py::arg("start"), py::arg("kinds"), py::arg("lengths"), py::arg("radii"),
             (std::string("curve_free and what it cost: {'free': bool, 'polygons': convex polygons tested, 'rows': cell rows\n"
                          "looked up}. ") + kCurveArgsDoc).c_str())
        .def("pieces",
             [](const FootprintChecker& c, py::handle kind, double length, double radius) {
                 const char* fn = "FootprintChecker.pieces";
                 const FootprintChecker::Pieces p =
                     c.pieces(segment_arg(parse_kind(kind, fn, "kind"), length, radius, fn, "length", "radius"));
                 py::dict d;
                 d["pieces"] = p.pieces;
                 d["piece_turn"] = p.piece_turn;
                 d["growth"] = p.growth;
                 return d;
             },
             py::arg("kind"), py::arg("length"), py::arg("radius") = 0.0,
             (std::string("How an arc or a turn in place is checked: {'pieces': n, 'piece_turn': rad, 'growth': world units\n"
                          "<= tolerance}; one piece of growth 0 for a straight segment. ") + kSegmentArgsDoc).c_str())
        .def("segment_polygons",
             [](const FootprintChecker& c, py::handle start, py::handle kind, double length, double radius) {
                 const char* fn = "FootprintChecker.segment_polygons";
                 const Pose2 from = pose_arg(start, fn, "start");
                 const CurveSegment s = segment_arg(parse_kind(kind, fn, "kind"), length, radius, fn, "length", "radius");
                 py::list out;
                 for (const std::vector<Vector2>& polygon : c.segment_polygons(from, s)) out.append(points_array(polygon));
                 return out;
             },
             py::arg("start"), py::arg("kind"), py::arg("length"), py::arg("radius") = 0.0,
             (std::string("The convex polygons segment_free tests, in order: a list of float64 arrays (M, 2), counter-\n"
                          "clockwise, world units. ") + kSegmentArgsDoc).c_str());
}

}  // namespace gridnav::bindings
