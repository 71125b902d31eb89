#pragma once
// The state space of a car-like or differential-drive robot: poses (x, y, yaw), the distance from one
// pose to another the cost of the shortest curve of the motion model between them (motion_model.hpp:
// Dubins, Reeds-Shepp, turns in place), steering along that curve cut after the step, and SampleFree
// a position drawn from the free cells' area with a heading drawn uniformly. The second state space of
// the planners (planning_problem.hpp): RRT, RRT*, Informed RRT* and RRT-Connect run on it unchanged.
//
// The distance is directed (a Dubins car cannot drive its curve backward), and the planners ask it in
// the direction the path travels: from a parent to its child. The nearest-neighbour structures are
// given the same function and may ask either way; for Dubins they are only as good as that
// approximation, which changes which vertex is extended, never a path's validity or its cost.
#include <cmath>
#include <random>
#include <vector>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/informed_sampling.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/planner_result.hpp"
#include "gridnav/se2_curve.hpp"

namespace gridnav {

inline bool operator==(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }
inline bool operator!=(const Pose2& a, const Pose2& b) { return !(a == b); }

// The informed set of a pose problem: every curve of every motion model here costs at least the
// straight distance between its ends (a reverse or a gear change only adds), so a pose can lie on a
// path cheaper than c_best only if its position lies in the ellipse of the positions (Gammell et al.
// 2014); the heading is free. The ellipse is sampled as in the plane and a heading drawn uniformly.
class Se2InformedSampler {
public:
    Se2InformedSampler(const Pose2& start, const Pose2& goal);
    // The ellipse's area times 2 pi, the measure of its poses; 0 when c_best <= the straight distance.
    double measure(double c_best) const;
    bool sample(std::mt19937_64& rng, double c_best, Pose2& out) const;

private:
    InformedSampler positions_;
};

// Sets `r` solved with `curve` as its path (PlannerResult::poses; `path` the positions of its samples,
// `spacing` apart at most) and the curve's cost under `model` as path_length.
void set_pose_path(PlannerResult& r, Curve curve, const MotionModel& model, double spacing,
                   std::vector<Pose2> waypoints = {});

class Se2Space {
public:
    using State = Pose2;
    using InformedSet = Se2InformedSampler;
    static constexpr int kDimension = 3;

    // Keeps references to `free_cells` and `model`, which must outlive the space.
    Se2Space(const FreeCellSampler& free_cells, const MotionModel& model) : free_cells_(&free_cells), model_(&model) {}

    const MotionModel& model() const { return *model_; }
    // The grid whose free cells the positions are drawn from.
    const OccupancyGrid& grid() const { return free_cells_->grid(); }

    // The cost of the model's cheapest curve from a to b.
    double distance(const State& a, const State& b) const;
    // The cheapest curve from a to b.
    Curve curve(const State& a, const State& b) const { return shortest_curve(*model_, a, b); }

    // `to` when the curve to it costs at most `step` (`d` = distance(from, to) > 0), else the pose the
    // curve reaches at cost `step`: the curve cut there, so that the motion to the new pose is the
    // beginning of the one asked for.
    State steer(const State& from, const State& to, double d, double step) const;
    // The goal tree's steer of RRT-Connect: a pose from which the curve to `to` costs at most `step`,
    // on the cheapest curve from `from` (a sample) to `to` (a vertex of the goal tree): `from` itself
    // when that curve costs at most `step`, else the pose `step` before its end.
    State steer_back(const State& to, const State& from, double d, double step) const;

    // The result's path through `points` (vertices, from the start to exactly the goal): the cheapest
    // curve between each two, joined (PlannerResult::poses), its cost as path_length.
    void set_path(PlannerResult& r, const std::vector<State>& points) const;

    // SampleFree: a position uniformly from the free cells' area, a heading uniformly in [-pi, pi).
    // The footprint is checked by the validity checker, not here.
    bool sample_free(std::mt19937_64& rng, State& out) const;

    // The measure of the poses over the free cells: their area times 2 pi.
    double free_measure() const;

    static void write(const State& s, double* row) {
        row[0] = s.x;
        row[1] = s.y;
        row[2] = s.yaw;
    }

private:
    const FreeCellSampler* free_cells_;
    const MotionModel* model_;
};

}  // namespace gridnav
