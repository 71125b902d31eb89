#pragma once
// What the single-tree planners (RRT, RRT*, Informed RRT*) share: the goal-biased sample, the vertices
// that reach the goal and the best of them, and the result's path and tree at the end. A private
// header of the core.
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "gridnav/portable_random.hpp"
#include "gridnav/planner_result.hpp"
#include "search_tree.hpp"

namespace gridnav::detail {

// SampleFree with goal bias: the goal with probability goal_bias, else `sample_free(out)`.
template <class Problem, class SampleFree>
bool goal_biased_sample(const Problem& p, std::mt19937_64& rng, typename Problem::State& out, SampleFree sample_free) {
    if (uniform01(rng) < p.options.goal_bias) {
        out = p.goal.state;
        return true;
    }
    return sample_free(out);
}

template <class Problem>
class GoalConnections {
public:
    using Space = typename Problem::SpaceType;

    explicit GoalConnections(const Problem& p) : p_(p) {}

    long long best() const { return best_; }
    double best_length() const { return best_length_; }

    // A vertex within the goal radius whose motion to the goal is valid reaches the goal.
    void offer(const Tree<Space>& tree, std::size_t i) {
        const auto& x = tree.point(i);
        if (p_.space.distance(x, p_.goal.state) <= p_.goal.radius && p_.validity.motion_valid(x, p_.goal.state)) {
            at_goal_.push_back(i);
        }
    }

    // Costs only fall (rewiring), so the best length never grows. True when it fell; the fall is
    // recorded as an improvement after `iteration` samples.
    bool update(const Tree<Space>& tree, long long iteration, PlannerResult& r) {
        const double before = best_length_;
        for (const std::size_t i : at_goal_) {
            const double length = tree.cost(i) + p_.space.distance(tree.point(i), p_.goal.state);
            if (length < best_length_) {
                best_length_ = length;
                best_ = static_cast<long long>(i);
            }
        }
        if (best_length_ < before) record_improvement(r, iteration, p_.budget.seconds(), best_length_);
        return best_length_ < before;
    }

    // After Tree::keep_only: `index` maps every old vertex to its new index (-1: dropped). The best
    // vertex must have been kept.
    void renumber(const std::vector<long long>& index) {
        std::vector<std::size_t> kept;
        for (const std::size_t i : at_goal_) {
            if (index[i] >= 0) kept.push_back(static_cast<std::size_t>(index[i]));
        }
        at_goal_.swap(kept);
        best_ = index[static_cast<std::size_t>(best_)];
    }

    // The tree into the result, and the path from the start through the best vertex to exactly the
    // goal when there is one.
    void finish(const Tree<Space>& tree, PlannerResult& r) const {
        r.tree = tree.arrays();
        if (best_ < 0) {
            r.status = PlannerStatus::NoPath;
            return;
        }
        auto points = tree.path_to_root(static_cast<std::size_t>(best_));
        std::reverse(points.begin(), points.end());
        if (points.back() != p_.goal.state) points.push_back(p_.goal.state);
        p_.space.set_path(r, points);
    }

private:
    const Problem& p_;
    std::vector<std::size_t> at_goal_;  // vertices within the goal radius whose motion to the goal is valid
    long long best_ = -1;               // the one of them on the best path
    double best_length_ = std::numeric_limits<double>::infinity();
};

}  // namespace gridnav::detail
