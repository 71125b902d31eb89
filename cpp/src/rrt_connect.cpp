#include "gridnav/rrt_connect.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "gridnav/segment_check.hpp"
#include "search_tree.hpp"

namespace gridnav {

namespace {

using detail::distance;
using detail::Tree;

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

// One of the two trees, and the direction the path travels its edges.
struct Side {
    Side(NearestNeighborsType type, bool from_start) : tree(type), from_start(from_start) {}

    bool edge_free(const OccupancyGrid& grid, const Vector2& parent, const Vector2& child) const {
        return from_start ? segment_is_free(grid, parent, child) : segment_is_free(grid, child, parent);
    }

    Tree tree;
    bool from_start;  // the start tree: the path goes parent -> child; the goal tree: child -> parent
};

// Steer from vertex i toward `target` by at most the step; the new vertex, or kNone when its edge is
// blocked.
std::size_t step_toward(const PlanningQuery& q, Side& side, std::size_t i, const Vector2& target) {
    const Vector2 p = side.tree.point(i);
    const double d = distance(p, target);
    const Vector2 x_new = d <= q.options.step ? target : Vector2(p + (target - p) * (q.options.step / d));
    if (!side.edge_free(q.grid, p, x_new)) return kNone;
    return side.tree.add(x_new, static_cast<long long>(i), side.tree.cost(i) + distance(p, x_new));
}

// Connect: steps toward `target` until the tree reaches it (its vertex there) or an edge is blocked
// or the time budget runs out (kNone). A step that ends within `step` of the target ends exactly on it.
std::size_t connect(const PlanningQuery& q, Side& side, const Vector2& target) {
    std::size_t i = side.tree.nearest(target);
    while (side.tree.point(i) != target) {
        if (q.out_of_time()) return kNone;
        i = step_toward(q, side, i, target);
        if (i == kNone) return kNone;
    }
    return i;
}

}  // namespace

void rrt_connect(const PlanningQuery& q, std::mt19937_64& rng, PlannerResult& r) {
    const PlannerOptions& o = q.options;
    Side start_side(o.nearest, true);
    Side goal_side(o.nearest, false);
    start_side.tree.add(q.start, -1, 0.0);
    goal_side.tree.add(q.goal, -1, 0.0);

    // The best connection: a vertex of each tree at the same point.
    std::size_t best_start = kNone;
    std::size_t best_goal = kNone;
    double best_length = std::numeric_limits<double>::infinity();
    auto offer = [&](std::size_t i_start, std::size_t i_goal, long long iteration) {
        const double length = start_side.tree.cost(i_start) + goal_side.tree.cost(i_goal);
        if (length < best_length) {
            best_length = length;
            best_start = i_start;
            best_goal = i_goal;
            record_improvement(r, iteration, q.seconds(), length);
        }
    };

    r.stop_reason = StopReason::IterationBudget;
    if (q.start == q.goal) offer(0, 0, 0);  // the two roots coincide
    if (best_start != kNone && !o.keep_running) {
        r.stop_reason = StopReason::FirstSolution;
    } else {
        Side* a = &start_side;
        Side* b = &goal_side;
        Vector2 x_rand;
        for (long long it = 1; it <= o.max_iterations; ++it) {
            if (q.out_of_time()) {
                r.stop_reason = StopReason::TimeLimit;
                break;
            }
            r.iterations = it;
            if (q.free_cells.sample(rng, x_rand)) {
                const std::size_t i_near = a->tree.nearest(x_rand);
                const std::size_t i_new =
                    distance(a->tree.point(i_near), x_rand) > 0.0 ? step_toward(q, *a, i_near, x_rand) : kNone;
                if (i_new != kNone) {
                    const Vector2 x_new = a->tree.point(i_new);
                    const std::size_t j = connect(q, *b, x_new);
                    if (j != kNone) {
                        if (a->from_start) {
                            offer(i_new, j, it);
                        } else {
                            offer(j, i_new, it);
                        }
                        if (!o.keep_running) {
                            r.stop_reason = StopReason::FirstSolution;
                            break;
                        }
                    }
                }
            }
            std::swap(a, b);
        }
    }

    start_side.tree.export_to(r.nodes, r.parents, r.costs);
    goal_side.tree.export_to(r.goal_nodes, r.goal_parents, r.goal_costs);
    if (best_start == kNone) {
        r.status = PlannerStatus::NoPath;
        return;
    }
    // Start tree from the root to the junction, then the goal tree from beyond the junction to its root.
    std::vector<Vector2> points = start_side.tree.path_to_root(best_start);
    std::reverse(points.begin(), points.end());
    const std::vector<Vector2> to_goal = goal_side.tree.path_to_root(best_goal);
    points.insert(points.end(), to_goal.begin() + 1, to_goal.end());
    set_solved_path(r, points);
}

}  // namespace gridnav
