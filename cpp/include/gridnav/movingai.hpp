#pragma once
// Maps and queries of N. Sturtevant's MovingAI grid benchmark (movingai.com) as gridnav problems.
//
// A .map is `type octile`, `height H`, `width W`, `map`, then H rows of W characters: '.', 'G' and
// 'S' are passable, anything else ('@', 'T', 'W', ...) is blocked. Row 0 is the top row and (0, 0)
// the upper-left cell, which is gridnav's canonical frame (y grows downward). The grid is
// GridGeometry(W, H, 1, -0.5, -0.5): the cell of map column x and row y is array cell (x, y), and its
// centre is the point (x, y), so a query's cells are the points planned between.
//
// A .scen is an optional `version` line, then one query per line: bucket, map, map width, map
// height, start x, start y, goal x, goal y, optimal length, separated by white space.
//
// Lines may end in "\n" or "\r\n". Errors:
//   - a file that cannot be opened (missing, unreadable, a directory): FileOpenError;
//   - a malformed file: std::invalid_argument "<path>:<line>: expected ..., got ...".
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/file_error.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// The map of a .map file. Throws FileOpenError, or std::invalid_argument for a missing or malformed
// header (each of `type octile`, `height H`, `width W` once, H, W >= 1, then `map`), a row of the
// wrong length, fewer than H rows, or anything but blank lines after them.
OccupancyGrid read_movingai_map(const std::string& path);

// One line of a .scen file. start and goal are map cells (column, row), which are also the points
// of read_movingai_map's frame. octile_length is the shortest 8-connected path (diagonal steps
// sqrt 2, no corner cutting), which an any-angle path can only undercut.
struct MovingAIQuery {
    int bucket = 0;
    std::string map;       // the map's name as the scenario gives it, e.g. "maps/dao/arena.map"
    int map_width = 0;     // cells
    int map_height = 0;
    Vector2 start = Vector2::Zero();
    Vector2 goal = Vector2::Zero();
    double octile_length = 0.0;
};

// Every query of a .scen file, in order. Throws FileOpenError, or std::invalid_argument for a line
// without exactly the nine fields, a field that is not a number (integers for all but the length,
// which must be finite and >= 0), a map size < 1, or a start or goal outside the query's map.
std::vector<MovingAIQuery> read_movingai_scenario(const std::string& path);

}  // namespace gridnav
