// Bindings of the planners (RRT, RRT*, RRT-Connect, Informed RRT*, the any-angle optimum as a planner), the
// optimum itself, the edge check and the distance transform. The planner's options have no defaults here and no checks of their own: the Python
// package owns the defaults, the core's validate() the checks.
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
#include "gridnav/rrt_planner.hpp"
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
    "at the goal point. max_iterations (>= 1), time_limit (seconds, > 0, inf allowed): the budgets; the\n"
    "first one reached ends the run. keep_running: keep sampling after the first solution to shorten it;\n"
    "None: True for 'rrt-star' and 'informed-rrt-star', False for the others. gamma: RRT* radius constant\n"
    "(> 0); None: 1.1 x Karaman & Frazzoli's bound sqrt(6 mu / pi) from the free area mu (Informed RRT*:\n"
    "from the informed set's area once it prunes). robot_radius: obstacles are inflated by it first (world\n"
    "units, >= 0). seed: the generator's seed (an integer in [0, 2^64)); the same seed gives the same tree\n"
    "and path bit for bit when the iteration budget ends the run. shortcut: shorten the path afterwards by\n"
    "straight segments the exact check accepts (path_before_shortcut keeps the planner's own).\n"
    "'rrt-connect' uses no goal_bias, goal_radius or gamma (its goal tree is rooted at the goal point);\n"
    "'any-angle' is the exact optimum: it uses robot_radius, shortcut and (for the shortcut) seed, and no\n"
    "budget.\n"
    "With robot_radius 0 the planner reads the grid passed in (it keeps it alive): do not change that grid\n"
    "while the planner is in use.\n"
    "Raises ValueError naming the option for a bad value, TypeError for a missing option.";

std::uint64_t parse_seed(py::handle h) {
    PyObject* index = PyNumber_Index(h.ptr());
    if (!index) {
        PyErr_Clear();
        throw py::type_error("RrtPlanner: seed must be an integer");
    }
    const unsigned long long v = PyLong_AsUnsignedLongLong(index);
    Py_DECREF(index);
    if (PyErr_Occurred()) {
        PyErr_Clear();
        throw py::value_error("RrtPlanner: seed must be an integer in [0, 2^64), got " + std::string(py::str(h)));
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
        throw py::value_error(std::string("RrtPlanner: ") + e.what());
    }
    o.step = step;
    o.goal_bias = goal_bias;
    o.goal_radius = goal_radius;
    // The type and the 64-bit range here (pybind11's own conversion names neither); >= 1 in validate().
    try {
        o.max_iterations = integer_in(max_iterations, std::numeric_limits<long long>::min(),
                                      std::numeric_limits<long long>::max(), "", "RrtPlanner", "max_iterations");
    } catch (const py::value_error&) {
        throw py::value_error("RrtPlanner: max_iterations must be >= 1 and at most 2^63 - 1, got " +
                              std::string(py::str(max_iterations)));
    }
    o.time_limit_s = time_limit;
    o.keep_running = keep_running.value_or(default_keep_running(o.planner));
    o.gamma = gamma;
    o.robot_radius = robot_radius;
    o.seed = parse_seed(seed);
    o.shortcut = shortcut;
    validate(o);
    return o;
}

// Invalid starts and goals are statuses in C++; to Python they are bad arguments.
PlannerResult checked_plan(const RrtPlanner& planner, py::handle start, py::handle goal, const char* fn) {
    const Vector2 s = point2(start, fn, "start");
    const Vector2 g = point2(goal, fn, "goal");
    PlannerResult r;
    {
        py::gil_scoped_release release;
        r = planner.plan(s, g);
    }
    if (r.status == PlannerStatus::InvalidStart || r.status == PlannerStatus::InvalidGoal) {
        throw py::value_error(std::string(fn) + ": " + r.message);
    }
    return r;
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

// Python's repr of a float: 617.49, nan, inf.
std::string float_repr(double v) { return py::repr(py::float_(v)); }

py::tuple names_tuple(const std::vector<std::string>& names) { return py::cast(names).cast<py::tuple>(); }

template <class Matrix>
py::array_t<typename Matrix::Scalar> matrix_array(const Matrix& m) {
    py::array_t<typename Matrix::Scalar> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
    std::copy(m.data(), m.data() + m.size(), out.mutable_data());
    return out;
}

// The three read-only arrays of one of the result's trees: vertices, parents, costs; names and docs in
// that order.
void def_tree(py::class_<PlannerResult>& cls, const std::array<const char*, 3>& names, Points2 PlannerResult::*nodes,
              std::vector<long long> PlannerResult::*parents, std::vector<double> PlannerResult::*costs,
              const std::array<const char*, 3>& docs) {
    cls.def_property_readonly(names[0], [nodes](const PlannerResult& r) { return points_array(r.*nodes); }, docs[0]);
    cls.def_property_readonly(names[1], [parents](const PlannerResult& r) { return vector_array(r.*parents); }, docs[1]);
    cls.def_property_readonly(names[2], [costs](const PlannerResult& r) { return vector_array(r.*costs); }, docs[2]);
}

// A read-only property of the planner's options, as the planner resolved them.
template <class T>
void def_option(py::class_<RrtPlanner>& cls, const char* name, T PlannerOptions::*field, const char* doc) {
    cls.def_property_readonly(name, [field](const RrtPlanner& p) { return p.options().*field; }, doc);
}

}  // namespace

