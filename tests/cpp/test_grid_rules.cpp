// Rules that live in one place: which cells a box covers, when a cell is known, the names of the
// insertion modes, and how error messages print numbers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "canonical_world.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/scan_insertion.hpp"

using namespace gridnav;

TEST_CASE("format_number prints the shortest text that reads back as the same value") {
    CHECK(format_number(0.0) == "0");
    CHECK(format_number(-0.0) == "-0");
    CHECK(format_number(1200.0) == "1200");
    CHECK(format_number(0.1) == "0.1");
    CHECK(format_number(-1.5) == "-1.5");
    CHECK(format_number(1e-7) == "1e-07");
    CHECK(format_number(123456789012.0) == "123456789012");
    CHECK(format_number(1e20) == "1e+20");
    CHECK(format_number(1.5e-6) == "1.5e-06");
    CHECK(format_number(0.000125) == "0.000125");
    CHECK(format_number(1.0 / 3.0) == "0.3333333333333333");
    CHECK(format_number(0.1 + 0.2) == "0.30000000000000004");
    CHECK(format_number(INFINITY) == "inf");
    CHECK(format_number(-INFINITY) == "-inf");
    CHECK(format_number(static_cast<double>(NAN)).find("nan") != std::string::npos);
    // Floats read back as floats: the canonical model prints as written.
    CHECK(format_number(0.9f) == "0.9");
    CHECK(format_number(-0.7f) == "-0.7");
    CHECK(format_point(1200, 5) == "(1200, 5)");
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 2000; ++i) {
        const double v = u(rng) * std::pow(10.0, static_cast<int>(i % 40) - 20);
        REQUIRE(std::strtod(format_number(v).c_str(), nullptr) == v);
    }
}

TEST_CASE("one table names the insertion modes; both spellings parse") {
    CHECK(std::size(kInsertModeNames) == 2);
    for (const InsertModeName& n : kInsertModeNames) {
        CHECK(parse_insert_mode(n.name, "test") == n.mode);
        CHECK(std::string(insert_mode_name(n.mode)) == n.name);
        std::string underscored = n.name;
        underscored[underscored.find('-')] = '_';
        CHECK(parse_insert_mode(underscored, "test") == n.mode);
    }
    CHECK(std::string(insert_mode_name(InsertMode::PerScan)) == "per-scan");
    CHECK(std::string(insert_mode_name(InsertMode::PerBeam)) == "per-beam");
    try {
        parse_insert_mode("sideways", "insert_scan");
        FAIL("no exception");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()) == "insert_scan: mode must be 'per-scan' or 'per-beam', got 'sideways'");
    }
    CHECK_THROWS_AS(parse_insert_mode("PER-SCAN", "f"), std::invalid_argument);
    CHECK_THROWS_AS(parse_insert_mode("", "f"), std::invalid_argument);
}

TEST_CASE("a cell is known exactly when it differs from the prior, everywhere that asks") {
    const GridGeometry g(7, 5, 0.5, -1.0, 2.0);
    const float prior = 0.3f;
    LogOddsGrid grid(g, prior);
    grid.set_log_odds(Cell{1, 1}, 2.0f);
    grid.set_log_odds(Cell{2, 1}, -2.0f);
    grid.set_log_odds(Cell{3, 1}, std::nextafter(prior, 1.0f));  // the nearest float above: known
    grid.set_log_odds(Cell{4, 1}, prior);                         // written back to the prior: unknown
    CHECK(grid.is_known(Cell{1, 1}));
    CHECK(grid.is_known(Cell{3, 1}));
    CHECK(!grid.is_known(Cell{4, 1}));
    CHECK(!grid.is_known(Cell{0, 0}));
    CHECK_THROWS_AS(grid.is_known(Cell{7, 0}), std::out_of_range);

    std::vector<double> p(static_cast<std::size_t>(g.cell_count()));
    std::unique_ptr<bool[]> known(new bool[static_cast<std::size_t>(g.cell_count())]);
    grid.fill_probabilities(p.data());
    grid.fill_known_mask(known.get());
    long long known_count = 0;
    for (int iy = 0; iy < g.height(); ++iy) {
        for (int ix = 0; ix < g.width(); ++ix) {
            const long long i = g.linear_index(Cell{ix, iy});
            CHECK(p[i] == grid.probability(Cell{ix, iy}));
            CHECK(known[i] == grid.is_known(Cell{ix, iy}));
            known_count += known[i];
        }
    }
    CHECK(known_count == 3);
    CHECK(p[g.linear_index(Cell{1, 1})] == doctest::Approx(1.0 / (1.0 + std::exp(-2.0))));

    // Thresholding for a planner asks the same rule: only the three known cells follow their values.
    const OccupancyGrid occ = OccupancyGrid::from_log_odds(grid, 0.5, UnknownPolicy::Occupied);
    CHECK(occ.occupied(Cell{1, 1}));
    CHECK(!occ.occupied(Cell{2, 1}));
    CHECK(occ.occupied(Cell{3, 1}));  // known, and p > 0.5 since the prior is above 0
    CHECK(occ.occupied(Cell{4, 1}));  // unknown, so the policy
    const OccupancyGrid free = OccupancyGrid::from_log_odds(grid, 0.5, UnknownPolicy::Free);
    CHECK(free.occupied_count() == 2);  // (1, 1) and (3, 1); the prior cells, 0.57 > 0.5, are unknown
}

