// Bindings of the file readers: MovingAI maps and scenarios. A file that cannot be opened raises
// OSError as Python's own open() would; a malformed one ValueError naming the file and the line.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "gridnav/file_error.hpp"
#include "gridnav/movingai.hpp"

namespace gridnav::bindings {

namespace py = pybind11;

namespace {

// A reader of one file, taking a str or an os.PathLike and releasing the GIL while it reads.
template <class Result>
void def_reader(py::module_& m, const char* name, Result (*read)(const std::string&), const char* doc) {
    m.def(
        name,
        [read](const std::filesystem::path& path) {
            py::gil_scoped_release release;
            return read(path.string());
        },
        py::arg("path"), doc);
}

// OSError(errno, message, filename): errno picks the subclass (FileNotFoundError, PermissionError,
// IsADirectoryError), and str() ends with the file's name.
void raise_os_error(const FileOpenError& e) {
    const py::object os_error = py::reinterpret_borrow<py::object>(PyExc_OSError);
    const py::object error = e.error_code() != 0
                                 ? os_error(e.error_code(), e.description() + ": " + std::strerror(e.error_code()), e.path())
                                 : os_error(e.what());
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
}

// Text from a file as str: a damaged file's bytes that are not UTF-8 become U+FFFD rather than an
// error on access.
py::str utf8_text(const std::string& s) {
    return py::reinterpret_steal<py::str>(PyUnicode_DecodeUTF8(s.data(), static_cast<py::ssize_t>(s.size()), "replace"));
}

py::tuple cell_tuple(const Vector2& p) { return py::make_tuple(static_cast<int>(p.x()), static_cast<int>(p.y())); }

}  // namespace

void bind_files(py::module_& m) {
    py::register_local_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const FileOpenError& e) {
            raise_os_error(e);
        }
    });

    py::class_<MovingAIQuery>(m, "MovingAIQuery", "One query (line) of a MovingAI .scen file.")
        .def_readonly("bucket", &MovingAIQuery::bucket, "The scenario's difficulty bucket.")
        .def_property_readonly("map", [](const MovingAIQuery& q) { return utf8_text(q.map); },
                               "The map's name as the scenario gives it, e.g. 'maps/dao/arena.map' (bytes that are\n"
                               "not UTF-8 read as U+FFFD).")
        .def_readonly("map_width", &MovingAIQuery::map_width, "The map's width in cells.")
        .def_readonly("map_height", &MovingAIQuery::map_height, "The map's height in cells.")
        .def_property_readonly("start", [](const MovingAIQuery& q) { return cell_tuple(q.start); },
                               "(x, y): the start cell, which is also the start point in read_movingai_map's frame.")
        .def_property_readonly("goal", [](const MovingAIQuery& q) { return cell_tuple(q.goal); },
                               "(x, y): the goal cell, as start.")
        .def_readonly("octile_length", &MovingAIQuery::octile_length,
                      "The shortest 8-connected path (diagonal steps sqrt 2, no corner cutting); an any-angle\n"
                      "path may only undercut it.")
        .def("__repr__", [](const MovingAIQuery& q) {
            return "MovingAIQuery(bucket=" + std::to_string(q.bucket) + ", map=" + std::string(py::repr(utf8_text(q.map))) + ", start=" +
                   std::string(py::repr(cell_tuple(q.start))) + ", goal=" + std::string(py::repr(cell_tuple(q.goal))) +
                   ", octile_length=" + std::string(py::repr(py::float_(q.octile_length))) + ")";
        });

    def_reader(m, "read_movingai_map", &read_movingai_map,
               "The OccupancyGrid of a MovingAI .map file: geometry (W, H, resolution 1, origin (-0.5, -0.5)), so\n"
               "that map column x, row y (row 0 at the top) is cell (x, y) with its centre at the point (x, y).\n"
               "'.', 'G' and 'S' are free, every other character occupied. Raises OSError (FileNotFoundError,\n"
               "...) for a file that cannot be opened, ValueError naming the file, the line and what was\n"
               "expected for a malformed one.");
    def_reader(m, "read_movingai_scenario", &read_movingai_scenario,
               "Every query of a MovingAI .scen file, in order: list[MovingAIQuery]. Raises OSError for a file\n"
               "that cannot be opened, ValueError naming the file and the line for a line without the nine\n"
               "fields, a field that is not a number, or a start or goal outside the query's map.");
}

}  // namespace gridnav::bindings
