// Bindings of the planner registry, the planners (RRT, RRT*, RRT-Connect, Informed RRT*, the any-angle
// optimum as a planner), the optimum itself, the edge check and the distance transform. The planner's
// options have no defaults here and no checks of their own: the defaults are PlannerOptions' (exported
// by planner_defaults() for the Python package's schema), the checks the core's validate().
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "gridnav/any_angle_optimum.hpp"
#include "gridnav/distance_transform.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/pose_planner.hpp"
#include "gridnav/planner_registry.hpp"
#include "gridnav/rrt_star.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav::bindings {

namespace {

constexpr const char* kOptionsDoc =
    "Every option is a required keyword argument.\n"
    "planner: 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star' or 'any-angle' (PLANNERS).\n"
    "nearest: OMPL's nearest-neighbour structure, 'gnat' (exact), 'sqrt-approx' (approximate) or 'linear'\n"
    "(exact brute force) (NEAREST_NEIGHBORS). step: maximum edge length (world units, > 0).\n"
    "goal_bias: probability in [0, 1] that a sample is the goal point.\n"
    "goal_radius: a vertex this close to the goal (world units, >= 0) connects to it; the path ends exactly\n"
    "at the goal point. max_iterations (>= 1, or None: no iteration budget, then time_limit must be\n"
    "finite), time_limit (seconds, > 0, inf allowed): the budgets; the first one reached ends the run.\n"
    "keep_running: keep sampling after the first solution to shorten it;\n"
    "None: True for 'rrt-star' and 'informed-rrt-star', False for the others. gamma: RRT* radius constant\n"
    "(> 0); None: 1.1 x Karaman & Frazzoli's bound sqrt(6 mu / pi) from the free area mu (Informed RRT*:\n"
    "from the informed set's area once it prunes). robot_radius: obstacles are inflated by it first (world\n"
    "units, >= 0). seed: the generator's seed (an integer in [0, 2^64)); the same seed gives the same tree\n"
    "and path bit for bit when the iteration budget ends the run. shortcut: shorten the path afterwards by\n"
    "straight segments the exact check accepts (result.shortcut keeps the planner's own path).\n"
    "Which planner reads which option: planner_registry()'s 'options'.\n"
    "With robot_radius 0 the planner reads the grid passed in (it keeps it alive): do not change that grid\n"
    "while the planner is in use.\n"
    "Raises ValueError naming the option for a bad value, TypeError for a missing option.";

std::uint64_t parse_seed(py::handle h) {
    PyObject* index = PyNumber_Index(h.ptr());
    if (!index) {
        PyErr_Clear();
        throw py::type_error("Planner: seed must be an integer");
    }
    const unsigned long long v = PyLong_AsUnsignedLongLong(index);
    Py_DECREF(index);
    if (PyErr_Occurred()) {
        PyErr_Clear();
        throw py::value_error("Planner: seed must be an integer in [0, 2^64), got " + std::string(py::str(h)));
    }
    return static_cast<std::uint64_t>(v);
}

// The core's validate() checks the values; only the conversions of names and of None happen here.
PlannerOptions make_options(const std::string& planner, const std::string& nearest, double step, double goal_bias,
                            double goal_radius, py::handle max_iterations, double time_limit,
                            std::optional<bool> keep_running, std::optional<double> gamma, double robot_radius,
                            py::handle seed, bool shortcut) {
    PlannerOptions o;
    try {
        o.planner = planner_type_from_name(planner);
        o.nearest = nearest_neighbors_from_name(nearest);
    } catch (const std::invalid_argument& e) {
        throw py::value_error(std::string("Planner: ") + e.what());
    }
    o.step = step;
    o.goal_bias = goal_bias;
    o.goal_radius = goal_radius;
    // The type and the 64-bit range here (pybind11's own conversion names neither); >= 1 in validate().
    if (max_iterations.is_none()) {
        o.max_iterations.reset();
    } else {
        try {
            o.max_iterations = integer_in(max_iterations, std::numeric_limits<long long>::min(),
                                          std::numeric_limits<long long>::max(), "", "Planner", "max_iterations");
        } catch (const py::value_error&) {
            throw py::value_error("Planner: max_iterations must be >= 1 and at most 2^63 - 1, got " +
                                  std::string(py::str(max_iterations)));
        }
    }
    o.time_limit_s = time_limit;
    o.keep_running = keep_running.value_or(planner_info(o.planner).anytime);
    o.gamma = gamma;
    o.robot_radius = robot_radius;
    o.seed = parse_seed(seed);
    o.shortcut = shortcut;
    validate(o);
    return o;
}

// Invalid starts and goals are statuses in C++; to Python they are bad arguments.
template <class AnyPlanner, class State>
PlannerResult planned_or_refused(const AnyPlanner& planner, const State& start, const State& goal, const char* fn) {
    PlannerResult r;
    {
        py::gil_scoped_release release;
        r = planner.plan(start, goal);
    }
    if (r.status == PlannerStatus::InvalidStart || r.status == PlannerStatus::InvalidGoal) {
        throw py::value_error(std::string(fn) + ": " + r.message);
    }
    return r;
}

PlannerResult checked_plan(const Planner& planner, py::handle start, py::handle goal, const char* fn) {
    return planned_or_refused(planner, point2(start, fn, "start"), point2(goal, fn, "goal"), fn);
}

py::array_t<double> points_array(const Points2& p) {
    py::array_t<double> out({static_cast<py::ssize_t>(p.rows()), static_cast<py::ssize_t>(2)});
    std::copy(p.data(), p.data() + p.size(), out.mutable_data());
    return out;
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& v) {
    py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

// Invalid starts and goals are statuses in C++; to Python they are bad arguments.
PlannerResult checked_pose_plan(const PosePlanner& planner, py::handle start, py::handle goal) {
    const char* fn = "PosePlanner.plan";
    return planned_or_refused(planner, pose3(start, fn, "start"), pose3(goal, fn, "goal"), fn);
}

py::array_t<double> poses_array(const std::vector<CurvePoint>& points) {
    py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(3)});
    double* o = out.mutable_data();
    for (std::size_t i = 0; i < points.size(); ++i) {
        o[3 * i] = points[i].pose.x;
        o[3 * i + 1] = points[i].pose.y;
        o[3 * i + 2] = points[i].pose.yaw;
    }
    return out;
}

