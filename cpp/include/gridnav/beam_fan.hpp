#pragma once
// A fan of range beams centred on the robot's heading, simulated exactly against a ground truth.
#include <vector>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// S robot poses, one per row: x, y (world units) and heading_deg (degrees, from +x toward +y).
using Poses3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using PosesView = Eigen::Ref<const Poses3>;

class BeamFan {
public:
    // Throws std::invalid_argument for beam_count < 1, a non-finite step, or max_range <= 0.
    BeamFan(int beam_count, double step_deg, double max_range);

    int beam_count() const { return beam_count_; }
    double step_deg() const { return step_deg_; }
    double max_range() const { return max_range_; }

    // Angle of beam k (degrees, from +x toward +y): heading + (k - (n-1)/2) * step.
    std::vector<double> angles_deg(double heading_deg) const;

    // The range each beam measures from (x, y): the distance at which it enters the first occupied
    // cell whose entry distance is <= max_range, or +infinity where there is none (a miss; a beam
    // that leaves the world first is a miss too). Throws std::invalid_argument for a non-finite
    // pose or a position outside the world.
    std::vector<double> simulate(const OccupancyGrid& world, double x, double y, double heading_deg) const;

    // simulate() for every pose (S, 3): ranges (S * beam_count), scan after scan, each bit for bit
    // what simulate() returns. Every pose is checked before the first is simulated; throws
    // std::invalid_argument naming the pose's index and value.
    std::vector<double> simulate_many(const OccupancyGrid& world, const PosesView& poses) const;
    // The same into a caller's buffer of S * beam_count values.
    void simulate_many(const OccupancyGrid& world, const PosesView& poses, double* ranges_out) const;
    // Throws MemoryLimitError when the ranges of `scans` scans would exceed the memory limit
    // (memory_budget.hpp): for a caller that allocates the buffer itself.
    void require_output_memory(long long scans) const;

private:
    // One scan into ranges_out (beam_count values); the pose has been checked.
    void simulate_into(const OccupancyGrid& world, double x, double y, double heading_deg, double* ranges_out) const;

    int beam_count_;
    double step_deg_;
    double max_range_;
};

}  // namespace gridnav
