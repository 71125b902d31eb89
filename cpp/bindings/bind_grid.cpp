// Bindings of GridGeometry, LogOddsGrid and OccupancyGrid.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "grid_claim.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/occupancy_grid.hpp"

namespace gridnav::bindings {

namespace {

constexpr long long kMaxSide = std::numeric_limits<int>::max();

GridGeometry make_geometry(py::handle width, py::handle height, py::handle resolution, py::handle origin) {
    const int w = static_cast<int>(integer_in(width, 1, kMaxSide, "cells", "GridGeometry", "width"));
    const int h = static_cast<int>(integer_in(height, 1, kMaxSide, "cells", "GridGeometry", "height"));
    const double res = real_number(resolution, "GridGeometry", "resolution");
    const Vector2 o = point2(origin, "GridGeometry", "origin");
    return GridGeometry(w, h, res, o.x(), o.y());
}

// A numpy view of a dense row-major matrix that lives in C++; `owner` keeps it alive.
template <class Matrix>
py::array matrix_view(Matrix& m, py::handle owner) {
    using T = typename Matrix::Scalar;
    return py::array_t<T>({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())},
                          {static_cast<py::ssize_t>(m.cols() * sizeof(T)), static_cast<py::ssize_t>(sizeof(T))},
                          m.data(), owner);
}

// A new array of the grid's shape (height, width), filled by one of the grid's whole-grid
// conversions with the GIL released.
template <class T>
py::array_t<T> filled_by(const LogOddsGrid& g, void (LogOddsGrid::*fill)(T*) const, const char* fn) {
    require_memory(static_cast<double>(g.geometry().cell_count()) * sizeof(T),
                   "an array of a " + g.geometry().describe(), fn);
    py::array_t<T> out({static_cast<py::ssize_t>(g.geometry().height()), static_cast<py::ssize_t>(g.geometry().width())});
    T* o = out.mutable_data();
    {
        const GridClaim claim(g, GridClaim::Kind::Read);
        py::gil_scoped_release release;
        (g.*fill)(o);
    }
    return out;
}

Cell cell_arg(py::handle ix, py::handle iy, const char* fn) { return Cell{index_arg(ix, fn, "ix"), index_arg(iy, fn, "iy")}; }

UnknownPolicy parse_unknown(const std::string& s) {
    if (s == "free") return UnknownPolicy::Free;
    if (s == "occupied") return UnknownPolicy::Occupied;
    throw py::value_error("OccupancyGrid.from_log_odds: unknown must be 'free' or 'occupied', got '" + s + "'");
}

}  // namespace

