// Cross-validation against OctoMap, the reference implementation: gridnav's traversal, per-scan and
// per-beam insertion and clamping must reproduce octomap::OcTree cell for cell in one z-plane.
//
// Both libraries are given the same numbers: coordinates on a lattice that float represents exactly.
// What remains different is arithmetic: OctoMap normalises a ray's direction in float, gridnav in
// double. Where that can flip a decision (a ray passing within float error of a cell corner, an
// endpoint within float error of a cell boundary or of max range), the traversal test counts the
// differences and checks each one is such a near tie; the insertion tests keep their beams clear of
// them so that every cell must agree. One test puts endpoints exactly on cell boundaries, where the
// two libraries' end-cell rules differ by design, and accounts for every cell that differs.
#include <doctest/doctest.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/beam_fan.hpp"
#include "gridnav/beam_walk.hpp"
#include "gridnav/direction.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/traversal.hpp"
#include "octomap_plane.hpp"

using namespace gridnav;
using test::OctomapPlane;

namespace {

// Multiples of 1/1024 below 1024 are exact in float (fewer than 24 significant bits).
constexpr double kLatticeStep = 1.0 / 1024.0;
// Float's relative rounding error is 2^-24 = 6e-8; OctoMap's float direction moves the distances to
// the next x and y boundary by about twice that, relative to the distance travelled. A decision
// closer than this is a near tie that float and double may break differently (margin about 8x).
constexpr double kNearTieRelative = 1e-6;

double lattice(std::mt19937_64& rng, double lo, double hi) {
    std::uniform_int_distribution<long long> u(static_cast<long long>(std::ceil(lo / kLatticeStep)),
                                               static_cast<long long>(std::floor(hi / kLatticeStep)) - 1);
    return u(rng) * kLatticeStep;
}

double round_to(double v, double step) { return std::nearbyint(v / step) * step; }

// True when both coordinates are more than `margin` from a cell boundary of the canonical grid
// (boundaries lie on half-integers).
bool away_from_boundaries(const Vector2& p, double margin) {
    for (double v : {p.x(), p.y()}) {
        const double f = (v + 0.5) - std::floor(v + 0.5);
        if (f <= margin || f >= 1.0 - margin) return false;
    }
    return true;
}

// The distances along the unit direction of `ray` at which the ray from `origin` leaves cell c through
// its next x and its next y boundary (in long double, far finer than either library's arithmetic);
// infinite along an axis.
struct BoundaryDistances {
    long double tx, ty;
    long double exit() const { return std::min(tx, ty); }
    // |tx - ty| relative to the distance travelled: 0 at an exact corner.
    long double relative_gap() const {
        const long double m = std::max(tx, ty);
        return std::isinf(m) ? std::numeric_limits<long double>::infinity() : std::abs(tx - ty) / m;
    }
};

BoundaryDistances boundary_distances(const GridGeometry& g, const Vector2& origin, const Vector2& ray, const Cell& c) {
    const long double len = std::sqrt(static_cast<long double>(ray.x()) * ray.x() + static_cast<long double>(ray.y()) * ray.y());
    auto along = [&](double o, double v, double lo_edge) -> long double {
        if (v == 0.0) return std::numeric_limits<long double>::infinity();
        const long double edge = v > 0.0 ? lo_edge + g.resolution() : lo_edge;
        return (edge - o) / (static_cast<long double>(v) / len);
    };
    return {along(origin.x(), ray.x(), g.origin_x() + c.ix * g.resolution()),
            along(origin.y(), ray.y(), g.origin_y() + c.iy * g.resolution())};
}

// gridnav's free cells of the beam from origin to origin + ray: those it leaves before its length.
std::vector<Cell> gridnav_ray_cells(const GridGeometry& g, const Vector2& origin, const Vector2& ray) {
    const double length = ray.norm();
    std::vector<Cell> out;
    CellWalker w = make_walker(g, origin, ray, "gridnav_ray_cells");
    while (w.inside() && w.exit() <= length) {
        out.push_back(w.cell());
        w.step();
    }
    return out;
}

// The smallest relative corner gap met by the walk of a beam over its first `length` units, ignoring
// exact ties (which both libraries break by the same rule).
long double closest_near_tie(const GridGeometry& g, const Vector2& origin, const Vector2& ray, double length) {
    long double closest = std::numeric_limits<long double>::infinity();
    CellWalker w = make_walker(g, origin, ray, "closest_near_tie");
    while (w.inside() && w.entry() <= length) {
        const long double gap = boundary_distances(g, origin, ray, w.cell()).relative_gap();
        if (gap > 0) closest = std::min(closest, gap);
        w.step();
    }
    return closest;
}

// One leaf per OcTree node against the gridnav cell it stands for.
struct MapComparison {
    long long octomap_nodes = 0;
    long long gridnav_known = 0;     // cells whose log-odds differ from the prior
    long long octomap_only = 0;      // nodes whose gridnav cell is still at the prior
    long long zero_nodes = 0;        // nodes holding exactly 0: known to OctoMap, "unknown" to gridnav
    long long outside = 0;           // nodes off the plane or outside gridnav's grid
    long long value_mismatches = 0;  // |difference| > 1e-6
    double max_abs_diff = 0.0;
};

MapComparison compare_maps(const LogOddsGrid& grid, const OctomapPlane& plane) {
    MapComparison r;
    const octomap::OcTree& tree = plane.tree();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
        ++r.octomap_nodes;
        const octomap::OcTreeKey k = it.getKey();
        const Cell c = plane.cell_of(k);
        if (it.getDepth() != tree.getTreeDepth() || !plane.in_plane(k) || !grid.geometry().contains(c)) {
            ++r.outside;
            continue;
        }
        const float mine = grid.data()(c.iy, c.ix);
        const float ref = it->getLogOdds();
        const double diff = std::abs(static_cast<double>(mine) - ref);
        r.max_abs_diff = std::max(r.max_abs_diff, diff);
        r.value_mismatches += diff > 1e-6;
        if (ref == 0.0f) {
            ++r.zero_nodes;
        } else if (mine == grid.prior_log_odds()) {
            ++r.octomap_only;
        }
    }
    r.gridnav_known = (grid.data().array() != grid.prior_log_odds()).count();
    return r;
}

