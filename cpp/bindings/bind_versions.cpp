// The versions of the libraries the core was compiled against, for `gridnav --version` and bug reports:
// Eigen's and OMPL's from their headers as this file saw them, OctoMap's from the CMake package found at
// build time (OctoMap has no version header; the core does not link it, the C++ tests cross-validate
// against it). A library the build did not find is left out.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <ompl/config.h>

#include <map>
#include <string>

#include "bindings.hpp"

namespace gridnav::bindings {

namespace {

std::string dotted(int major, int minor, int patch) {
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace

void bind_versions(pybind11::module_& m) {
    m.def(
        "library_versions",
        [] {
            std::map<std::string, std::string> versions;
            versions["Eigen"] = dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
            // Debian's OMPL 1.5.2 defines OMPL_VERSION as "": its three numbers are always set.
            versions["OMPL"] = dotted(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION);
#ifdef GRIDNAV_OCTOMAP_VERSION
            versions["OctoMap"] = GRIDNAV_OCTOMAP_VERSION;
#endif
            versions["pybind11"] = dotted(PYBIND11_VERSION_MAJOR, PYBIND11_VERSION_MINOR, PYBIND11_VERSION_PATCH);
            return versions;
        },
        "The libraries this module was compiled against, name -> version ('3.4.0'): Eigen and OMPL from\n"
        "their headers, OctoMap (the C++ tests' reference, not linked) from the CMake package found at\n"
        "build time when one was, and pybind11.");
}

}  // namespace gridnav::bindings
