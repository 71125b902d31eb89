#pragma once
// Inserting range scans into a LogOddsGrid: ray casting plus the Bayes update.
#include <cstdint>
#include <string>
#include <vector>

#include "gridnav/beam_walk.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/sensor_model.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// PerScan: each cell is updated at most once per scan and a cell that any beam ends in is updated
// as occupied, never also as free (OctoMap's insertPointCloud). PerBeam: each beam in turn updates
// the cells it crosses as free and then its end cell as occupied (OctoMap's insertRay).
enum class InsertMode { PerScan, PerBeam };

// The one table of mode names: the canonical spelling of each mode, in the enum's order.
struct InsertModeName {
    InsertMode mode;
    const char* name;
};
inline constexpr InsertModeName kInsertModeNames[] = {{InsertMode::PerScan, "per-scan"},
                                                      {InsertMode::PerBeam, "per-beam"}};
const char* insert_mode_name(InsertMode mode);
// A canonical name, or the same with '_' for '-' ("per_scan"). Throws std::invalid_argument naming
// `caller` and listing the names otherwise.
InsertMode parse_insert_mode(const std::string& name, const char* caller);

// Views of the caller's arrays, so that numpy's buffers are read in place: points (N, 2) row-major,
// and the offsets of a ragged batch.
using PointsView = Eigen::Ref<const Points2>;
using Offsets = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>;
using OffsetsView = Eigen::Ref<const Offsets>;

// What one beam measures. A beam of length L <= max_range is a hit: the cells it crosses before its
// end cell are free and the end cell is occupied. For a polar beam (an angle and a range) the end
// cell is the cell it is in at distance L; for a beam given by its endpoint it is the cell the beam
// enters at the endpoint, decided exactly from the endpoint's coordinates (entered_cell in
// beam_walk.hpp: on a cell boundary, the cell beyond it). A longer beam (or an infinite range) is a
// miss: the cells it crosses before the cell it is in at distance max_range are free, none is
// occupied. Cells outside the grid are skipped; a beam stops where it leaves the grid.
struct InsertStats {
    long long free_updates = 0;
    long long occupied_updates = 0;
};

// Reusable working memory for PerScan insertion, kept between scans to avoid reallocation: the
// scan's beams, a mark per cell of the window the scan can reach (so that duplicates are found
// without sets or sorting) and, for sparse scans, the list of distinct cells found. Marks are a byte
// (at long ranges the scan's working set, not the arithmetic, is what costs) and go back to None
// once the scan is applied.
class ScanScratch {
public:
    std::size_t memory_bytes() const {
        return beams_.capacity() * sizeof(Beam) + endpoint_beams_.capacity() * sizeof(EndpointBeam) +
               marks_.capacity() * sizeof(Mark) + found_.capacity() * sizeof(std::size_t);
    }

private:
    friend class ScanInserter;
    // Not a character type, so that the compiler need not assume a store to a mark changes any
    // other variable of the inner loop.
    enum class Mark : std::uint8_t { None = 0, Free = 1, Occupied = 2 };  // occupied outranks free
    std::vector<Beam> beams_;                   // a polar scan's
    std::vector<EndpointBeam> endpoint_beams_;  // a scan's given as endpoints
    std::vector<Mark> marks_;         // window rows of a power-of-two length
    std::vector<std::size_t> found_;  // window indices of the distinct cells, in the order first reached
};

// Every call validates all of its input before the first cell is updated, so a call that throws
// (std::invalid_argument naming the function, the argument, the scan and the value) leaves the grid
// as it was. Not thread-safe: the scratch is shared by the calls of one inserter.
class ScanInserter {
public:
    ScanInserter(const SensorModel& model, InsertMode mode) : model_(model), mode_(mode) {}

    const SensorModel& model() const { return model_; }
    InsertMode mode() const { return mode_; }

    // One scan from `origin` given as beam endpoints (B, 2), world units. Throws for a non-finite or
    // out-of-grid origin, non-finite endpoints, or max_range <= 0 / NaN.
    InsertStats insert_endpoints(LogOddsGrid& grid, const Vector2& origin, const PointsView& endpoints,
                                 double max_range);

    // One scan given as beam angles (degrees, from +x toward +y) and ranges, B each. A range may be
    // +infinity (a miss); a negative or NaN range or a non-finite angle throws. Ranges measured by
    // BeamFan::simulate insert exactly: the end cell is the cell the beam entered at that range.
    InsertStats insert_polar(LogOddsGrid& grid, const Vector2& origin, const double* angles_deg,
                             const double* ranges, long long beam_count, double max_range);

    // S = origins.rows() polar scans of beam_count beams each: angles_deg and ranges hold
    // S * beam_count values, scan after scan. The same cells and stats as S insert_polar calls.
    InsertStats insert_scans(LogOddsGrid& grid, const PointsView& origins, const double* angles_deg,
                             const double* ranges, long long beam_count, double max_range);

    // S = origins.rows() scans given as endpoints (N, 2): scan i's beams are the rows
    // offsets[i] .. offsets[i+1] - 1. offsets has S + 1 values, starts at 0, never decreases and
    // ends at N; anything else throws. The same cells and stats as S insert_endpoints calls.
    InsertStats insert_endpoint_scans(LogOddsGrid& grid, const PointsView& origins, const PointsView& endpoints,
                                      const OffsetsView& offsets, double max_range);

    const ScanScratch& scratch() const { return scratch_; }

private:
    // Throws MemoryLimitError (memory_budget.hpp) before the first update when the scratch a scan of
    // `beams` beams reaching max_range could need on a grid of geometry `g` exceeds the limit.
    void require_scratch(const GridGeometry& g, double max_range, long long beams, const char* fn) const;
    // Inserts beam_count beams from `origin`, beam(k) giving each; the input has been validated.
    template <class BeamSource>
    InsertStats insert(LogOddsGrid& grid, const Vector2& origin, long long beam_count, double max_range,
                       const BeamSource& beam);
    // PerScan insertion of the scan's beams (Beam or EndpointBeam: a template, so that a polar scan's
    // walk has no end-cell test in it).
    template <class BeamType>
    InsertStats insert_per_scan(LogOddsGrid& grid, const Vector2& origin, double max_range,
                                const std::vector<BeamType>& beams);

    // Pass 2 sweeps the scan's box when it holds at most this many cells per cell visit (a swept cell
    // costs a fraction of a listed one); otherwise it lists the distinct cells. Measured with
    // gridnav_bench's scaling sweeps.
    static constexpr double kSweepCellsPerVisit = 3.0;

    SensorModel model_;
    InsertMode mode_;
    ScanScratch scratch_;
};

}  // namespace gridnav