void check_same_map(const MapComparison& r) {
    CHECK(r.outside == 0);
    CHECK(r.value_mismatches == 0);
    CHECK(r.max_abs_diff <= 1e-6);
    CHECK(r.zero_nodes == 0);
    CHECK(r.octomap_only == 0);
    // Every node stands for a distinct cell, so with no node unknown to gridnav, equal counts mean
    // the same set of known cells.
    CHECK(r.gridnav_known == r.octomap_nodes - r.zero_nodes);
}

// A scan as both libraries take it: gridnav's endpoints (canonical coordinates) and OctoMap's cloud.
struct Scan {
    Vector2 origin;
    Points2 ends;
};

octomap::Pointcloud to_cloud(const Scan& s) {
    octomap::Pointcloud cloud;
    for (Eigen::Index k = 0; k < s.ends.rows(); ++k) cloud.push_back(OctomapPlane::to_octomap(s.ends.row(k).transpose()));
    return cloud;
}

// Insert one scan into both maps, gridnav in `mode`, OctoMap with the call that mode mirrors.
void insert_both(LogOddsGrid& grid, ScanInserter& inserter, InsertMode mode, OctomapPlane& plane, const Scan& s,
                 double max_range) {
    inserter.insert_endpoints(grid, s.origin, s.ends, max_range);
    const octomap::point3d o = OctomapPlane::to_octomap(s.origin);
    if (mode == InsertMode::PerScan) {
        plane.tree().insertPointCloud(to_cloud(s), o, max_range);
    } else {
        for (Eigen::Index k = 0; k < s.ends.rows(); ++k) {
            plane.tree().insertRay(o, OctomapPlane::to_octomap(s.ends.row(k).transpose()), max_range);
        }
    }
}

// Offsets on this lattice keep origin + offset exact in float for canonical origins (multiples of
// 1/2) below 1024, and keep a diagonal's two components equal, so that its corner ties stay exact.
constexpr double kOffsetStep = 1.0 / 16384.0;

