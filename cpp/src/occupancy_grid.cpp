#include "gridnav/occupancy_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/log_odds_grid.hpp"
#include "gridnav/memory_budget.hpp"

namespace gridnav {

namespace {
// All cells free, once the memory limit allows the grid.
OccupancyMatrix free_cells(const GridGeometry& g) {
    require_memory(static_cast<double>(g.cell_count()) * sizeof(std::uint8_t), "a " + g.describe(), "OccupancyGrid");
    return OccupancyMatrix::Zero(g.height(), g.width());
}
}  // namespace

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry) : geometry_(geometry), data_(free_cells(geometry)) {}

long long OccupancyGrid::add_rectangle(double x_min, double y_min, double x_max, double y_max) {
    const CellBox c = geometry_.cells_in_box(x_min, y_min, x_max, y_max, "OccupancyGrid.add_rectangle");
    if (c.empty()) return 0;
    data_.block(c.iy0, c.ix0, c.iy1 - c.iy0 + 1, c.ix1 - c.ix0 + 1).setConstant(1);
    return c.cell_count();
}

bool OccupancyGrid::occupied(const Cell& c) const {
    if (!geometry_.contains(c)) {
        throw std::out_of_range("OccupancyGrid.occupied: cell (" + std::to_string(c.ix) + ", " +
                                std::to_string(c.iy) + ") outside the " + geometry_.describe());
    }
    return occupied_unchecked(c);
}

void OccupancyGrid::set_occupied(const Cell& c, bool value) {
    if (!geometry_.contains(c)) {
        throw std::out_of_range("OccupancyGrid.set_occupied: cell (" + std::to_string(c.ix) + ", " +
                                std::to_string(c.iy) + ") outside the " + geometry_.describe());
    }
    data_(c.iy, c.ix) = value ? 1 : 0;
}

bool OccupancyGrid::is_free_point(double x, double y) const {
    if (!geometry_.contains_point(x, y)) return false;
    return !occupied_unchecked(geometry_.world_to_cell(x, y));
}

long long OccupancyGrid::occupied_count() const {
    return (data_.array() != 0).count();
}

OccupancyGrid OccupancyGrid::from_log_odds(const LogOddsGrid& grid, double occupied_above, UnknownPolicy unknown) {
    if (!(occupied_above > 0.0 && occupied_above < 1.0)) {
        throw std::invalid_argument("OccupancyGrid.from_log_odds: occupied_above must lie in (0, 1), got " +
                                    format_number(occupied_above));
    }
    const double threshold = probability_to_log_odds(occupied_above);
    const std::uint8_t unknown_value = unknown == UnknownPolicy::Occupied ? 1 : 0;
    OccupancyGrid out(grid.geometry());
    const float* in = grid.data().data();
    std::uint8_t* o = out.data_.data();
    const long long n = grid.geometry().cell_count();
    for (long long i = 0; i < n; ++i) {
        o[i] = !grid.is_known_value(in[i]) ? unknown_value : (in[i] > threshold ? 1 : 0);
    }
    return out;
}

}  // namespace gridnav
