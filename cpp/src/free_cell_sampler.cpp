#include "gridnav/free_cell_sampler.hpp"

#include <algorithm>

#include "gridnav/portable_random.hpp"

namespace gridnav {

FreeCellSampler::FreeCellSampler(const OccupancyGrid& grid) : grid_(&grid) {
    const std::uint8_t* cells = grid.data().data();
    const long long n = grid.geometry().cell_count();
    free_before_.reserve(static_cast<std::size_t>(n / kBlock + 2));
    free_before_.push_back(0);
    long long free = 0;
    for (long long b = 0; b < n; b += kBlock) {
        const long long end = std::min(b + kBlock, n);
        int occupied = 0;
        for (long long i = b; i < end; ++i) occupied += cells[i] != 0;  // branch-free, vectorised
        free += (end - b) - occupied;
        free_before_.push_back(free);
    }
}

long long FreeCellSampler::free_cell(long long k) const {
    // The last block whose count before it is <= k, then the (k - that count)-th free cell in it.
    const auto after = std::upper_bound(free_before_.begin(), free_before_.end(), k);
    const long long block = static_cast<long long>(after - free_before_.begin()) - 1;
    long long rest = k - free_before_[static_cast<std::size_t>(block)];
    const std::uint8_t* cells = grid_->data().data();
    const long long end = std::min((block + 1) * kBlock, grid_->geometry().cell_count());
    long long i = block * kBlock;
    for (; i < end - 1; ++i) {
        if (!cells[i] && rest-- == 0) break;
    }
    return i;  // the last cell of the block if the grid changed under the sampler: sample() checks it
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