// The endpoint OctoMap needs for a beam gridnav simulated: gridnav's range is the entry distance of
// the hit cell, exactly on its boundary, so the endpoint goes to the middle of the beam's chord
// through that cell. A miss gets an endpoint beyond max range.
Vector2 endpoint_for(const GridGeometry& g, const OccupancyGrid& world, const Vector2& origin, double angle_deg,
                     double range, double max_range) {
    const Vector2 d = direction_from_degrees(angle_deg);
    if (!std::isfinite(range)) {
        REQUIRE(away_from_boundaries(origin + d * max_range, 1e-3));
        return origin + Vector2(round_to(d.x() * (max_range + 25.0), kOffsetStep), round_to(d.y() * (max_range + 25.0), kOffsetStep));
    }
    const RayCells r = cast_ray(g, origin, d, max_range, &world);
    REQUIRE(r.hit);
    REQUIRE(r.entry.back() == range);
    const Cell hit = r.cells.back();
    const double exit = static_cast<double>(boundary_distances(g, origin, d, hit).exit());
    const double t = 0.5 * (range + exit);
    const Vector2 end = origin + Vector2(round_to(d.x() * t, kOffsetStep), round_to(d.y() * t, kOffsetStep));
    REQUIRE(g.world_to_cell(end.x(), end.y()) == hit);
    REQUIRE(away_from_boundaries(end, 1e-3));
    return end;
}

std::string mode_label(InsertMode mode) {
    return mode == InsertMode::PerScan ? "per-scan vs insertPointCloud" : "per-beam vs insertRay";
}

struct Pose {
    double x, y, compass_deg;
};

// The nine poses of docs/conventions.md and the default tenth measurement.
const Pose kCanonicalPoses[] = {{210, 300, 90}, {210, 450, 90}, {300, 210, 180}, {450, 210, 180}, {540, 300, 270},
                                {540, 450, 270}, {300, 540, 0},  {450, 540, 0},   {215, 215, 135}, {540, 540, 315}};

}  // namespace

TEST_CASE("octomap cross-validation: the configuration stores the canonical model exactly") {
    OctomapPlane plane;
    CHECK(plane.tree().getProbHitLog() == 0.9f);
    CHECK(plane.tree().getProbMissLog() == -0.7f);
    const SensorModel m = plane.matching_model();
    CHECK(m.l_occ == 0.9f);
    CHECK(m.l_free == -0.7f);
    const LogOddsGrid grid = plane.matching_grid(test::canonical_geometry());
    CHECK(grid.clamp_min() == plane.tree().getClampingThresMinLog());
    CHECK(grid.clamp_max() == plane.tree().getClampingThresMaxLog());
    // The half-cell offset: canonical cell (x, y) is the OctoMap key of the point (x + 1/2, y + 1/2).
    const octomap::OcTreeKey k = plane.tree().coordToKey(OctomapPlane::to_octomap(Vector2(250.49, 249.51)));
    CHECK(plane.cell_of(k) == test::at(250, 250));
}

TEST_CASE("octomap cross-validation: traversal equals OcTree::computeRayKeys on random rays") {
    OctomapPlane plane;
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(4242);
    std::uniform_int_distribution<int> coin(0, 1);
    const int kRays = 10000;
    long long cells = 0;
    int differ = 0;
    long double largest_gap = 0;
    for (int n = 0; n < kRays; ++n) {
        const Vector2 o(lattice(rng, 0.5, 1000.5), lattice(rng, 0.5, 1000.5));
        Vector2 e;
        do {
            // Half long rays across the map, half short ones.
            if (coin(rng)) {
                e = Vector2(lattice(rng, 0.5, 1000.5), lattice(rng, 0.5, 1000.5));
            } else {
                e = Vector2(lattice(rng, std::max(0.5, o.x() - 30), std::min(1000.5, o.x() + 30)),
                            lattice(rng, std::max(0.5, o.y() - 30), std::min(1000.5, o.y() + 30)));
            }
            // An endpoint within float error of a boundary could fall in different cells.
        } while (!away_from_boundaries(e, 2 * kLatticeStep) || e == o);
        REQUIRE(OctomapPlane::exact_in_float(o));
        REQUIRE(OctomapPlane::exact_in_float(e));
        const std::vector<Cell> mine = gridnav_ray_cells(g, o, e - o);
        const std::vector<Cell> ref = plane.ray_cells(o, e);
        cells += static_cast<long long>(ref.size());
        if (mine == ref) continue;
        ++differ;
        // At the first cell where the sequences part, the last common cell's exit must be a near tie.
        std::size_t i = 0;
        while (i < mine.size() && i < ref.size() && mine[i] == ref[i]) ++i;
        REQUIRE(i > 0);
        const long double gap = boundary_distances(g, o, e - o, mine[i - 1]).relative_gap();
        CHECK(gap < kNearTieRelative);
        largest_gap = std::max(largest_gap, gap);
    }
    MESSAGE("traversal: " << kRays << " random rays, " << cells << " cells compared, " << differ
                          << " rays differ, each at a near-corner tie (largest relative gap "
                          << static_cast<double>(largest_gap) << ")");
    // About one ray in a thousand passes within float error of a corner: a bound ten times that.
    CHECK(differ <= kRays / 100);
}

