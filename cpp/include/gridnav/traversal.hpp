#pragma once
// Exact grid traversal (Amanatides & Woo, 1987): every cell a ray crosses, in order, with the
// distance at which the ray enters it. No fixed-step sampling, so no cell is ever skipped.
#include <limits>
#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// One axis of a walk from coordinate p in direction component d, in the cell of index `index` of a
// grid whose cells start at `origin` and are `res` wide: the step (+1, -1, or 0 when d = 0 and no
// boundary of that axis is ever crossed), the distance to the first boundary crossed and the
// distance between two boundaries.
struct AxisWalk {
    int step;
    double t_max;
    double t_delta;
};

inline AxisWalk axis_walk(double p, double d, double origin, int index, double res) {
    if (d > 0.0) return AxisWalk{1, (origin + (index + 1) * res - p) / d, res / d};
    if (d < 0.0) return AxisWalk{-1, (origin + index * res - p) / d, -res / d};
    const double inf = std::numeric_limits<double>::infinity();
    return AxisWalk{0, inf, inf};
}

// Walks a ray cell by cell. Distances are in world units along the unit direction.
//
// Tie rule: where the ray passes exactly through a cell corner (the distances to the next x and the
// next y boundary are equal), it steps in y first. That is the rule of OctoMap's computeRayKeys, so
// both visit the same cells. The walker is defined in this header because it is the inner loop of
// mapping, simulation and collision checking and must inline there.
class CellWalker {
public:
    // (x, y) must lie inside the grid and (dx, dy) be a unit vector; the constructor does not check
    // (make_walker below does).
    CellWalker(const GridGeometry& g, double x, double y, double dx, double dy)
        : width_(g.width()), height_(g.height()) {
        const Cell c = g.world_to_cell(x, y);
        ix_ = c.ix;
        iy_ = c.iy;
        const AxisWalk ax = axis_walk(x, dx, g.origin_x(), ix_, g.resolution());
        const AxisWalk ay = axis_walk(y, dy, g.origin_y(), iy_, g.resolution());
        step_x_ = ax.step;
        t_max_x_ = ax.t_max;
        t_delta_x_ = ax.t_delta;
        step_y_ = ay.step;
        t_max_y_ = ay.t_max;
        t_delta_y_ = ay.t_delta;
    }

    Cell cell() const { return Cell{ix_, iy_}; }
    int ix() const { return ix_; }
    int iy() const { return iy_; }
    long long linear_index() const { return static_cast<long long>(iy_) * width_ + ix_; }
    // Distance at which the ray entered the current cell (0 for the start cell).
    double entry() const { return t_entry_; }
    // Distance at which the ray leaves the current cell.
    double exit() const { return t_max_x_ < t_max_y_ ? t_max_x_ : t_max_y_; }
    bool inside() const { return ix_ >= 0 && iy_ >= 0 && ix_ < width_ && iy_ < height_; }

    void step() {
        if (t_max_x_ < t_max_y_) {
            ix_ += step_x_;
            t_entry_ = t_max_x_;
            t_max_x_ += t_delta_x_;
        } else {  // ties step in y: the documented rule
            iy_ += step_y_;
            t_entry_ = t_max_y_;
            t_max_y_ += t_delta_y_;
        }
    }

private:
    int width_, height_;
    int ix_ = 0, iy_ = 0;
    int step_x_ = 0, step_y_ = 0;
    double t_entry_ = 0.0;
    double t_max_x_ = 0.0, t_max_y_ = 0.0;
    double t_delta_x_ = 0.0, t_delta_y_ = 0.0;
};

// A checked walker: throws std::invalid_argument (naming `caller`) when the origin is non-finite or
// outside the grid, or the direction is non-finite or zero. The direction is normalised here.
CellWalker make_walker(const GridGeometry& g, const Vector2& origin, const Vector2& direction,
                       const char* caller);

// The cells a ray crosses, in order, and the distance at which it enters each.
struct RayCells {
    std::vector<Cell> cells;
    std::vector<double> entry;
    bool hit = false;  // stopped at an occupied cell (then the last cell is that cell)
};

class OccupancyGrid;

// Every cell whose entry distance is <= max_range, until the ray leaves the grid. With `stop_at`,
// the walk also ends at (and includes) the first occupied cell of that grid, which must have the
// same geometry. Throws std::invalid_argument for a bad origin or direction, a negative or NaN
// max_range, or a stop grid of another geometry.
RayCells cast_ray(const GridGeometry& g, const Vector2& origin, const Vector2& direction,
                  double max_range, const OccupancyGrid* stop_at = nullptr);

}  // namespace gridnav
