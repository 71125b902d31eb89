#include "gridnav/grid_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gridnav {

GridGeometry::GridGeometry(int width, int height, double resolution, double origin_x, double origin_y)
    : width_(width), height_(height), resolution_(resolution), origin_x_(origin_x), origin_y_(origin_y), precise_(false) {
    if (width < 1 || height < 1) {
        throw std::invalid_argument("GridGeometry: width and height must be >= 1, got " + std::to_string(width) +
                                    " x " + std::to_string(height));
    }
    if (!std::isfinite(resolution) || resolution <= 0.0) {
        throw std::invalid_argument("GridGeometry: resolution must be finite and > 0, got " +
                                    format_number(resolution));
    }
    if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
        throw std::invalid_argument("GridGeometry: origin must be finite, got " + format_point(origin_x, origin_y));
    }
    const double largest = std::max({std::abs(origin_x), std::abs(origin_y), std::abs(origin_x + width * resolution),
                                     std::abs(origin_y + height * resolution)});
    precise_ = resolution >= largest * kPreciseRelativeResolution;  // false for an infinite extent
}

bool GridGeometry::contains_point(double x, double y) const {
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
    return contains(world_to_cell(x, y));
}

int GridGeometry::cell_index(double floored) {
    if (floored < -1e9) return -1000000000;
    if (floored > 1e9) return 1000000000;
    return static_cast<int>(floored);
}

Cell GridGeometry::world_to_cell(double x, double y) const {
    return Cell{cell_index(std::floor(grid_x(x))), cell_index(std::floor(grid_y(y)))};
}

Vector2 GridGeometry::cell_center(const Cell& c) const {
    return Vector2(origin_x_ + (c.ix + 0.5) * resolution_, origin_y_ + (c.iy + 0.5) * resolution_);
}

CellBox GridGeometry::cells_in_box(double x_min, double y_min, double x_max, double y_max, const char* caller) const {
    if (!std::isfinite(x_min) || !std::isfinite(y_min) || !std::isfinite(x_max) || !std::isfinite(y_max)) {
        throw std::invalid_argument(std::string(caller) + ": bounds must be finite, got x " + format_number(x_min) +
                                    ".." + format_number(x_max) + ", y " + format_number(y_min) + ".." +
                                    format_number(y_max));
    }
    if (x_min > x_max || y_min > y_max) {
        throw std::invalid_argument(std::string(caller) + ": need x_min <= x_max and y_min <= y_max, got x " +
                                    format_number(x_min) + ".." + format_number(x_max) + ", y " +
                                    format_number(y_min) + ".." + format_number(y_max));
    }
    // Cell i has its centre at grid coordinate i + 1/2: the cells with centres in [lo, hi] are
    // ceil(lo - 1/2) .. floor(hi - 1/2). Clipped in double, so that no bound far outside the grid
    // has to fit an int.
    auto first = [](double q, int size) {
        return static_cast<int>(std::min<double>(size, std::max(0.0, std::ceil(q - 0.5))));
    };
    auto last = [](double q, int size) {
        return static_cast<int>(std::max(-1.0, std::min<double>(size - 1, std::floor(q - 0.5))));
    };
    CellBox box{first(grid_x(x_min), width_), first(grid_y(y_min), height_), last(grid_x(x_max), width_),
                last(grid_y(y_max), height_)};
    if (box.empty()) box = CellBox{};
    return box;
}

WorldBox GridGeometry::covered_box(const CellBox& c) const {
    return WorldBox{origin_x_ + c.ix0 * resolution_, origin_y_ + c.iy0 * resolution_,
                    origin_x_ + (c.ix1 + 1) * resolution_, origin_y_ + (c.iy1 + 1) * resolution_};
}

bool GridGeometry::operator==(const GridGeometry& other) const {
    return width_ == other.width_ && height_ == other.height_ && resolution_ == other.resolution_ &&
           origin_x_ == other.origin_x_ && origin_y_ == other.origin_y_;
}

std::string GridGeometry::describe() const {
    return std::to_string(width_) + " x " + std::to_string(height_) + " grid";
}

namespace {

// The fewest significant digits that read back as v (max_digits always do), in fixed notation
// unless the exponent is below -5 or not below max_digits (where %g would switch too, but %g also
// switches for 1200 at two digits); %g for inf and nan.
template <class T, class Parse>
std::string shortest(T v, int max_digits, Parse parse) {
    char buf[48];
    if (!std::isfinite(v)) {
        std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
        return buf;
    }
    int digits = 1;
    for (; digits < max_digits; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, static_cast<double>(v));
        if (parse(buf) == v) break;
    }
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, static_cast<double>(v));
    const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
    if (exponent >= -5 && exponent < max_digits) {
        std::snprintf(buf, sizeof buf, "%.*g", std::max(digits, exponent + 1), static_cast<double>(v));
    } else {
        std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    }
    return buf;
}

}  // namespace

std::string format_number(double v) {
    return shortest(v, 17, [](const char* s) { return std::strtod(s, nullptr); });
}

std::string format_number(float v) {
    return shortest(v, 9, [](const char* s) { return std::strtof(s, nullptr); });
}

std::string format_point(double x, double y) { return "(" + format_number(x) + ", " + format_number(y) + ")"; }

}  // namespace gridnav