// Python's repr of a float: 617.49, nan, inf.
std::string float_repr(double v) { return py::repr(py::float_(v)); }

py::tuple names_tuple(const std::vector<std::string>& names) { return py::cast(names).cast<py::tuple>(); }

template <class Matrix>
py::array_t<typename Matrix::Scalar> matrix_array(const Matrix& m) {
    py::array_t<typename Matrix::Scalar> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
    std::copy(m.data(), m.data() + m.size(), out.mutable_data());
    return out;
}

py::tuple registry_tuple() {
    py::list out;
    for (const PlannerInfo& p : planner_registry()) {
        py::dict d;
        d["name"] = p.name;
        d["aliases"] = names_tuple(p.aliases);
        d["title"] = p.title;
        d["kind"] = planner_kind_name(p.kind);
        d["point"] = p.run != nullptr;
        d["poses"] = p.run_poses != nullptr;
        d["anytime"] = p.anytime;
        d["options"] = names_tuple(p.options);
        d["summary"] = p.summary;
        out.append(d);
    }
    return py::tuple(out);
}

py::dict defaults_dict() {
    const PlannerOptions o;
    py::dict d;
    d["planner"] = planner_type_name(o.planner);
    d["nearest"] = nearest_neighbors_name(o.nearest);
    d["step"] = o.step;
    d["goal_bias"] = o.goal_bias;
    d["goal_radius"] = o.goal_radius;
    d["max_iterations"] = o.max_iterations;
    d["time_limit"] = o.time_limit_s;
    d["keep_running"] = py::none();  // the planner's own choice
    d["gamma"] = o.gamma;
    d["robot_radius"] = o.robot_radius;
    d["seed"] = o.seed;
    d["shortcut"] = o.shortcut;
    return d;
}