TEST_CASE("cells_in_box: the cells whose centres lie in the closed box, clipped, and what they cover") {
    const GridGeometry canon = test::canonical_geometry();
    const CellBox square = canon.cells_in_box(250, 250, 500, 500);
    CHECK(square == CellBox{249, 249, 499, 499});
    CHECK(square.cell_count() == 251LL * 251LL);
    const WorldBox cover = canon.covered_box(square);
    CHECK(cover.x_min == 249.5);
    CHECK(cover.y_min == 249.5);
    CHECK(cover.x_max == 500.5);
    CHECK(cover.y_max == 500.5);
    // Between two centres: no cell. Beyond the grid: clipped, or nothing.
    CHECK(canon.cells_in_box(250.2, 250.2, 250.8, 250.8).empty());
    CHECK(canon.cells_in_box(-50, -50, 1e300, 3) == CellBox{0, 0, 999, 2});
    CHECK(canon.cells_in_box(1200, 5, 1300, 6).empty());
    CHECK(canon.cells_in_box(-1e300, -1e300, -1e299, 5).empty());
    CHECK(canon.cells_in_box(7, 9, 7, 9) == CellBox{6, 8, 6, 8});  // a degenerate box on a centre
    CHECK(CellBox{}.empty());
    CHECK(CellBox{}.cell_count() == 0);
    CHECK_THROWS_AS(canon.cells_in_box(5, 5, 4, 6), std::invalid_argument);
    CHECK_THROWS_AS(canon.cells_in_box(NAN, 5, 4, 6), std::invalid_argument);
    try {
        OccupancyGrid(canon).add_rectangle(0, 0, INFINITY, 1);
        FAIL("no exception");
    } catch (const std::invalid_argument& e) {
        CHECK(std::string(e.what()).rfind("OccupancyGrid.add_rectangle: bounds must be finite", 0) == 0);
    }

    // Against a brute force over the cell centres, on an offset grid of an awkward resolution.
    const GridGeometry g(40, 30, 0.37, 0.3, -1.7);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> x(-2.0, 16.5), y(-4.0, 10.5), len(0.0, 6.0);
    int nonempty = 0;
    for (int n = 0; n < 500; ++n) {
        const double x0 = x(rng), y0 = y(rng), x1 = x0 + len(rng), y1 = y0 + len(rng);
        const CellBox c = g.cells_in_box(x0, y0, x1, y1);
        OccupancyGrid world(g);
        const long long count = world.add_rectangle(x0, y0, x1, y1);
        CHECK(count == c.cell_count());
        long long brute = 0;
        for (int iy = 0; iy < g.height(); ++iy) {
            for (int ix = 0; ix < g.width(); ++ix) {
                const Vector2 m = g.cell_center(Cell{ix, iy});
                const bool in = m.x() >= x0 && m.x() <= x1 && m.y() >= y0 && m.y() <= y1;
                const bool in_box = !c.empty() && ix >= c.ix0 && ix <= c.ix1 && iy >= c.iy0 && iy <= c.iy1;
                CHECK(in_box == world.occupied(Cell{ix, iy}));
                // The centre of a cell, computed in double, may lie within rounding of a bound.
                if (in != in_box) {
                    CHECK((std::abs(m.x() - x0) < 1e-12 || std::abs(m.x() - x1) < 1e-12 ||
                           std::abs(m.y() - y0) < 1e-12 || std::abs(m.y() - y1) < 1e-12));
                }
                brute += in;
            }
        }
        if (!c.empty()) {
            ++nonempty;
            const WorldBox b = g.covered_box(c);
            CHECK(b.x_min == doctest::Approx(0.3 + c.ix0 * 0.37));
            CHECK(b.x_max == doctest::Approx(0.3 + (c.ix1 + 1) * 0.37));
            CHECK(b.y_max - b.y_min == doctest::Approx((c.iy1 - c.iy0 + 1) * 0.37));
        }
    }
    CHECK(nonempty > 300);
}
