#pragma once
// The validity checker of the point space on an occupancy grid: a state is valid on a free cell, a
// motion when the exact traversal of its straight segment meets no occupied cell (segment_check.hpp).
// Exact, so no path a planner returns ever clips a corner.
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/segment_check.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

class PointValidity {
public:
    // Keeps a reference to `grid` (obstacles already inflated), which must outlive the checker.
    explicit PointValidity(const OccupancyGrid& grid) : grid_(&grid) {}

    const OccupancyGrid& grid() const { return *grid_; }
    bool state_valid(const Vector2& p) const { return grid_->is_free_point(p.x(), p.y()); }
    // Directed: the planners check an edge in the direction the path travels it.
    bool motion_valid(const Vector2& from, const Vector2& to) const { return segment_is_free(*grid_, from, to); }

private:
    const OccupancyGrid* grid_;
};

}  // namespace gridnav
