#pragma once
// Exact path shortcutting: sub-paths replaced by straight edges that the exact check accepts.
#include <random>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// The sum of the segment lengths of a (K, 2) polyline; 0 for K < 2.
double polyline_length(const Points2& path);

// A path from path's first point to its last, never longer than `path` (in the lengths
// polyline_length computes) and made only of `path`'s own segments and of segments that
// segment_is_free(grid, a, b) accepts in the direction travelled, a -> b. `path` (K, 2) must itself be
// such a path (every planner's is). In rounds, until a round shortens nothing:
//   1. greedy: from vertex i = 0, connect i to the farthest later vertex j with a free segment, drop
//      the vertices between, continue from j (deterministic; O(K^2) exact checks);
//   2. random: 20 K attempts (K the vertex count then) at joining two points drawn uniformly by arc
//      length on different segments, kept when the three new segments are free and the path gets
//      shorter (Geraerts & Overmars' partial shortcuts); the draws come from `rng` (uniform01).
// At most 32 rounds, so the work is bounded. Paths with fewer than 3 points are returned as they are.
Points2 shortcut_path(const OccupancyGrid& grid, const Points2& path, std::mt19937_64& rng);

}  // namespace gridnav
