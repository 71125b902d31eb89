#include "gridnav/segment_check.hpp"

#include <cmath>
#include <cstdio>

#include "gridnav/traversal.hpp"

namespace gridnav {

namespace {

std::string coordinate(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

}  // namespace

bool segment_is_free(const OccupancyGrid& grid, const Vector2& from, const Vector2& to) {
    const GridGeometry& g = grid.geometry();
    if (!g.contains_point(from.x(), from.y()) || !g.contains_point(to.x(), to.y())) return false;
    // The end cell by its own half-open rule: rounding in the walker's distances must never leave the
    // cell that holds `to` unchecked.
    if (grid.occupied_unchecked(g.world_to_cell(to.x(), to.y()))) return false;
    const double dx = to.x() - from.x();
    const double dy = to.y() - from.y();
    const double length = std::sqrt(dx * dx + dy * dy);
    if (length == 0.0) return true;  // the one cell, checked above
    CellWalker w(g, from.x(), from.y(), dx / length, dy / length);
    while (true) {
        if (!w.inside() || grid.occupied_unchecked(w.cell())) return false;
        if (w.exit() > length) return true;
        w.step();
    }
}

std::string endpoint_problem(const OccupancyGrid& grid, const Vector2& p, const std::string& what) {
    const GridGeometry& g = grid.geometry();
    const std::string point = "(" + coordinate(p.x()) + ", " + coordinate(p.y()) + ")";
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return what + " must be finite, got " + point;
    if (!g.contains_point(p.x(), p.y())) {
        return what + " " + point + " lies outside the map (" + std::to_string(g.width()) + " x " +
               std::to_string(g.height()) + " cells)";
    }
    if (grid.occupied_unchecked(g.world_to_cell(p.x(), p.y()))) return what + " " + point + " lies on an occupied cell";
    return {};
}

}  // namespace gridnav
