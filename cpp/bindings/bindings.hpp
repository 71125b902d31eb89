#pragma once
// The pieces of the _core module, one per area; module.cpp calls each once.
#include <pybind11/pybind11.h>

namespace gridnav::bindings {

void bind_grid(pybind11::module_& m);
void bind_mapping(pybind11::module_& m);
void bind_planning(pybind11::module_& m);
void bind_footprint(pybind11::module_& m);
void bind_motion_models(pybind11::module_& m);
void bind_files(pybind11::module_& m);
void bind_memory(pybind11::module_& m);
void bind_versions(pybind11::module_& m);

}  // namespace gridnav::bindings
