// The end cell of a beam given by its endpoint, exactly on cell boundaries: the occupied cell is the
// cell the beam enters there, the free cells are the traversal's cells before it, whatever the
// rounding of the direction.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "gridnav/beam_walk.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"
#include "gridnav/traversal.hpp"

using namespace gridnav;

namespace {

const SensorModel kModel{0.9f, -0.7f};

// The first boundary k, k + 1, ... that a double lies exactly on, and that double.
struct Boundary {
    long long k;
    double at;
};

bool less(const Cell& a, const Cell& b) { return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix; }

// A world coordinate whose grid coordinate, computed as the grid computes it, is exactly the integer
// k: boundary k as world_to_cell sees it. origin + k * res is not always one, so nearby doubles are
// tried. Some boundaries have no double on them at all (about a quarter at these resolutions and
// origins: the doubles near k * res divide to neighbours of k), and give nothing.
std::optional<double> boundary_coordinate(double grid_origin, double resolution, long long k) {
    const double start = grid_origin + static_cast<double>(k) * resolution;
    double up = start, down = start;
    for (int i = 0; i < 256; ++i) {
        if ((up - grid_origin) / resolution == static_cast<double>(k)) return up;
        if ((down - grid_origin) / resolution == static_cast<double>(k)) return down;
        up = std::nextafter(up, INFINITY);
        down = std::nextafter(down, -INFINITY);
    }
    return std::nullopt;
}

Boundary first_boundary_from(double grid_origin, double resolution, long long k);

// A coordinate at least `margin` cells from every boundary (in the grid's own arithmetic).
double off_boundary(std::mt19937_64& rng, double grid_origin, double resolution, double lo_cells, double hi_cells,
                    double margin = 1e-3) {
    std::uniform_real_distribution<double> u(lo_cells, hi_cells);
    for (;;) {
        const double v = grid_origin + u(rng) * resolution;
        const double q = (v - grid_origin) / resolution;
        const double f = q - std::floor(q);
        if (f > margin && f < 1.0 - margin) return v;
    }
}

Boundary first_boundary_from(double grid_origin, double resolution, long long k) {
    for (long long i = k;; ++i) {
        if (const std::optional<double> b = boundary_coordinate(grid_origin, resolution, i)) return Boundary{i, *b};
    }
}

// The oracle for "the cell the beam enters at e", independent of entered_cell's integer test: on an
// axis the beam moves along, the cell of a point a millionth of a cell beyond e in the direction of
// motion, in long double; on an axis it does not move along, the half-open rule.
int entered_index(double o, double e, double grid_origin, double resolution) {
    if (e == o) return static_cast<int>(std::floor((e - grid_origin) / resolution));
    const long double beyond = static_cast<long double>(e) + (e > o ? 1e-6L : -1e-6L) * resolution;
    return static_cast<int>(std::floor((beyond - grid_origin) / static_cast<long double>(resolution)));
}

Cell entered_oracle(const GridGeometry& g, const Vector2& o, const Vector2& e) {
    return Cell{entered_index(o.x(), e.x(), g.origin_x(), g.resolution()),
                entered_index(o.y(), e.y(), g.origin_y(), g.resolution())};
}

struct Expected {
    std::vector<Cell> free;     // in walk order
    std::optional<Cell> end;    // none when the walk leaves the grid first or E lies outside
    bool near_tie;              // the walk stayed inside, but the walker's own next cell is not E
    bool distance_rule_agrees;  // the former rule (exit distance <= |e - o|) ends in E too
};

// The traversal with the direction insertion uses, walked |E - o|_1 steps.
Expected expected_cells(const GridGeometry& g, const Vector2& o, const Vector2& e, const Cell& end) {
    const Vector2 v = e - o;
    const double length = v.norm();
    const Vector2 d = length > 0 ? Vector2(v / length) : Vector2(1.0, 0.0);
    const Cell oc = g.world_to_cell(o.x(), o.y());
    const long long steps =
        std::abs(static_cast<long long>(end.ix) - oc.ix) + std::abs(static_cast<long long>(end.iy) - oc.iy);
    Expected out;
    CellWalker w(g, o.x(), o.y(), d.x(), d.y());
    bool left = false;
    for (long long k = 0; k < steps; ++k) {
        if (!w.inside()) {
            left = true;
            break;
        }
        out.free.push_back(w.cell());
        w.step();
    }
    if (!left && g.contains(end)) out.end = end;
    out.near_tie = !left && w.cell() != end;
    CellWalker old(g, o.x(), o.y(), d.x(), d.y());
    while (old.exit() <= length && std::abs(old.ix() - oc.ix) + std::abs(old.iy() - oc.iy) <= steps + 2) old.step();
    out.distance_rule_agrees = old.cell() == end;
    return out;
}

struct Observed {
    std::vector<Cell> free, occupied;
    int other = 0;  // cells holding anything but the prior, l_free or l_occ
};

Observed observe(const LogOddsGrid& grid) {
    Observed r;
    for (int iy = 0; iy < grid.geometry().height(); ++iy) {
        for (int ix = 0; ix < grid.geometry().width(); ++ix) {
            const float v = grid.data()(iy, ix);
            if (v == kModel.l_free) {
                r.free.push_back(Cell{ix, iy});
            } else if (v == kModel.l_occ) {
                r.occupied.push_back(Cell{ix, iy});
            } else if (v != 0.0f) {
                ++r.other;
            }
        }
    }
    return r;
}

struct Tally {
    int beams = 0, negative = 0, positive = 0, on_x = 0, on_y = 0, corners = 0, outside = 0;
    int near_ties = 0, distance_rule_wrong = 0;  // the latter counts beams with an end cell only
};

// Inserts the single beam o -> e in both modes and checks the cells against the oracle: E the cell
// entered at e, unless the caller knows it.
void check_beam(const GridGeometry& g, const Vector2& o, const Vector2& e, Tally& t,
                std::optional<Cell> known_end = std::nullopt) {
    const Expected want = expected_cells(g, o, e, known_end ? *known_end : entered_oracle(g, o, e));
    std::vector<Cell> want_free = want.free;
    std::sort(want_free.begin(), want_free.end(), less);
    for (InsertMode mode : {InsertMode::PerBeam, InsertMode::PerScan}) {
        LogOddsGrid grid(g);
        ScanInserter ins(kModel, mode);
        Points2 ends(1, 2);
        ends.row(0) = e.transpose();
        const InsertStats s = ins.insert_endpoints(grid, o, ends, 1e9);
        const Observed got = observe(grid);
        CAPTURE(o.x());
        CAPTURE(o.y());
        CAPTURE(e.x());
        CAPTURE(e.y());
        REQUIRE(got.other == 0);
        REQUIRE(got.free == want_free);  // observe() lists cells in the same row-major order
        if (want.end) {
            REQUIRE(got.occupied.size() == 1);
            REQUIRE(got.occupied[0] == *want.end);
        } else {
            REQUIRE(got.occupied.empty());
        }
        CHECK(s.free_updates == static_cast<long long>(want.free.size()));
        CHECK(s.occupied_updates == (want.end ? 1 : 0));
    }
    ++t.beams;
    t.outside += !want.end;
    t.near_ties += want.near_tie;
    t.distance_rule_wrong += want.end && !want.distance_rule_agrees;
}

// The resolutions and grid origins every boundary case is tried on.
struct GridCase {
    double resolution, ox, oy;
};
const GridCase kGrids[] = {{1.0, 0.3, -1.7}, {0.05, 0.3, -1.7}, {0.37, 0.3, -1.7}, {0.1, 0.3, -1.7},
                           {1.0, 0.5, 0.5},  {0.05, 0.0, 0.0},  {0.37, -12.345, 7.77}, {0.1, -3.05, 2.15}};
constexpr int kCells = 80;

}  // namespace

