#pragma once
// A binary grid: each cell occupied or free. It is the ground-truth world that the simulated sensor
// measures, and the map a planner plans on.
#include "gridnav/grid_geometry.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

class LogOddsGrid;

// What a planner should assume about cells that were never observed.
enum class UnknownPolicy { Free, Occupied };

class OccupancyGrid {
public:
    // All cells free. Throws std::invalid_argument for a bad geometry.
    explicit OccupancyGrid(const GridGeometry& geometry);

    const GridGeometry& geometry() const { return geometry_; }

    // Marks occupied every cell whose centre lies in the closed box [x_min, x_max] x [y_min, y_max]
    // (world units; GridGeometry::cells_in_box). Returns how many cells of the grid that box covers.
    // Throws std::invalid_argument for non-finite bounds or x_min > x_max or y_min > y_max.
    long long add_rectangle(double x_min, double y_min, double x_max, double y_max);

    // Single-cell access; throws std::out_of_range outside the grid.
    bool occupied(const Cell& c) const;
    void set_occupied(const Cell& c, bool value);
    // Unchecked access for inner loops; the caller guarantees the cell is inside.
    bool occupied_unchecked(const Cell& c) const { return data_(c.iy, c.ix) != 0; }
    // False outside the grid, so that "free" always means "known free inside the map".
    bool is_free_point(double x, double y) const;

    OccupancyMatrix& data() { return data_; }
    const OccupancyMatrix& data() const { return data_; }
    long long occupied_count() const;

    // A cell is occupied when its probability exceeds occupied_above; unknown cells
    // (LogOddsGrid::is_known_value) follow the policy. Throws std::invalid_argument unless 0 < occupied_above < 1.
    static OccupancyGrid from_log_odds(const LogOddsGrid& grid, double occupied_above, UnknownPolicy unknown);

private:
    GridGeometry geometry_;
    OccupancyMatrix data_;
};

}  // namespace gridnav
