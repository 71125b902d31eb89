// Cross-validation against OctoMap on real laser scans: 80 consecutive scans of the Intel Research
// Lab log (14,400 beams; tests/data/intel_scans_200_279.txt, written from the log by gridnav's own
// CARMEN reader) into a gridnav LogOddsGrid and an octomap::OcTree, both at 5 cm, with gridnav's
// per-scan endpoint insertion and OctoMap's insertPointCloud and the same sensor model.
//
// Both libraries get the same numbers: OctoMap takes float points, so every coordinate is rounded to
// float once and gridnav gets those floats as doubles. The grid's origin lies on whole metres, a
// boundary of OctoMap's keys (test::covering_grid), so that each gridnav cell is one OctoMap key.
// What still differs is arithmetic and one rule, and the test accounts for every cell in which the
// maps differ. Scan by scan it compares the cells each library updates (gridnav's from the
// grid's change, OctoMap's from its own computeUpdate, which insertPointCloud applies), and puts
// every cell that differs down to one of these reasons, recomputed from the beam's geometry:
//   (a) boundary endpoint: a hit whose endpoint lies exactly on a cell boundary. gridnav ends the
//       beam in the cell it enters there (docs/conventions.md), OctoMap in coordToKey's cell, the one
//       with the larger index: two cells for a beam moving toward smaller coordinates on that axis,
//       at most one (the cell before the end, left unfreed by OctoMap's float length test) otherwise.
//   (b) near corner: the beam passes within float rounding of a cell corner (OctoMap normalises the
//       direction and measures distances in float, gridnav in double), so the two walks step around
//       the corner on different sides: the cells beside that corner.
//   (c) max range: a beam whose length is within float rounding of max_range (hit for one library,
//       miss for the other), or a miss whose cut point at max_range (OctoMap computes it in float)
//       lies within float rounding of a cell boundary: the cells around that point.
// A differing cell with none of these reasons is unexplained, and there must be none. The final maps
// are then compared cell by cell: the same known cells and log-odds except in cells that differed in
// some scan. Clamping is matched and as wide as OctoMap can store it, so that a difference in one
// scan is not hidden by a clamp later.
#include <doctest/doctest.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "gridnav/beam_walk.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"
#include "gridnav/traversal.hpp"
#include "octomap_plane.hpp"
#include "real_scan_file.hpp"

using namespace gridnav;

namespace {

constexpr double kResolution = 0.05;
constexpr float kPlaneZ = 0.025f;  // the middle of one layer of keys
// OctoMap's float direction moves its distances to the next x and y boundary by about 1e-7 of the
// distance travelled (float's rounding is 6e-8); a corner closer than this, relative to the
// distance, is a near tie that float and double may break differently (margin about 8x).
constexpr double kNearTieRelative = 1e-6;
// How far OctoMap's float cut point at max_range, and its float length, can lie from the exact ones:
// half a float ulp of a coordinate below 64 m (3.8e-6 m) plus max_range times the float direction's
// relative error (30 m x 1.2e-7 = 3.6e-6 m); margin about 2.7x. The same bound serves a hit's length.
constexpr double kRangeTolerance = 2e-5;

// OctoMap keeps log-odds in float and clamps them; these are about its widest bounds: log-odds -690.8
// and +34.5 (it takes probabilities, and 1 - 1e-15 is close to the largest below 1). 80 scans of
// misses reach -56, never the lower one; the upper one takes 39 hits more than its misses outweigh,
// in both libraries alike (gridnav's grid is clamped at the same floats).
constexpr double kWideClampMinProbability = 1e-300;
constexpr double kWideClampMaxProbability = 1.0 - 1e-15;

Vector2 as_float(double x, double y) {
    return Vector2(static_cast<double>(static_cast<float>(x)), static_cast<double>(static_cast<float>(y)));
}
octomap::point3d to_octomap(const Vector2& p) {
    return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), kPlaneZ);
}

enum class Update : std::uint8_t { None = 0, Free = 1, Occupied = 2 };

