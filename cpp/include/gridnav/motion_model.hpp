#pragma once
// The motion models of the SE(2) planners and their exact steering: the minimum-cost curve between two
// poses, in closed form, for three kinds of robot.
//
// - Dubins (a car that drives forward only, turning at most at `turning_radius`): the six words LSL,
//   RSR, LSR, RSL, RLR and LRL (Dubins 1957; classification of Shkel & Lumelsky 2001), each solved
//   from the geometry of its circles; the shortest is the optimum.
// - Reeds-Shepp (the same car, forward and reverse): every word of the Reeds-Shepp family (Reeds &
//   Shepp 1990: 48 words, obtained from eight formulas by time-flip, reflection and reversal), with the
//   minimum of the weighted cost below. With reverse_cost = 1 and gear_change_cost = 0 that is the
//   shortest Reeds-Shepp curve, exact: the paper proves the family sufficient for length. With other
//   factors the minimum is taken over the same words, which is the exact optimum only for equal costs:
//   a curve outside the family (a long forward detour rather than a reverse) may then cost less.
// - PointTurn (a differential drive): turn in place to face the goal position, drive straight, turn
//   in place to the goal heading, each turn the shorter way (a half turn clockwise); no reverse. When
//   the positions coincide, one turn. With rotation_cost = 0 its length is the Euclidean distance.
//
// Frames and units: se2_curve.hpp (radians, counter-clockwise in the grid's coordinates; lengths in
// world units). Costs are world units: length driven forward, plus reverse length x reverse_cost,
// plus gear_change_cost per change of direction, plus rotation_cost x radians turned in place.
//
// Every function is deterministic and exact up to rounding: a curve ends at the goal pose to about
// 1e-15 of max(turning radius, coordinates) (tested to 1e-9). Where a word needs two circles to touch
// and they miss by at most 1e-12 turning radii, they are taken as touching (the curve then misses the
// goal by as much) rather than paying the detour of order 1e-6 that the exact optimum would. Coincident poses (within 1e-12 of that
// scale in position and 1e-12 rad in heading) give the empty curve, of cost 0. Segments shorter than
// 1e-12 of the turning radius (for PointTurn: straights under 1e-12 of the scale, turns under 1e-12
// rad) are dropped, and neighbouring segments of the same kind and direction merged, so no curve
// carries a zero-length segment or a cusp of none.
#include <string>
#include <vector>

#include "gridnav/se2_curve.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

enum class MotionKind { Dubins, ReedsShepp, PointTurn };

const char* motion_kind_name(MotionKind kind);  // "dubins", "reeds-shepp", "point-turn"
// The kind of a name; std::invalid_argument listing the names otherwise.
MotionKind motion_kind_from_name(const std::string& name);

struct MotionModel {
    MotionKind kind = MotionKind::Dubins;
    double turning_radius = 1.0;    // Dubins, ReedsShepp: > 0, finite (world units)
    double reverse_cost = 1.0;      // ReedsShepp: cost per unit length driven in reverse, >= 1
    double gear_change_cost = 0.0;  // ReedsShepp: cost of each change of direction (world units), >= 0
    double rotation_cost = 0.0;     // PointTurn: cost per radian turned in place (world units / rad), >= 0
};

// std::invalid_argument naming the field and the value when a field the kind reads is out of range
// or not finite, or when a field the kind does not read differs from its default (a reverse cost
// given to Dubins would otherwise be ignored in silence).
void validate(const MotionModel& model);

// The minimum-cost curve from `from` to `to` (the first of candidate_curves). Poses must be finite
// (std::invalid_argument otherwise); the model is validated.
Curve shortest_curve(const MotionModel& model, const Pose2& from, const Pose2& to);

// curve_cost(model, shortest_curve(model, from, to)), bit for bit, without building a curve or
// touching the heap: every word's segments are tidied and costed on the stack, in the same
// arithmetic, and the least cost kept. The distance of the SE(2) planners and Hybrid A*'s heuristic.
// Throws as shortest_curve does.
double shortest_curve_cost(const MotionModel& model, const Pose2& from, const Pose2& to);

// Every admissible word's curve from `from` to `to`, cheapest first (ties in the fixed order of the
// words): Dubins at most 6 (one per word), Reeds-Shepp at most 44 (one per base formula and symmetry:
// C|C|C and C|CC share a formula, so 44 evaluations cover the 48 words; the same curve can come from
// two of them), PointTurn 1; the empty curve alone for coincident poses. For tests
// and for a planner that wants an alternative to the optimum.
std::vector<Curve> candidate_curves(const MotionModel& model, const Pose2& from, const Pose2& to);

// The cost of `curve` under `model`: forward length + reverse length x reverse_cost + gear changes x
// gear_change_cost + radians turned in place x rotation_cost. std::invalid_argument when the curve has
// a segment the model cannot drive (Dubins: reverse or turn in place; ReedsShepp: turn in place;
// PointTurn: an arc or reverse).
double curve_cost(const MotionModel& model, const Curve& curve);

// The prefix of `curve` of cost `cost` (>= 0, std::invalid_argument otherwise): the whole curve when
// cost >= curve_cost, else the curve up to the first point where the cost is reached (a zero-cost turn
// in place after that point is not included). A gear change is paid all at once where the next
// segment starts, so a cost that falls inside it ends the prefix at the cusp, whose cost is then the
// largest reachable below the one asked.
Curve truncate_by_cost(const MotionModel& model, const Curve& curve, double cost);

// The number of switches between forward and reverse along the curve (turns in place do not count).
int direction_changes(const Curve& curve);

// Whether cost(a, b) == cost(b, a) for all poses: never for Dubins; for Reeds-Shepp when reverse_cost
// is 1 (a curve driven backwards from b to a swaps forward and reverse); for PointTurn when
// rotation_cost is 0 (the turns differ when the robot faces the other way).
bool symmetric(const MotionModel& model);

// The edges of a search tree as the robot drives them, for a picture: for every vertex i with a parent
// (parents[i] >= 0), in the order of the vertices, the positions sample_curve(c, spacing) gives along
// c = shortest_curve(model, nodes[parents[i]], nodes[i]) (with child_to_parent, c from nodes[i] to its
// parent, as RRT-Connect's goal tree drives its edges), one row of NaN between two edges: one polyline
// that a plotting library draws as separate pieces. Empty when no vertex has a parent. That curve is
// the edge the sampling planners checked and charged (se2_validity.hpp: a motion is the cheapest
// curve from one pose to the other); Hybrid A*'s edges are its primitives, which are the cheapest
// curves between their ends (its arcs turn a few heading bins of 5 degrees; at unit costs an arc of
// the turning radius is the cheapest curve up to a half turn). Throws std::invalid_argument
// when nodes and parents differ in length, a parent is not -1 or another vertex's index, a node is not
// finite, spacing is not > 0, one edge would need more than sample_curve's poses or the whole
// polyline more than the memory limit (memory_budget.hpp).
Points2 tree_curve_points(const MotionModel& model, const std::vector<Pose2>& nodes, const std::vector<long long>& parents,
                          double spacing, bool child_to_parent);

}  // namespace gridnav
