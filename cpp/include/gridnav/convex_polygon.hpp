#pragma once
// The plane geometry of the footprint check: a footprint placed at a pose, the convex hull of
// points, and a convex polygon grown outward by a distance. Polygons are vertex lists,
// counter-clockwise, world units.
#include <vector>

#include "gridnav/footprint.hpp"
#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// The footprint's vertices in the world when its reference point stands at `pose` (rotated by yaw,
// then translated), appended to `out`.
void place_footprint(const Footprint& footprint, const Pose2& pose, std::vector<Vector2>& out);

// The convex hull of `points`, counter-clockwise, without collinear or repeated vertices (Andrew's
// monotone chain). Fewer than 3 vertices when the points are all collinear.
std::vector<Vector2> convex_hull(std::vector<Vector2> points);

// A convex polygon that contains `ccw` grown by a disc of radius `d` >= 0 (the Minkowski sum
// ccw + disc(d)), and lies within sqrt(2) * d of `ccw`: each edge moved outward by d, consecutive
// moved edges meeting at a mitre where the polygon turns by at most 90 degrees; where it turns by
// more, the mitre is cut by the line tangent to the disc of radius d about the vertex, facing the
// bisecting direction, so that no corner reaches beyond d / cos(45 degrees). `ccw` is convex,
// counter-clockwise, with at least 3 vertices and none collinear (as convex_hull returns).
std::vector<Vector2> grown_polygon(const std::vector<Vector2>& ccw, double d);

}  // namespace gridnav
