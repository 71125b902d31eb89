// The gridnav._core extension module. It converts and validates; the work is in the core library.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
    m.doc() = "gridnav's C++ core: log-odds grids, exact ray casting, scan insertion, planning, motion models and map files.";
    gridnav::bindings::bind_grid(m);
    gridnav::bindings::bind_mapping(m);
    gridnav::bindings::bind_planning(m);
    gridnav::bindings::bind_footprint(m);
    gridnav::bindings::bind_motion_models(m);
    gridnav::bindings::bind_files(m);
    gridnav::bindings::bind_memory(m);
    gridnav::bindings::bind_versions(m);
}