TEST_CASE("octomap cross-validation: exact corner and axis rays agree exactly, ties stepping in y") {
    OctomapPlane plane;
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(777);
    int rays = 0, ties = 0;
    long long cells = 0;
    for (int n = 0; n < 4000; ++n) {
        const int sx = (n & 1) ? -1 : 1, sy = (n & 2) ? -1 : 1;
        const bool axis = (n & 4) != 0;
        Vector2 o, e;
        do {
            o.x() = lattice(rng, 100, 900);
            if (axis) {
                o.y() = lattice(rng, 100, 900);
                const double a = lattice(rng, 1, 90);
                e = (n & 8) ? o + Vector2(sx * a, 0) : o + Vector2(0, sy * a);
            } else {
                // x - y (or x + y) an integer puts the diagonal through cell corners exactly.
                const double k = std::uniform_int_distribution<int>(-50, 50)(rng);
                o.y() = sx == sy ? o.x() + k : 1000.0 + k - o.x();
                const double a = lattice(rng, 1, 90);
                e = o + Vector2(sx * a, sy * a);
            }
        } while (!g.contains_point(e.x(), e.y()) || !away_from_boundaries(e, 2 * kLatticeStep));
        REQUIRE(OctomapPlane::exact_in_float(o));
        REQUIRE(OctomapPlane::exact_in_float(e));
        const std::vector<Cell> mine = gridnav_ray_cells(g, o, e - o);
        const std::vector<Cell> ref = plane.ray_cells(o, e);
        REQUIRE(mine == ref);
        ++rays;
        cells += static_cast<long long>(ref.size());
        for (std::size_t i = 0; i + 1 < mine.size(); ++i) {
            if (boundary_distances(g, o, e - o, mine[i]).relative_gap() == 0) {
                ++ties;
                CHECK(mine[i + 1].iy != mine[i].iy);  // the tie went to y
            }
        }
    }
    MESSAGE("traversal: " << rays << " diagonal and axis rays, " << cells << " cells, " << ties
                          << " exact corner ties, all equal");
    CHECK(ties > 10000);
}

