#pragma once
// The Eigen types gridnav uses, named once.
#include <Eigen/Core>
#include <cstdint>

namespace gridnav {

// Dense per-cell storage, row-major and indexed [iy, ix] so that a row of the map is contiguous and
// a numpy view of it has the shape (height, width).
using LogOddsMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using OccupancyMatrix = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// N points in the plane, one per row: (N, 2), world units.
using Points2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using Vector2 = Eigen::Vector2d;
// N states of a state space, one per row: (N, D), D the space's dimension (2 for a point: x, y).
using StateRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A cell index: ix is the column, iy the row.
struct Cell {
    int ix = 0;
    int iy = 0;
    bool operator==(const Cell& other) const { return ix == other.ix && iy == other.iy; }
    bool operator!=(const Cell& other) const { return !(*this == other); }
};

}  // namespace gridnav
