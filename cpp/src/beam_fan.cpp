#include "gridnav/beam_fan.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gridnav/direction.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/traversal.hpp"

namespace gridnav {

BeamFan::BeamFan(int beam_count, double step_deg, double max_range)
    : beam_count_(beam_count), step_deg_(step_deg), max_range_(max_range) {
    if (beam_count < 1) {
        throw std::invalid_argument("BeamFan: beam_count must be >= 1, got " + std::to_string(beam_count));
    }
    // Every scan holds its angles and its ranges.
    require_memory(static_cast<double>(beam_count) * 2 * sizeof(double),
                   "a scan of " + std::to_string(beam_count) + " beams", "BeamFan");
    if (!std::isfinite(step_deg)) {
        throw std::invalid_argument("BeamFan: step_deg must be finite, got " + format_number(step_deg));
    }
    if (!std::isfinite(max_range) || max_range <= 0.0) {
        throw std::invalid_argument("BeamFan: max_range must be finite and > 0, got " + format_number(max_range));
    }
}

std::vector<double> BeamFan::angles_deg(double heading_deg) const {
    if (!std::isfinite(heading_deg)) throw std::invalid_argument("BeamFan.angles_deg: heading must be finite");
    std::vector<double> out(beam_count_);
    for (int k = 0; k < beam_count_; ++k) {
        // 2k - (n-1) is an integer, so a fan of whole-degree steps has whole-degree beams.
        out[k] = heading_deg + 0.5 * (2 * k - (beam_count_ - 1)) * step_deg_;
    }
    return out;
}

namespace {

// Throws unless the pose is finite and its position inside the world; `what` names it in the message.
void check_pose(const GridGeometry& g, double x, double y, double heading_deg, const char* caller,
                const std::string& what) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading_deg)) {
        throw std::invalid_argument(std::string(caller) + ": " + what + " = (" + format_number(x) + ", " +
                                    format_number(y) + ", " + format_number(heading_deg) + ") must be finite");
    }
    if (!g.contains_point(x, y)) {
        throw std::invalid_argument(std::string(caller) + ": " + what + " position " + format_point(x, y) +
                                    " lies outside the world (" + g.describe() + ")");
    }
}

}  // namespace

std::vector<double> BeamFan::simulate(const OccupancyGrid& world, double x, double y, double heading_deg) const {
    check_pose(world.geometry(), x, y, heading_deg, "BeamFan.simulate", "pose");
    std::vector<double> ranges(beam_count_);
    simulate_into(world, x, y, heading_deg, ranges.data());
    return ranges;
}

std::vector<double> BeamFan::simulate_many(const OccupancyGrid& world, const PosesView& poses) const {
    require_output_memory(poses.rows());
    std::vector<double> ranges(static_cast<std::size_t>(poses.rows()) * beam_count_);
    simulate_many(world, poses, ranges.data());
    return ranges;
}

void BeamFan::simulate_many(const OccupancyGrid& world, const PosesView& poses, double* ranges_out) const {
    for (Eigen::Index i = 0; i < poses.rows(); ++i) {
        check_pose(world.geometry(), poses(i, 0), poses(i, 1), poses(i, 2), "BeamFan.simulate_many",
                   "poses[" + std::to_string(i) + "]");
    }
    for (Eigen::Index i = 0; i < poses.rows(); ++i) {
        simulate_into(world, poses(i, 0), poses(i, 1), poses(i, 2), ranges_out + i * beam_count_);
    }
}

void BeamFan::require_output_memory(long long scans) const {
    require_memory(static_cast<double>(scans) * beam_count_ * sizeof(double),
                   "the ranges of " + std::to_string(scans) + " scans of " + std::to_string(beam_count_) + " beams",
                   "BeamFan.simulate_many");
}

void BeamFan::simulate_into(const OccupancyGrid& world, double x, double y, double heading_deg,
                            double* ranges_out) const {
    const GridGeometry& g = world.geometry();
    const std::vector<double> angles = angles_deg(heading_deg);
    for (int k = 0; k < beam_count_; ++k) {
        ranges_out[k] = std::numeric_limits<double>::infinity();
        const Vector2 d = direction_from_degrees(angles[k]);
        CellWalker w(g, x, y, d.x(), d.y());
        while (w.inside() && w.entry() <= max_range_) {
            if (world.occupied_unchecked(w.cell())) {
                ranges_out[k] = w.entry();
                break;
            }
            w.step();
        }
    }
}

}  // namespace gridnav