// An OcTree at 5 cm addressed in gridnav's cells: a key is the cell index plus a fixed offset.
class RealPlane {
public:
    explicit RealPlane(const GridGeometry& g) : tree_(kResolution), g_(g) {
        tree_.setProbHit(test::kOctomapProbHit);
        tree_.setProbMiss(test::kOctomapProbMiss);
        tree_.setClampingThresMin(kWideClampMinProbability);
        tree_.setClampingThresMax(kWideClampMaxProbability);
        const octomap::OcTreeKey k = tree_.coordToKey(to_octomap(Vector2(g.origin_x(), g.origin_y())));
        offset_x_ = static_cast<int>(k[0]);
        offset_y_ = static_cast<int>(k[1]);
        z_key_ = k[2];
    }
    octomap::OcTree& tree() { return tree_; }
    const octomap::OcTree& tree() const { return tree_; }
    bool in_plane(const octomap::OcTreeKey& k) const { return k[2] == z_key_; }
    Cell cell_of(const octomap::OcTreeKey& k) const {
        return Cell{static_cast<int>(k[0]) - offset_x_, static_cast<int>(k[1]) - offset_y_};
    }
    Cell cell_of(const Vector2& p) const { return cell_of(tree_.coordToKey(to_octomap(p))); }
    LogOddsGrid matching_grid() const {
        return LogOddsGrid(g_, 0.0f, tree_.getClampingThresMinLog(), tree_.getClampingThresMaxLog());
    }
    SensorModel matching_model() const { return SensorModel::constant(tree_.getProbHitLog(), tree_.getProbMissLog()); }

private:
    octomap::OcTree tree_;
    GridGeometry g_;
    int offset_x_ = 0, offset_y_ = 0;
    octomap::key_type z_key_ = 0;
};

// The cells one beam updates, as each library decides them (free cells, then a hit's end cell).
struct BeamCells {
    std::vector<Cell> free;
    bool hit = false;
    Cell end;
};

BeamCells gridnav_beam(const GridGeometry& g, const Vector2& o, const Vector2& e, double max_range) {
    BeamCells b;
    walk_beam(g, o, endpoint_beam(g, o, e, max_range), [&](const CellWalker& w) { b.free.push_back(w.cell()); },
              [&](const CellWalker& w) {
                  b.hit = true;
                  b.end = w.cell();
              });
    return b;
}

// What OccupancyOcTreeBase::computeUpdate does with one point (no bounding box set), for telling
// which beam touched a cell; the per-scan sets themselves come from computeUpdate.
BeamCells octomap_beam(const RealPlane& plane, const Vector2& o, const Vector2& e, double max_range,
                       octomap::KeyRay& ray) {
    const octomap::OcTree& tree = plane.tree();
    const octomap::point3d origin = to_octomap(o), p = to_octomap(e);
    BeamCells b;
    if ((p - origin).norm() <= max_range) {
        tree.computeRayKeys(origin, p, ray);
        b.hit = true;
        b.end = plane.cell_of(tree.coordToKey(p));
    } else {
        const octomap::point3d cut = origin + (p - origin).normalized() * static_cast<float>(max_range);
        tree.computeRayKeys(origin, cut, ray);
    }
    for (const octomap::OcTreeKey& k : ray) b.free.push_back(plane.cell_of(k));
    return b;
}

bool chebyshev_within_one(const Cell& a, const Cell& b) { return std::abs(a.ix - b.ix) <= 1 && std::abs(a.iy - b.iy) <= 1; }

bool on_grid_line(double q) { return q == std::floor(q); }

// A grid coordinate's distance to the nearest cell boundary, metres.
double to_nearest_line(double q, double res) { return std::abs(q - std::nearbyint(q)) * res; }

// The near-float decisions of one beam, from its geometry in long double: what reasons (a) to (c)
// can explain, and where.
struct BeamRisks {
    bool boundary_end = false;  // (a) a hit (for either library) ending exactly on a cell boundary
    Cell end_cell;              //     gridnav's end cell (entered_cell)
    std::vector<Cell> boundary_cells;  // the cells the end-cell rules can part: E, and per axis on a
                                       // boundary the cell beyond E (moving down) or before it (up)
    bool range_tie = false;     // (c) length within kRangeTolerance of max_range
    bool cut_near_line = false; // (c) a miss whose max-range point lies within kRangeTolerance of a boundary
    Cell range_cell;            //     the cell of the max-range point (or of the endpoint)
    std::vector<std::array<Cell, 4>> near_corners;  // (b) the four cells around each near tie
};

