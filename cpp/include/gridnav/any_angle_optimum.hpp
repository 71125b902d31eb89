#pragma once
// The optimum that RRT* converges to on a grid: the shortest path from start to goal made of straight
// segments that gridnav's exact check accepts (segment_is_free, in the direction travelled), found on
// the visibility graph.
//
// A shortest path among polygons bends only at their convex corners. Here the polygons are the blocked
// cells (cells outside the grid count as blocked): a grid vertex is a convex corner, seen from one of
// its four cells f, when f and its two neighbours at the vertex are free and the cell diagonally
// opposite f is blocked. Each such corner becomes a graph vertex nudged by 1e-6 cells into f, so that
// the exact check, which treats a point on a cell boundary as inside the next cell, accepts segments
// that graze the corner; the length found exceeds the infimum by at most that nudge per bend. Where two
// blocked cells touch only at a corner, no path passes between them (segment_is_free steps y first at
// an exact corner), and none is found here.
#include <cstddef>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

struct AnyAngleOptimum {
    double length = 0.0;             // +inf when the goal cannot be reached
    Points2 path;                    // (K, 2) start, the corners bent at, goal; empty when unreachable
    std::size_t corners = 0;         // graph vertices besides start and goal
    long long segment_checks = 0;    // exact checks A* needed
};

// A* over the visibility graph (Euclidean heuristic, edges checked when first relaxed); start and goal
// in world units. Building the graph visits every grid vertex and A* relaxes up to all pairs of
// corners, so it suits benchmark-sized maps, not an inner loop. Throws std::invalid_argument naming
// "start" or "goal" when one is non-finite, outside the grid or on an occupied cell.
AnyAngleOptimum any_angle_optimum(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal);

}  // namespace gridnav
