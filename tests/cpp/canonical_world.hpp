#pragma once
// The canonical scenario's geometry, shared by the C++ tests (see docs/conventions.md): 1000 x 1000
// cells of size 1 whose centres are the assignment's integer indices, and the square obstacle
// 250..500; and the data files the project ships.
#include <filesystem>
#include <string>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/occupancy_grid.hpp"

namespace gridnav::test {

inline GridGeometry canonical_geometry() { return GridGeometry(1000, 1000, 1.0, 0.5, 0.5); }

inline OccupancyGrid canonical_world() {
    OccupancyGrid w(canonical_geometry());
    w.add_rectangle(250, 250, 500, 500);
    return w;
}

// Assignment index (1-based cell centre) -> array cell.
inline Cell at(int x, int y) { return Cell{x - 1, y - 1}; }

// The assignment's compass heading (0 = -y, clockwise) as gridnav's angle (from +x toward +y).
inline double compass(double heading_deg) { return heading_deg - 90.0; }

// A file of the MovingAI maps and queries under data/movingai, found from this header so that the
// tests run from any working directory.
inline std::string movingai_file(const std::string& name) {
    return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "data" / "movingai" / name).string();
}

}  // namespace gridnav::test