// Every pose's fan holds exact diagonals (beams at 45 degrees from the heading). A diagonal hit's
// endpoint keeps both offsets equal, so OctoMap's ties stay exact and follow the same y-first rule.
// A diagonal miss is cut by OctoMap at max range in float (origin + direction * maxrange), whose two
// coordinates round separately and may tilt the ray off the corners; on the canonical poses they do
// not, which this equality shows (the random scenes keep clear of such beams instead).
TEST_CASE("octomap cross-validation: the canonical scenario maps identically") {
    const GridGeometry g = test::canonical_geometry();
    const OccupancyGrid world = test::canonical_world();
    const BeamFan fan(13, 15.0, 50.0);
    for (InsertMode mode : {InsertMode::PerScan, InsertMode::PerBeam}) {
        const std::string label = mode_label(mode);
        CAPTURE(label);
        OctomapPlane plane;
        LogOddsGrid grid = plane.matching_grid(g);
        ScanInserter polar(plane.matching_model(), mode);
        int hits = 0, misses = 0;
        MapComparison last;
        for (const Pose& p : kCanonicalPoses) {
            const Vector2 origin(p.x, p.y);
            const double heading = test::compass(p.compass_deg);
            const std::vector<double> angles = fan.angles_deg(heading);
            const std::vector<double> ranges = fan.simulate(world, p.x, p.y, heading);
            // gridnav maps the simulated ranges as the canonical run does; OctoMap the equivalent points.
            polar.insert_polar(grid, origin, angles.data(), ranges.data(), fan.beam_count(), fan.max_range());
            Scan s{origin, Points2(fan.beam_count(), 2)};
            for (int k = 0; k < fan.beam_count(); ++k) {
                s.ends.row(k) = endpoint_for(g, world, origin, angles[k], ranges[k], fan.max_range()).transpose();
                REQUIRE(OctomapPlane::exact_in_float(s.ends.row(k).transpose()));
                (std::isfinite(ranges[k]) ? hits : misses) += 1;
            }
            const octomap::point3d o = OctomapPlane::to_octomap(origin);
            if (mode == InsertMode::PerScan) {
                plane.tree().insertPointCloud(to_cloud(s), o, fan.max_range());
            } else {
                for (int k = 0; k < fan.beam_count(); ++k) {
                    plane.tree().insertRay(o, OctomapPlane::to_octomap(s.ends.row(k).transpose()), fan.max_range());
                }
            }
            last = compare_maps(grid, plane);
            check_same_map(last);
        }
        MESSAGE("canonical, " << label << ": " << hits << " hits, " << misses << " misses, " << last.octomap_nodes << " cells compared, max |diff| "
                << last.max_abs_diff << ", zero-valued nodes " << last.zero_nodes);
        CHECK(hits > 0);
        CHECK(misses > 0);
    }
}

namespace {

// A random scene: obstacles in a square region, scans from random free points in it, random beam
// angles. Beams whose float and double results could part are redrawn (and counted).
struct SceneSpec {
    std::uint64_t seed;
    double region_lo, region_hi;  // obstacles and origins lie in [lo, hi]^2
    int obstacles;
    double max_range;
    int scans, beams;
};

struct Scene {
    std::vector<Scan> scans;
    int hits = 0, spurious_hits = 0, misses = 0, redrawn = 0;
};

Scene make_scene(const GridGeometry& g, const SceneSpec& spec) {
    std::mt19937_64 rng(spec.seed);
    OccupancyGrid world(g);
    std::uniform_real_distribution<double> corner(spec.region_lo, spec.region_hi), size(2, 25);
    for (int i = 0; i < spec.obstacles; ++i) {
        const double x = corner(rng), y = corner(rng);
        world.add_rectangle(x, y, x + size(rng), y + size(rng));
    }
    const double max_range = spec.max_range;
    std::uniform_real_distribution<double> angle(0.0, 360.0), unit(0.0, 1.0), beyond(1.1, 2.0);
    Scene scene;
    while (static_cast<int>(scene.scans.size()) < spec.scans) {
        const Vector2 o(lattice(rng, spec.region_lo, spec.region_hi), lattice(rng, spec.region_lo, spec.region_hi));
        if (!world.is_free_point(o.x(), o.y())) continue;
        Scan s{o, Points2(spec.beams, 2)};
        for (int k = 0; k < spec.beams;) {
            const Vector2 d = direction_from_degrees(angle(rng));
            const RayCells r = cast_ray(g, o, d, max_range, &world);
            // One return in five comes from something the world does not hold (noise, a person), so
            // that one beam's end cell is another's free cell and "occupied wins" is exercised.
            const bool spurious = unit(rng) < 0.2;
            double t;
            if (spurious) {
                t = unit(rng) * (r.hit ? r.entry.back() : max_range);
            } else if (r.hit) {
                t = 0.5 * (r.entry.back() + static_cast<double>(boundary_distances(g, o, d, r.cells.back()).exit()));
            } else {
                t = max_range * beyond(rng);
            }
            const Vector2 end(round_to(o.x() + d.x() * t, kLatticeStep), round_to(o.y() + d.y() * t, kLatticeStep));
            const Vector2 ray = end - o;
            const double length = ray.norm();
            // Keep float-vs-double decisions apart: the range test, the end cell, and every corner.
            const bool clear = length > 0 && std::abs(length - max_range) > 1e-3 &&
                               away_from_boundaries(length <= max_range ? end : Vector2(o + ray / length * max_range), 2e-3) &&
                               closest_near_tie(g, o, ray, std::min(length, max_range)) > 10 * kNearTieRelative;
            if (!clear || !g.contains_point(end.x(), end.y())) {
                ++scene.redrawn;
                continue;
            }
            if (length > max_range) {
                ++scene.misses;
            } else {
                ++(spurious ? scene.spurious_hits : scene.hits);
            }
            s.ends.row(k++) = end.transpose();
        }
        scene.scans.push_back(s);
    }
    return scene;
}

}  // namespace

