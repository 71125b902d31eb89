// Batch calls in the core: insert_scans, insert_endpoint_scans and BeamFan::simulate_many equal a
// loop of single calls, and validate everything before the first update.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/beam_fan.hpp"
#include "gridnav/direction.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"

using namespace gridnav;

namespace {

const SensorModel kModel{0.9f, -0.7f};
constexpr double kMaxRange = 40.0;

OccupancyGrid random_world(const GridGeometry& g, std::mt19937_64& rng, int obstacles) {
    OccupancyGrid world(g);
    std::uniform_real_distribution<double> x(g.origin_x(), g.origin_x() + g.width() * g.resolution());
    std::uniform_real_distribution<double> y(g.origin_y(), g.origin_y() + g.height() * g.resolution());
    std::uniform_real_distribution<double> size(1.0, 12.0);
    for (int i = 0; i < obstacles; ++i) {
        const double x0 = x(rng), y0 = y(rng);
        world.add_rectangle(x0, y0, x0 + size(rng) * g.resolution(), y0 + size(rng) * g.resolution());
    }
    return world;
}

// S polar scans of B beams from free points: simulated ranges, with some made up (short, beyond
// max_range, infinite) so that hits, misses and shared cells all occur.
struct PolarScans {
    Points2 origins;
    std::vector<double> angles, ranges;
    long long beams;
};

PolarScans random_polar_scans(const OccupancyGrid& world, std::mt19937_64& rng, int scans, int beams) {
    const GridGeometry& g = world.geometry();
    std::uniform_real_distribution<double> x(g.origin_x(), g.origin_x() + g.width() * g.resolution());
    std::uniform_real_distribution<double> y(g.origin_y(), g.origin_y() + g.height() * g.resolution());
    std::uniform_real_distribution<double> heading(0.0, 360.0), unit(0.0, 1.0);
    const BeamFan fan(beams, 360.0 / beams, kMaxRange);
    PolarScans s{Points2(scans, 2), {}, {}, beams};
    for (int i = 0; i < scans;) {
        const double ox = x(rng), oy = y(rng);
        if (!world.is_free_point(ox, oy)) continue;
        const double h = heading(rng);
        const std::vector<double> a = fan.angles_deg(h), r = fan.simulate(world, ox, oy, h);
        for (int k = 0; k < beams; ++k) {
            const double u = unit(rng);
            s.angles.push_back(a[k]);
            s.ranges.push_back(u < 0.1 ? unit(rng) * kMaxRange : u < 0.15 ? kMaxRange * 1.5 : r[k]);
        }
        s.origins.row(i++) << ox, oy;
    }
    return s;
}

// The same beams as endpoints, ragged: scan i keeps a random number of them (0 for some scans).
// Every fifth endpoint is moved exactly onto a cell boundary of the canonical grid (half-integers).
struct EndpointScans {
    Points2 origins, endpoints;
    Offsets offsets;
};

EndpointScans as_endpoint_scans(const PolarScans& p, std::mt19937_64& rng) {
    std::uniform_int_distribution<long long> keep(0, p.beams);
    EndpointScans e{p.origins, Points2(0, 2), Offsets(p.origins.rows() + 1)};
    std::vector<Vector2> ends;
    e.offsets[0] = 0;
    for (Eigen::Index i = 0; i < p.origins.rows(); ++i) {
        const long long n = i % 7 == 3 ? 0 : keep(rng);
        for (long long k = 0; k < n; ++k) {
            const long long j = i * p.beams + k;
            const double r = std::isfinite(p.ranges[j]) ? p.ranges[j] : 2 * kMaxRange;
            Vector2 end = p.origins.row(i).transpose() + direction_from_degrees(p.angles[j]) * r;
            if (j % 5 == 0) end.x() = std::floor(end.x()) + 0.5;
            ends.push_back(end);
        }
        e.offsets[i + 1] = static_cast<std::int64_t>(ends.size());
    }
    e.endpoints.resize(static_cast<Eigen::Index>(ends.size()), 2);
    for (std::size_t k = 0; k < ends.size(); ++k) e.endpoints.row(static_cast<Eigen::Index>(k)) = ends[k].transpose();
    return e;
}

void add(InsertStats& total, const InsertStats& s) {
    total.free_updates += s.free_updates;
    total.occupied_updates += s.occupied_updates;
}

// Runs `call`, which must throw std::invalid_argument, and returns its message.
std::string message_of(const std::function<void()>& call) {
    try {
        call();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    FAIL("no std::invalid_argument");
    return "";
}

}  // namespace

TEST_CASE("insert_scans equals a loop of insert_polar calls, cell for cell and in stats") {
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(8080);
    const OccupancyGrid world = random_world(g, rng, 300);
    const PolarScans s = random_polar_scans(world, rng, 60, 48);
    for (InsertMode mode : {InsertMode::PerScan, InsertMode::PerBeam}) {
        CAPTURE(insert_mode_name(mode));
        LogOddsGrid batch(g), loop(g);
        ScanInserter a(kModel, mode), b(kModel, mode);
        const InsertStats got = a.insert_scans(batch, s.origins, s.angles.data(), s.ranges.data(), s.beams, kMaxRange);
        InsertStats want;
        for (Eigen::Index i = 0; i < s.origins.rows(); ++i) {
            add(want, b.insert_polar(loop, s.origins.row(i).transpose(), s.angles.data() + i * s.beams,
                                     s.ranges.data() + i * s.beams, s.beams, kMaxRange));
        }
        CHECK(batch.data() == loop.data());
        CHECK(got.free_updates == want.free_updates);
        CHECK(got.occupied_updates == want.occupied_updates);
        CHECK(want.occupied_updates > 100);
        CHECK(want.free_updates > 10 * want.occupied_updates);
    }
}

TEST_CASE("insert_endpoint_scans equals a loop of insert_endpoints calls on ragged scans") {
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(4343);
    const OccupancyGrid world = random_world(g, rng, 300);
    const EndpointScans e = as_endpoint_scans(random_polar_scans(world, rng, 50, 40), rng);
    REQUIRE(e.endpoints.rows() > 500);
    for (InsertMode mode : {InsertMode::PerScan, InsertMode::PerBeam}) {
        CAPTURE(insert_mode_name(mode));
        LogOddsGrid batch(g), loop(g);
        ScanInserter a(kModel, mode), b(kModel, mode);
        const InsertStats got = a.insert_endpoint_scans(batch, e.origins, e.endpoints, e.offsets, kMaxRange);
        InsertStats want;
        for (Eigen::Index i = 0; i < e.origins.rows(); ++i) {
            const Points2 mine = e.endpoints.middleRows(e.offsets[i], e.offsets[i + 1] - e.offsets[i]);
            add(want, b.insert_endpoints(loop, e.origins.row(i).transpose(), mine, kMaxRange));
        }
        CHECK(batch.data() == loop.data());
        CHECK(got.free_updates == want.free_updates);
        CHECK(got.occupied_updates == want.occupied_updates);
        CHECK(want.occupied_updates > 100);
    }
    // An empty batch is valid and changes nothing.
    LogOddsGrid grid(g);
    Offsets zero(1);
    zero[0] = 0;
    const InsertStats none = ScanInserter(kModel, InsertMode::PerScan)
                                 .insert_endpoint_scans(grid, Points2(0, 2), Points2(0, 2), zero, kMaxRange);
    CHECK(none.free_updates + none.occupied_updates == 0);
    CHECK((grid.data().array() == 0.0f).all());
}

TEST_CASE("a bad polar scan anywhere in a batch leaves the grid untouched; the error names it") {
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(77);
    const OccupancyGrid world = random_world(g, rng, 100);
    const PolarScans good = random_polar_scans(world, rng, 9, 12);
    // A grid that already holds a map, so that "untouched" is not just "all zero".
    LogOddsGrid grid(g);
    ScanInserter ins(kModel, InsertMode::PerScan);
    ins.insert_scans(grid, good.origins, good.angles.data(), good.ranges.data(), good.beams, kMaxRange);
    const LogOddsMatrix before = grid.data();
    struct Breakage {
        const char* name;
        std::function<void(PolarScans&, long long scan)> apply;
        std::string expect;  // with {i} for the scan index
    };
    const Breakage breakages[] = {
        {"origin outside", [](PolarScans& s, long long i) { s.origins.row(i) << 1200.0, 5.0; },
         "insert_scans: origins[{i}] = (1200, 5) lies outside the 1000 x 1000 grid"},
        {"origin nan", [](PolarScans& s, long long i) { s.origins(i, 1) = NAN; }, "insert_scans: origins[{i}] = ("},
        {"negative range", [](PolarScans& s, long long i) { s.ranges[i * s.beams + 3] = -1.5; },
         "insert_scans: ranges[{i}, 3] = -1.5 must be >= 0 (+inf for a miss)"},
        {"nan range", [](PolarScans& s, long long i) { s.ranges[i * s.beams + 11] = NAN; },
         "insert_scans: ranges[{i}, 11] = nan"},
        {"infinite angle", [](PolarScans& s, long long i) { s.angles[i * s.beams] = -INFINITY; },
         "insert_scans: angles_deg[{i}, 0] = -inf must be finite"},
    };
    for (const Breakage& b : breakages) {
        for (long long scan : {0LL, 4LL, 8LL}) {
            CAPTURE(b.name);
            CAPTURE(scan);
            PolarScans bad = good;
            b.apply(bad, scan);
            const std::string msg = message_of([&] {
                ins.insert_scans(grid, bad.origins, bad.angles.data(), bad.ranges.data(), bad.beams, kMaxRange);
            });
            std::string expect = b.expect;
            expect.replace(expect.find("{i}"), 3, std::to_string(scan));
            CHECK(msg.rfind(expect, 0) == 0);
            CHECK(grid.data() == before);
        }
    }
    for (double max_range : {0.0, -3.0, static_cast<double>(NAN)}) {
        const std::string msg = message_of([&] {
            ins.insert_scans(grid, good.origins, good.angles.data(), good.ranges.data(), good.beams, max_range);
        });
        CHECK(msg.find("insert_scans: max_range must be > 0, got ") == 0);
        CHECK(grid.data() == before);
    }
    CHECK(message_of([&] {
              ins.insert_scans(grid, good.origins, good.angles.data(), good.ranges.data(), good.beams, 0.0);
          }) == "insert_scans: max_range must be > 0, got 0");
}

TEST_CASE("a bad endpoint scan anywhere in a batch leaves the grid untouched; the error names it") {
    const GridGeometry g = test::canonical_geometry();
    std::mt19937_64 rng(78);
    const OccupancyGrid world = random_world(g, rng, 100);
    const EndpointScans good = as_endpoint_scans(random_polar_scans(world, rng, 9, 12), rng);
    LogOddsGrid grid(g);
    ScanInserter ins(kModel, InsertMode::PerBeam);
    ins.insert_endpoint_scans(grid, good.origins, good.endpoints, good.offsets, kMaxRange);
    const LogOddsMatrix before = grid.data();
    for (long long scan : {0LL, 5LL, 8LL}) {
        CAPTURE(scan);
        EndpointScans bad = good;
        bad.origins.row(scan) << -3.0, 17.0;
        CHECK(message_of([&] { ins.insert_endpoint_scans(grid, bad.origins, bad.endpoints, bad.offsets, kMaxRange); }) ==
              "insert_endpoint_scans: origins[" + std::to_string(scan) + "] = (-3, 17) lies outside the 1000 x 1000 grid");
        CHECK(grid.data() == before);
        if (good.offsets[scan + 1] == good.offsets[scan]) continue;  // a scan without beams
        bad = good;
        const long long row = good.offsets[scan + 1] - 1;  // the scan's last endpoint
        bad.endpoints(row, 0) = INFINITY;
        CHECK(message_of([&] { ins.insert_endpoint_scans(grid, bad.origins, bad.endpoints, bad.offsets, kMaxRange); }) ==
              "insert_endpoint_scans: endpoints[" + std::to_string(row) + "] (scan " + std::to_string(scan) +
                  ") = (inf, " + format_number(good.endpoints(row, 1)) + ") must be finite");
        CHECK(grid.data() == before);
    }
}

TEST_CASE("ragged offsets are validated: length, start, order and end") {
    const GridGeometry g = test::canonical_geometry();
    LogOddsGrid grid(g);
    ScanInserter ins(kModel, InsertMode::PerScan);
    Points2 origins(3, 2), ends(5, 2);
    origins << 100, 100, 200, 200, 300, 300;
    ends << 110, 100, 100, 90, 300, 310, 290, 300, 300, 280;  // all within max range of (300, 300)
    auto offsets = [](std::vector<std::int64_t> v) { return Offsets(Eigen::Map<const Offsets>(v.data(), v.size())); };
    auto msg = [&](const Offsets& off) {
        return message_of([&] { ins.insert_endpoint_scans(grid, origins, ends, off, kMaxRange); });
    };
    CHECK(msg(offsets({0, 2, 5})) == "insert_endpoint_scans: offsets has 3 values, need one per scan and one more: 4");
    CHECK(msg(offsets({0, 2, 3, 4, 5})) == "insert_endpoint_scans: offsets has 5 values, need one per scan and one more: 4");
    CHECK(msg(offsets({1, 2, 3, 5})) == "insert_endpoint_scans: offsets[0] = 1 must be 0");
    CHECK(msg(offsets({0, 3, 2, 5})) == "insert_endpoint_scans: offsets[2] = 2 < offsets[1] = 3: offsets must not decrease");
    CHECK(msg(offsets({0, 2, 3, 4})) == "insert_endpoint_scans: offsets[3] = 4 must equal the number of endpoints, 5");
    CHECK(msg(offsets({0, 2, 3, 6})) == "insert_endpoint_scans: offsets[3] = 6 must equal the number of endpoints, 5");
    CHECK((grid.data().array() == 0.0f).all());
    // A valid split, with an empty scan in the middle.
    const InsertStats s = ins.insert_endpoint_scans(grid, origins, ends, offsets({0, 2, 2, 5}), kMaxRange);
    CHECK(s.occupied_updates == 5);
}

TEST_CASE("single-scan calls name their function, argument and value") {
    LogOddsGrid grid(test::canonical_geometry());
    ScanInserter ins(kModel, InsertMode::PerScan);
    const double angles[2] = {0.0, 10.0}, ranges[2] = {10.0, -0.25};
    CHECK(message_of([&] { ins.insert_polar(grid, Vector2(100, 100), angles, ranges, 2, 50.0); }) ==
          "insert_scan: ranges[1] = -0.25 must be >= 0 (+inf for a miss)");
    CHECK(message_of([&] { ins.insert_polar(grid, Vector2(1000.5, 100), angles, ranges, 2, 50.0); }) ==
          "insert_scan: origin = (1000.5, 100) lies outside the 1000 x 1000 grid");
    Points2 ends(2, 2);
    ends << 110, 100, NAN, 3;
    CHECK(message_of([&] { ins.insert_endpoints(grid, Vector2(100, 100), ends, 50.0); }) ==
          "insert_scan_endpoints: endpoints[1] = (nan, 3) must be finite");
    CHECK(message_of([&] { ins.insert_endpoints(grid, Vector2(100, 100), ends, NAN); }) ==
          "insert_scan_endpoints: max_range must be > 0, got nan");
    CHECK((grid.data().array() == 0.0f).all());
}

TEST_CASE("BeamFan::simulate_many equals simulate pose by pose and checks every pose first") {
    const OccupancyGrid world = test::canonical_world();
    const BeamFan fan(13, 15.0, 50.0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> xy(1.0, 999.0), h(-180.0, 540.0);
    Poses3 poses(200, 3);
    for (Eigen::Index i = 0; i < poses.rows();) {
        const double x = xy(rng), y = xy(rng);
        if (!world.is_free_point(x, y)) continue;
        poses.row(i++) << x, y, h(rng);
    }
    poses.row(7) << 215, 215, test::compass(135);  // the canonical corner pose: exact diagonals
    const std::vector<double> many = fan.simulate_many(world, poses);
    REQUIRE(many.size() == 200u * 13u);
    int hits = 0;
    for (Eigen::Index i = 0; i < poses.rows(); ++i) {
        const std::vector<double> one = fan.simulate(world, poses(i, 0), poses(i, 1), poses(i, 2));
        for (int k = 0; k < 13; ++k) {
            REQUIRE(many[i * 13 + k] == one[k]);  // bit for bit, infinities included
            hits += std::isfinite(one[k]);
        }
    }
    CHECK(hits > 20);
    Poses3 bad = poses;
    bad.row(150) << 500.2, 1001.0, 0.0;
    CHECK(message_of([&] { fan.simulate_many(world, bad); }) ==
          "BeamFan.simulate_many: poses[150] position (500.2, 1001) lies outside the world (1000 x 1000 grid)");
    bad.row(3) << 10, 10, NAN;
    CHECK(message_of([&] { fan.simulate_many(world, bad); }) == "BeamFan.simulate_many: poses[3] = (10, 10, nan) must be finite");
    CHECK(fan.simulate_many(world, Poses3(0, 3)).empty());
}
