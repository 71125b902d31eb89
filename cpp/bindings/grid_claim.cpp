// The claims on LogOddsGrids: a table from grid to its state, behind one mutex. It is touched twice
// per call (not per cell), so one mutex for every grid costs nothing measurable.
#include "grid_claim.hpp"

#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace gridnav::bindings {

namespace {

// Per claimed grid: the number of reads, or -1 while it is updated. A grid without a claim has
// no entry.
std::mutex claims_mutex;
std::unordered_map<const LogOddsGrid*, int> claims;

}  // namespace

GridClaim::GridClaim(const LogOddsGrid& grid, Kind kind) : grid_(&grid), kind_(kind) {
    std::lock_guard<std::mutex> lock(claims_mutex);
    const auto it = claims.find(grid_);
    if (it != claims.end()) {
        if (it->second < 0) throw std::runtime_error("LogOddsGrid is being updated by another thread");
        if (kind_ == Kind::Update) throw std::runtime_error("LogOddsGrid is being read by another thread");
        ++it->second;
        return;
    }
    claims.emplace(grid_, kind_ == Kind::Update ? -1 : 1);
}

GridClaim::~GridClaim() {
    std::lock_guard<std::mutex> lock(claims_mutex);
    const auto it = claims.find(grid_);
    if (kind_ == Kind::Update || --it->second == 0) claims.erase(it);
}

}  // namespace gridnav::bindings