TEST_CASE("octomap cross-validation: random scenes of many scans map identically") {
    const GridGeometry g = test::canonical_geometry();
    // A cluttered corner where scans overlap so much that most cells clamp, and a sparse long-range
    // scene over the whole map.
    const SceneSpec specs[] = {{31337, 60, 340, 40, 40.0, 150, 90}, {4711, 150, 850, 60, 150.0, 25, 120}};
    for (const SceneSpec& spec : specs) {
        const Scene scene = make_scene(g, spec);
        for (InsertMode mode : {InsertMode::PerScan, InsertMode::PerBeam}) {
            const std::string label = mode_label(mode);
            CAPTURE(label);
            CAPTURE(spec.seed);
            OctomapPlane plane;
            LogOddsGrid grid = plane.matching_grid(g);
            ScanInserter inserter(plane.matching_model(), mode);
            MapComparison last;
            for (std::size_t i = 0; i < scene.scans.size(); ++i) {
                insert_both(grid, inserter, mode, plane, scene.scans[i], spec.max_range);
                if (i % 20 == 19 || i + 1 == scene.scans.size()) {
                    last = compare_maps(grid, plane);
                    check_same_map(last);
                }
            }
            const long long clamped = (grid.data().array() == grid.clamp_min()).count() +
                                      (grid.data().array() == grid.clamp_max()).count();
            MESSAGE("random scene (max range " << spec.max_range << "), " << label << ": " << scene.scans.size()
                    << " scans, " << scene.hits << " hits on obstacles, " << scene.spurious_hits << " in free space, "
                    << scene.misses << " misses (" << scene.redrawn << " beams redrawn), " << last.octomap_nodes
                    << " cells compared, " << clamped << " at a clamping bound, max |diff| " << last.max_abs_diff
                    << ", zero-valued nodes " << last.zero_nodes);
            CHECK(scene.hits > 0);
            CHECK(scene.spurious_hits > 0);
            CHECK(scene.misses > 0);
            CHECK(clamped > 0);
        }
    }
}

