// The memory limit: requests beyond it are refused before anything is allocated, with the amount
// needed and the limit in the message; the limit can be set and restored.
#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "gridnav/beam_fan.hpp"
#include "gridnav/distance_transform.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/planner.hpp"
#include "gridnav/scan_insertion.hpp"

using namespace gridnav;

namespace {

// Sets a limit for one test case and restores the default afterwards.
struct LimitFor {
    explicit LimitFor(std::uint64_t bytes) { set_memory_limit(bytes); }
    ~LimitFor() { set_memory_limit(0); }
};

std::string refusal(void (*f)()) {
    try {
        f();
    } catch (const MemoryLimitError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("format_bytes gives three significant digits in decimal units") {
    CHECK(format_bytes(512) == "512 B");
    CHECK(format_bytes(4e12) == "4.00 TB");
    CHECK(format_bytes(12.6e9) == "12.6 GB");
    CHECK(format_bytes(999.6e6) == "1.00 GB");
    CHECK(format_bytes(250e3) == "250 kB");
}

TEST_CASE("parse_bytes reads a number with an optional decimal unit and refuses anything else") {
    CHECK(parse_bytes("4096", "x") == 4096u);
    CHECK(parse_bytes("8GB", "x") == 8'000'000'000u);
    CHECK(parse_bytes("512 mb", "x") == 512'000'000u);
    CHECK(parse_bytes("1.5e9", "x") == 1'500'000'000u);
    for (const char* bad : {"", "abc", "0", "-1GB", "8 GiB", "inf", "nan"}) {
        CHECK_THROWS_WITH_AS(parse_bytes(bad, "GRIDNAV_MEMORY_LIMIT"), doctest::Contains("GRIDNAV_MEMORY_LIMIT"),
                             std::invalid_argument);
    }
}

TEST_CASE("the default limit is half the physical memory unless the environment sets it") {
    const std::uint64_t physical = physical_memory_bytes();
    REQUIRE(physical > 0);
    if (std::getenv("GRIDNAV_MEMORY_LIMIT") == nullptr) CHECK(default_memory_limit() == physical / 2);
    set_memory_limit(12345);
    CHECK(memory_limit() == 12345u);
    set_memory_limit(0);
    CHECK(memory_limit() == default_memory_limit());
}

TEST_CASE("grids beyond the limit are refused with what they need and the limit") {
    const LimitFor limit(1'000'000);
    const std::string log_odds = refusal([] { LogOddsGrid g(GridGeometry(1000, 1000, 1.0, 0.0, 0.0)); });
    CHECK(log_odds == "LogOddsGrid: a 1000 x 1000 grid needs 4.00 MB of memory; the limit is 1.00 MB "
                      "(gridnav.set_memory_limit or GRIDNAV_MEMORY_LIMIT)");
    CHECK(refusal([] { OccupancyGrid g(GridGeometry(1000, 1001, 1.0, 0.0, 0.0)); }).find("1.00 MB of memory") !=
          std::string::npos);
    // Just under the limit is allowed.
    CHECK_NOTHROW(OccupancyGrid(GridGeometry(1000, 1000, 1.0, 0.0, 0.0)));
    const OccupancyGrid small(GridGeometry(500, 500, 1.0, 0.0, 0.0));
    CHECK(refusal([] {
              const OccupancyGrid g(GridGeometry(500, 500, 1.0, 0.0, 0.0));
              distance_transform(g);
          }).find("distance_transform: the distance transform of a 500 x 500 grid needs 2.00 MB") == 0);
}

TEST_CASE("a per-scan window of scratch beyond the limit is refused before the grid changes") {
    set_memory_limit(0);
    LogOddsGrid grid(GridGeometry(2000, 2000, 1.0, 0.0, 0.0));
    const LimitFor limit(4'000'000);
    ScanInserter inserter(SensorModel::constant(0.9, -0.7), InsertMode::PerScan);
    const double angle = 0.0, range = 5.0;
    CHECK_NOTHROW(inserter.insert_polar(grid, Vector2(1000.5, 1000.5), &angle, &range, 1, 100.0));
    const LogOddsMatrix before = grid.data();
    CHECK_THROWS_WITH_AS(inserter.insert_polar(grid, Vector2(1000.5, 1000.5), &angle, &range, 1, 1e9),
                         doctest::Contains("the working memory of a scan of 1 beams reaching 1000000000"),
                         MemoryLimitError);
    CHECK(grid.data() == before);
    // Per-beam insertion keeps no scratch.
    ScanInserter per_beam(SensorModel::constant(0.9, -0.7), InsertMode::PerBeam);
    CHECK_NOTHROW(per_beam.insert_polar(grid, Vector2(1000.5, 1000.5), &angle, &range, 1, 1e9));
}

TEST_CASE("a planner whose iteration budget alone could outgrow the limit is refused at construction") {
    const OccupancyGrid grid(GridGeometry(100, 100, 1.0, 0.0, 0.0));
    const LimitFor limit(100'000'000);
    PlannerOptions o;
    o.max_iterations = 1'000'000'000;
    o.time_limit_s = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH_AS(Planner(grid, o), doctest::Contains("Planner: a tree of max_iterations + 1 = 1000000001 vertices needs"),
                         MemoryLimitError);
    o.planner = PlannerType::AnyAngle;  // no tree
    CHECK_NOTHROW(Planner(grid, o));
    o.planner = PlannerType::Rrt;
    o.max_iterations = 10'000;
    CHECK_NOTHROW(Planner(grid, o));
    // A time limit may end the run first: the budget is then no reason to refuse the planner.
    o.max_iterations = 1'000'000'000'000;
    o.time_limit_s = 0.01;
    CHECK_NOTHROW(Planner(grid, o));
}

TEST_CASE("a tree that outgrows the limit while the clock runs is refused before it grows") {
    const OccupancyGrid grid(GridGeometry(100, 100, 1.0, 0.0, 0.0));
    const LimitFor limit(100'000);
    PlannerOptions o;
    o.planner = PlannerType::RrtStar;
    o.keep_running = true;
    o.max_iterations = 100'000;
    o.time_limit_s = 600.0;
    o.step = 2.0;
    const Planner planner(grid, o);
    CHECK_THROWS_WITH_AS(planner.plan(Vector2(1.5, 1.5), Vector2(98.5, 98.5)),
                         doctest::Contains("Planner.plan: growing a tree of 512 vertices needs"), MemoryLimitError);
}

TEST_CASE("a beam fan refuses scans and simulation outputs beyond the limit") {
    const LimitFor limit(1'000'000);
    CHECK_THROWS_AS(BeamFan(100'000, 1.0, 10.0), MemoryLimitError);
    const BeamFan fan(13, 15.0, 10.0);
    CHECK_THROWS_WITH_AS(fan.require_output_memory(10'000), doctest::Contains("the ranges of 10000 scans of 13 beams"),
                         MemoryLimitError);
    CHECK_NOTHROW(fan.require_output_memory(1'000));
}