TEST_CASE("an endpoint exactly on a cell boundary ends in the cell the beam enters, both axes and signs") {
    std::mt19937_64 rng(20240917);
    Tally t;
    int no_double = 0;
    for (const GridCase& gc : kGrids) {
        const GridGeometry g(kCells, kCells, gc.resolution, gc.ox, gc.oy);
        std::uniform_int_distribution<int> axis_coin(0, 1), reach(-30, 30);
        for (int n = 0; n < 600; ++n) {
            // Origins anywhere in the grid, so that some beams leave it (the checked walk).
            const Vector2 o(off_boundary(rng, gc.ox, gc.resolution, 0.0, kCells),
                            off_boundary(rng, gc.oy, gc.resolution, 0.0, kCells));
            const bool on_x = axis_coin(rng) == 1;  // endpoint on a vertical boundary x = ox + k * res
            const Cell oc = g.world_to_cell(o.x(), o.y());
            // +1 every other time, so that the origin's own boundaries are drawn from both sides.
            const long long k = (on_x ? oc.ix : oc.iy) + reach(rng) + (n % 2);
            const std::optional<double> b = boundary_coordinate(on_x ? gc.ox : gc.oy, gc.resolution, k);
            if (!b) {
                ++no_double;
                continue;
            }
            const double other_lo = (on_x ? oc.iy : oc.ix) - 30.0, other_hi = (on_x ? oc.iy : oc.ix) + 30.0;
            const double other = off_boundary(rng, on_x ? gc.oy : gc.ox, gc.resolution, other_lo, other_hi);
            const Vector2 e = on_x ? Vector2(*b, other) : Vector2(other, *b);
            REQUIRE((on_x ? g.grid_x(e.x()) : g.grid_y(e.y())) == static_cast<double>(k));
            const bool negative = on_x ? e.x() < o.x() : e.y() < o.y();
            t.negative += negative;
            t.positive += !negative;
            (on_x ? t.on_x : t.on_y) += 1;
            check_beam(g, o, e, t);
        }
    }
    MESSAGE("boundary endpoints: " << t.beams << " (" << t.on_x << " on x boundaries, " << t.on_y << " on y; "
            << t.negative << " entered moving down the axis, " << t.positive << " up), " << t.outside
            << " without an end cell in the grid, " << t.near_ties << " where the walker's staircase passed beside E, "
            << t.distance_rule_wrong << " that the former distance rule put in another cell; " << no_double
            << " boundaries drawn had no double exactly on them");
    CHECK(t.negative > 1000);
    CHECK(t.positive > 1000);
    CHECK(t.outside > 0);
    CHECK(t.outside < t.beams / 2);
    // The reason for the rule: comparing rounded distances gets a good share of these wrong.
    CHECK(t.distance_rule_wrong > t.beams / 20);
}

