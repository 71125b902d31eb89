// Bindings of the sensor model, the beam fan, ray casting and scan insertion.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "grid_claim.hpp"
#include "gridnav/beam_fan.hpp"
#include "gridnav/direction.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"
#include "gridnav/traversal.hpp"

namespace gridnav::bindings {

namespace {

constexpr const char* kInsertScanDoc =
    "Insert one scan: beam angles (B,) in degrees and ranges (B,), +inf or > max_range a miss.\n"
    "Raises ValueError for a bad origin, negative or NaN ranges, non-finite angles, wrong shapes\n"
    "or max_range <= 0; nothing is written then.";

constexpr const char* kInsertScanEndpointsDoc =
    "Insert one scan given as beam endpoints (B, 2): a beam no longer than max_range is a hit\n"
    "and ends in the cell it enters at its endpoint (on a cell boundary, the cell beyond it).\n"
    "Raises ValueError like insert_scan.";

constexpr const char* kInsertScansDoc =
    "Insert S scans in one call: origins (S, 2), angles_deg (S, B), ranges (S, B); the same as S\n"
    "insert_scan calls. Everything is validated before the first update, so a bad scan leaves\n"
    "the grid untouched; the error names the scan.";

constexpr const char* kInsertEndpointScansDoc =
    "Insert S scans given as endpoints in one call: origins (S, 2), endpoints (N, 2) and integer\n"
    "offsets (S + 1,): scan i's beams are endpoints[offsets[i]:offsets[i + 1]]. offsets starts at\n"
    "0, never decreases and ends at N. The same as S insert_scan_endpoints calls, validated\n"
    "before the first update.";

py::array_t<double> to_numpy(const std::vector<double>& v) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

// The Python ScanInserter: the core's, and a lock. Its calls release the GIL and share the
// inserter's scratch, so two threads using one inserter take turns instead of corrupting it. Two
// threads inserting into one grid do not take turns: the second raises RuntimeError (GridClaim).
class BoundInserter {
public:
    BoundInserter(const SensorModel& model, const std::string& mode, const char* fn)
        : inserter_(model, parse_insert_mode(mode, fn)) {}