// A read-only property of the planner's options, as the planner resolved them.
template <class T>
void def_option(py::class_<Planner>& cls, const char* name, T PlannerOptions::*field, const char* doc) {
    cls.def_property_readonly(name, [field](const Planner& p) { return p.options().*field; }, doc);
}

}  // namespace

void bind_planning(py::module_& m) {
    // The canonical names from the core's tables, for the Python package's option schema.
    m.attr("PLANNERS") = names_tuple(planner_type_names());
    m.attr("NEAREST_NEIGHBORS") = names_tuple(nearest_neighbors_names());

    m.def("planner_registry", &registry_tuple,
          "The planners, in order: one dict each with name, aliases, title, kind ('single-tree', 'two-trees',\n"
          "'exact-search' or 'lattice-search'), point and poses (whether it plans for a point robot, and for a\n"
          "robot with a heading), anytime (improves its path while it runs: keep_running's default), options (the\n"
          "options it reads) and summary (one line). The one table the Python package derives its planner\n"
          "choices, traits and help from.");
    m.def("planner_defaults", &defaults_dict,
          "The default of every planner option (PlannerOptions' initial values), as the keyword arguments of\n"
          "Planner take them; keep_running None: the planner's own choice (its 'anytime').");

    py::class_<TreeArrays>(m, "SearchTree", "A search tree as arrays (fresh copies on every access); row 0 is the root.")
        .def_property_readonly("nodes", [](const TreeArrays& t) { return matrix_array(t.nodes); },
                               "float64 (N, D): the vertices' states (D = 2 for a point: x, y).")
        .def_property_readonly("parents", [](const TreeArrays& t) { return vector_array(t.parents); },
                               "int64 (N,): each vertex's parent index, -1 for the root.")
        .def_property_readonly("costs", [](const TreeArrays& t) { return vector_array(t.costs); },
                               "float64 (N,): the length of the tree path between the root and each vertex.")
        .def_property_readonly("size", [](const TreeArrays& t) { return t.nodes.rows(); }, "N, the number of vertices.")
        .def("__len__", [](const TreeArrays& t) { return t.nodes.rows(); })
        .def("__repr__", [](const TreeArrays& t) { return "SearchTree(size=" + std::to_string(t.nodes.rows()) + ")"; });

    py::class_<ShortcutReport>(m, "ShortcutReport", "The path as the planner found it, before the shortcut replaced it.")
        .def_property_readonly("path_before", [](const ShortcutReport& s) { return points_array(s.path_before); },
                               "float64 (K, 2): the planner's own path.")
        .def_readonly("length_before", &ShortcutReport::length_before, "Its length.")
        .def_readonly("time_s", &ShortcutReport::time_s, "Seconds the shortcut took; included in elapsed_s.");

    py::class_<PosePath>(m, "PosePath",
                         "The path of a robot with a heading as it drives it (fresh copies on every access). The\n"
                         "segments rebuild it exactly from `start`: a kind ('left', 'straight', 'right',\n"
                         "'turn-in-place'), a signed length (< 0: in reverse; the signed angle in radians for a\n"
                         "turn in place) and the turning radius (0 unless an arc), as se2_curve.hpp defines them.")
        .def_property_readonly("start", [](const PosePath& p) { return py::make_tuple(p.curve.start.x, p.curve.start.y, p.curve.start.yaw); },
                               "(x, y, yaw) the path starts at.")
        .def_property_readonly("kinds",
                               [](const PosePath& p) {
                                   py::list out;
                                   for (const CurveSegment& s : p.curve.segments) out.append(segment_kind_name(s.kind));
                                   return py::tuple(out);
                               },
                               "tuple of str (K,): each segment's kind.")
        .def_property_readonly("lengths",
                               [](const PosePath& p) {
                                   std::vector<double> v;
                                   for (const CurveSegment& s : p.curve.segments) v.push_back(s.length);
                                   return vector_array(v);
                               },
                               "float64 (K,): each segment's signed length (radians for a turn in place).")
        .def_property_readonly("radii",
                               [](const PosePath& p) {
                                   std::vector<double> v;
                                   for (const CurveSegment& s : p.curve.segments) v.push_back(s.radius);
                                   return vector_array(v);
                               },
                               "float64 (K,): each segment's turning radius (0 unless an arc).")
        .def_property_readonly("poses", [](const PosePath& p) { return poses_array(p.samples); },
                               "float64 (N, 3): poses along the path, at most `spacing` apart, every segment's end\n"
                               "included; the first is the start and the last exactly the goal.")
        .def_property_readonly("directions",
                               [](const PosePath& p) {
                                   std::vector<std::int8_t> v;
                                   for (const CurvePoint& c : p.samples) v.push_back(static_cast<std::int8_t>(c.direction));
                                   return vector_array(v);
                               },
                               "int8 (N,): the direction driven at each pose: 1 forward, -1 in reverse, 0 turning in place.")
        .def_readonly("spacing", &PosePath::spacing, "The poses' spacing at most (world units; radians in a turn in place).")
        .def_readonly("travelled", &PosePath::travelled, "The distance the reference point drives.")
        .def_readonly("direction_changes", &PosePath::direction_changes, "Changes between forward and reverse.")
        .def("__repr__", [](const PosePath& p) {
            return "PosePath(segments=" + std::to_string(p.curve.segments.size()) + ", travelled=" + float_repr(p.travelled) +
                   ", direction_changes=" + std::to_string(p.direction_changes) + ")";
        });

    py::class_<PlannerResult>(m, "PlannerResult",
                              "What one planning call found: a core every planner fills, and the parts that apply\n"
                              "to its planner only (None elsewhere). Arrays are fresh copies on every access.")
        .def_property_readonly("status", [](const PlannerResult& r) { return status_name(r.status); },
                               "'solved' or 'no_path' (the budget ran out first, or an exact search proved none).")
        .def_property_readonly("solved", [](const PlannerResult& r) { return r.status == PlannerStatus::Solved; },
                               "True when status is 'solved'.")
        .def_property_readonly("stop_reason", [](const PlannerResult& r) { return stop_reason_name(r.stop_reason); },
                               "'first_solution', 'iteration_budget', 'time_limit', or 'search_complete' (an exact search).")
        .def_property_readonly("path", [](const PlannerResult& r) { return points_array(r.path); },
                               "float64 (K, 2): the path from the start point to exactly the goal point;\n"
                               "(0, 2) unless solved.")
        .def_readonly("path_length", &PlannerResult::path_length,
                      "Sum of the path's segment lengths (world units); nan unless solved.")
        .def_readonly("iterations", &PlannerResult::iterations, "Samples drawn (0 for an exact search).")
        .def_readonly("first_solution_iteration", &PlannerResult::first_solution_iteration,
                      "Samples drawn when the first solution appeared; -1 without one.")
        .def_readonly("time_to_first_solution_s", &PlannerResult::time_to_first_solution_s,
                      "Seconds from the call to the first solution; nan without one.")
        .def_readonly("elapsed_s", &PlannerResult::elapsed_s, "Seconds the whole call took, the shortcut included.")
        .def_readonly("setup_s", &PlannerResult::setup_s,
                      "Seconds the planner's construction took (inflation, free cells); not in elapsed_s. The\n"
                      "time to a first solution including the set-up is setup_s + time_to_first_solution_s.")
        .def_readonly("tree", &PlannerResult::tree,
                      "SearchTree grown from the start (the sampling planners); None for an exact search.")
        .def_readonly("goal_tree", &PlannerResult::goal_tree,
                      "SearchTree grown from the goal, costs to the goal (the two-tree planners); None otherwise.")
        .def_property_readonly(
            "convergence",
            [](const PlannerResult& r) -> std::optional<py::array_t<double>> {
                if (!r.convergence) return std::nullopt;
                const std::vector<Improvement>& c = *r.convergence;
                py::array_t<double> out({static_cast<py::ssize_t>(c.size()), static_cast<py::ssize_t>(3)});
                double* o = out.mutable_data();
                for (std::size_t i = 0; i < c.size(); ++i) {
                    o[3 * i] = static_cast<double>(c[i].iteration);
                    o[3 * i + 1] = c[i].time_s;
                    o[3 * i + 2] = c[i].length;
                }
                return out;
            },
            "float64 (M, 3): (iteration, time_s, best length) at every decrease of the best path length, the\n"
            "first solution first (lengths strictly decrease); the sampling planners; None for an exact search.")
        .def_readonly("gamma", &PlannerResult::gamma,
                      "The RRT* radius constant used last (RRT*, Informed RRT*: the informed set's); None otherwise.")
        .def_readonly("shortcut", &PlannerResult::shortcut,
                      "ShortcutReport (the planner's own path) when the shortcut ran; None otherwise.")
        .def_readonly("poses", &PlannerResult::poses,
                      "PosePath (the path as the robot drives it: exact segments and sampled poses) for a robot\n"
                      "with a heading (PosePlanner) when solved; None otherwise.")
        .def_property_readonly(
            "expanded",
            [](const PlannerResult& r) -> std::optional<py::array_t<double>> {
                if (!r.expanded) return std::nullopt;
                return matrix_array(*r.expanded);
            },
            "float64 (N, 3): the poses Hybrid A* expanded, in order; None for the other planners.")
        .def("__repr__", [](const PlannerResult& r) {
            return std::string("PlannerResult(status='") + status_name(r.status) + "', path_length=" +
                   float_repr(r.path_length) + ", iterations=" + std::to_string(r.iterations) + ")";
        });

    py::class_<Planner> planner(m, "Planner",
                                "A planner of the registry (RRT, RRT*, RRT-Connect, Informed RRT*, the exact any-angle\n"
                                "optimum) for a point robot on an OccupancyGrid: straight motions checked by the exact\n"
                                "traversal, OMPL's nearest-neighbour structures.");
    // keep_alive: without a robot radius the planner reads the caller's grid, not a copy. On the heap:
    // its parts point into its own members, so it is never moved.
    planner.def(py::init([](const OccupancyGrid& grid, const std::string& planner, const std::string& nearest,
                            double step, double goal_bias, double goal_radius, py::handle max_iterations,
                            double time_limit, std::optional<bool> keep_running, std::optional<double> gamma,
                            double robot_radius, py::handle seed, bool shortcut) {
                    const PlannerOptions o = make_options(planner, nearest, step, goal_bias, goal_radius, max_iterations,
                                                          time_limit, keep_running, gamma, robot_radius, seed, shortcut);
                    py::gil_scoped_release release;  // inflation and the free cells
                    return std::make_unique<Planner>(grid, o);
                }),
                py::keep_alive<1, 2>(), py::arg("grid"), py::kw_only(), py::arg("planner"), py::arg("nearest"),
                py::arg("step"), py::arg("goal_bias"), py::arg("goal_radius"), py::arg("max_iterations").none(true),
                py::arg("time_limit"), py::arg("keep_running").none(true), py::arg("gamma").none(true),
                py::arg("robot_radius"), py::arg("seed"), py::arg("shortcut"), kOptionsDoc)
        .def("plan", [](const Planner& p, py::handle start, py::handle goal) { return checked_plan(p, start, goal, "Planner.plan"); },
             py::arg("start"), py::arg("goal"),
             "Plan from start to goal, each (x, y) in world units. Raises ValueError for a start or goal that\n"
             "is non-finite, outside the map or on an occupied (or inflated) cell.")
        .def_property_readonly("planning_grid", [](const Planner& p) { return p.planning_grid(); },
                               "A copy of the grid planned on: the input, with inflated obstacles.")
        .def_property_readonly("setup_s", &Planner::setup_s,
                               "Seconds the construction took: the inflation (robot_radius > 0), the free cells.")
        .def_property_readonly("free_area", &Planner::free_area, "Area of the free cells (world units^2).")
        .def_property_readonly("gamma", &Planner::gamma, "The RRT* radius constant a run starts with.")
        .def("near_radius", &Planner::near_radius, py::arg("n"),
             "The RRT* neighbourhood radius with n vertices: min(gamma sqrt(log n / n), step).")
        .def_property_readonly("planner", [](const Planner& p) { return p.info().name; },
                               "The planner's canonical name (one of PLANNERS).")
        .def_property_readonly("nearest", [](const Planner& p) { return nearest_neighbors_name(p.options().nearest); },
                               "The nearest-neighbour structure's canonical name.")
        .def_property_readonly("max_iterations", [](const Planner& p) { return p.options().max_iterations; },
                               "The iteration budget: samples drawn at most; None: none (the time limit ends a run).");
    // The resolved options, one read-only property each.
    def_option(planner, "step", &PlannerOptions::step, "Maximum edge length.");
    def_option(planner, "goal_bias", &PlannerOptions::goal_bias, "Probability that a sample is the goal point.");
    def_option(planner, "goal_radius", &PlannerOptions::goal_radius, "A vertex this close to the goal connects to it.");
    def_option(planner, "time_limit", &PlannerOptions::time_limit_s, "The wall-clock budget in seconds.");
    def_option(planner, "keep_running", &PlannerOptions::keep_running,
               "Whether sampling goes on after the first solution (None resolved to the planner's choice).");
    def_option(planner, "robot_radius", &PlannerOptions::robot_radius, "The radius the obstacles were inflated by.");
    def_option(planner, "seed", &PlannerOptions::seed, "The generator's seed.");
    def_option(planner, "shortcut", &PlannerOptions::shortcut, "Whether the path is shortcut after planning.");

    py::class_<PosePlanner> pose_planner(
        m, "PosePlanner",
        "A planner of the registry for a robot with a heading: its footprint (Footprint) and motion model\n"
        "(MotionModel) on an OccupancyGrid. RRT, RRT*, Informed RRT* and RRT-Connect on the poses, steering\n"
        "along the model's exact cheapest curves, and Hybrid A*; every motion certified collision-free for\n"
        "the footprint by FootprintChecker (check_tolerance: its bound along arcs, world units, > 0).");
    pose_planner.def(
        py::init([](const OccupancyGrid& grid, const Footprint& footprint, const MotionModel& motion,
                    const std::string& planner, const std::string& nearest, double step, double goal_bias,
                    double goal_radius, py::handle max_iterations, double time_limit, std::optional<bool> keep_running,
                    std::optional<double> gamma, py::handle seed, bool shortcut, double check_tolerance) {
            const PlannerOptions o = make_options(planner, nearest, step, goal_bias, goal_radius, max_iterations,
                                                  time_limit, keep_running, gamma, 0.0, seed, shortcut);
            const Robot robot{footprint, motion, check_tolerance};
            try {
                py::gil_scoped_release release;  // the free cells and the checker's tables
                return std::make_unique<PosePlanner>(grid, robot, o);
            } catch (const std::invalid_argument& e) {
                throw py::value_error(e.what());
            }
        }),
        py::keep_alive<1, 2>(), py::arg("grid"), py::arg("footprint"), py::arg("motion"), py::kw_only(),
        py::arg("planner"), py::arg("nearest"), py::arg("step"), py::arg("goal_bias"), py::arg("goal_radius"),
        py::arg("max_iterations").none(true), py::arg("time_limit"), py::arg("keep_running").none(true),
        py::arg("gamma").none(true), py::arg("seed"), py::arg("shortcut"), py::arg("check_tolerance"),
        "The options are the point planner's (Planner) but robot_radius; the distance and the step are the\n"
        "cost of the model's curves (their length without cost factors). shortcut: drop the path's\n"
        "waypoints where the cheapest curve between two non-adjacent ones is cheaper and certified free.")
        .def("plan", &checked_pose_plan, py::arg("start"), py::arg("goal"),
             "Plan from start to goal, each (x, y, yaw): yaw in radians, counter-clockwise in the grid's\n"
             "coordinates. Raises ValueError for a pose that is non-finite, outside the map, or where the\n"
             "footprint overlaps an occupied cell.")
        .def_property_readonly("planner", [](const PosePlanner& p) { return p.info().name; }, "The planner's canonical name.")
        .def_property_readonly("setup_s", &PosePlanner::setup_s, "Seconds the construction took.")
        .def_property_readonly("keep_running", [](const PosePlanner& p) { return p.options().keep_running; },
                               "Whether sampling goes on after the first solution (None resolved to the planner's choice).")
        .def_property_readonly("seed", [](const PosePlanner& p) { return p.options().seed; }, "The generator's seed.")
        .def_property_readonly("check_tolerance", [](const PosePlanner& p) { return p.robot().check_tolerance; },
                               "The footprint check's bound along arcs (world units).");

    py::class_<AnyAngleOptimum>(m, "AnyAngleOptimum",
                                "The shortest path of straight segments that segment_is_free accepts, from\n"
                                "any_angle_optimum: what RRT* converges to on the grid.")
        .def_readonly("length", &AnyAngleOptimum::length, "The path's length (world units); inf when unreachable.")
        .def_property_readonly("path", [](const AnyAngleOptimum& a) { return points_array(a.path); },
                               "float64 (K, 2): the start, the corners bent at, the goal; (0, 2) when unreachable.")
        .def_readonly("corners", &AnyAngleOptimum::corners,
                      "The convex corners of the blocked cells: the graph's vertices besides start and goal.")
        .def_readonly("segment_checks", &AnyAngleOptimum::segment_checks, "The exact segment checks A* needed.")
        .def("__repr__", [](const AnyAngleOptimum& a) {
            return "AnyAngleOptimum(length=" + float_repr(a.length) + ", path_points=" + std::to_string(a.path.rows()) +
                   ", corners=" + std::to_string(a.corners) + ")";
        });

    m.def("any_angle_optimum",
          [](const OccupancyGrid& grid, py::handle start, py::handle goal) {
              const Vector2 s = point2(start, "any_angle_optimum", "start");
              const Vector2 g = point2(goal, "any_angle_optimum", "goal");
              py::gil_scoped_release release;
              return any_angle_optimum(grid, s, g);
          },
          py::arg("grid"), py::arg("start"), py::arg("goal"),
          "The shortest path from start to goal ((x, y), world units) made of straight segments that\n"
          "segment_is_free accepts in the direction travelled: A* on the visibility graph of the blocked\n"
          "cells' convex corners (cells outside the grid count as blocked), each nudged 1e-6 cells into\n"
          "the free cell that sees it. The optimum that RRT* converges to. Raises ValueError for a start\n"
          "or goal that is non-finite, outside the grid or on an occupied cell.");

    m.def("segment_is_free",
          [](const OccupancyGrid& grid, py::handle start, py::handle end) {
              return segment_is_free(grid, point2(start, "segment_is_free", "start"), point2(end, "segment_is_free", "end"));
          },
          py::arg("grid"), py::arg("start"), py::arg("end"),
          "True when the straight segment crosses no occupied cell (the exact traversal from start, exact\n"
          "corner crossings stepping in y first) and both ends lie inside the grid.");

    m.def("inflate_obstacles",
          [](const OccupancyGrid& grid, double radius) {
              py::gil_scoped_release release;
              return inflate_obstacles(grid, radius);
          },
          py::arg("grid"), py::arg("radius"),
          "A copy whose occupied cells are the occupied cells of grid plus every cell with a point closer\n"
          "than radius (world units) to a point of an occupied cell. Raises ValueError for radius < 0.");

    m.def("distance_transform",
          [](const OccupancyGrid& grid) {
              DistanceMatrix d;
              {
                  py::gil_scoped_release release;
                  d = distance_transform(grid);
              }
              return matrix_array(d);
          },
          py::arg("grid"),
          "float64 (height, width): Euclidean distance (world units) from each cell's centre to the centre\n"
          "of the nearest occupied cell; 0 on occupied cells, inf when none is occupied. Exact.");

    m.def("default_rrt_star_gamma", static_cast<double (*)(double)>(&default_rrt_star_gamma), py::arg("free_area"),
          "1.1 * sqrt(6 free_area / pi): Karaman & Frazzoli's RRT* radius bound for the plane, with margin.");
}

}  // namespace gridnav::bindings