TEST_CASE("an endpoint exactly on a cell corner ends in the diagonal cell the beam enters") {
    std::mt19937_64 rng(5150);
    Tally t;
    int signs[2][2] = {{0, 0}, {0, 0}};
    for (const GridCase& gc : kGrids) {
        const GridGeometry g(kCells, kCells, gc.resolution, gc.ox, gc.oy);
        std::uniform_int_distribution<int> reach(-25, 25);
        for (int n = 0; n < 200; ++n) {
            // Corners within the grid from here: k in [2, 79] on both axes.
            const Vector2 o(off_boundary(rng, gc.ox, gc.resolution, 27.0, kCells - 27.0),
                            off_boundary(rng, gc.oy, gc.resolution, 27.0, kCells - 27.0));
            const Cell oc = g.world_to_cell(o.x(), o.y());
            const std::optional<double> bx = boundary_coordinate(gc.ox, gc.resolution, oc.ix + reach(rng) + (n % 2));
            const std::optional<double> by = boundary_coordinate(gc.oy, gc.resolution, oc.iy + reach(rng) + (n / 2 % 2));
            if (!bx || !by) continue;
            const Vector2 e(*bx, *by);
            const Cell want = entered_oracle(g, o, e);
            // Both rules at once: below the corner on each axis the beam moves down.
            CHECK(want.ix == static_cast<int>(g.grid_x(e.x())) - (e.x() < o.x() ? 1 : 0));
            CHECK(want.iy == static_cast<int>(g.grid_y(e.y())) - (e.y() < o.y() ? 1 : 0));
            CHECK(entered_cell(g, o, e) == want);
            ++signs[e.x() < o.x()][e.y() < o.y()];
            ++t.corners;
            check_beam(g, o, e, t);
        }
    }
    MESSAGE("corner endpoints: " << t.beams << ", " << t.near_ties << " where the walker passed beside E, "
            << t.distance_rule_wrong << " that the former distance rule put in another cell");
    for (auto& row : signs) {
        for (int count : row) CHECK(count > 100);
    }
    CHECK(t.outside == 0);
}

