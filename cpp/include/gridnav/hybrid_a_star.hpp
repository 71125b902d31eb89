#pragma once
// Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008, "Practical search techniques in path planning for
// autonomous driving"): A* over cells of (x, y, heading) whose nodes keep the continuous pose they were
// reached at. Successors are the motion primitives of the robot's model: arcs at the turning radius to
// the left and right and a straight piece, forward (and in reverse for Reeds-Shepp); for a robot that
// turns in place, turns by one heading bin and the straight piece. Each primitive is checked with the
// certified footprint check (footprint_check.hpp). An analytic expansion tries the model's exact
// cheapest curve to the goal (Dubins, Reeds-Shepp) from the nodes it expands, and ends the search when
// that curve is collision-free: the path ends exactly at the goal pose.
//
// The heuristic is the larger of two estimates of the cost to go: the cost of the model's cheapest
// curve to the goal without obstacles (a lower bound), and the obstacle-aware distance of the position
// to the goal's in the plane, computed once per query by Dijkstra over the free cells (8 neighbours),
// which may exceed the true distance by up to 8 % (the largest ratio of an 8-neighbour path's length to
// the straight distance it covers, 1.0824): the search is fast, and not guaranteed to find the best
// path of its lattice. An analytic curve is refused unchecked only where it is shorter than a true
// lower bound of the plane's distance (that field less a cell's diagonal, divided by 1.0824).
//
// Deterministic: no random draws, ties in the open list go to the node made first. It is complete on
// its lattice (the search ends with a path or a proof that the lattice holds none, stop reason
// search_complete) unless a budget ends it first: options.max_iterations counts expansions.
#include <random>

#include "gridnav/planner_result.hpp"

namespace gridnav {

struct PoseProblem;

// The heading bins of the search: 72, five degrees each, as Nav2's Smac Hybrid-A* by default, centred
// on the start's heading plus whole bins (the headings the primitives reach).
inline constexpr int kHybridHeadingBins = 72;

// Runs Hybrid A* on `problem` (the generator is not used: the search is deterministic). Fills the
// result's status, stop reason, iterations (expansions), convergence (its one solution), the path as
// poses (PlannerResult::poses), `tree` (the expanded nodes: poses and parents) and `expanded` cells.
void hybrid_a_star(const PoseProblem& problem, std::mt19937_64& rng, PlannerResult& result);

}  // namespace gridnav