TEST_CASE("octomap cross-validation: repeated hits and misses saturate at the same values") {
    const GridGeometry g = test::canonical_geometry();
    const OccupancyGrid world = test::canonical_world();
    const Vector2 origin(210, 300);
    const double kSurfaceMaxRange = 50.0, kBehindMaxRange = 60.0;
    // Beams toward the face x = 249.5 (hits) and two steep ones along it (max-range misses). No exact
    // diagonal: OctoMap cuts a miss at max range in float, which can tilt a diagonal off its corners
    // (see the canonical case), and this test is about clamping.
    const std::vector<double> angles = {-80, -30, -20, -10, 0, 10, 20, 30, 80};
    const int beams = static_cast<int>(angles.size());
    // Phase 1 ends on the obstacle face; phase 2 ends 5.5 cells behind it, freeing the former hits.
    Scan surface{origin, Points2(beams, 2)}, behind{origin, Points2(beams, 2)};
    for (int k = 0; k < beams; ++k) {
        const Vector2 d = direction_from_degrees(angles[k]);
        const RayCells r = cast_ray(g, origin, d, kSurfaceMaxRange, &world);
        const double range = r.hit ? r.entry.back() : INFINITY;
        surface.ends.row(k) = endpoint_for(g, world, origin, angles[k], range, kSurfaceMaxRange).transpose();
        const double t = r.hit ? range + 5.5 : kBehindMaxRange + 25.0;
        const Vector2 end = origin + Vector2(round_to(d.x() * t, kOffsetStep), round_to(d.y() * t, kOffsetStep));
        REQUIRE(away_from_boundaries(r.hit ? end : Vector2(origin + d * kBehindMaxRange), 1e-3));
        behind.ends.row(k) = end.transpose();
    }
    const Cell face = test::at(250, 300), path = test::at(230, 300);
    for (InsertMode mode : {InsertMode::PerScan, InsertMode::PerBeam}) {
        const std::string label = mode_label(mode);
        CAPTURE(label);
        OctomapPlane plane;
        LogOddsGrid grid = plane.matching_grid(g);
        ScanInserter inserter(plane.matching_model(), mode);
        const octomap::OcTreeNode* face_node = nullptr;
        for (int n = 0; n < 8; ++n) {
            insert_both(grid, inserter, mode, plane, surface, kSurfaceMaxRange);
            check_same_map(compare_maps(grid, plane));
        }
        // 4 x 0.9 > 3.511 and 3 x -0.7 < -2.00003: eight scans saturate both.
        face_node = plane.tree().search(OctomapPlane::to_octomap(Vector2(250, 300)));
        REQUIRE(face_node != nullptr);
        CHECK(face_node->getLogOdds() == plane.tree().getClampingThresMaxLog());
        CHECK(grid.log_odds(face) == plane.tree().getClampingThresMaxLog());
        CHECK(grid.log_odds(path) == plane.tree().getClampingThresMinLog());
        for (int n = 0; n < 8; ++n) {
            insert_both(grid, inserter, mode, plane, behind, kBehindMaxRange);
            check_same_map(compare_maps(grid, plane));
        }
        face_node = plane.tree().search(OctomapPlane::to_octomap(Vector2(250, 300)));
        REQUIRE(face_node != nullptr);
        CHECK(face_node->getLogOdds() == plane.tree().getClampingThresMinLog());
        CHECK(grid.log_odds(face) == plane.tree().getClampingThresMinLog());
        CHECK(grid.log_odds(test::at(255, 300)) == plane.tree().getClampingThresMaxLog());
    }
}