BeamRisks beam_risks(const GridGeometry& g, const Vector2& o, const Vector2& e, double max_range) {
    BeamRisks r;
    const Vector2 v = e - o;
    const long double length = std::sqrt(static_cast<long double>(v.x()) * v.x() + static_cast<long double>(v.y()) * v.y());
    const double res = g.resolution();
    const bool maybe_hit = length <= max_range + kRangeTolerance;
    r.end_cell = entered_cell(g, o, e);
    const bool on_x = on_grid_line(g.grid_x(e.x())), on_y = on_grid_line(g.grid_y(e.y()));
    r.boundary_end = maybe_hit && (on_x || on_y);
    if (r.boundary_end) {
        r.boundary_cells.push_back(r.end_cell);
        if (on_x) r.boundary_cells.push_back(Cell{r.end_cell.ix + (e.x() < o.x() ? 1 : -1), r.end_cell.iy});
        if (on_y) r.boundary_cells.push_back(Cell{r.end_cell.ix, r.end_cell.iy + (e.y() < o.y() ? 1 : -1)});
    }
    r.range_tie = std::abs(length - static_cast<long double>(max_range)) <= kRangeTolerance;
    const Vector2 d = v / static_cast<double>(length);
    const Vector2 cut = o + d * max_range;
    r.range_cell = g.world_to_cell(cut.x(), cut.y());
    r.cut_near_line = length > max_range - kRangeTolerance && (to_nearest_line(g.grid_x(cut.x()), res) <= kRangeTolerance ||
                                                               to_nearest_line(g.grid_y(cut.y()), res) <= kRangeTolerance);
    // The walk up to the beam's end (a cell beyond it: OctoMap overshoots a hit's end cell when its
    // float walk passes beside it), with the distances to the next x and y boundary in long double.
    const long double limit = std::min(length, static_cast<long double>(max_range)) + 2 * res;
    const long double ux = v.x() / length, uy = v.y() / length;
    CellWalker w = make_walker(g, o, d, "beam_risks");
    const int sx = v.x() > 0 ? 1 : -1, sy = v.y() > 0 ? 1 : -1;
    while (w.inside() && w.entry() <= limit) {
        const Cell c = w.cell();
        if (v.x() != 0 && v.y() != 0) {
            const long double bx = g.origin_x() + static_cast<long double>(c.ix + (sx > 0)) * res;
            const long double by = g.origin_y() + static_cast<long double>(c.iy + (sy > 0)) * res;
            const long double tx = (bx - o.x()) / ux, ty = (by - o.y()) / uy;
            if (std::abs(tx - ty) <= kNearTieRelative * std::max(tx, ty)) {
                r.near_corners.push_back({c, Cell{c.ix + sx, c.iy}, Cell{c.ix, c.iy + sy}, Cell{c.ix + sx, c.iy + sy}});
            }
        }
        w.step();
    }
    return r;
}

enum Reason { kBoundaryEnd = 0, kNearCorner = 1, kMaxRange = 2, kUnexplained = 3, kReasons = 4 };
const char* const kReasonNames[kReasons] = {"(a) endpoint on a cell boundary", "(b) near a cell corner",
                                            "(c) at max range", "unexplained"};

Reason classify(const Cell& c, const BeamRisks& r) {
    if (std::find(r.boundary_cells.begin(), r.boundary_cells.end(), c) != r.boundary_cells.end()) return kBoundaryEnd;
    if ((r.range_tie || r.cut_near_line) && (chebyshev_within_one(c, r.range_cell) || chebyshev_within_one(c, r.end_cell))) {
        return kMaxRange;
    }
    for (const auto& corner : r.near_corners) {
        if (std::find(corner.begin(), corner.end(), c) != corner.end()) return kNearCorner;
    }
    return kUnexplained;
}

struct RunCounts {
    long long scans = 0, beams = 0, hits = 0, misses = 0, no_returns = 0;
    // Beams at risk of each reason, over every beam of the run.
    long long boundary_beams = 0, range_beams = 0, near_ties = 0;
    // Scan by scan: cell updates compared (the union of both libraries' updates per scan) and those
    // that differ, by reason.
    long long updates_compared = 0;
    std::array<long long, kReasons> differing_updates{};
    // The final maps.
    long long cells_compared = 0, identical = 0, zero_nodes = 0;
    long long outside = 0;             // OctoMap updates or nodes off the plane or outside the grid
    long long unexpected_updates = 0;  // a scan's change in a gridnav cell other than l_occ or l_free
    long long known_only_gridnav = 0, known_only_octomap = 0;  // (zero-valued nodes aside)
    std::array<long long, kReasons> differing_cells{};
    long long unaccounted_final = 0;  // differ at the end without a difference in any scan
    long long end_cell_mismatches = 0;  // off-boundary hits whose end cell the two place differently
};

