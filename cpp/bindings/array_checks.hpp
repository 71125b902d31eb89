#pragma once
// Conversion and validation of numpy arguments, shared by every binding. A wrong dtype raises
// TypeError, a wrong shape or value ValueError, each naming the function and the argument.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gridnav/se2_curve.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/types.hpp"

namespace gridnav::bindings {

namespace py = pybind11;

template <class T>
using CArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

inline std::string where(const char* fn, const char* arg) { return std::string(fn) + ": " + arg; }

// Any array-like as a numpy array whose dtype kind is one of `kinds`, converted to a C-contiguous
// array of T; `what` describes the kinds for the TypeError.
template <class T>
CArray<T> array_of_kind(py::handle obj, const char* kinds, const char* what, const char* fn, const char* arg) {
    py::array a;
    try {
        a = py::array::ensure(obj);
    } catch (const py::error_already_set&) {
        a = py::array();
    }
    if (!a) throw py::type_error(where(fn, arg) + " must be " + what);
    if (std::string(kinds).find(a.dtype().kind()) == std::string::npos) {
        throw py::type_error(where(fn, arg) + " must be " + what + ", got dtype " + std::string(py::str(a.dtype())));
    }
    return CArray<T>::ensure(a);
}

// Any numeric (bool, integer or float) array-like, converted to a C-contiguous array of T. Strings,
// objects and complex numbers are refused rather than cast.
template <class T>
CArray<T> numeric_array(py::handle obj, const char* fn, const char* arg) {
    return array_of_kind<T>(obj, "biuf", "a numeric array", fn, arg);
}

// Integers only (indices, offsets): a float array is refused rather than truncated.
template <class T>
CArray<T> integer_array(py::handle obj, const char* fn, const char* arg) {
    return array_of_kind<T>(obj, "iu", "an integer array", fn, arg);
}

// Checks the shape; -1 in `shape` accepts any length on that axis.
template <class T>
void check_shape(const CArray<T>& a, std::vector<py::ssize_t> shape, const char* fn, const char* arg) {
    bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
    for (std::size_t i = 0; ok && i < shape.size(); ++i) ok = shape[i] < 0 || a.shape(i) == shape[i];
    if (!ok) {
        std::string want = "(", got = "(";
        for (std::size_t i = 0; i < shape.size(); ++i) want += (i ? ", " : "") + (shape[i] < 0 ? std::string("N") : std::to_string(shape[i]));
        for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
        throw py::value_error(where(fn, arg) + " must have shape " + want + ")" + ", got " + got + ")");
    }
}

// "[i, j]": the index of the flat element `flat` of a C-contiguous array.
template <class T>
std::string element_index(const CArray<T>& a, py::ssize_t flat) {
    std::string out;
    for (py::ssize_t axis = a.ndim() - 1; axis >= 0; --axis) {
        out = std::to_string(flat % a.shape(axis)) + (out.empty() ? "" : ", ") + out;
        flat /= a.shape(axis);
    }
    return "[" + out + "]";
}

// Names the first non-finite element and its value:
// "insert_scans: origins must be finite, got origins[3, 1] = nan".
inline void check_finite(const CArray<double>& a, const char* fn, const char* arg) {
    const double* p = a.data();
    for (py::ssize_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(p[i])) {
            throw py::value_error(where(fn, arg) + " must be finite, got " + arg + element_index(a, i) + " = " +
                                  format_number(p[i]));
        }
    }
}

// A point given as any length-2 sequence of finite numbers.
inline Vector2 point2(py::handle obj, const char* fn, const char* arg) {
    CArray<double> a = numeric_array<double>(obj, fn, arg);
    check_shape(a, {2}, fn, arg);
    const Vector2 p(a.data()[0], a.data()[1]);
    if (!p.allFinite()) throw py::value_error(where(fn, arg) + " must be finite, got " + format_point(p.x(), p.y()));
    return p;
}

// A pose (x, y, yaw): three finite numbers.
inline Pose2 pose3(py::handle obj, const char* fn, const char* arg) {
    CArray<double> a = numeric_array<double>(obj, fn, arg);
    check_shape(a, {3}, fn, arg);
    check_finite(a, fn, arg);
    return {a.data()[0], a.data()[1], a.data()[2]};
}

// A Python integer (anything with __index__: int, numpy integers; not bool or float) in [lo, hi],
// checked here rather than by pybind11's overload resolution, whose "incompatible arguments" names
// neither the argument nor the value: "GridGeometry: width must be between 1 and 2147483647 cells,
// got 2147483648".
inline long long integer_in(py::handle obj, long long lo, long long hi, const char* unit, const char* fn,
                            const char* arg) {
    if (PyBool_Check(obj.ptr()) || !PyIndex_Check(obj.ptr())) {
        throw py::type_error(where(fn, arg) + " must be an integer, got " + std::string(py::repr(obj)) + " (" +
                             std::string(py::str(obj.get_type().attr("__name__"))) + ")");
    }
    const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(obj.ptr()));
    if (!value) throw py::error_already_set();
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow != 0 || v < lo || v > hi) {
        throw py::value_error(where(fn, arg) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                              (*unit ? " " : "") + unit + ", got " + std::string(py::str(value)));
    }
    return v;
}

// A Python real number (int, float, numpy scalars; not bool, str or None) as a double, with a
// TypeError naming the argument otherwise; its value is for the caller to check.
inline double real_number(py::handle obj, const char* fn, const char* arg) {
    if (PyBool_Check(obj.ptr()) || !(PyFloat_Check(obj.ptr()) || PyIndex_Check(obj.ptr()) ||
                                     py::hasattr(obj, "__float__")) || PyComplex_Check(obj.ptr())) {
        throw py::type_error(where(fn, arg) + " must be a number, got " + std::string(py::repr(obj)) + " (" +
                             std::string(py::str(obj.get_type().attr("__name__"))) + ")");
    }
    const double v = PyFloat_AsDouble(obj.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw py::value_error(where(fn, arg) + " must be a number that fits a double, got " + std::string(py::str(obj)));
    }
    return v;
}

// A cell index (ix or iy): any Python integer; one beyond int range lies outside every grid and
// raises IndexError here, as an index outside the grid does in the core.
inline int index_arg(py::handle obj, const char* fn, const char* arg) {
    constexpr long long kMin = std::numeric_limits<int>::min(), kMax = std::numeric_limits<int>::max();
    try {
        return static_cast<int>(integer_in(obj, kMin, kMax, "", fn, arg));
    } catch (const py::value_error&) {
        throw py::index_error(where(fn, arg) + " = " + std::string(py::str(obj)) + " lies outside the grid");
    }
}

// A log-odds value as the grid stores it (float32): a finite double beyond float range would become
// infinite on the way, so it is refused naming the argument; inf and nan pass for the core to judge.
inline float float32_arg(double v, const char* fn, const char* arg) {
    const float f = static_cast<float>(v);
    if (std::isfinite(v) && !std::isfinite(f)) {
        throw py::value_error(where(fn, arg) + " = " + format_number(v) + " lies beyond the float32 range of log-odds (" +
                              format_number(std::numeric_limits<float>::max()) + ")");
    }
    return f;
}

inline double finite_number(double v, const char* fn, const char* arg) {
    if (!std::isfinite(v)) throw py::value_error(where(fn, arg) + " must be finite, got " + format_number(v));
    return v;
}

}  // namespace gridnav::bindings