void bind_grid(py::module_& m) {
    py::class_<GridGeometry>(m, "GridGeometry",
                             "Size, resolution and placement of a grid. Cell (ix, iy) covers\n"
                             "[ox + ix*res, ox + (ix+1)*res) x [oy + iy*res, oy + (iy+1)*res).")
        .def(py::init(&make_geometry), py::arg("width"), py::arg("height"), py::arg("resolution") = 1.0,
             py::arg("origin") = py::make_tuple(0.0, 0.0),
             "width, height in cells; resolution in world units per cell; origin = world (x, y) of the\n"
             "corner of cell (0, 0). Raises TypeError for a size that is not an integer, ValueError for sizes\n"
             "outside [1, 2^31 - 1], resolution <= 0 and non-finite values.")
        .def_property_readonly("width", &GridGeometry::width, "Width in cells.")
        .def_property_readonly("height", &GridGeometry::height, "Height in cells.")
        .def_property_readonly("resolution", &GridGeometry::resolution, "World units per cell.")
        .def_property_readonly("origin", [](const GridGeometry& g) { return py::make_tuple(g.origin_x(), g.origin_y()); },
                               "World (x, y) of the corner of cell (0, 0) with the smallest coordinates.")
        .def_property_readonly("shape", [](const GridGeometry& g) { return py::make_tuple(g.height(), g.width()); },
                               "(height, width): the shape of the grid's arrays, indexed [iy, ix].")
        .def("contains_point", &GridGeometry::contains_point, py::arg("x"), py::arg("y"),
             "True when the point lies in the grid's half-open extent (False for non-finite values).")
        .def("world_to_cell",
             [](const GridGeometry& g, double x, double y) {
                 finite_number(x, "GridGeometry.world_to_cell", "x");
                 finite_number(y, "GridGeometry.world_to_cell", "y");
                 const Cell c = g.world_to_cell(x, y);
                 return py::make_tuple(c.ix, c.iy);
             },
             py::arg("x"), py::arg("y"), "(ix, iy) of the cell containing the point; may lie outside the grid.")
        .def("world_to_cells",
             [](const GridGeometry& g, py::handle points) {
                 CArray<double> p = numeric_array<double>(points, "GridGeometry.world_to_cells", "points");
                 check_shape(p, {-1, 2}, "GridGeometry.world_to_cells", "points");
                 check_finite(p, "GridGeometry.world_to_cells", "points");
                 const py::ssize_t n = p.shape(0);
                 py::array_t<long long> out({n, static_cast<py::ssize_t>(2)});
                 long long* o = out.mutable_data();
                 const double* in = p.data();
                 {
                     py::gil_scoped_release release;  // scoped: `out` is a Python object, returned with the GIL
                     for (py::ssize_t i = 0; i < n; ++i) {
                         const Cell c = g.world_to_cell(in[2 * i], in[2 * i + 1]);
                         o[2 * i] = c.ix;
                         o[2 * i + 1] = c.iy;
                     }
                 }
                 return out;
             },
             py::arg("points"), "points (N, 2) float -> cells (N, 2) int64 as (ix, iy); may lie outside the grid.")
        .def("cell_center",
             [](const GridGeometry& g, int ix, int iy) {
                 const Vector2 c = g.cell_center(Cell{ix, iy});
                 return py::make_tuple(c.x(), c.y());
             },
             py::arg("ix"), py::arg("iy"), "World (x, y) of the centre of cell (ix, iy).")
        .def("cells_in_box",
             [](const GridGeometry& g, double x_min, double y_min, double x_max, double y_max)
                 -> std::optional<std::tuple<int, int, int, int>> {
                 const CellBox c = g.cells_in_box(x_min, y_min, x_max, y_max);
                 if (c.empty()) return std::nullopt;
                 return std::make_tuple(c.ix0, c.iy0, c.ix1, c.iy1);
             },
             py::arg("x_min"), py::arg("y_min"), py::arg("x_max"), py::arg("y_max"),
             "(ix0, iy0, ix1, iy1), inclusive: the cells whose centres lie in the closed box\n"
             "[x_min, x_max] x [y_min, y_max] (world units), clipped to the grid; None when there is none.\n"
             "The cells OccupancyGrid.add_rectangle occupies. Raises ValueError for non-finite bounds or\n"
             "x_min > x_max or y_min > y_max.")
        .def("covered_box",
             [](const GridGeometry& g, double x_min, double y_min, double x_max, double y_max)
                 -> std::optional<std::tuple<double, double, double, double>> {
                 const CellBox c = g.cells_in_box(x_min, y_min, x_max, y_max, "GridGeometry.covered_box");
                 if (c.empty()) return std::nullopt;
                 const WorldBox b = g.covered_box(c);
                 return std::make_tuple(b.x_min, b.y_min, b.x_max, b.y_max);
             },
             py::arg("x_min"), py::arg("y_min"), py::arg("x_max"), py::arg("y_max"),
             "(x0, y0, x1, y1): the world rectangle covered by the cells of cells_in_box (their union,\n"
             "[x0, x1) x [y0, y1)); None when there is none. Raises ValueError like cells_in_box.")
        .def("__eq__", &GridGeometry::operator==, py::arg("other"), "Same size, resolution and origin.")
        .def("__repr__",
             [](const GridGeometry& g) {
                 return "GridGeometry(width=" + std::to_string(g.width()) + ", height=" + std::to_string(g.height()) +
                        ", resolution=" + format_number(g.resolution()) +
                        ", origin=" + format_point(g.origin_x(), g.origin_y()) + ")";
             },
             "GridGeometry(width=..., height=..., resolution=..., origin=(...)).");

    py::class_<LogOddsGrid>(m, "LogOddsGrid",
                            "Dense 2D log-odds occupancy map (float32, row-major, indexed [iy, ix]).\n"
                            "A cell is unknown while it equals the prior exactly.\n"
                            "Threads: any number of calls may read a grid at once, but an update (an insertion,\n"
                            "set_log_odds, set_clamping, reset) overlaps no other call on the same grid: the later\n"
                            "call raises RuntimeError instead of waiting. The log_odds view is not guarded.")
        .def(py::init([](const GridGeometry& g, double prior, double lo, double hi) {
                 return LogOddsGrid(g, float32_arg(prior, "LogOddsGrid", "prior_log_odds"),
                                    float32_arg(lo, "LogOddsGrid", "clamp_min"), float32_arg(hi, "LogOddsGrid", "clamp_max"));
             }),
             py::arg("geometry"), py::arg("prior_log_odds") = 0.0, py::arg("clamp_min") = LogOddsGrid::kDefaultClampMin,
             py::arg("clamp_max") = LogOddsGrid::kDefaultClampMax,
             "Every cell starts at prior_log_odds; updates are clamped to [clamp_min, clamp_max].\n"
             "Raises ValueError unless clamp_min <= prior_log_odds <= clamp_max.")
        .def_property_readonly("geometry", &LogOddsGrid::geometry, "The grid's GridGeometry.")
        .def_property_readonly("prior_log_odds", &LogOddsGrid::prior_log_odds,
                               "The value every cell starts at; a cell is unknown while it holds it.")
        .def_property_readonly("clamp_min", &LogOddsGrid::clamp_min, "Lower clamping bound of every update.")
        .def_property_readonly("clamp_max", &LogOddsGrid::clamp_max, "Upper clamping bound of every update.")
        .def("set_clamping",
             [](LogOddsGrid& g, double lo, double hi) {
                 const float clamp_min = float32_arg(lo, "LogOddsGrid.set_clamping", "clamp_min");
                 const float clamp_max = float32_arg(hi, "LogOddsGrid.set_clamping", "clamp_max");
                 const GridClaim claim(g, GridClaim::Kind::Update);
                 g.set_clamping(clamp_min, clamp_max);
             },
             py::arg("clamp_min"), py::arg("clamp_max"),
             "New clamping bounds for later updates; existing values are kept. Raises ValueError unless\n"
             "clamp_min <= prior_log_odds <= clamp_max.")
        .def_property_readonly("log_odds", [](py::object self) { return matrix_view(self.cast<LogOddsGrid&>().data(), self); },
                               "Writable zero-copy float32 view (height, width) of the log-odds, indexed [iy, ix];\n"
                               "it keeps the grid alive.")
        .def("probabilities", [](const LogOddsGrid& g) { return filled_by(g, &LogOddsGrid::fill_probabilities, "LogOddsGrid.probabilities"); },
             "A new float64 array (height, width) of occupancy probabilities.")
        .def("known_mask", [](const LogOddsGrid& g) { return filled_by(g, &LogOddsGrid::fill_known_mask, "LogOddsGrid.known_mask"); },
             "A new bool array (height, width): True where a cell is known, i.e. differs from the prior.")
        .def("get_log_odds",
             [](const LogOddsGrid& g, py::handle ix, py::handle iy) {
                 const Cell c = cell_arg(ix, iy, "LogOddsGrid.get_log_odds");
                 const GridClaim claim(g, GridClaim::Kind::Read);
                 return g.log_odds(c);
             },
             py::arg("ix"), py::arg("iy"), "Raises IndexError outside the grid.")
        .def("set_log_odds",
             [](LogOddsGrid& g, py::handle ix, py::handle iy, py::handle v) {
                 const char* fn = "LogOddsGrid.set_log_odds";
                 const Cell c = cell_arg(ix, iy, fn);
                 const float value = float32_arg(real_number(v, fn, "value"), fn, "value");
                 const GridClaim claim(g, GridClaim::Kind::Update);
                 g.set_log_odds(c, value);
             },
             py::arg("ix"), py::arg("iy"), py::arg("value"), "Raises IndexError outside the grid.")
        .def("probability",
             [](const LogOddsGrid& g, py::handle ix, py::handle iy) {
                 const Cell c = cell_arg(ix, iy, "LogOddsGrid.probability");
                 const GridClaim claim(g, GridClaim::Kind::Read);
                 return g.probability(c);
             },
             py::arg("ix"), py::arg("iy"), "Raises IndexError outside the grid.")
        .def("reset",
             [](LogOddsGrid& g) {
                 const GridClaim claim(g, GridClaim::Kind::Update);
                 py::gil_scoped_release release;
                 g.reset();
             },
             "Every cell back to the prior.")
        .def_property_readonly("memory_bytes", &LogOddsGrid::memory_bytes, "Bytes of the dense storage.");

    py::class_<OccupancyGrid>(m, "OccupancyGrid",
                              "Binary grid (uint8, 1 = occupied): the ground-truth world and the map a planner uses.")
        .def(py::init<const GridGeometry&>(), py::arg("geometry"), "All cells free.")
        .def_static(
            "from_array",
            [](py::handle occupied, double resolution, py::handle origin) {
                CArray<double> a = numeric_array<double>(occupied, "OccupancyGrid.from_array", "occupied");
                check_shape(a, {-1, -1}, "OccupancyGrid.from_array", "occupied");
                if (a.size() == 0 || a.shape(0) > kMaxSide || a.shape(1) > kMaxSide) {
                    throw py::value_error("OccupancyGrid.from_array: occupied must have between 1 and " +
                                          std::to_string(kMaxSide) + " rows and columns, got shape (" +
                                          std::to_string(a.shape(0)) + ", " + std::to_string(a.shape(1)) + ")");
                }
                const Vector2 o = point2(origin, "OccupancyGrid.from_array", "origin");
                OccupancyGrid g(GridGeometry(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), resolution,
                                             o.x(), o.y()));
                const double* in = a.data();
                std::uint8_t* out = g.data().data();
                bool has_nan = false;
                {
                    py::gil_scoped_release release;
                    for (py::ssize_t i = 0; i < a.size(); ++i) {
                        has_nan |= std::isnan(in[i]);
                        out[i] = in[i] != 0.0;
                    }
                }
                if (has_nan) throw py::value_error("OccupancyGrid.from_array: occupied contains NaN");
                return g;
            },
            py::arg("occupied"), py::arg("resolution") = 1.0, py::arg("origin") = py::make_tuple(0.0, 0.0),
            "From an array (height, width), indexed [iy, ix], non-zero = occupied.")
        .def_static(
            "from_log_odds",
            [](const LogOddsGrid& grid, double occupied_above, const std::string& unknown) {
                const UnknownPolicy policy = parse_unknown(unknown);
                const GridClaim claim(grid, GridClaim::Kind::Read);
                py::gil_scoped_release release;
                return OccupancyGrid::from_log_odds(grid, occupied_above, policy);
            },
            py::arg("grid"), py::arg("occupied_above") = 0.5, py::arg("unknown") = "occupied",
            "Threshold a mapped grid: occupied where p > occupied_above; cells still at the prior\n"
            "follow `unknown` ('free' or 'occupied').")
        .def_property_readonly("geometry", &OccupancyGrid::geometry, "The grid's GridGeometry.")
        .def("add_rectangle", &OccupancyGrid::add_rectangle, py::arg("x_min"), py::arg("y_min"), py::arg("x_max"),
             py::arg("y_max"),
             "Occupy every cell whose centre lies in the closed box (world units), the cells of\n"
             "GridGeometry.cells_in_box; returns their count.")
        .def("occupied",
             [](const OccupancyGrid& g, py::handle ix, py::handle iy) { return g.occupied(cell_arg(ix, iy, "OccupancyGrid.occupied")); },
             py::arg("ix"), py::arg("iy"), "Raises IndexError outside the grid.")
        .def("set_occupied",
             [](OccupancyGrid& g, py::handle ix, py::handle iy, bool v) { g.set_occupied(cell_arg(ix, iy, "OccupancyGrid.set_occupied"), v); },
             py::arg("ix"), py::arg("iy"), py::arg("value"), "Raises IndexError outside the grid.")
        .def("is_free_point", &OccupancyGrid::is_free_point, py::arg("x"), py::arg("y"),
             "True for a point inside the grid on a free cell.")
        .def_property_readonly("cells", [](py::object self) { return matrix_view(self.cast<OccupancyGrid&>().data(), self); },
                               "Writable zero-copy uint8 view (height, width), 1 = occupied, indexed [iy, ix].")
        .def_property_readonly("occupied_count", &OccupancyGrid::occupied_count, "Number of occupied cells.");

    m.def("log_odds_to_probability", &log_odds_to_probability, py::arg("log_odds"), "p = 1 / (1 + exp(-l)).");
    m.def("probability_to_log_odds", &probability_to_log_odds, py::arg("probability"),
          "Raises ValueError unless 0 < probability < 1.");
}

}  // namespace gridnav::bindings
