#pragma once
// A LogOddsGrid shared by Python threads: the bindings release the GIL while they update or read a
// grid, so two threads could otherwise touch the same cells at once. Instead of waiting (the order of
// two concurrent insertions, and so the clamped result, would depend on timing), a call that would
// overlap another on the same grid raises RuntimeError: one update at a time, or any number of reads.
#include "gridnav/log_odds_grid.hpp"

namespace gridnav::bindings {

// Held for the duration of one call. Throws std::runtime_error (Python's RuntimeError) when the
// grid is updated by another call (either kind), or read by another call (an update).
class GridClaim {
public:
    enum class Kind { Read, Update };
    GridClaim(const LogOddsGrid& grid, Kind kind);
    ~GridClaim();
    GridClaim(const GridClaim&) = delete;
    GridClaim& operator=(const GridClaim&) = delete;

private:
    const LogOddsGrid* grid_;
    Kind kind_;
};

}  // namespace gridnav::bindings
