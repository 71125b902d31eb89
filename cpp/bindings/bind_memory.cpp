// Bindings of the memory limit (memory_budget.hpp). A request beyond it is a MemoryLimitError, an
// std::invalid_argument, which pybind11 raises as ValueError.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <limits>
#include <string>

#include "array_checks.hpp"
#include "bindings.hpp"
#include "gridnav/memory_budget.hpp"

namespace gridnav::bindings {

namespace {

// An int of bytes, or a text such as "8GB"; None for the default.
std::uint64_t limit_argument(py::handle limit) {
    if (limit.is_none()) return 0;
    if (py::isinstance<py::str>(limit)) return parse_bytes(limit.cast<std::string>(), "set_memory_limit: limit");
    return static_cast<std::uint64_t>(
        integer_in(limit, 1, std::numeric_limits<long long>::max(), "bytes", "set_memory_limit", "limit"));
}

}  // namespace

void bind_memory(py::module_& m) {
    m.def("memory_limit", &memory_limit,
          "The most bytes one grid, scratch buffer, output array or planner tree may take; a request\n"
          "beyond it raises ValueError before anything is allocated. It starts as GRIDNAV_MEMORY_LIMIT\n"
          "(e.g. '8GB') when that is set, otherwise half of the machine's physical memory.");
    m.def("set_memory_limit", [](py::handle limit) { set_memory_limit(limit_argument(limit)); }, py::arg("limit"),
          "Set the memory limit for this process: a number of bytes (int), a text with a decimal unit\n"
          "('512MB', '8GB', '1.5e9'), or None for the default (GRIDNAV_MEMORY_LIMIT, else half of the\n"
          "physical memory). Raises TypeError or ValueError for anything else.");
    m.def("physical_memory", &physical_memory_bytes, "Bytes of physical memory of the machine; 0 when unknown.");
    m.def("require_memory",
          [](double bytes, const std::string& what, const std::string& caller) {
              require_memory(finite_number(bytes, "require_memory", "bytes"), what, caller.c_str());
          },
          py::arg("bytes"), py::arg("what"), py::arg("caller"),
          "Raise ValueError '<caller>: <what> needs N of memory; the limit is M (...)' when bytes exceeds\n"
          "memory_limit(): the check the core makes, for the Python package's own large arrays.");
}

}  // namespace gridnav::bindings