// snap_to_boundaries: move every hit's endpoint along x onto the nearest cell boundary that float
// holds exactly (x a multiple of 0.25 m, where x / 0.05 is a whole number in both libraries'
// arithmetic), so that reason (a) is exercised on real geometry; the log itself has no such endpoint.
RunCounts cross_validate(const test::RealScans& scans, double max_range, bool snap_to_boundaries = false) {
    const GridGeometry g = test::covering_grid(scans, max_range, kResolution);
    RealPlane plane(g);
    // The key of the grid's origin corner is cell (0, 0): the grid's cells are OctoMap's keys.
    REQUIRE(plane.cell_of(Vector2(g.origin_x(), g.origin_y())) == Cell{0, 0});
    REQUIRE(plane.cell_of(g.cell_center(Cell{3, 7})) == Cell{3, 7});
    LogOddsGrid grid = plane.matching_grid();
    const SensorModel model = plane.matching_model();
    ScanInserter inserter(model, InsertMode::PerScan);
    // A second grid whose change in one scan is that scan's updates: no clamping, back to 0 after.
    LogOddsGrid scratch(g, 0.0f, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
    ScanInserter scratch_inserter(model, InsertMode::PerScan);

    RunCounts n;
    const long long cells = g.cell_count();
    std::vector<Update> mine(cells, Update::None), theirs(cells, Update::None);
    std::vector<std::uint8_t> differs_now(cells, 0), differed_ever(cells, 0);
    std::vector<std::int8_t> first_reason(cells, -1), reason(cells, -1);
    std::vector<long long> touched;
    octomap::KeyRay ray;
    for (long long s = 0; s < scans.scan_count(); ++s) {
        const Vector2 o = as_float(scans.origins(s, 0), scans.origins(s, 1));
        const long long beams = scans.beams_of(s);
        Points2 ends(beams, 2);
        octomap::Pointcloud cloud;
        for (long long k = 0; k < beams; ++k) {
            const long long b = scans.first_beam(s) + k;
            ends.row(k) = as_float(scans.ends(b, 0), scans.ends(b, 1)).transpose();
            if (snap_to_boundaries && (ends.row(k).transpose() - o).norm() <= max_range) {
                ends(k, 0) = std::nearbyint(ends(k, 0) * 4.0) / 4.0;
            }
            cloud.push_back(to_octomap(ends.row(k).transpose()));
            const bool hit = (ends.row(k).transpose() - o).norm() <= max_range;
            ++(hit ? n.hits : n.misses);
            n.no_returns += scans.no_return[b];
        }
        n.beams += beams;
        ++n.scans;

        // This scan's updates in each library.
        scratch_inserter.insert_endpoints(scratch, o, ends, max_range);
        const CellBox box = g.cells_in_box(o.x() - max_range - kResolution, o.y() - max_range - kResolution,
                                           o.x() + max_range + kResolution, o.y() + max_range + kResolution);
        touched.clear();
        for (int iy = box.iy0; iy <= box.iy1; ++iy) {
            for (int ix = box.ix0; ix <= box.ix1; ++ix) {
                float& v = scratch.data()(iy, ix);
                if (v == 0.0f) continue;
                const long long i = g.linear_index(Cell{ix, iy});
                n.unexpected_updates += v != model.l_occ && v != model.l_free;
                mine[i] = v == model.l_occ ? Update::Occupied : Update::Free;
                touched.push_back(i);
                v = 0.0f;
            }
        }
        octomap::KeySet free_keys, occupied_keys;
        plane.tree().computeUpdate(cloud, to_octomap(o), free_keys, occupied_keys, max_range);
        for (const auto* set : {&free_keys, &occupied_keys}) {
            for (const octomap::OcTreeKey& k : *set) {
                const Cell c = plane.cell_of(k);
                if (!plane.in_plane(k) || !g.contains(c)) {
                    ++n.outside;
                    continue;
                }
                const long long i = g.linear_index(c);
                if (mine[i] == Update::None && theirs[i] == Update::None) touched.push_back(i);
                theirs[i] = set == &occupied_keys ? Update::Occupied : Update::Free;
            }
        }
        // The maps themselves, through each library's own call.
        inserter.insert_endpoints(grid, o, ends, max_range);
        plane.tree().insertPointCloud(cloud, to_octomap(o), max_range);

        std::vector<long long> differing;
        for (long long i : touched) {
            ++n.updates_compared;
            if (mine[i] != theirs[i]) {
                differing.push_back(i);
                differs_now[i] = 1;
            }
        }
        // Every beam's risks, for the bounds and the reasons.
        std::vector<BeamRisks> risks;
        risks.reserve(beams);
        for (long long k = 0; k < beams; ++k) {
            const Vector2 e = ends.row(k).transpose();
            risks.push_back(beam_risks(g, o, e, max_range));
            const BeamRisks& r = risks.back();
            n.boundary_beams += r.boundary_end;
            n.range_beams += r.range_tie || r.cut_near_line;
            n.near_ties += static_cast<long long>(r.near_corners.size());
            // An off-boundary hit's end cell is the same in both: gridnav's entered_cell, OctoMap's coordToKey.
            if ((e - o).norm() <= max_range && !r.boundary_end && r.end_cell != plane.cell_of(e)) ++n.end_cell_mismatches;
        }
        if (!differing.empty()) {
            // Each differing cell gets the first reason (in kReasonNames' order) that one of the beams
            // touching it in either library has there.
            for (long long k = 0; k < beams; ++k) {
                const Vector2 e = ends.row(k).transpose();
                for (const BeamCells& b : {gridnav_beam(g, o, e, max_range), octomap_beam(plane, o, e, max_range, ray)}) {
                    auto consider = [&](const Cell& c) {
                        if (!g.contains(c)) return;
                        const long long i = g.linear_index(c);
                        if (!differs_now[i]) return;
                        const std::int8_t r = static_cast<std::int8_t>(classify(c, risks[k]));
                        if (reason[i] < 0 || r < reason[i]) reason[i] = r;
                    };
                    for (const Cell& c : b.free) consider(c);
                    if (b.hit) consider(b.end);
                }
            }
            for (long long i : differing) {
                const Reason best = reason[i] < 0 ? kUnexplained : static_cast<Reason>(reason[i]);
                ++n.differing_updates[best];
                if (first_reason[i] < 0) first_reason[i] = static_cast<std::int8_t>(best);
                differed_ever[i] = 1;
                reason[i] = -1;
            }
        }
        for (long long i : touched) {
            mine[i] = theirs[i] = Update::None;
            differs_now[i] = 0;
        }
    }

    // The final maps: every OctoMap node against its gridnav cell, and every known gridnav cell.
    std::vector<std::uint8_t> has_node(cells, 0);
    for (auto it = plane.tree().begin_leafs(), end = plane.tree().end_leafs(); it != end; ++it) {
        const octomap::OcTreeKey k = it.getKey();
        const Cell c = plane.cell_of(k);
        if (it.getDepth() != plane.tree().getTreeDepth() || !plane.in_plane(k) || !g.contains(c)) {
            ++n.outside;
            continue;
        }
        const long long i = g.linear_index(c);
        has_node[i] = 1;
        ++n.cells_compared;
        const float ref = it->getLogOdds();
        const float value = grid.data().data()[i];
        n.known_only_octomap += ref != 0.0f && value == grid.prior_log_odds();
        if (value == ref) {
            ++n.identical;
            n.zero_nodes += ref == 0.0f;
        } else if (differed_ever[i]) {
            ++n.differing_cells[first_reason[i]];
        } else {
            ++n.unaccounted_final;
        }
    }
    for (long long i = 0; i < cells; ++i) {
        if (has_node[i] || grid.data().data()[i] == grid.prior_log_odds()) continue;
        ++n.cells_compared;
        ++n.known_only_gridnav;
        if (differed_ever[i]) {
            ++n.differing_cells[first_reason[i]];
        } else {
            ++n.unaccounted_final;
        }
    }
    return n;
}

std::string report(const RunCounts& n, double max_range, const char* what) {
    std::ostringstream m;
    m << "real scans (" << what << ", " << n.scans << " scans, " << n.beams << " beams, max range " << max_range << " m): "
      << n.hits << " hits, " << n.misses << " misses (" << n.no_returns << " no-return readings); beams at risk: "
      << n.boundary_beams << " ending on a boundary, " << n.near_ties << " near ties at corners, " << n.range_beams
      << " at max range.\n  per scan: " << n.updates_compared << " cell updates compared, differing:";
    for (int r = 0; r < kReasons; ++r) m << " " << kReasonNames[r] << " " << n.differing_updates[r] << ";";
    long long differ = 0;
    for (long long v : n.differing_cells) differ += v;
    m << "\n  final maps: " << n.cells_compared << " cells compared, " << n.identical << " identical (" << n.zero_nodes
      << " of them OctoMap nodes back at log-odds 0, unknown to gridnav by its rule), " << differ << " differ ("
      << n.known_only_gridnav << " known to gridnav only, " << n.known_only_octomap << " to OctoMap only):";
    for (int r = 0; r < kReasons; ++r) m << " " << kReasonNames[r] << " " << n.differing_cells[r] << ";";
    m << " " << n.unaccounted_final << " without a difference in any scan";
    return m.str();
}

}  // namespace

