#pragma once
// The search of RRT* (Karaman & Frazzoli 2011, Alg. 6) and of Informed RRT* (Gammell, Srinivasa &
// Barfoot 2014), which is RRT* with two additions, as in OMPL where InformedRRTstar is RRTstar with
// informed sampling and pruning switched on: once it has a solution of length c_best it samples the
// informed set (the space's direct sampler, when that set is the smaller one), and it prunes the
// vertices that cannot lie on a shorter path. A private header of the core, used by rrt_star.cpp and
// informed_rrt_star.cpp.
//
// Informed pruning: a vertex whose cost-to-come plus distance to the goal (a lower bound of its
// cost-to-go) is not below the best length lies on no shorter path, nor does anything grown from it
// (that sum never falls from parent to child: the triangle inequality). Such vertices are pruned
// lazily: never the parent of a new vertex, and dropped from the tree once they are a twentieth of it.
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "gridnav/planner_result.hpp"
#include "gridnav/rrt_star.hpp"
#include "goal_connections.hpp"
#include "search_tree.hpp"

namespace gridnav::detail {

template <class Problem, bool kInformed>
class RrtStarSearch {
public:
    using Space = typename Problem::SpaceType;
    using State = typename Problem::State;

    RrtStarSearch(const Problem& p, std::mt19937_64& rng, PlannerResult& r)
        : p_(p), o_(p.options), rng_(rng), r_(r), tree_(p.space, p.options.nearest), goal_(p),
          informed_set_(p.start, p.goal.state), free_measure_(p.space.free_measure()),
          gamma_(resolved_rrt_star_gamma(p.options, free_measure_, Space::kDimension)) {
        tree_.add(p.start, -1, 0.0);
        goal_.offer(tree_, 0);
        goal_.update(tree_, 0, r_);
    }

    bool solved() const { return goal_.best() >= 0; }

    void iterate(long long it) {
        const long long i_new = extend();
        if (i_new < 0) return;
        goal_.offer(tree_, static_cast<std::size_t>(i_new));
        if (goal_.update(tree_, it, r_) && kInformed) prune();
    }

    void finish() {
        goal_.finish(tree_, r_);
        r_.gamma = gamma_;
    }

private:
    // SampleFree (goal-biased); Informed RRT* with a solution draws from the informed set instead when
    // its measure is below the free space's. A draw off the free cells is drawn again, at most 64
    // times (then the iteration adds nothing): every iteration does a bounded amount of work.
    bool sample(State& x_rand) {
        return goal_biased_sample(p_, rng_, x_rand, [this](State& out) {
            if (!(kInformed && solved() && informed_set_.measure(goal_.best_length()) < free_measure_)) {
                return p_.space.sample_free(rng_, out);
            }
            for (int draw = 0; draw < 64; ++draw) {
                if (!informed_set_.sample(rng_, goal_.best_length(), out)) return false;
                if (p_.validity.state_valid(out)) return true;
            }
            return false;
        });
    }

    // One iteration: Sample, Nearest, Steer, ObstacleFree, choose the parent and rewire. The new
    // vertex, or -1 when the iteration adds none.
    long long extend() {
        State x_rand;
        if (!sample(x_rand)) return -1;
        const std::size_t i_near = tree_.nearest(x_rand);
        const State x_near = tree_.point(i_near);
        const double d = dist(x_near, x_rand);
        if (d == 0.0) return -1;  // already a vertex
        const State x_new = p_.space.steer(x_near, x_rand, d, o_.step);
        if (!p_.validity.motion_valid(x_near, x_new)) return -1;
        // Choose the parent: the cheapest valid motion to x_new among the neighbours.
        tree_.near(x_new, rrt_star_radius(gamma_, tree_.size(), o_.step, Space::kDimension), neighbours_);
        const bool near_ok = can_improve(i_near);
        long long parent = near_ok ? static_cast<long long>(i_near) : -1;
        double c_min = near_ok ? tree_.cost(i_near) + dist(x_near, x_new) : std::numeric_limits<double>::infinity();
        for (const std::size_t j : neighbours_) {
            if (j == i_near || !can_improve(j)) continue;
            const double c = tree_.cost(j) + dist(tree_.point(j), x_new);
            if (c < c_min && p_.validity.motion_valid(tree_.point(j), x_new)) {
                parent = static_cast<long long>(j);
                c_min = c;
            }
        }
        if (parent < 0) return -1;
        if (kInformed && solved() && !(c_min + dist(x_new, p_.goal.state) < goal_.best_length())) return -1;
        const std::size_t i_new = tree_.add(x_new, parent, c_min);
        // Rewire: neighbours reached more cheaply through x_new (motions checked parent -> child).
        for (const std::size_t j : neighbours_) {
            if (static_cast<long long>(j) == parent) continue;
            const double c = c_min + dist(x_new, tree_.point(j));
            if (c < tree_.cost(j) && p_.validity.motion_valid(x_new, tree_.point(j))) tree_.reparent(j, i_new, c);
        }
        return static_cast<long long>(i_new);
    }

    double dist(const State& a, const State& b) const { return p_.space.distance(a, b); }

    bool can_improve(std::size_t i) const {
        return !kInformed || !solved() || tree_.cost(i) + dist(tree_.point(i), p_.goal.state) < goal_.best_length();
    }

    // Drops the vertices that cannot improve once they are a twentieth of the tree; the best path
    // always stays.
    void prune() {
        const std::size_t n = tree_.size();
        std::vector<char> keep(n, 0);
        for (long long v = goal_.best(); v >= 0; v = tree_.parent(static_cast<std::size_t>(v))) {
            keep[static_cast<std::size_t>(v)] = 1;
        }
        std::size_t dead = 0;
        for (std::size_t i = 0; i < n; ++i) dead += (keep[i] || can_improve(i)) ? 0 : 1;
        if (dead * 20 < n) return;
        // Top-down from the root, so that a kept vertex always keeps its parent.
        std::vector<std::size_t> stack{0};
        std::vector<char> reached(n, 0);
        reached[0] = 1;
        while (!stack.empty()) {
            const std::size_t u = stack.back();
            stack.pop_back();
            for (const std::size_t c : tree_.children(u)) {
                if (keep[c] || can_improve(c)) {
                    reached[c] = 1;
                    stack.push_back(c);
                }
            }
        }
        goal_.renumber(tree_.keep_only(reached));
        // The radius constant for the informed set's measure (Gammell et al. 2018; OMPL does the same):
        // fewer vertices in a smaller region, the same density.
        if (!o_.gamma.has_value()) {
            const double measure = std::min(informed_set_.measure(goal_.best_length()), free_measure_);
            if (measure > 0.0) gamma_ = default_rrt_star_gamma(measure, Space::kDimension);
        }
    }

    const Problem& p_;
    const PlannerOptions& o_;
    std::mt19937_64& rng_;
    PlannerResult& r_;
    Tree<Space> tree_;
    GoalConnections<Problem> goal_;
    const typename Space::InformedSet informed_set_;
    const double free_measure_;
    double gamma_;
    std::vector<std::size_t> neighbours_;
};

// Runs the search on `problem` under its budgets.
template <class Problem, bool kInformed>
void run_rrt_star(const Problem& problem, std::mt19937_64& rng, PlannerResult& result) {
    RrtStarSearch<Problem, kInformed> search(problem, rng, result);
    run_iterations(problem.budget, problem.options.keep_running, search, result);
    search.finish();
}

}  // namespace gridnav::detail
