#pragma once
// The state space of a point robot without kinematic constraints: states are points of the plane,
// the distance is Euclidean, steering moves straight toward the target by at most the step, and
// SampleFree draws uniformly from the free cells' area. The first state space of the planners
// (planning_problem.hpp); every planner is written against the members below.
#include <cmath>
#include <random>
#include <vector>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/informed_sampling.hpp"
#include "gridnav/planner_result.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

class PointSpace {
public:
    using State = Vector2;
    // The direct sampler of the informed set (Informed RRT*): the ellipse with foci start and goal.
    using InformedSet = InformedSampler;
    static constexpr int kDimension = 2;

    // Keeps a reference to `free_cells` (and through it to its grid), which must outlive the space.
    explicit PointSpace(const FreeCellSampler& free_cells) : free_cells_(&free_cells) {}

    // Euclidean distance, computed the one way every planner and the nearest-neighbour structures use;
    // also the length of the straight motion from a to b, the cost of an edge.
    static double distance(const State& a, const State& b) {
        const double dx = a.x() - b.x();
        const double dy = a.y() - b.y();
        return std::sqrt(dx * dx + dy * dy);
    }

    // Steer: `to` when it is within `step` of `from` (`d` = distance(from, to) > 0), else the point
    // `step` along the straight line toward it.
    static State steer(const State& from, const State& to, double d, double step) {
        return d <= step ? to : State(from + (to - from) * (step / d));
    }

    // The goal tree's steer of RRT-Connect (se2_space.hpp): from `to` toward `from` by at most `step`,
    // which for straight motions is steer itself.
    static State steer_back(const State& to, const State& from, double d, double step) { return steer(to, from, d, step); }

    // The result's path through `points` (from the start to exactly the goal) and its length.
    static void set_path(PlannerResult& r, const std::vector<State>& points) { set_solved_path(r, points); }

    // SampleFree: a point drawn uniformly from the free cells' area (FreeCellSampler::sample); false
    // when the bounded number of draws all failed.
    bool sample_free(std::mt19937_64& rng, State& out) const { return free_cells_->sample(rng, out); }

    // The measure of X_free: the free cells' area, world units^2.
    double free_measure() const {
        const double res = free_cells_->grid().geometry().resolution();
        return static_cast<double>(free_cells_->free_count()) * res * res;
    }

    // A state as a row of TreeArrays::nodes.
    static void write(const State& s, double* row) {
        row[0] = s.x();
        row[1] = s.y();
    }

private:
    const FreeCellSampler* free_cells_;
};

}  // namespace gridnav
