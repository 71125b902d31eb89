#include "gridnav/footprint_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "gridnav/convex_polygon.hpp"
#include "gridnav/memory_budget.hpp"

namespace gridnav {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The largest turn of one piece: the sagitta bound needs at most half a turn; a quarter keeps the
// hull of the piece's two copies close to what it sweeps even where the tolerance is loose.
constexpr double kMaxPieceTurn = 0.5 * kPi;
// More pieces than this for one segment is a tolerance far too fine for the segment's size.
constexpr double kMaxPieces = 1e8;

// A few values on the stack, more on the heap: the checks run in a planner's inner loop, where a
// heap allocation per polygon would cost as much as the test itself.
template <class T, std::size_t N>
class ScratchArray {
public:
    explicit ScratchArray(std::size_t n) : n_(n) {
        if (n > N) heap_.resize(n);
    }
    T* data() { return n_ > N ? heap_.data() : stack_.data(); }
    T& operator[](std::size_t i) { return data()[i]; }

private:
    std::size_t n_;
    std::array<T, N> stack_;
    std::vector<T> heap_;
};

bool finite_pose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

void check_segment(const CurveSegment& s, const char* fn) {
    if (s.kind != SegmentKind::Left && s.kind != SegmentKind::Right && s.kind != SegmentKind::Straight &&
        s.kind != SegmentKind::TurnInPlace) {
        throw std::invalid_argument(std::string(fn) + ": unknown segment kind " + std::to_string(static_cast<int>(s.kind)));
    }
    if (!std::isfinite(s.length)) {
        throw std::invalid_argument(std::string(fn) + ": a " + segment_kind_name(s.kind) +
                                    " segment's length must be finite, got " + format_number(s.length));
    }
    if ((s.kind == SegmentKind::Left || s.kind == SegmentKind::Right) && !(std::isfinite(s.radius) && s.radius > 0.0)) {
        throw std::invalid_argument(std::string(fn) + ": a " + segment_kind_name(s.kind) +
                                    " arc's radius must be finite and > 0, got " + format_number(s.radius));
    }
}

// The tested polygon of a piece: the hull of the footprint at both ends of the piece, grown by
// `growth`. A hull that rounding made flat (possible only for coordinates far beyond the
// footprint's size) is replaced by its bounding box grown by `growth`, which still contains it.
std::vector<Vector2> piece_polygon(std::vector<Vector2> both_copies, double growth) {
    std::vector<Vector2> hull = convex_hull(both_copies);
    if (hull.size() >= 3) return grown_polygon(hull, growth);
    double x0 = both_copies[0].x(), x1 = x0, y0 = both_copies[0].y(), y1 = y0;
    for (const Vector2& p : both_copies) {
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    return {Vector2(x0 - growth, y0 - growth), Vector2(x1 + growth, y0 - growth), Vector2(x1 + growth, y1 + growth),
            Vector2(x0 - growth, y1 + growth)};
}

}  // namespace

FootprintChecker::FootprintChecker(const OccupancyGrid& grid, Footprint footprint, double tolerance)
    : geometry_(grid.geometry()), footprint_(std::move(footprint)), tolerance_(tolerance) {
    if (!std::isfinite(tolerance) || tolerance <= 0.0) {
        throw std::invalid_argument("FootprintChecker: tolerance must be finite and > 0 (world units), got " +
                                    format_number(tolerance));
    }
    const std::size_t w = static_cast<std::size_t>(geometry_.width()), h = static_cast<std::size_t>(geometry_.height());
    require_memory(static_cast<double>(w + 1) * static_cast<double>(h) * sizeof(std::int32_t),
                   "the row prefix sums of a " + geometry_.describe(), "FootprintChecker");
    prefix_.assign((w + 1) * h, 0);
    const OccupancyMatrix& cells = grid.data();
    for (std::size_t iy = 0; iy < h; ++iy) {
        std::int32_t* row = prefix_.data() + iy * (w + 1);
        const std::uint8_t* occupied = cells.data() + iy * w;
        for (std::size_t ix = 0; ix < w; ++ix) row[ix + 1] = row[ix] + (occupied[ix] != 0 ? 1 : 0);
    }
}

bool FootprintChecker::polygon_free(const std::vector<Vector2>& polygon, FootprintCheckCost* cost) const {
    return polygon_free(polygon.data(), polygon.size(), cost);
}

bool FootprintChecker::polygon_free(const Vector2* polygon, std::size_t n, FootprintCheckCost* cost) const {
    if (cost) ++cost->polygons;
    if (n < 3) return false;
    // Grid coordinates (cells from the origin), and a slack toward collision that covers the
    // rounding of the placed vertices and of this conversion: 1e-9 cell, plus 1e-12 of the largest
    // coordinate in cells (a few hundred ulps of it).
    const double res = geometry_.resolution(), ox = geometry_.origin_x(), oy = geometry_.origin_y();
    ScratchArray<Vector2, 160> g(n);
    double magnitude = std::max(std::abs(ox), std::abs(oy)) / res;
    double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& w = polygon[i];
        const double gx = geometry_.grid_x(w.x()), gy = geometry_.grid_y(w.y());
        if (!std::isfinite(gx) || !std::isfinite(gy)) return false;
        g[i] = Vector2(gx, gy);
        magnitude = std::max({magnitude, std::abs(gx), std::abs(gy), std::abs(w.x()) / res, std::abs(w.y()) / res});
        x_min = std::min(x_min, gx), x_max = std::max(x_max, gx), y_min = std::min(y_min, gy), y_max = std::max(y_max, gy);
    }
    const double s = 1e-9 + 1e-12 * magnitude;
    // Touching the map's border is touching the outside, which is occupied; inside it, every index
    // below lies in the grid.
    if (x_min - s <= 0.0 || y_min - s <= 0.0 || x_max + s >= geometry_.width() || y_max + s >= geometry_.height()) {
        return false;
    }
    // Row iy's closed strip [iy, iy + 1] (grown by s): the polygon's x-interval within it is spanned
    // by the pieces of its edges clipped to the strip, since the convex polygon cut by the strip has
    // its vertices on them.
    const long row0 = static_cast<long>(std::ceil(y_min - s)) - 1, row1 = static_cast<long>(std::floor(y_max + s));
    const std::size_t rows = static_cast<std::size_t>(row1 - row0 + 1);
    ScratchArray<double, 64> lo(rows), hi(rows);
    for (std::size_t r = 0; r < rows; ++r) lo[r] = std::numeric_limits<double>::infinity(), hi[r] = -lo[r];
    for (std::size_t i = 0; i < n; ++i) {
        const Vector2& a = g[i];
        const Vector2& b = g[i + 1 == n ? 0 : i + 1];
        const double y_lo = std::min(a.y(), b.y()), y_hi = std::max(a.y(), b.y());
        const long first = std::max(row0, static_cast<long>(std::ceil(y_lo - s)) - 1);
        const long last = std::min(row1, static_cast<long>(std::floor(y_hi + s)));
        const double dy = b.y() - a.y(), dx = b.x() - a.x();
        for (long j = first; j <= last; ++j) {
            double xa = a.x(), xb = b.x();
            if (dy != 0.0) {
                const double t0 = std::clamp((std::max(y_lo, j - s) - a.y()) / dy, 0.0, 1.0);
                const double t1 = std::clamp((std::min(y_hi, j + 1 + s) - a.y()) / dy, 0.0, 1.0);
                xa = a.x() + t0 * dx, xb = a.x() + t1 * dx;
            }
            const std::size_t r = static_cast<std::size_t>(j - row0);
            lo[r] = std::min({lo[r], xa, xb}), hi[r] = std::max({hi[r], xa, xb});
        }
    }
    const std::size_t stride = static_cast<std::size_t>(geometry_.width()) + 1;
    for (std::size_t r = 0; r < rows; ++r) {
        if (cost) ++cost->rows;
        if (lo[r] > hi[r]) lo[r] = x_min, hi[r] = x_max;  // no edge reached the row: cannot happen, but never guess free
        // Closed cells [ix, ix + 1] meeting [lo, hi] (grown by s).
        const long col0 = static_cast<long>(std::ceil(lo[r] - s)) - 1, col1 = static_cast<long>(std::floor(hi[r] + s));
        const std::int32_t* row = prefix_.data() + static_cast<std::size_t>(row0 + static_cast<long>(r)) * stride;
        if (row[col1 + 1] - row[col0] > 0) return false;
    }
    return true;
}

