#pragma once
// The certified collision check of a robot's footprint on an occupancy grid: a pose, a segment of a
// curve or a whole curve (arcs, straight pieces, turns in place) is free only when every point the
// footprint covers on the way stays off every occupied cell and inside the map. Never optimistic:
// what it calls free is free. A pose and a straight piece are tested exactly; an arc or a turn in
// place is tested on a region that contains its swept area and reaches at most a stated bound
// beyond it (docs/footprint-check.md gives the proof).
//
// Sets are closed: a footprint that touches an occupied cell's boundary, or the map's, collides.
// Everything outside the map counts as occupied.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridnav/footprint.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// What a check cost, added up over the checks it is passed to: the convex polygons tested (one per
// pose, per straight piece, per piece of an arc or a turn) and the cell rows looked up for them.
struct FootprintCheckCost {
    long long polygons = 0;
    long long rows = 0;
};

class FootprintChecker {
public:
    // Reads the grid once (a row prefix sum of its occupied cells): later changes to `grid` are not
    // seen; build a new checker for them. `tolerance` (world units, finite, > 0) bounds how far the
    // region tested for each piece of an arc or a turn in place may bulge beyond the hull of the
    // footprint at the piece's two ends. Throws std::invalid_argument for a bad tolerance, and
    // MemoryLimitError when the prefix sum (4 (width + 1) height bytes) exceeds the memory limit.
    FootprintChecker(const OccupancyGrid& grid, Footprint footprint, double tolerance);

    const GridGeometry& geometry() const { return geometry_; }
    const Footprint& footprint() const { return footprint_; }
    double tolerance() const { return tolerance_; }

    // Exact: the footprint's polygon placed at `pose` meets no occupied cell and stays inside the
    // map. False for a non-finite pose. Never throws.
    bool pose_free(const Pose2& pose, FootprintCheckCost* cost = nullptr) const;
    // pose_free of `count` poses given as rows (x, y, yaw) of `poses` (3 count doubles), written
    // to free_out[0 .. count).
    void poses_free(const double* poses, std::size_t count, bool* free_out, FootprintCheckCost* cost = nullptr) const;

    // The footprint driven along `segment` from `from` meets no occupied cell: a straight piece
    // exactly (the hull of its two end copies is its swept area); an arc or a turn in place by
    // pieces whose tested polygons contain the area they sweep (see grown_piece). A zero-length
    // segment is its pose. False for a non-finite pose. Throws std::invalid_argument for a
    // non-finite length, or an arc whose radius is not finite and > 0 (Straight and TurnInPlace
    // ignore the radius).
    bool segment_free(const Pose2& from, const CurveSegment& segment, FootprintCheckCost* cost = nullptr) const;
    // Every segment of the curve in turn, from its start; stops at the first collision. A curve
    // without segments is its start pose. Throws like segment_free.
    bool curve_free(const Curve& curve, FootprintCheckCost* cost = nullptr) const;

    // How segment_free splits an arc or a turn in place: into `pieces` equal turns of `piece_turn`
    // radians each (of the whole turn, or of one full turn where the segment turns further: a
    // second time around sweeps nothing new), each tested as the hull of its two end copies grown by
    // `growth` = R (1 - cos(piece_turn / 2)) <= tolerance, R the largest distance of a footprint
    // vertex from the centre of the rotation. One piece with zero growth for a straight segment.
    struct Pieces {
        int pieces = 1;
        double piece_turn = 0.0;
        double growth = 0.0;
    };
    Pieces pieces(const CurveSegment& segment) const;

    // The convex polygons (counter-clockwise, world units) that segment_free tests for `segment`
    // from `from`, in order: for drawing and for tests. Throws like segment_free.
    std::vector<std::vector<Vector2>> segment_polygons(const Pose2& from, const CurveSegment& segment) const;

    // Exact: a convex polygon (vertices in order, either orientation, world units) meets no
    // occupied cell and stays inside the map. The check every other one ends in. False for a
    // non-finite vertex or fewer than 3 vertices.
    bool polygon_free(const std::vector<Vector2>& polygon, FootprintCheckCost* cost = nullptr) const;

private:
    bool polygon_free(const Vector2* polygon, std::size_t n, FootprintCheckCost* cost) const;
    // Calls visit(polygon) for each polygon segment_free tests, in order, until visit returns false;
    // returns false when it did.
    template <class Visit>
    bool for_each_polygon(const Pose2& from, const CurveSegment& segment, Visit&& visit) const;

    GridGeometry geometry_;
    Footprint footprint_;
    double tolerance_;
    // prefix_[iy * (width + 1) + ix]: the occupied cells of row iy left of column ix.
    std::vector<std::int32_t> prefix_;
};

}  // namespace gridnav