TEST_CASE("octomap cross-validation on real scans: every differing cell has a reason") {
    const test::RealScans scans = test::read_real_scans(test::test_data_file("intel_scans_200_279.txt"));
    REQUIRE(scans.scan_count() == 80);
    REQUIRE(scans.beam_count() == 80 * 180);
    // At 30 m every reading of the log is a hit (its largest is 25.4 m) and the no-return readings
    // are misses; at 5 m a quarter of the beams are misses, some of them readings of exactly 5.00 m.
    for (double max_range : {30.0, 5.0}) {
        CAPTURE(max_range);
        const RunCounts n = cross_validate(scans, max_range);
        MESSAGE(report(n, max_range, "Intel log"));
        CHECK(n.hits > 0);
        CHECK(n.misses > 0);
        CHECK(n.outside == 0);
        CHECK(n.unexpected_updates == 0);
        CHECK(n.end_cell_mismatches == 0);
        CHECK(n.differing_updates[kUnexplained] == 0);
        CHECK(n.differing_cells[kUnexplained] == 0);
        CHECK(n.unaccounted_final == 0);
        // Each reason's cells are bounded by the beams at risk of it: an endpoint on a boundary moves
        // two cells; a near tie swaps the two cells beside its corner; a decision at max range moves
        // the one cell whose exit lies there (two at a corner).
        CHECK(n.differing_updates[kBoundaryEnd] <= 2 * n.boundary_beams);
        CHECK(n.differing_updates[kNearCorner] <= 2 * n.near_ties);
        CHECK(n.differing_updates[kMaxRange] <= 2 * n.range_beams);
        // And all of them are rare: at most 1 in 10,000 of the cell updates compared.
        long long differing = 0;
        for (long long v : n.differing_updates) differing += v;
        CHECK(differing * 10000 <= n.updates_compared);
        CHECK(n.cells_compared > 40000);
    }
}

TEST_CASE("octomap cross-validation on real scans: endpoints on cell boundaries differ by the end-cell rule") {
    const test::RealScans scans = test::read_real_scans(test::test_data_file("intel_scans_200_279.txt"));
    const double max_range = 30.0;
    const RunCounts n = cross_validate(scans, max_range, true);
    MESSAGE(report(n, max_range, "Intel log, hits moved onto x boundaries"));
    CHECK(n.boundary_beams == n.hits);
    CHECK(n.outside == 0);
    CHECK(n.unexpected_updates == 0);
    CHECK(n.differing_updates[kUnexplained] == 0);
    CHECK(n.differing_cells[kUnexplained] == 0);
    CHECK(n.unaccounted_final == 0);
    CHECK(n.end_cell_mismatches == 0);
    // About half of the beams move toward smaller x: two cells each where no other beam of the scan
    // covers them; the rest at most one.
    CHECK(n.differing_updates[kBoundaryEnd] > n.hits / 10);
    CHECK(n.differing_updates[kBoundaryEnd] <= 2 * n.boundary_beams);
    CHECK(n.differing_updates[kNearCorner] <= 2 * n.near_ties);
    CHECK(n.differing_updates[kMaxRange] <= 2 * n.range_beams);
}
