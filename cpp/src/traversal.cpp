#include "gridnav/traversal.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/occupancy_grid.hpp"

namespace gridnav {

CellWalker make_walker(const GridGeometry& g, const Vector2& origin, const Vector2& direction, const char* caller) {
    if (!std::isfinite(origin.x()) || !std::isfinite(origin.y())) {
        throw std::invalid_argument(std::string(caller) + ": origin must be finite, got " +
                                    format_point(origin.x(), origin.y()));
    }
    if (!g.contains_point(origin.x(), origin.y())) {
        throw std::invalid_argument(std::string(caller) + ": origin " + format_point(origin.x(), origin.y()) +
                                    " lies outside the " + g.describe());
    }
    const double norm = direction.norm();
    if (!std::isfinite(norm) || norm == 0.0) {
        throw std::invalid_argument(std::string(caller) + ": direction must be finite and non-zero, got " +
                                    format_point(direction.x(), direction.y()));
    }
    const Vector2 d = norm == 1.0 ? direction : Vector2(direction / norm);
    return CellWalker(g, origin.x(), origin.y(), d.x(), d.y());
}

RayCells cast_ray(const GridGeometry& g, const Vector2& origin, const Vector2& direction, double max_range,
                  const OccupancyGrid* stop_at) {
    if (std::isnan(max_range) || max_range < 0.0) {
        throw std::invalid_argument("cast_ray: max_range must be >= 0, got " + format_number(max_range));
    }
    if (stop_at && !(stop_at->geometry() == g)) {
        throw std::invalid_argument("cast_ray: the stop grid has another geometry");
    }
    CellWalker w = make_walker(g, origin, direction, "cast_ray");
    RayCells out;
    while (w.inside() && w.entry() <= max_range) {
        out.cells.push_back(w.cell());
        out.entry.push_back(w.entry());
        if (stop_at && stop_at->occupied_unchecked(w.cell())) {
            out.hit = true;
            break;
        }
        w.step();
    }
    return out;
}

}  // namespace gridnav