void bind_planning(py::module_& m) {
    // The canonical names from the core's tables, for the Python package's option schema.
    m.attr("PLANNERS") = names_tuple(planner_type_names());
    m.attr("NEAREST_NEIGHBORS") = names_tuple(nearest_neighbors_names());

    py::class_<PlannerResult> result(m, "PlannerResult",
                                     "What one planning call found. Arrays are fresh copies on every access.");
    def_tree(result, {"nodes", "parents", "costs"}, &PlannerResult::nodes, &PlannerResult::parents,
             &PlannerResult::costs,
             {"float64 (N, 2): the vertices of the tree grown from the start (RRT-Connect's start tree); row 0\n"
              "is the start; (0, 2) for 'any-angle'.",
              "int64 (N,): each vertex's parent index in nodes, -1 for the root.",
              "float64 (N,): length of the tree path from the start to each vertex."});
    def_tree(result, {"goal_nodes", "goal_parents", "goal_costs"}, &PlannerResult::goal_nodes,
             &PlannerResult::goal_parents, &PlannerResult::goal_costs,
             {"float64 (M, 2): the vertices of RRT-Connect's tree grown from the goal; row 0 is the goal;\n"
              "(0, 2) for the other planners.",
              "int64 (M,): each vertex's parent index in goal_nodes, -1 for the root.",
              "float64 (M,): length of the tree path from each vertex to the goal."});
    result.def_property_readonly("status", [](const PlannerResult& r) { return status_name(r.status); },
                               "'solved' or 'no_path' (the budget ran out first).")
        .def_property_readonly("solved", [](const PlannerResult& r) { return r.status == PlannerStatus::Solved; },
                               "True when status is 'solved'.")
        .def_property_readonly("stop_reason", [](const PlannerResult& r) { return stop_reason_name(r.stop_reason); },
                               "'first_solution', 'iteration_budget', 'time_limit', or 'search_complete' (any-angle).")
        .def_property_readonly("path", [](const PlannerResult& r) { return points_array(r.path); },
                               "float64 (K, 2): the path from the start point to exactly the goal point;\n"
                               "(0, 2) unless solved.")
        .def_property_readonly("path_length", [](const PlannerResult& r) { return r.path_length; },
                               "Sum of the path's segment lengths (world units); nan unless solved.")
        .def_property_readonly("tree_size", [](const PlannerResult& r) { return r.nodes.rows(); },
                               "N: the number of the start tree's vertices (rows of nodes).")
        .def_property_readonly("path_before_shortcut",
                               [](const PlannerResult& r) { return points_array(r.path_before_shortcut); },
                               "float64 (K, 2): the path as the planner found it; equal to path when shortcut\n"
                               "is off.")
        .def_readonly("length_before_shortcut", &PlannerResult::length_before_shortcut,
                      "The length of path_before_shortcut; nan unless solved.")
        .def_readonly("shortcut_time_s", &PlannerResult::shortcut_time_s,
                      "Seconds the shortcut took (0 when off); included in elapsed_s.")
        .def_readonly("setup_s", &PlannerResult::setup_s,
                      "Seconds the planner's construction took (inflation, free cells); not in elapsed_s. The\n"
                      "time to a first solution including the set-up is setup_s + time_to_first_solution_s.")
        .def_readonly("iterations", &PlannerResult::iterations, "Samples drawn.")
        .def_readonly("first_solution_iteration", &PlannerResult::first_solution_iteration,
                      "Samples drawn when the first solution appeared; -1 without one.")
        .def_readonly("time_to_first_solution_s", &PlannerResult::time_to_first_solution_s,
                      "Seconds from the call to the first solution; nan without one.")
        .def_readonly("elapsed_s", &PlannerResult::elapsed_s, "Seconds the whole call took.")
        .def_property_readonly(
            "improvements",
            [](const PlannerResult& r) {
                const py::ssize_t n = static_cast<py::ssize_t>(r.improvements.size());
                py::array_t<double> out({n, static_cast<py::ssize_t>(3)});
                double* o = out.mutable_data();
                for (py::ssize_t i = 0; i < n; ++i) {
                    o[3 * i] = static_cast<double>(r.improvements[i].iteration);
                    o[3 * i + 1] = r.improvements[i].time_s;
                    o[3 * i + 2] = r.improvements[i].length;
                }
                return out;
            },
            "float64 (M, 3): (iteration, time_s, best length) at every decrease of the best path length,\n"
            "the first solution first; the lengths strictly decrease.")
        .def_readonly("gamma", &PlannerResult::gamma,
                      "The RRT* radius constant used last (RRT*, Informed RRT*); nan for the others.")
        .def("__repr__", [](const PlannerResult& r) {
            return std::string("PlannerResult(status='") + status_name(r.status) + "', path_length=" +
                   float_repr(r.path_length) + ", tree_size=" + std::to_string(r.nodes.rows()) +
                   ", iterations=" + std::to_string(r.iterations) + ")";
        });

    py::class_<RrtPlanner> rrt(m, "RrtPlanner",
                               "The sampling planners (RRT, RRT*, RRT-Connect, Informed RRT*) and the exact\n"
                               "any-angle optimum for a point robot on an OccupancyGrid, with straight edges checked\n"
                               "by the exact traversal and OMPL's nearest-neighbour structures.");
    // keep_alive: without a robot radius the planner reads the caller's grid, not a copy.
    rrt.def(py::init([](const OccupancyGrid& grid, const std::string& planner, const std::string& nearest,
                         double step, double goal_bias, double goal_radius, py::handle max_iterations,
                         double time_limit, std::optional<bool> keep_running, std::optional<double> gamma,
                         double robot_radius, py::handle seed, bool shortcut) {
                 const PlannerOptions o = make_options(planner, nearest, step, goal_bias, goal_radius, max_iterations,
                                                       time_limit, keep_running, gamma, robot_radius, seed, shortcut);
                 py::gil_scoped_release release;  // inflation and the free cells
                 return RrtPlanner(grid, o);
             }),
             py::keep_alive<1, 2>(), py::arg("grid"), py::kw_only(), py::arg("planner"), py::arg("nearest"),
             py::arg("step"), py::arg("goal_bias"), py::arg("goal_radius"), py::arg("max_iterations"),
             py::arg("time_limit"), py::arg("keep_running").none(true), py::arg("gamma").none(true),
             py::arg("robot_radius"), py::arg("seed"), py::arg("shortcut"), kOptionsDoc)
        .def("plan", [](const RrtPlanner& p, py::handle start, py::handle goal) { return checked_plan(p, start, goal, "RrtPlanner.plan"); },
             py::arg("start"), py::arg("goal"),
             "Plan from start to goal, each (x, y) in world units. Raises ValueError for a start or goal that\n"
             "is non-finite, outside the map or on an occupied (or inflated) cell.")
        .def_property_readonly("planning_grid", [](const RrtPlanner& p) { return p.planning_grid(); },
                               "A copy of the grid planned on: the input, with inflated obstacles.")
        .def_property_readonly("setup_s", &RrtPlanner::setup_s,
                               "Seconds the construction took: the inflation (robot_radius > 0), the free cells.")
        .def_property_readonly("free_area", &RrtPlanner::free_area, "Area of the free cells (world units^2).")
        .def_property_readonly("gamma", &RrtPlanner::gamma, "The RRT* radius constant.")
        .def("near_radius", &RrtPlanner::near_radius, py::arg("n"),
             "The RRT* neighbourhood radius with n vertices: min(gamma sqrt(log n / n), step).")
        .def_property_readonly("planner", [](const RrtPlanner& p) { return planner_type_name(p.options().planner); },
                               "The planner's canonical name (one of PLANNERS).")
        .def_property_readonly("nearest", [](const RrtPlanner& p) { return nearest_neighbors_name(p.options().nearest); },
                               "The nearest-neighbour structure's canonical name.");
    // The resolved options, one read-only property each.
    def_option(rrt, "step", &PlannerOptions::step, "Maximum edge length.");
    def_option(rrt, "goal_bias", &PlannerOptions::goal_bias, "Probability that a sample is the goal point.");
    def_option(rrt, "goal_radius", &PlannerOptions::goal_radius, "A vertex this close to the goal connects to it.");
    def_option(rrt, "max_iterations", &PlannerOptions::max_iterations, "The iteration budget: samples drawn at most.");
    def_option(rrt, "time_limit", &PlannerOptions::time_limit_s, "The wall-clock budget in seconds.");
    def_option(rrt, "keep_running", &PlannerOptions::keep_running,
               "Whether sampling goes on after the first solution (None resolved to the planner's choice).");
    def_option(rrt, "robot_radius", &PlannerOptions::robot_radius, "The radius the obstacles were inflated by.");
    def_option(rrt, "seed", &PlannerOptions::seed, "The generator's seed.");
    def_option(rrt, "shortcut", &PlannerOptions::shortcut, "Whether the path is shortcut after planning.");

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

    m.def("default_rrt_star_gamma", &default_rrt_star_gamma, py::arg("free_area"),
          "1.1 * sqrt(6 free_area / pi): Karaman & Frazzoli's RRT* radius bound for the plane, with margin.");
}

}  // namespace gridnav::bindings