TEST_CASE("exact diagonals through corners: the end is the diagonal cell, the y-side cell before it is free") {
    // Cells of size 1 centred on integers; a 45-degree beam from a centre passes through every corner.
    const GridGeometry g(40, 40, 1.0, 0.5, 0.5);
    for (int sx : {-1, 1}) {
        for (int sy : {-1, 1}) {
            CAPTURE(sx);
            CAPTURE(sy);
            const Vector2 o(20.0, 20.0);               // centre of cell (19, 19)
            const Vector2 e(20.0 + 4.5 * sx, 20.0 + 4.5 * sy);  // the corner 4.5 cells away on each axis
            const Cell want{19 + (sx > 0 ? 5 : -5), 19 + (sy > 0 ? 5 : -5)};
            REQUIRE(entered_cell(g, o, e) == want);
            Tally t;
            check_beam(g, o, e, t);
            LogOddsGrid grid(g);
            Points2 ends(1, 2);
            ends.row(0) = e.transpose();
            ScanInserter(kModel, InsertMode::PerBeam).insert_endpoints(grid, o, ends, 50.0);
            // Ties step in y first: the cell beside E in y (same column as the cell before) is crossed
            // and freed, the one beside it in x is not touched.
            const Cell before{want.ix - sx, want.iy - sy};
            CHECK(grid.log_odds(before) == kModel.l_free);
            CHECK(grid.log_odds(Cell{before.ix, want.iy}) == kModel.l_free);
            CHECK(grid.log_odds(Cell{want.ix, before.iy}) == 0.0f);
            CHECK(grid.log_odds(want) == kModel.l_occ);
            CHECK(t.near_ties == 0);
        }
    }
}

TEST_CASE("near a corner tie the walker may pass beside E: E is still the occupied cell, never freed") {
    // Endpoints exactly on a vertical boundary and a few ulps off a horizontal one: the beam crosses
    // the horizontal boundary within rounding of its endpoint, so the walker's last step may go in y
    // instead of x. E is decided by the endpoint: the column beyond the vertical boundary, the row
    // the endpoint's y lies in.
    const GridGeometry g(80, 80, 0.1, -3.05, 2.15);
    std::mt19937_64 rng(909);
    std::uniform_int_distribution<int> reach(3, 25), ulps(1, 6), coin(0, 1);
    Tally t;
    for (int n = 0; n < 3000; ++n) {
        const Vector2 o(off_boundary(rng, -3.05, 0.1, 30, 50), off_boundary(rng, 2.15, 0.1, 30, 50));
        const Cell oc = g.world_to_cell(o.x(), o.y());
        const int sx = coin(rng) ? 1 : -1, sy = coin(rng) ? 1 : -1;
        const std::optional<double> bx = boundary_coordinate(-3.05, 0.1, oc.ix + sx * reach(rng) + (sx > 0));
        const std::optional<double> by = boundary_coordinate(2.15, 0.1, oc.iy + sy * reach(rng) + (sy > 0));
        if (!bx || !by) continue;
        // A few ulps short of the horizontal boundary, on the side the beam comes from (past the
        // doubles whose grid coordinate still rounds to the integer).
        const double toward = sy > 0 ? -INFINITY : INFINITY;
        double ey = *by;
        while (g.grid_y(ey) == std::floor(g.grid_y(ey))) ey = std::nextafter(ey, toward);
        for (int i = ulps(rng); i > 1; --i) ey = std::nextafter(ey, toward);
        const Vector2 e(*bx, ey);
        const double qy = g.grid_y(e.y());
        REQUIRE(qy != std::floor(qy));
        const Cell want{static_cast<int>(g.grid_x(e.x())) - (sx < 0), static_cast<int>(std::floor(qy))};
        REQUIRE(entered_cell(g, o, e) == want);
        check_beam(g, o, e, t, want);
    }
    MESSAGE("endpoints within ulps of a corner: " << t.beams << ", the walker passed beside E on " << t.near_ties);
    CHECK(t.beams > 1000);  // the rest drew a boundary with no double on it
    CHECK(t.near_ties > 0);
    CHECK(t.outside == 0);
}

