#pragma once
// Walking one beam of a scan over the cells it measures. Scan insertion is built on it, and so is
// anything that must visit exactly the same cells (the benchmarks' traversal floor). A polar beam
// (an angle and a range) ends where its length does; a beam given by its endpoint ends in the cell
// it enters there, decided exactly (entered_cell).
#include <algorithm>
#include <cmath>
#include <limits>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/traversal.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// A beam from a scan's origin: its unit direction and the length that decides its cells (the range
// for a hit, max_range for a miss).
struct Beam {
    Vector2 direction;
    double length;
    bool hit;
};

// A beam of a scan given by its endpoint (endpoint_beam below): a hit also carries the cell it ends
// in, and then that cell, not the length, decides where the walk ends. A miss is a plain Beam. A
// type of its own, not a flag in Beam, so that polar scans compile to the walk without the test.
struct EndpointBeam {
    Beam beam;
    Cell end_cell;  // for a hit: entered_cell() of the endpoint
};

// The cell a beam from `origin` enters at its endpoint `end`, decided from the endpoint's
// coordinates alone.
//
// Why not from distances: the walker's distances to cell boundaries are rounded, and so is
// |end - origin|, so comparing them puts an endpoint that lies exactly on a cell boundary on either
// side of it depending on the rounding of the direction: about half of such endpoints land in the
// wrong cell (tests/cpp/test_endpoint_boundary.cpp counts them), and float32 laser endpoints on
// centimetre cells land exactly on boundaries often enough for that to matter. Exactly: per axis,
// q = (end - grid origin) / resolution as world_to_cell computes it (GridGeometry::grid_x); the index
// is floor(q), except on a boundary (q an integer) when the beam moves toward smaller coordinates on
// that axis (end < origin), where it enters the cell below: floor(q) - 1. A beam moving exactly
// along a boundary (no motion on that axis) keeps the half-open rule, floor(q). An endpoint on a
// cell corner gets both rules at once: the diagonal cell the beam enters there (the walker reaches
// it through the cell beside it in y, its tie rule, and that cell is freed like any other before it).
inline Cell entered_cell(const GridGeometry& g, const Vector2& origin, const Vector2& end) {
    auto index = [](double q, bool decreasing) {
        const double f = std::floor(q);
        return GridGeometry::cell_index(f) - (decreasing && f == q ? 1 : 0);
    };
    return Cell{index(g.grid_x(end.x()), end.x() < origin.x()), index(g.grid_y(end.y()), end.y() < origin.y())};
}

// The beam of a scan given by its endpoint: a hit ending in entered_cell() when |end - origin| <=
// max_range, otherwise a miss cut at max_range by distance (as for a polar scan). A zero-length
// beam ends in the origin's cell; its direction is then irrelevant.
inline EndpointBeam endpoint_beam(const GridGeometry& g, const Vector2& origin, const Vector2& end, double max_range) {
    const Vector2 v = end - origin;
    const double length = v.norm();
    const Vector2 d = length > 0.0 ? Vector2(v / length) : Vector2(1.0, 0.0);
    if (!(length <= max_range)) return EndpointBeam{Beam{d, max_range, false}, Cell{}};
    return EndpointBeam{Beam{d, length, true}, entered_cell(g, origin, end)};
}

// True when every cell the walk can visit lies inside the grid: the beam's bounding box, widened by
// a cell on each side (far more than the walk's rounding on a precise grid), is inside. False for an
// infinite length and on a grid that is not GridGeometry::precise().
inline bool beam_stays_inside(const GridGeometry& g, const Vector2& origin, const Beam& b) {
    // On a grid its coordinates do not resolve, the walk's rounding is not bounded by a cell.
    if (!g.precise() || !(b.length < std::numeric_limits<double>::infinity())) return false;
    const double r = g.resolution();
    const double ex = origin.x() + b.direction.x() * b.length;
    const double ey = origin.y() + b.direction.y() * b.length;
    return std::min(origin.x(), ex) >= g.origin_x() + r && std::max(origin.x(), ex) < g.origin_x() + (g.width() - 1) * r &&
           std::min(origin.y(), ey) >= g.origin_y() + r && std::max(origin.y(), ey) < g.origin_y() + (g.height() - 1) * r;
}

// Calls on_free(walker) on each cell the beam crosses before the cell it is in at its length (the
// cells whose exit distance is <= length), then, for a hit, on_end(walker) on that cell. Cells
// outside the grid are never visited: the walk stops where the beam leaves the grid. The origin must
// lie inside the grid.
template <class OnFree, class OnEnd>
inline void walk_beam(const GridGeometry& g, const Vector2& origin, const Beam& b, OnFree&& on_free, OnEnd&& on_end) {
    CellWalker w(g, origin.x(), origin.y(), b.direction.x(), b.direction.y());
    if (beam_stays_inside(g, origin, b)) {
        // The same walk without the four bounds tests of every step: most beams of a scan need none.
        while (w.exit() <= b.length) {
            on_free(w);
            w.step();
        }
        if (b.hit) on_end(w);
        return;
    }
    while (w.inside()) {
        if (w.exit() > b.length) {
            if (b.hit) on_end(w);
            return;
        }
        on_free(w);
        w.step();
    }
}

// The same for a beam given by its endpoint. A miss walks as above. A hit ends in its end cell E:
// the walker is a monotone 4-connected staircase, so E is |E.ix - o.ix| + |E.iy - o.iy| steps from
// the origin's cell o, and the cells before it are the walk's first that many, whatever the rounding
// of the distances. Near a float tie the walker's staircase may pass beside E rather than through it;
// E is still the end cell, and it is never among the cells before (they are fewer steps from o).
// Each cell of the walk stays within a cell of the box from o to E, so when that box widened by one
// is inside the grid no step needs a bounds test. Where the walk leaves the grid it stops, and a hit
// whose E lies outside has no end cell.
template <class OnFree, class OnEnd>
inline void walk_beam(const GridGeometry& g, const Vector2& origin, const EndpointBeam& eb, OnFree&& on_free,
                      OnEnd&& on_end) {
    const Beam& b = eb.beam;
    if (!b.hit) {
        walk_beam(g, origin, b, on_free, on_end);
        return;
    }
    CellWalker w(g, origin.x(), origin.y(), b.direction.x(), b.direction.y());
    const Cell o = w.cell();
    const Cell e = eb.end_cell;
    const long long steps = std::abs(static_cast<long long>(e.ix) - o.ix) + std::abs(static_cast<long long>(e.iy) - o.iy);
    if (g.precise() && std::min(o.ix, e.ix) >= 1 && std::max(o.ix, e.ix) <= g.width() - 2 &&
        std::min(o.iy, e.iy) >= 1 && std::max(o.iy, e.iy) <= g.height() - 2) {
        for (long long k = 0; k < steps; ++k) {
            on_free(w);
            w.step();
        }
    } else {
        for (long long k = 0; k < steps; ++k) {
            if (!w.inside()) return;
            on_free(w);
            w.step();
        }
        if (!g.contains(e)) return;
    }
    if (w.cell() == e) {
        on_end(w);
    } else {
        // The rare near tie: a walker standing in E (its centre maps back to E for any sane grid).
        const Vector2 c = g.cell_center(e);
        on_end(CellWalker(g, c.x(), c.y(), b.direction.x(), b.direction.y()));
    }
}

}  // namespace gridnav
