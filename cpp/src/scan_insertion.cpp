#include "gridnav/scan_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "gridnav/beam_walk.hpp"
#include "gridnav/direction.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/traversal.hpp"

namespace gridnav {

const char* insert_mode_name(InsertMode mode) {
    for (const InsertModeName& n : kInsertModeNames) {
        if (n.mode == mode) return n.name;
    }
    throw std::invalid_argument("insert_mode_name: not an InsertMode");
}

InsertMode parse_insert_mode(const std::string& name, const char* caller) {
    std::string canonical = name;
    std::replace(canonical.begin(), canonical.end(), '_', '-');
    std::string names;
    for (const InsertModeName& n : kInsertModeNames) {
        if (canonical == n.name) return n.mode;
        names += std::string(names.empty() ? "" : " or ") + "'" + n.name + "'";
    }
    throw std::invalid_argument(std::string(caller) + ": mode must be " + names + ", got '" + name + "'");
}

namespace {

// How the messages of one call name its arguments: a single scan's "origin" and "ranges[5]", or
// scan 3 of a batch's "origins[3]" and "ranges[3, 5]".
struct ScanArgs {
    const char* fn;
    long long scan = -1;  // -1 for a single-scan call

    std::string origin() const { return scan < 0 ? "origin" : "origins[" + std::to_string(scan) + "]"; }
    std::string beam(const char* arg, long long k) const {
        return std::string(arg) + "[" + (scan < 0 ? "" : std::to_string(scan) + ", ") + std::to_string(k) + "]";
    }
    // Endpoints are rows of one (N, 2) array in both calls; a batch also says whose they are.
    std::string endpoint(Eigen::Index row) const {
        return "endpoints[" + std::to_string(row) + "]" + (scan < 0 ? "" : " (scan " + std::to_string(scan) + ")");
    }
    std::invalid_argument error(const std::string& what) const {
        return std::invalid_argument(std::string(fn) + ": " + what);
    }
};

void check_max_range(double max_range, const char* fn) {
    if (std::isnan(max_range) || !(max_range > 0.0)) {
        throw std::invalid_argument(std::string(fn) + ": max_range must be > 0, got " + format_number(max_range));
    }
}

void check_origin(const GridGeometry& g, const Vector2& origin, const ScanArgs& a) {
    if (!std::isfinite(origin.x()) || !std::isfinite(origin.y())) {
        throw a.error(a.origin() + " = " + format_point(origin.x(), origin.y()) + " must be finite");
    }
    if (!g.contains_point(origin.x(), origin.y())) {
        throw a.error(a.origin() + " = " + format_point(origin.x(), origin.y()) + " lies outside the " + g.describe());
    }
}

void check_polar_beams(const double* angles_deg, const double* ranges, long long beam_count, const ScanArgs& a) {
    for (long long k = 0; k < beam_count; ++k) {
        if (!std::isfinite(angles_deg[k])) {
            throw a.error(a.beam("angles_deg", k) + " = " + format_number(angles_deg[k]) + " must be finite");
        }
        if (std::isnan(ranges[k]) || ranges[k] < 0.0) {
            throw a.error(a.beam("ranges", k) + " = " + format_number(ranges[k]) + " must be >= 0 (+inf for a miss)");
        }
    }
}

void check_endpoints(const PointsView& endpoints, Eigen::Index first, Eigen::Index end, const ScanArgs& a) {
    for (Eigen::Index k = first; k < end; ++k) {
        if (!std::isfinite(endpoints(k, 0)) || !std::isfinite(endpoints(k, 1))) {
            throw a.error(a.endpoint(k) + " = " + format_point(endpoints(k, 0), endpoints(k, 1)) + " must be finite");
        }
    }
}

// offsets (S + 1): 0, never decreasing, N.
void check_offsets(const OffsetsView& offsets, Eigen::Index scans, Eigen::Index endpoints, const char* fn) {
    auto fail = [fn](const std::string& what) { return std::invalid_argument(std::string(fn) + ": " + what); };
    if (offsets.size() != scans + 1) {
        throw fail("offsets has " + std::to_string(offsets.size()) + " values, need one per scan and one more: " +
                   std::to_string(scans + 1));
    }
    if (offsets[0] != 0) throw fail("offsets[0] = " + std::to_string(offsets[0]) + " must be 0");
    for (Eigen::Index i = 0; i < scans; ++i) {
        if (offsets[i + 1] < offsets[i]) {
            throw fail("offsets[" + std::to_string(i + 1) + "] = " + std::to_string(offsets[i + 1]) + " < offsets[" +
                       std::to_string(i) + "] = " + std::to_string(offsets[i]) + ": offsets must not decrease");
        }
    }
    if (offsets[scans] != endpoints) {
        throw fail("offsets[" + std::to_string(scans) + "] = " + std::to_string(offsets[scans]) +
                   " must equal the number of endpoints, " + std::to_string(endpoints));
    }
}

// The distance-rule part of a beam, and the cell it ends in (or, for a distance beam, the cell of the
// point at its length, which is its end cell give or take one).
const Beam& distance_part(const Beam& b) { return b; }
const Beam& distance_part(const EndpointBeam& b) { return b.beam; }
Cell end_cell_estimate(const GridGeometry& g, const Vector2& origin, const Beam& b) {
    return g.world_to_cell(origin.x() + b.direction.x() * b.length, origin.y() + b.direction.y() * b.length);
}
Cell end_cell_estimate(const GridGeometry& g, const Vector2& origin, const EndpointBeam& b) {
    return b.beam.hit ? b.end_cell : end_cell_estimate(g, origin, b.beam);
}

// The beams of a polar scan, made as insertion reaches them. (A scan given as endpoints makes them
// with endpoint_beam in a lambda: a functor holding references to its arguments costs the per-beam
// walk a fifth more instructions, measured with callgrind.)
struct PolarBeams {
    const double* angles_deg;
    const double* ranges;
    double max_range;
    Beam operator()(long long k) const {
        const Vector2 d = direction_from_degrees(angles_deg[k]);
        return ranges[k] <= max_range ? Beam{d, ranges[k], true} : Beam{d, max_range, false};
    }
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// How many cells a scan reaching max_range can update on either side of its origin's cell, +inf
// for an unbounded range. On a grid its coordinates do not resolve, the walk's rounding is not
// bounded by a cell: the reach is then unbounded too (the whole grid).
double reach_in_cells(const GridGeometry& g, double max_range) {
    return g.precise() ? std::ceil(max_range / g.resolution()) + 1.0 : kInfinity;
}

// The side of the marks window, at its largest, of a scan reaching `reach` cells in a grid side
// `side` cells long, as insert_per_scan sizes it (rows a power of two long when `pow2`).
double window_side(double reach, int side, bool pow2) {
    double cells = std::min(2.0 * reach + 1.0, static_cast<double>(side));
    if (pow2) cells = std::exp2(std::ceil(std::log2(cells)));
    return cells;
}

void add(InsertStats& total, const InsertStats& s) {
    total.free_updates += s.free_updates;
    total.occupied_updates += s.occupied_updates;
}

}  // namespace

// Always inlined into each public call: as a function of its own the per-beam loop costs an
// instruction more per cell (measured with callgrind: +3.5 % for per-beam polar scans).
template <class BeamSource>
[[gnu::always_inline]] inline InsertStats ScanInserter::insert(LogOddsGrid& grid, const Vector2& origin,
                                                              long long beam_count, double max_range,
                                                              const BeamSource& beam) {
    if (mode_ == InsertMode::PerBeam) {
        const GridGeometry& g = grid.geometry();
        const float l_free = model_.l_free;
        const float l_occ = model_.l_occ;
        // The map and its bounds in locals: through grid.add() the compiler must assume that every
        // store to a cell may change the bounds and reload them.
        float* const cells = grid.data().data();
        const float lo = grid.clamp_min();
        const float hi = grid.clamp_max();
        long long free_updates = 0, occupied_updates = 0;
        for (long long k = 0; k < beam_count; ++k) {
            walk_beam(
                g, origin, beam(k),
                [&](const CellWalker& w) {
                    float& v = cells[w.linear_index()];
                    v = LogOddsGrid::clamped_sum(v, l_free, lo, hi);
                    ++free_updates;
                },
                [&](const CellWalker& w) {
                    float& v = cells[w.linear_index()];
                    v = LogOddsGrid::clamped_sum(v, l_occ, lo, hi);
                    ++occupied_updates;
                });
        }
        InsertStats stats;
        stats.free_updates = free_updates;
        stats.occupied_updates = occupied_updates;
        return stats;
    }
    using BeamType = decltype(beam(0LL));
    std::vector<BeamType>* beams;
    if constexpr (std::is_same_v<BeamType, Beam>) {
        beams = &scratch_.beams_;
    } else {
        beams = &scratch_.endpoint_beams_;
    }
    beams->resize(static_cast<std::size_t>(beam_count));
    for (long long k = 0; k < beam_count; ++k) (*beams)[k] = beam(k);
    return insert_per_scan(grid, origin, max_range, *beams);
}

template <class BeamType>
InsertStats ScanInserter::insert_per_scan(LogOddsGrid& grid, const Vector2& origin, double max_range,
                                          const std::vector<BeamType>& beams) {
    using Mark = ScanScratch::Mark;
    const GridGeometry& g = grid.geometry();
    ScanScratch& s = scratch_;
    const float l_free = model_.l_free;
    const float l_occ = model_.l_occ;
    float* const cells = grid.data().data();  // locals, as in the per-beam loop
    const float lo = grid.clamp_min();
    const float hi = grid.clamp_max();
    const long long width = g.width();

    // Every cell a beam can reach lies within max_range of the origin, so the marks cover that
    // window only: small enough to stay in cache, whatever the size of the map. Window rows are a
    // power of two long, so that a window index is a shift and an or.
    const double res = g.resolution();
    const int largest_side = std::max(g.width(), g.height());
    // Unbounded (a grid its coordinates do not resolve, see reach_in_cells): the window is the whole
    // grid, and so is the box below.
    const double reach_cells = reach_in_cells(g, max_range);
    const int reach = reach_cells < largest_side ? static_cast<int>(reach_cells) : largest_side;
    const Cell oc = g.world_to_cell(origin.x(), origin.y());
    // In 64 bits: a cell index plus a reach as long as a side can exceed int on a grid over 2^30 wide.
    const long long r = reach;
    const int wx0 = static_cast<int>(std::max(0LL, oc.ix - r)), wx1 = static_cast<int>(std::min(width - 1, oc.ix + r));
    const int wy0 = static_cast<int>(std::max(0LL, oc.iy - r));
    const int wy1 = static_cast<int>(std::min(static_cast<long long>(g.height()) - 1, oc.iy + r));
    int row_shift = 0;
    while ((1LL << row_shift) < wx1 - wx0 + 1) ++row_shift;
    const std::size_t window_cells = static_cast<std::size_t>(wy1 - wy0 + 1) << row_shift;
    if (s.marks_.size() < window_cells) s.marks_.assign(window_cells, Mark::None);
    Mark* const marks = s.marks_.data();
    auto window_index = [wx0, wy0, row_shift](const CellWalker& w) {
        return (static_cast<std::size_t>(w.iy() - wy0) << row_shift) | static_cast<std::size_t>(w.ix() - wx0);
    };

    // The box of cells the beams can reach (a beam moves monotonically from the origin's cell to its
    // end cell, the cell of its end point, or its exact end cell, give or take one) and a bound on the
    // cells they visit.
    int box_x0 = oc.ix, box_x1 = oc.ix, box_y0 = oc.iy, box_y1 = oc.iy;
    double visit_bound = 0.0;
    for (const BeamType& beam : beams) {
        const Beam& b = distance_part(beam);
        if (!std::isfinite(b.length) || !g.precise()) {  // an unbounded miss: the whole window
            box_x0 = wx0;
            box_x1 = wx1;
            box_y0 = wy0;
            box_y1 = wy1;
            visit_bound = std::numeric_limits<double>::infinity();
            continue;
        }
        const Cell e = end_cell_estimate(g, origin, beam);
        box_x0 = std::min(box_x0, e.ix - 1);
        box_x1 = std::max(box_x1, e.ix + 1);
        box_y0 = std::min(box_y0, e.iy - 1);
        box_y1 = std::max(box_y1, e.iy + 1);
        visit_bound += (std::abs(b.direction.x()) + std::abs(b.direction.y())) * b.length / res + 3.0;
    }
    box_x0 = std::max(box_x0, wx0) - wx0;
    box_x1 = std::min(box_x1, wx1) - wx0;
    box_y0 = std::max(box_y0, wy0) - wy0;
    box_y1 = std::min(box_y1, wy1) - wy0;
    const double box_cells = static_cast<double>(box_x1 - box_x0 + 1) * (box_y1 - box_y0 + 1);

    // Each cell is updated once, as occupied if any beam ends in it (its mark never goes back from
    // occupied to free), otherwise as free; the order of the updates does not matter
    // (insertPointCloud: free, then occupied). Marks go back to None for the next scan. Pass 2 either
    // sweeps the box, a vectorised fraction of a visit per cell, or, when the beams are sparse in
    // their box (few or short beams), goes through the list of the distinct cells pass 1 found.
    long long free_updates = 0, occupied_updates = 0;
    if (box_cells <= kSweepCellsPerVisit * visit_bound) {
        for (const BeamType& b : beams) {
            walk_beam(
                g, origin, b,
                [&](const CellWalker& w) {
                    Mark& m = marks[window_index(w)];
                    m = std::max(m, Mark::Free);
                },
                [&](const CellWalker& w) { marks[window_index(w)] = Mark::Occupied; });
        }
        for (int r = box_y0; r <= box_y1; ++r) {
            Mark* const mrow = marks + (static_cast<std::size_t>(r) << row_shift);
            float* const vrow = cells + static_cast<long long>(wy0 + r) * width + wx0;
            // 32-bit counts per row keep the loop in 32-bit vector lanes.
            int row_free = 0, row_occupied = 0;
            for (int c = box_x0; c <= box_x1; ++c) {
                const Mark m = mrow[c];
                const float updated = LogOddsGrid::clamped_sum(vrow[c], m == Mark::Occupied ? l_occ : l_free, lo, hi);
                vrow[c] = m == Mark::None ? vrow[c] : updated;
                row_free += m == Mark::Free;
                row_occupied += m == Mark::Occupied;
                mrow[c] = Mark::None;
            }
            free_updates += row_free;
            occupied_updates += row_occupied;
        }
    } else {
        // Room for every distinct cell and one more: each visit writes its entry first and then
        // decides, without a branch, whether to keep it.
        const std::size_t capacity = static_cast<std::size_t>(std::min(visit_bound, static_cast<double>(window_cells))) + 1;
        if (s.found_.size() < capacity) s.found_.resize(capacity);
        std::size_t* const found = s.found_.data();
        std::size_t distinct = 0;
        for (const BeamType& b : beams) {
            walk_beam(
                g, origin, b,
                [&](const CellWalker& w) {
                    const std::size_t wi = window_index(w);
                    const Mark m = marks[wi];
                    found[distinct] = wi;
                    distinct += m == Mark::None;
                    marks[wi] = std::max(m, Mark::Free);
                },
                [&](const CellWalker& w) {
                    const std::size_t wi = window_index(w);
                    found[distinct] = wi;
                    distinct += marks[wi] == Mark::None;
                    marks[wi] = Mark::Occupied;
                });
        }
        float* const window_origin = cells + static_cast<long long>(wy0) * width + wx0;
        const std::size_t column_mask = (std::size_t{1} << row_shift) - 1;
        for (std::size_t i = 0; i < distinct; ++i) {
            const std::size_t wi = found[i];
            const bool occupied = marks[wi] == Mark::Occupied;
            marks[wi] = Mark::None;
            float& v = window_origin[static_cast<long long>(wi >> row_shift) * width + static_cast<long long>(wi & column_mask)];
            v = LogOddsGrid::clamped_sum(v, occupied ? l_occ : l_free, lo, hi);
            occupied_updates += occupied;
        }
        free_updates = static_cast<long long>(distinct) - occupied_updates;
    }
    InsertStats stats;
    stats.free_updates = free_updates;
    stats.occupied_updates = occupied_updates;
    return stats;
}

void ScanInserter::require_scratch(const GridGeometry& g, double max_range, long long beams, const char* fn) const {
    if (mode_ != InsertMode::PerScan) return;
    // The marks window at its largest (a scan in the middle of the grid) and the list of distinct
    // cells, which insert_per_scan keeps only while it is under a third of the window.
    const double reach = reach_in_cells(g, max_range);
    const double rows = window_side(reach, g.height(), false);
    const double cols = window_side(reach, g.width(), true);
    const double marks = rows * cols * sizeof(ScanScratch::Mark);
    const double found = (rows * cols / kSweepCellsPerVisit + 1.0) * sizeof(std::size_t);
    const double beam_bytes = static_cast<double>(beams) * std::max(sizeof(Beam), sizeof(EndpointBeam));
    require_memory(marks + found + beam_bytes,
                   "the working memory of a scan of " + std::to_string(beams) + " beams reaching " +
                       format_number(max_range) + " on a " + g.describe() + " (a " + format_number(cols) + " x " +
                       format_number(rows) + " cell window)",
                   fn);
}

InsertStats ScanInserter::insert_endpoints(LogOddsGrid& grid, const Vector2& origin, const PointsView& endpoints,
                                           double max_range) {
    const ScanArgs args{"insert_scan_endpoints"};
    check_max_range(max_range, args.fn);
    check_origin(grid.geometry(), origin, args);
    check_endpoints(endpoints, 0, endpoints.rows(), args);
    require_scratch(grid.geometry(), max_range, endpoints.rows(), args.fn);
    const GridGeometry& g = grid.geometry();
    return insert(grid, origin, endpoints.rows(), max_range, [&](long long k) {
        return endpoint_beam(g, origin, Vector2(endpoints(k, 0), endpoints(k, 1)), max_range);
    });
}

InsertStats ScanInserter::insert_polar(LogOddsGrid& grid, const Vector2& origin, const double* angles_deg,
                                       const double* ranges, long long beam_count, double max_range) {
    const ScanArgs args{"insert_scan"};
    check_max_range(max_range, args.fn);
    check_origin(grid.geometry(), origin, args);
    check_polar_beams(angles_deg, ranges, beam_count, args);
    require_scratch(grid.geometry(), max_range, beam_count, args.fn);
    return insert(grid, origin, beam_count, max_range, PolarBeams{angles_deg, ranges, max_range});
}

InsertStats ScanInserter::insert_scans(LogOddsGrid& grid, const PointsView& origins, const double* angles_deg,
                                       const double* ranges, long long beam_count, double max_range) {
    const char* fn = "insert_scans";
    check_max_range(max_range, fn);
    if (beam_count < 0) {
        throw std::invalid_argument(std::string(fn) + ": beam_count must be >= 0, got " + std::to_string(beam_count));
    }
    for (Eigen::Index i = 0; i < origins.rows(); ++i) {
        const ScanArgs args{fn, i};
        check_origin(grid.geometry(), origins.row(i).transpose(), args);
        check_polar_beams(angles_deg + i * beam_count, ranges + i * beam_count, beam_count, args);
    }
    require_scratch(grid.geometry(), max_range, beam_count, fn);
    InsertStats total;
    for (Eigen::Index i = 0; i < origins.rows(); ++i) {
        add(total, insert(grid, origins.row(i).transpose(), beam_count, max_range,
                          PolarBeams{angles_deg + i * beam_count, ranges + i * beam_count, max_range}));
    }
    return total;
}

InsertStats ScanInserter::insert_endpoint_scans(LogOddsGrid& grid, const PointsView& origins,
                                                const PointsView& endpoints, const OffsetsView& offsets,
                                                double max_range) {
    const char* fn = "insert_endpoint_scans";
    check_max_range(max_range, fn);
    check_offsets(offsets, origins.rows(), endpoints.rows(), fn);
    for (Eigen::Index i = 0; i < origins.rows(); ++i) {
        const ScanArgs args{fn, i};
        check_origin(grid.geometry(), origins.row(i).transpose(), args);
        check_endpoints(endpoints, offsets[i], offsets[i + 1], args);
    }
    long long most_beams = 0;
    for (Eigen::Index i = 0; i < origins.rows(); ++i) most_beams = std::max<long long>(most_beams, offsets[i + 1] - offsets[i]);
    require_scratch(grid.geometry(), max_range, most_beams, fn);
    const GridGeometry& g = grid.geometry();
    InsertStats total;
    for (Eigen::Index i = 0; i < origins.rows(); ++i) {
        const Vector2 origin = origins.row(i).transpose();
        const Eigen::Index first = offsets[i];
        add(total, insert(grid, origin, offsets[i + 1] - first, max_range, [&](long long k) {
                return endpoint_beam(g, origin, Vector2(endpoints(first + k, 0), endpoints(first + k, 1)), max_range);
            }));
    }
    return total;
}

}  // namespace gridnav