TEST_CASE("a beam moving along a boundary keeps the half-open rule on that axis") {
    const GridGeometry g(60, 60, 0.37, 0.3, -1.7);
    const Boundary bx = first_boundary_from(0.3, 0.37, 20), bx_far = first_boundary_from(0.3, 0.37, 40);
    const Boundary by0 = first_boundary_from(-1.7, 0.37, 30), by1 = first_boundary_from(-1.7, 0.37, 22);
    const double x = bx.at, y0 = by0.at, y1 = by1.at;
    const int col = static_cast<int>(bx.k);  // the larger of the two columns the boundary separates
    for (double from_y : {y0, y1}) {
        const double to_y = from_y == y0 ? y1 : y0;
        const Vector2 o(x, from_y), e(x, to_y);
        // No motion in x: the larger column, as for any point on the boundary.
        const Cell want{col, static_cast<int>(to_y < from_y ? by1.k - 1 : by0.k)};
        CHECK(entered_cell(g, o, e) == want);
        Tally t;
        check_beam(g, o, e, t);
        LogOddsGrid grid(g);
        Points2 ends(1, 2);
        ends.row(0) = e.transpose();
        ScanInserter(kModel, InsertMode::PerScan).insert_endpoints(grid, o, ends, 50.0);
        CHECK(grid.log_odds(want) == kModel.l_occ);
        // Every cell before it is in that column too, one per row crossed.
        const Observed got = observe(grid);
        CHECK(got.free.size() == static_cast<std::size_t>(std::abs(want.iy - (from_y == y0 ? by0.k : by1.k))));
        for (const Cell& c : got.free) CHECK(c.ix == col);
    }
    // Along a horizontal boundary, moving down in x onto a vertical one.
    const Vector2 o(bx_far.at, y0), e(x, y0);
    CHECK(entered_cell(g, o, e) == Cell{col - 1, static_cast<int>(by0.k)});
    Tally t;
    check_beam(g, o, e, t);
}

TEST_CASE("an endpoint on the grid's own edge has no end cell inside: only the cells before are freed") {
    const GridGeometry g(50, 40, 0.1, -3.05, 2.15);
    // The edges lie exactly on doubles here (checked), so each endpoint is on the edge itself.
    const std::optional<double> l = boundary_coordinate(-3.05, 0.1, 0), r = boundary_coordinate(-3.05, 0.1, 50);
    const std::optional<double> b = boundary_coordinate(2.15, 0.1, 0), tp = boundary_coordinate(2.15, 0.1, 40);
    REQUIRE((l && r && b && tp));
    const double left = *l, right = *r, bottom = *b, top = *tp;
    std::mt19937_64 rng(31);
    Tally t;
    int checked = 0;
    for (int n = 0; n < 400; ++n) {
        const Vector2 o(off_boundary(rng, -3.05, 0.1, 0.0, 50.0), off_boundary(rng, 2.15, 0.1, 0.0, 40.0));
        Vector2 e;
        switch (n % 4) {  // the four edges: q = 0 moving down, q = size moving up
            case 0: e = Vector2(left, off_boundary(rng, 2.15, 0.1, 0, 40)); break;
            case 1: e = Vector2(right, off_boundary(rng, 2.15, 0.1, 0, 40)); break;
            case 2: e = Vector2(off_boundary(rng, -3.05, 0.1, 0, 50), bottom); break;
            default: e = Vector2(off_boundary(rng, -3.05, 0.1, 0, 50), top); break;
        }
        REQUIRE(!g.contains(entered_cell(g, o, e)));
        check_beam(g, o, e, t);
        ++checked;
    }
    CHECK(t.outside == checked);
}