bool FootprintChecker::pose_free(const Pose2& pose, FootprintCheckCost* cost) const {
    if (!finite_pose(pose)) return false;
    const std::vector<Vector2>& body = footprint_.vertices();
    ScratchArray<Vector2, 64> placed(body.size());
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (std::size_t i = 0; i < body.size(); ++i) {  // as place_footprint, without a heap allocation
        placed[i] = Vector2(pose.x + c * body[i].x() - s * body[i].y(), pose.y + s * body[i].x() + c * body[i].y());
    }
    return polygon_free(placed.data(), body.size(), cost);
}

void FootprintChecker::poses_free(const double* poses, std::size_t count, bool* free_out, FootprintCheckCost* cost) const {
    for (std::size_t i = 0; i < count; ++i) {
        free_out[i] = pose_free(Pose2{poses[3 * i], poses[3 * i + 1], poses[3 * i + 2]}, cost);
    }
}

FootprintChecker::Pieces FootprintChecker::pieces(const CurveSegment& segment) const {
    check_segment(segment, "FootprintChecker.pieces");
    const double turn = std::min(std::abs(heading_change(segment)), 2.0 * kPi);
    if (segment.kind == SegmentKind::Straight || turn == 0.0) return Pieces{};
    // The centre of the rotation in the robot's frame, and the farthest vertex from it.
    const double side = segment.kind == SegmentKind::Left ? 1.0 : segment.kind == SegmentKind::Right ? -1.0 : 0.0;
    const Vector2 centre(0.0, side * segment.radius);
    double far = 0.0;
    for (const Vector2& v : footprint_.vertices()) far = std::max(far, (v - centre).norm());
    // far (1 - cos(turn / 2)) = 2 far sin^2(turn / 4) <= tolerance, written with the sine so that
    // a tiny tolerance on a large radius keeps its precision.
    const double ratio = tolerance_ / (2.0 * far);
    const double widest = ratio >= 1.0 ? kMaxPieceTurn : std::min(kMaxPieceTurn, 4.0 * std::asin(std::sqrt(ratio)));
    const double count = std::ceil(turn / widest);
    if (!(count <= kMaxPieces)) {
        throw std::invalid_argument("FootprintChecker: a " + std::string(segment_kind_name(segment.kind)) +
                                    " segment turning " + format_number(turn) + " rad with the footprint " +
                                    format_number(far) + " from its centre needs " + format_number(count) +
                                    " pieces at tolerance " + format_number(tolerance_) + " (at most 1e8)");
    }
    Pieces p;
    p.pieces = std::max(1, static_cast<int>(count));
    p.piece_turn = turn / p.pieces;
    const double q = std::sin(0.25 * p.piece_turn);
    p.growth = 2.0 * far * q * q;
    return p;
}

