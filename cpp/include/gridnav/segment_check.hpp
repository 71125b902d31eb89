#pragma once
// Collision check of a straight edge against an occupancy grid, by the exact traversal, and the check
// of a path's end points.
#include <string>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// True when the segment from `from` to `to` (world units) crosses no occupied cell: every cell that
// the exact traversal (CellWalker: Amanatides & Woo, an exact corner crossing steps in y first, as in
// mapping) visits from `from` with an entry distance <= |to - from|, and the cell that contains `to`,
// lies inside the grid and is free. No fixed-step sampling, so no corner is ever cut.
// The check is directed: where the segment passes exactly through a cell corner, from->to and to->from
// may pass it on different sides; the planner checks every edge from parent to child.
// False when an end is non-finite or outside the grid. Never throws.
bool segment_is_free(const OccupancyGrid& grid, const Vector2& from, const Vector2& to);

// Why `p` (world units) cannot be an end of a path on `grid`: it is non-finite, outside the grid or on
// an occupied cell. A sentence that starts with `what` ("start", "goal"), e.g. "goal (400, 400) lies
// on an occupied cell"; empty when `p` can be an end. Never throws.
std::string endpoint_problem(const OccupancyGrid& grid, const Vector2& p, const std::string& what);

}  // namespace gridnav