TEST_CASE("endpoint beams: misses keep the distance rule, hits carry their cell") {
    const GridGeometry g(100, 100, 1.0, 0.5, 0.5);
    const Vector2 o(10.0, 10.0);
    const EndpointBeam hit = endpoint_beam(g, o, Vector2(40.5, 10.0), 50.0);
    CHECK(hit.beam.hit);
    CHECK(hit.beam.length == 30.5);
    CHECK(hit.end_cell == Cell{40, 9});
    const EndpointBeam miss = endpoint_beam(g, o, Vector2(80.5, 10.0), 50.0);
    CHECK(!miss.beam.hit);
    CHECK(miss.beam.length == 50.0);
    CHECK(miss.beam.direction == Vector2(1.0, 0.0));
    // Zero length: the origin's cell, whatever the direction.
    const EndpointBeam zero = endpoint_beam(g, o, o, 50.0);
    CHECK(zero.beam.hit);
    CHECK(zero.end_cell == g.world_to_cell(o.x(), o.y()));
    LogOddsGrid grid(g);
    Points2 ends(1, 2);
    ends.row(0) = o.transpose();
    const InsertStats s = ScanInserter(kModel, InsertMode::PerBeam).insert_endpoints(grid, o, ends, 50.0);
    CHECK(s.free_updates == 0);
    CHECK(s.occupied_updates == 1);
    CHECK(grid.log_odds(zero.end_cell) == kModel.l_occ);
}

TEST_CASE("float32 endpoints on 5 cm cells: the rule holds where the distance rule fails") {
    // Endpoints as a laser driver delivers them: float32 coordinates. The ones that land exactly on a
    // boundary of a 5 cm grid are collected; their origins (the sensor) are float32 too.
    const GridGeometry g(400, 400, 0.05, 0.0, 0.0);
    std::vector<float> on_boundary;
    for (int k = 1; k < 400; ++k) {
        for (float v : {static_cast<float>(k * 0.05), std::nextafter(static_cast<float>(k * 0.05), 0.0f),
                        std::nextafter(static_cast<float>(k * 0.05), 100.0f)}) {
            const double q = g.grid_x(v);
            if (q == std::floor(q)) on_boundary.push_back(v);
        }
    }
    REQUIRE(on_boundary.size() > 50);
    std::mt19937_64 rng(77);
    std::uniform_int_distribution<std::size_t> pick(0, on_boundary.size() - 1);
    Tally t;
    for (int n = 0; n < 1500; ++n) {
        const Vector2 o(static_cast<float>(off_boundary(rng, 0.0, 0.05, 100, 300)),
                        static_cast<float>(off_boundary(rng, 0.0, 0.05, 100, 300)));
        const float b = on_boundary[pick(rng)];
        const float other = static_cast<float>(off_boundary(rng, 0.0, 0.05, 100, 300));
        const Vector2 e = n % 2 ? Vector2(b, other) : Vector2(other, b);
        if ((e - o).norm() > 15.0 || !g.contains_point(o.x(), o.y())) continue;
        check_beam(g, o, e, t);
    }
    MESSAGE("float32 boundary endpoints at 5 cm: " << t.beams << ", the former distance rule got "
            << t.beams - t.distance_rule_wrong << " right");
    CHECK(t.beams > 200);
    CHECK(t.distance_rule_wrong > t.beams / 20);
}
