#include "gridnav/free_cell_sampler.hpp"

#include <algorithm>

#include "gridnav/portable_random.hpp"

namespace gridnav {

FreeCellSampler::FreeCellSampler(const OccupancyGrid& grid) : grid_(&grid) {
    const std::uint8_t* cells = grid.data().data();
    const long long n = grid.geometry().cell_count();
    for (long long i = 0; i < n; ++i) {
        if (!cells[i]) free_cells_.push_back(i);
    }
}

bool FreeCellSampler::sample(std::mt19937_64& rng, Vector2& out, int max_draws) const {
    const long long n = free_count();
    if (n == 0) return false;
    const GridGeometry& g = grid_->geometry();
    const double res = g.resolution();
    const double n_free = static_cast<double>(n);
    for (int draw = 0; draw < max_draws; ++draw) {
        const long long k = std::min(static_cast<long long>(uniform01(rng) * n_free), n - 1);
        const long long cell = free_cell(k);
        const long long ix = cell % g.width();
        const long long iy = cell / g.width();
        const double ux = uniform01(rng);
        const double uy = uniform01(rng);
        out = Vector2(g.origin_x() + (static_cast<double>(ix) + ux) * res,
                      g.origin_y() + (static_cast<double>(iy) + uy) * res);
        if (grid_->is_free_point(out.x(), out.y())) return true;
    }
    return false;
}

}  // namespace gridnav
