#pragma once
// Where a grid lies in the world: its size in cells, its resolution and the corner of cell (0, 0).
#include <string>

#include "gridnav/types.hpp"

namespace gridnav {

// An inclusive range of cell indices, [ix0, ix1] x [iy0, iy1]; empty when ix0 > ix1 or iy0 > iy1.
struct CellBox {
    int ix0 = 0, iy0 = 0, ix1 = -1, iy1 = -1;
    bool empty() const { return ix0 > ix1 || iy0 > iy1; }
    long long cell_count() const {
        return empty() ? 0 : static_cast<long long>(ix1 - ix0 + 1) * (iy1 - iy0 + 1);
    }
    bool operator==(const CellBox& o) const { return ix0 == o.ix0 && iy0 == o.iy0 && ix1 == o.ix1 && iy1 == o.iy1; }
};

// A rectangle in world units, [x_min, x_max) x [y_min, y_max).
struct WorldBox {
    double x_min, y_min, x_max, y_max;
};

// Cell (ix, iy) covers [ox + ix*res, ox + (ix+1)*res) x [oy + iy*res, oy + (iy+1)*res): half-open, so
// a point on a shared boundary belongs to the cell with the larger index.
class GridGeometry {
public:
    // Throws std::invalid_argument for width or height < 1, resolution <= 0 or non-finite values.
    GridGeometry(int width, int height, double resolution, double origin_x, double origin_y);

    // True when world coordinates resolve the cells with room to spare: a cell spans at least 2^-32
    // of the largest world coordinate of the grid (20 bits of a double below a cell; a 5 cm grid
    // 10^7 m from the origin still is). Far from the origin with fine cells (0.1 at 10^15, where
    // doubles are 0.125 apart) the traversal's distances to cell boundaries are rounded by whole
    // cells; the walks then test every step against the grid's bounds instead of a precomputed box.
    bool precise() const { return precise_; }
    static constexpr double kPreciseRelativeResolution = 1.0 / 4294967296.0;

    int width() const { return width_; }
    int height() const { return height_; }
    double resolution() const { return resolution_; }
    double origin_x() const { return origin_x_; }
    double origin_y() const { return origin_y_; }
    long long cell_count() const { return static_cast<long long>(width_) * height_; }

    bool contains(const Cell& c) const { return c.ix >= 0 && c.iy >= 0 && c.ix < width_ && c.iy < height_; }
    // True when the point lies inside the grid's half-open extent.
    bool contains_point(double x, double y) const;
    // The cell containing the point: floor of its grid coordinates; may lie outside the grid (check
    // with contains()).
    Cell world_to_cell(double x, double y) const;
    // A world coordinate in cells from the grid's origin, (x - origin_x) / resolution: the one
    // computation behind world_to_cell, so that a rule stated on it (an integer value means a point
    // on a cell boundary) agrees with world_to_cell bit for bit.
    double grid_x(double x) const { return (x - origin_x_) / resolution_; }
    double grid_y(double y) const { return (y - origin_y_) / resolution_; }
    // A floored grid coordinate as a cell index; values beyond int range are clamped far outside
    // every grid instead of overflowing.
    static int cell_index(double floored);
    Vector2 cell_center(const Cell& c) const;
    // Row-major linear index of a cell inside the grid.
    long long linear_index(const Cell& c) const { return static_cast<long long>(c.iy) * width_ + c.ix; }

    // The cells whose centres lie in the closed box [x_min, x_max] x [y_min, y_max] (world units),
    // clipped to the grid; empty when there is none. Throws std::invalid_argument (naming `caller`)
    // for non-finite bounds or x_min > x_max or y_min > y_max.
    CellBox cells_in_box(double x_min, double y_min, double x_max, double y_max,
                         const char* caller = "GridGeometry.cells_in_box") const;
    // The world rectangle a non-empty box of cells covers: its cells' union, half-open like a cell.
    WorldBox covered_box(const CellBox& cells) const;

    bool operator==(const GridGeometry& other) const;
    // "W x H grid", for error messages.
    std::string describe() const;

private:
    int width_;
    int height_;
    double resolution_;
    double origin_x_;
    double origin_y_;
    bool precise_;
};

// Numbers as error messages print them: the shortest text that reads back as the same double
// ("0.1", "1200", "-inf", "nan"), not std::to_string's fixed six decimals ("0.000000").
std::string format_number(double v);
// The same for a float (a log-odds value): the shortest text that reads back as the same float.
std::string format_number(float v);
// "(x, y)" with format_number.
std::string format_point(double x, double y);

}  // namespace gridnav