    // f(inserter) with the GIL released, the grid claimed for an update and the inserter to itself.
    template <class F>
    InsertStats run(LogOddsGrid& grid, F&& f) {
        const GridClaim claim(grid, GridClaim::Kind::Update);
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(mutex_);
        return f(inserter_);
    }
    const ScanInserter& inserter() const { return inserter_; }
    std::size_t scratch_bytes() {
        std::lock_guard<std::mutex> lock(mutex_);
        return inserter_.scratch().memory_bytes();
    }

private:
    ScanInserter inserter_;
    std::mutex mutex_;
};

// The four insertions: conversion and shape checks here, everything else in the core. Each serves
// both the ScanInserter method and the module function of the same name.

InsertStats insert_scan(BoundInserter& self, LogOddsGrid& grid, py::handle origin, py::handle angles_deg,
                        py::handle ranges, double max_range) {
    const char* fn = "insert_scan";
    const Vector2 o = point2(origin, fn, "origin");
    const CArray<double> a = numeric_array<double>(angles_deg, fn, "angles_deg");
    const CArray<double> r = numeric_array<double>(ranges, fn, "ranges");
    check_shape(a, {-1}, fn, "angles_deg");
    check_shape(r, {a.shape(0)}, fn, "ranges");
    check_finite(a, fn, "angles_deg");
    return self.run(grid,
        [&](ScanInserter& ins) { return ins.insert_polar(grid, o, a.data(), r.data(), a.shape(0), max_range); });
}

InsertStats insert_scan_endpoints(BoundInserter& self, LogOddsGrid& grid, py::handle origin, py::handle endpoints,
                                  double max_range) {
    const char* fn = "insert_scan_endpoints";
    const Vector2 o = point2(origin, fn, "origin");
    const CArray<double> e = numeric_array<double>(endpoints, fn, "endpoints");
    check_shape(e, {-1, 2}, fn, "endpoints");
    check_finite(e, fn, "endpoints");
    const Eigen::Map<const Points2> pts(e.data(), e.shape(0), 2);
    return self.run(grid, [&](ScanInserter& ins) { return ins.insert_endpoints(grid, o, pts, max_range); });
}

InsertStats insert_scans(BoundInserter& self, LogOddsGrid& grid, py::handle origins, py::handle angles_deg,
                         py::handle ranges, double max_range) {
    const char* fn = "insert_scans";
    const CArray<double> o = numeric_array<double>(origins, fn, "origins");
    const CArray<double> a = numeric_array<double>(angles_deg, fn, "angles_deg");
    const CArray<double> r = numeric_array<double>(ranges, fn, "ranges");
    check_shape(o, {-1, 2}, fn, "origins");
    check_shape(a, {o.shape(0), -1}, fn, "angles_deg");
    check_shape(r, {o.shape(0), a.shape(1)}, fn, "ranges");
    check_finite(o, fn, "origins");
    check_finite(a, fn, "angles_deg");
    const Eigen::Map<const Points2> os(o.data(), o.shape(0), 2);
    return self.run(grid,
        [&](ScanInserter& ins) { return ins.insert_scans(grid, os, a.data(), r.data(), a.shape(1), max_range); });
}

InsertStats insert_endpoint_scans(BoundInserter& self, LogOddsGrid& grid, py::handle origins, py::handle endpoints,
                                  py::handle offsets, double max_range) {
    const char* fn = "insert_endpoint_scans";
    const CArray<double> o = numeric_array<double>(origins, fn, "origins");
    const CArray<double> e = numeric_array<double>(endpoints, fn, "endpoints");
    const CArray<std::int64_t> off = integer_array<std::int64_t>(offsets, fn, "offsets");
    check_shape(o, {-1, 2}, fn, "origins");
    check_shape(e, {-1, 2}, fn, "endpoints");
    check_shape(off, {-1}, fn, "offsets");  // its length and values: the core
    check_finite(o, fn, "origins");
    check_finite(e, fn, "endpoints");
    const Eigen::Map<const Points2> os(o.data(), o.shape(0), 2), es(e.data(), e.shape(0), 2);
    const Eigen::Map<const Offsets> offs(off.data(), off.shape(0));
    return self.run(grid, [&](ScanInserter& ins) { return ins.insert_endpoint_scans(grid, os, es, offs, max_range); });
}

constexpr const char* kModeDoc =
    "mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or\n"
    "'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.";

// Defines `name` twice over `call`: as a ScanInserter method, and as a module function that takes
// the model and the mode and uses a fresh inserter. `args` name the arguments after the grid.
template <class... Args, class... Names>
void def_insertion(py::class_<BoundInserter>& cls, py::module_& m, const char* name,
                   InsertStats (*call)(BoundInserter&, LogOddsGrid&, Args...), const std::string& doc,
                   const Names&... args) {
    cls.def(name, call, py::arg("grid"), args..., doc.c_str());
    const std::string module_doc = doc + "\n" + kModeDoc;
    m.def(name,
          [call, name](LogOddsGrid& grid, const SensorModel& model, Args... rest, const std::string& mode) {
              BoundInserter inserter(model, mode, name);
              return call(inserter, grid, rest...);
          },
          py::arg("grid"), py::arg("model"), args..., py::arg("mode") = "per_scan", module_doc.c_str());
}

void bind_insertion(py::module_& m) {
    py::tuple names(std::size(kInsertModeNames));
    for (std::size_t i = 0; i < std::size(kInsertModeNames); ++i) names[i] = py::str(kInsertModeNames[i].name);
    m.attr("INSERT_MODES") = names;

    py::class_<BoundInserter> cls(
        m, "ScanInserter",
        "Inserts scans into LogOddsGrids with one sensor model and mode, keeping its working memory\n"
        "between calls (what the module functions of the same names do with a fresh one). Every call\n"
        "validates all of its input before the first update, releases the GIL, and returns InsertStats.\n"
        "One inserter serves one call at a time; calls from several threads take turns. Two calls into\n"
        "the same grid at once are refused instead (RuntimeError, see LogOddsGrid).");
    cls.def(py::init([](const SensorModel& model, const std::string& mode) {
                return std::make_unique<BoundInserter>(model, mode, "ScanInserter");
            }),
            py::arg("model"), py::arg("mode") = "per-scan",
            (std::string("Raises ValueError for an unknown mode.\n") + kModeDoc).c_str())
        .def_property_readonly("mode", [](const BoundInserter& b) { return insert_mode_name(b.inserter().mode()); },
                               "The canonical name of the mode, one of INSERT_MODES.")
        .def_property_readonly("model", [](const BoundInserter& b) { return b.inserter().model(); },
                               "The sensor model (a copy).")
        .def_property_readonly("scratch_bytes", &BoundInserter::scratch_bytes,
                               "Bytes of working memory kept between calls.");

    def_insertion(cls, m, "insert_scan", &insert_scan, kInsertScanDoc,
                  py::arg("origin"), py::arg("angles_deg"), py::arg("ranges"), py::arg("max_range"));
    def_insertion(cls, m, "insert_scan_endpoints", &insert_scan_endpoints, kInsertScanEndpointsDoc,
                  py::arg("origin"), py::arg("endpoints"), py::arg("max_range"));
    def_insertion(cls, m, "insert_scans", &insert_scans, kInsertScansDoc,
                  py::arg("origins"), py::arg("angles_deg"), py::arg("ranges"), py::arg("max_range"));
    def_insertion(cls, m, "insert_endpoint_scans", &insert_endpoint_scans, kInsertEndpointScansDoc,
                  py::arg("origins"), py::arg("endpoints"), py::arg("offsets"), py::arg("max_range"));
}

}  // namespace

void bind_mapping(py::module_& m) {
    py::class_<SensorModel>(m, "SensorModel",
                            "Inverse sensor model in log-odds: l_occ is added to a cell measured occupied,\n"
                            "l_free to a cell measured free.")
        .def(py::init(&SensorModel::constant), py::arg("l_occ") = 0.9, py::arg("l_free") = -0.7,
             "The constant model (the assignment's +0.9 / -0.7). Raises ValueError unless l_occ > 0 > l_free.")
        .def_static("from_probabilities", &SensorModel::from_probabilities, py::arg("p_hit_given_occupied"),
                    py::arg("p_hit_given_free"),
                    "l_occ = log(p(z=1|m=1) / p(z=1|m=0)), l_free = -log(p(z=0|m=0) / p(z=0|m=1)).\n"
                    "Raises ValueError unless both lie in (0, 1) and p_hit_given_occupied > p_hit_given_free.")
        .def_readonly("l_occ", &SensorModel::l_occ, "Log-odds added to a cell measured occupied (> 0).")
        .def_readonly("l_free", &SensorModel::l_free, "Log-odds added to a cell measured free (< 0).")
        .def("__repr__",
             [](const SensorModel& s) {
                 return "SensorModel(l_occ=" + format_number(s.l_occ) + ", l_free=" + format_number(s.l_free) + ")";
             },
             "SensorModel(l_occ=..., l_free=...).");

    py::class_<InsertStats>(m, "InsertStats", "How many cell updates one insertion made.")
        .def_readonly("free_updates", &InsertStats::free_updates, "Cell updates with l_free.")
        .def_readonly("occupied_updates", &InsertStats::occupied_updates, "Cell updates with l_occ.")
        .def("__repr__",
             [](const InsertStats& s) {
                 return "InsertStats(free_updates=" + std::to_string(s.free_updates) +
                        ", occupied_updates=" + std::to_string(s.occupied_updates) + ")";
             },
             "InsertStats(free_updates=..., occupied_updates=...).");

    py::class_<BeamFan>(m, "BeamFan",
                        "A fan of beams centred on a heading. Angles in degrees, measured from +x toward +y.")
        .def(py::init([](py::handle beams, double step_deg, double max_range) {
                 const int n = static_cast<int>(integer_in(beams, 1, std::numeric_limits<int>::max(), "beams", "BeamFan",
                                                           "beam_count"));
                 return BeamFan(n, step_deg, max_range);
             }),
             py::arg("beam_count"), py::arg("step_deg"), py::arg("max_range"),
             "beam_count beams step_deg apart, centred on the heading, each measuring up to max_range.\n"
             "Raises ValueError for beam_count < 1, a non-finite step or max_range <= 0.")
        .def_property_readonly("beam_count", &BeamFan::beam_count, "Number of beams.")
        .def_property_readonly("step_deg", &BeamFan::step_deg, "Degrees between neighbouring beams.")
        .def_property_readonly("max_range", &BeamFan::max_range, "The longest range measured, world units.")
        .def("angles_deg", [](const BeamFan& f, double heading_deg) { return to_numpy(f.angles_deg(heading_deg)); },
             py::arg("heading_deg"), "Beam angles (beam_count,) in degrees.")
        .def("simulate",
             [](const BeamFan& f, const OccupancyGrid& world, double x, double y, double heading_deg) {
                 std::vector<double> r;
                 {
                     py::gil_scoped_release release;
                     r = f.simulate(world, x, y, heading_deg);
                 }
                 return to_numpy(r);
             },
             py::arg("world"), py::arg("x"), py::arg("y"), py::arg("heading_deg"),
             "Ranges (beam_count,): distance at which each beam enters the first occupied cell within\n"
             "max_range, +inf for a miss. Raises ValueError for a non-finite pose or one outside the world.")
        .def("simulate_many",
             [](const BeamFan& f, const OccupancyGrid& world, py::handle poses) {
                 const CArray<double> p = numeric_array<double>(poses, "BeamFan.simulate_many", "poses");
                 check_shape(p, {-1, 3}, "BeamFan.simulate_many", "poses");
                 const Eigen::Map<const Poses3> ps(p.data(), p.shape(0), 3);
                 f.require_output_memory(p.shape(0));
                 py::array_t<double> out({p.shape(0), static_cast<py::ssize_t>(f.beam_count())});
                 double* o = out.mutable_data();
                 {
                     py::gil_scoped_release release;
                     f.simulate_many(world, ps, o);
                 }
                 return out;
             },
             py::arg("world"), py::arg("poses"),
             "poses (S, 3) as x, y, heading_deg -> ranges (S, beam_count), each row what simulate returns.\n"
             "Raises ValueError naming the first bad pose before simulating any.");

    m.def("direction_from_degrees",
          [](double a) {
              const Vector2 d = direction_from_degrees(a);
              return py::make_tuple(d.x(), d.y());
          },
          py::arg("angle_deg"), "(cos a, sin a), exact at multiples of 90 degrees and symmetric at 45.");

    m.def("cast_ray",
          [](const GridGeometry& g, py::handle origin, py::handle direction, double max_range,
             const OccupancyGrid* stop_at) {
              const Vector2 o = point2(origin, "cast_ray", "origin");
              const Vector2 d = point2(direction, "cast_ray", "direction");
              RayCells r;
              {
                  py::gil_scoped_release release;
                  r = cast_ray(g, o, d, max_range, stop_at);
              }
              const py::ssize_t n = static_cast<py::ssize_t>(r.cells.size());
              py::array_t<long long> cells({n, static_cast<py::ssize_t>(2)});
              py::array_t<double> entry(n);
              long long* c = cells.mutable_data();
              double* e = entry.mutable_data();
              for (py::ssize_t i = 0; i < n; ++i) {
                  c[2 * i] = r.cells[i].ix;
                  c[2 * i + 1] = r.cells[i].iy;
                  e[i] = r.entry[i];
              }
              return py::make_tuple(cells, entry, r.hit);
          },
          py::arg("geometry"), py::arg("origin"), py::arg("direction"), py::arg("max_range"),
          py::arg("stop_at") = nullptr,
          "Exact traversal: (cells (N, 2) int64 as (ix, iy), entry distances (N,), hit) for every cell\n"
          "entered at a distance <= max_range; with stop_at (an OccupancyGrid of the same geometry) it\n"
          "ends at the first occupied cell and hit tells whether it did. Exact corner crossings step in\n"
          "y first.");

    bind_insertion(m);
}

}  // namespace gridnav::bindings