template <class Visit>
bool FootprintChecker::for_each_polygon(const Pose2& from, const CurveSegment& segment, Visit&& visit) const {
    const std::size_t k = footprint_.vertices().size();
    std::vector<Vector2> copies;
    copies.reserve(2 * k);
    if (segment.length == 0.0) {
        place_footprint(footprint_, from, copies);
        return visit(copies);
    }
    const Pieces p = pieces(segment);
    // The segment's parameter (distance, or angle in place) at the end of the last piece: all of it,
    // or one full turn of it.
    const bool whole = std::abs(heading_change(segment)) <= 2.0 * kPi;
    const double span = whole ? segment.length
                              : std::copysign(2.0 * kPi * (segment.kind == SegmentKind::TurnInPlace ? 1.0 : segment.radius),
                                              segment.length);
    Pose2 a = from;
    for (int i = 1; i <= p.pieces; ++i) {
        const Pose2 b = advance(from, segment, i == p.pieces ? span : span * (static_cast<double>(i) / p.pieces));
        copies.clear();
        place_footprint(footprint_, a, copies);
        place_footprint(footprint_, b, copies);
        if (!visit(piece_polygon(copies, p.growth))) return false;
        a = b;
    }
    return true;
}

bool FootprintChecker::segment_free(const Pose2& from, const CurveSegment& segment, FootprintCheckCost* cost) const {
    check_segment(segment, "FootprintChecker.segment_free");
    if (!finite_pose(from)) return false;
    return for_each_polygon(from, segment, [&](const std::vector<Vector2>& polygon) { return polygon_free(polygon, cost); });
}

bool FootprintChecker::curve_free(const Curve& curve, FootprintCheckCost* cost) const {
    for (const CurveSegment& s : curve.segments) check_segment(s, "FootprintChecker.curve_free");
    if (!finite_pose(curve.start)) return false;
    if (curve.segments.empty()) return pose_free(curve.start, cost);
    Pose2 p = curve.start;
    for (const CurveSegment& s : curve.segments) {
        if (!segment_free(p, s, cost)) return false;
        p = advance(p, s, s.length);
    }
    return true;
}

std::vector<std::vector<Vector2>> FootprintChecker::segment_polygons(const Pose2& from, const CurveSegment& segment) const {
    check_segment(segment, "FootprintChecker.segment_polygons");
    if (!finite_pose(from)) {
        throw std::invalid_argument("FootprintChecker.segment_polygons: the pose must be finite, got (" +
                                    format_number(from.x) + ", " + format_number(from.y) + ", " + format_number(from.yaw) + ")");
    }
    std::vector<std::vector<Vector2>> out;
    for_each_polygon(from, segment, [&](const std::vector<Vector2>& polygon) {
        out.push_back(polygon);
        return true;
    });
    return out;
}

}  // namespace gridnav
