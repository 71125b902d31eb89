#include "gridnav/rrt_connect.hpp"

#include "gridnav/pose_planner.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "search_tree.hpp"

namespace gridnav {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

template <class Problem>
class RrtConnectSearch {
public:
    using Space = typename Problem::SpaceType;
    using State = typename Problem::State;

    RrtConnectSearch(const Problem& p, std::mt19937_64& rng, PlannerResult& r)
        : p_(p), rng_(rng), r_(r), start_side_(p.space, p.options.nearest, true),
          goal_side_(p.space, p.options.nearest, false) {
        start_side_.tree.add(p.start, -1, 0.0);
        goal_side_.tree.add(p.goal.state, -1, 0.0);
        if (p.start == p.goal.state) offer(0, 0, 0);  // the two roots coincide
    }

    bool solved() const { return best_start_ != kNone; }

    void iterate(long long it) {
        State x_rand;
        if (p_.space.sample_free(rng_, x_rand)) {
            const std::size_t i_near = a_->tree.nearest(x_rand);
            const std::size_t i_new =
                p_.space.distance(a_->tree.point(i_near), x_rand) > 0.0 ? step_toward(*a_, i_near, x_rand) : kNone;
            if (i_new != kNone) {
                const State x_new = a_->tree.point(i_new);
                const std::size_t j = connect(*b_, x_new);
                if (j != kNone) {
                    if (a_->from_start) {
                        offer(i_new, j, it);
                    } else {
                        offer(j, i_new, it);
                    }
                }
            }
        }
        std::swap(a_, b_);
    }

    void finish() {
        r_.tree = start_side_.tree.arrays();
        r_.goal_tree = goal_side_.tree.arrays();
        if (best_start_ == kNone) {
            r_.status = PlannerStatus::NoPath;
            return;
        }
        // Start tree from the root to the junction, then the goal tree from beyond the junction to its root.
        std::vector<State> points = start_side_.tree.path_to_root(best_start_);
        std::reverse(points.begin(), points.end());
        const std::vector<State> to_goal = goal_side_.tree.path_to_root(best_goal_);
        points.insert(points.end(), to_goal.begin() + 1, to_goal.end());
        p_.space.set_path(r_, points);
    }

private:
    // One of the two trees, and the direction the path travels its edges.
    struct Side {
        Side(const Space& space, NearestNeighborsType type, bool from_start) : tree(space, type), from_start(from_start) {}
        detail::Tree<Space> tree;
        bool from_start;  // the start tree: the path goes parent -> child; the goal tree: child -> parent
    };

    bool motion_valid(const Side& side, const State& parent, const State& child) const {
        return side.from_start ? p_.validity.motion_valid(parent, child) : p_.validity.motion_valid(child, parent);
    }

    // Steer from vertex i toward `target` by at most the step; the new vertex, or kNone when its
    // motion is invalid.
    // The goal tree's edges are driven from child to parent, so it steers backward along the curve from
    // the target to the vertex (the same as forward for the point space), and its costs run to the goal.
    std::size_t step_toward(Side& side, std::size_t i, const State& target) {
        const State x = side.tree.point(i);
        const double step = p_.options.step;
        const State x_new = side.from_start ? p_.space.steer(x, target, p_.space.distance(x, target), step)
                                            : p_.space.steer_back(x, target, p_.space.distance(target, x), step);
        if (!motion_valid(side, x, x_new)) return kNone;
        const double edge = side.from_start ? p_.space.distance(x, x_new) : p_.space.distance(x_new, x);
        return side.tree.add(x_new, static_cast<long long>(i), side.tree.cost(i) + edge);
    }

    // Connect: steps toward `target` until the tree reaches it (its vertex there) or a motion is
    // invalid or the time budget runs out (kNone). A step that ends within `step` of the target ends
    // exactly on it.
    std::size_t connect(Side& side, const State& target) {
        std::size_t i = side.tree.nearest(target);
        while (side.tree.point(i) != target) {
            if (p_.budget.out_of_time()) return kNone;
            i = step_toward(side, i, target);
            if (i == kNone) return kNone;
        }
        return i;
    }

    // The best connection: a vertex of each tree at the same state.
    void offer(std::size_t i_start, std::size_t i_goal, long long iteration) {
        const double length = start_side_.tree.cost(i_start) + goal_side_.tree.cost(i_goal);
        if (length < best_length_) {
            best_length_ = length;
            best_start_ = i_start;
            best_goal_ = i_goal;
            record_improvement(r_, iteration, p_.budget.seconds(), length);
        }
    }

    const Problem& p_;
    std::mt19937_64& rng_;
    PlannerResult& r_;
    Side start_side_;
    Side goal_side_;
    Side* a_ = &start_side_;
    Side* b_ = &goal_side_;
    std::size_t best_start_ = kNone;
    std::size_t best_goal_ = kNone;
    double best_length_ = std::numeric_limits<double>::infinity();
};

}  // namespace

template <class Problem>
void rrt_connect(const Problem& problem, std::mt19937_64& rng, PlannerResult& result) {
    RrtConnectSearch<Problem> search(problem, rng, result);
    run_iterations(problem.budget, problem.options.keep_running, search, result);
    search.finish();
}

template void rrt_connect<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
template void rrt_connect<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav
