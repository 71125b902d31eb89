#pragma once
// SampleFree on an occupancy grid: points drawn uniformly from the area of its free cells.
#include <random>
#include <vector>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// The k-th free cell is found without a list of the free cells (8 bytes a cell): the grid is read in
// blocks of 64 cells in row-major order, and the free cells before each block are counted once (one
// pass, 1/64 of an index a cell). A lookup is a binary search over the blocks and a scan of one.
class FreeCellSampler {
public:
    // Counts the free cells of `grid` once, and keeps a reference to it: `grid` must outlive the
    // sampler and not change while it is in use.
    explicit FreeCellSampler(const OccupancyGrid& grid);

    const OccupancyGrid& grid() const { return *grid_; }
    // The number of free cells.
    long long free_count() const { return free_before_.back(); }
    // Row-major linear index of the k-th free cell (k from 0, cells in index order); k in [0, free_count()).
    long long free_cell(long long k) const;

    // A point drawn uniformly from the free cells' area: a free cell uniformly (one uniform01 draw,
    // scaled to the free count), then a point uniformly inside it (two more). A point that rounding
    // puts on a neighbouring occupied cell is drawn again, at most `max_draws` times; returns false
    // (and leaves `out` unspecified) when every draw failed or no cell is free, so that every call does
    // a bounded amount of work. The draws are the same on every platform (uniform01).
    bool sample(std::mt19937_64& rng, Vector2& out, int max_draws = 64) const;

private:
    static constexpr long long kBlock = 64;
    const OccupancyGrid* grid_;
    // The free cells before block b (cells [64 b, 64 b + 64)), and one more at the end: all of them.
    std::vector<long long> free_before_;
};

}  // namespace gridnav