// Endpoints exactly on a cell boundary: gridnav ends a beam in the cell it enters there (see
// entered_cell in beam_walk.hpp); OctoMap in coordToKey's cell, the one with the larger index. The two
// agree for a beam moving up the axis and differ, by design, by one cell for a beam moving down it:
// OctoMap occupies the cell K = E + 1 the beam is in when it reaches the boundary (and frees the cells
// before K), gridnav frees K and occupies E. So such a beam differs in exactly two cells. A beam moving
// up the axis may differ in one: computeRayKeys stops when the distance to the next boundary exceeds
// the ray's float length, and at an endpoint on a boundary those two are equal up to rounding, so it
// may leave the last cell before E unfreed. Every other cell must agree.
TEST_CASE("octomap cross-validation: endpoints on cell boundaries differ exactly where the rules do") {
    // A corner of the canonical grid, for fresh maps per beam; same origin and resolution.
    const GridGeometry g(320, 320, 1.0, 0.5, 0.5);
    std::mt19937_64 rng(2718);
    std::uniform_int_distribution<int> axis_coin(0, 1), reach(-40, 40);
    int beams = 0, down = 0, up = 0, up_unfreed = 0, redrawn = 0;
    long long cells_compared = 0, cells_differing = 0;
    while (beams < 1500) {
        const Vector2 o(lattice(rng, 60, 260), lattice(rng, 60, 260));
        const int axis = axis_coin(rng);
        const int k = static_cast<int>(std::floor(o[axis] - 0.5)) + reach(rng);  // boundary k lies at k + 0.5
        Vector2 e;
        e[axis] = k + 0.5;
        e[1 - axis] = lattice(rng, o[1 - axis] - 40, o[1 - axis] + 40);
        const double f = (e[1 - axis] + 0.5) - std::floor(e[1 - axis] + 0.5);
        const Vector2 ray = e - o;
        if (e[axis] == o[axis] || f < 1e-3 || f > 1 - 1e-3 || !away_from_boundaries(o, 2 * kLatticeStep) ||
            closest_near_tie(g, o, ray, ray.norm()) < 10 * kNearTieRelative) {
            ++redrawn;
            continue;
        }
        REQUIRE(OctomapPlane::exact_in_float(o));
        REQUIRE(OctomapPlane::exact_in_float(e));
        const double q = axis == 0 ? g.grid_x(e.x()) : g.grid_y(e.y());
        REQUIRE(q == std::floor(q));  // exactly on the boundary, in the grid's arithmetic
        ++beams;

        OctomapPlane plane;
        LogOddsGrid grid = plane.matching_grid(g);
        Points2 ends(1, 2);
        ends.row(0) = e.transpose();
        ScanInserter(plane.matching_model(), InsertMode::PerBeam).insert_endpoints(grid, o, ends, 100.0);
        plane.tree().insertRay(OctomapPlane::to_octomap(o), OctomapPlane::to_octomap(e), 100.0);

        // Both maps as cell -> value; a cell absent from one holds the prior, 0, there.
        std::map<long long, float> ref;
        for (auto it = plane.tree().begin_leafs(), stop = plane.tree().end_leafs(); it != stop; ++it) {
            const Cell c = plane.cell_of(it.getKey());
            REQUIRE(plane.in_plane(it.getKey()));
            REQUIRE(g.contains(c));
            ref[g.linear_index(c)] = it->getLogOdds();
        }
        std::map<long long, std::pair<float, float>> differ;  // index -> (gridnav, octomap)
        for (long long i = 0; i < g.cell_count(); ++i) {
            const float mine = grid.data().data()[i];
            const float theirs = ref.count(i) ? ref[i] : 0.0f;
            cells_compared += grid.is_known_value(mine) || ref.count(i);
            if (mine != theirs) differ[i] = {mine, theirs};
        }
        cells_differing += static_cast<long long>(differ.size());

        const Cell end = entered_cell(g, o, e);
        const Cell octomap_end = plane.cell_of(plane.tree().coordToKey(OctomapPlane::to_octomap(e)));
        const bool moving_down = e[axis] < o[axis];
        Cell step_back = end;  // the cell before E along the boundary's axis
        (axis == 0 ? step_back.ix : step_back.iy) += moving_down ? 1 : -1;
        const float l_free = plane.matching_model().l_free, l_occ = plane.matching_model().l_occ;
        CAPTURE(o.x());
        CAPTURE(o.y());
        CAPTURE(e.x());
        CAPTURE(e.y());
        if (moving_down) {
            ++down;
            // OctoMap's end cell is the one the beam is in on reaching the boundary: the cell before E.
            REQUIRE(octomap_end == step_back);
            REQUIRE(differ.size() == 2);
            const std::pair<float, float> at_k = differ[g.linear_index(step_back)], at_e = differ[g.linear_index(end)];
            CHECK(at_k.first == l_free);
            CHECK(at_k.second == l_occ);
            CHECK(at_e.first == l_occ);
            CHECK(at_e.second == 0.0f);
        } else {
            ++up;
            REQUIRE(octomap_end == end);
            REQUIRE(differ.size() <= 1);
            if (!differ.empty()) {
                ++up_unfreed;
                const auto& [index, values] = *differ.begin();
                CHECK(index == g.linear_index(step_back));
                CHECK(values.first == l_free);
                CHECK(values.second == 0.0f);
            }
        }
    }
    MESSAGE("boundary endpoints vs insertRay: " << beams << " beams (" << redrawn << " redrawn), " << cells_compared
            << " cells compared, " << cells_differing << " differ: 2 for each of the " << down
            << " beams moving down the boundary's axis (the rules differ by design), 1 for " << up_unfreed << " of the "
            << up << " moving up (OctoMap's float length test left the last cell before E unfreed)");
    CHECK(cells_differing == 2LL * down + up_unfreed);
    CHECK(down > 500);
    CHECK(up > 500);
}
