// tree_curve_points (motion_model.hpp): a whole tree's edges sampled in one call, so that a picture of
// a pose planner's tree costs one crossing of the Python boundary, not one per vertex.
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/motion_model.hpp"

namespace gridnav {

Points2 tree_curve_points(const MotionModel& model, const std::vector<Pose2>& nodes, const std::vector<long long>& parents,
                          double spacing, bool child_to_parent) {
    constexpr const char* fn = "tree_curve_points";
    validate(model);
    if (nodes.size() != parents.size()) {
        throw std::invalid_argument(std::string(fn) + ": nodes and parents must have the same length, got " +
                                    std::to_string(nodes.size()) + " and " + std::to_string(parents.size()));
    }
    if (!(spacing > 0.0)) throw std::invalid_argument(std::string(fn) + ": spacing must be > 0, got " + format_number(spacing));
    const long long n = static_cast<long long>(nodes.size());
    for (long long i = 0; i < n; ++i) {
        const Pose2& p = nodes[static_cast<std::size_t>(i)];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
            throw std::invalid_argument(std::string(fn) + ": nodes[" + std::to_string(i) + "] must be finite, got (" +
                                        format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.yaw) + ")");
        }
        const long long parent = parents[static_cast<std::size_t>(i)];
        if (parent < -1 || parent >= n || parent == i) {
            throw std::invalid_argument(std::string(fn) + ": parents[" + std::to_string(i) +
                                        "] must be -1 or the index of another vertex (0.." + std::to_string(n - 1) +
                                        "), got " + std::to_string(parent));
        }
    }
    // The curves first, so that the polyline is allocated once at its size; each is solved once.
    std::vector<Curve> curves;
    double rows = 0.0;
    for (long long i = 0; i < n; ++i) {
        const long long parent = parents[static_cast<std::size_t>(i)];
        if (parent < 0) continue;
        const Pose2& child = nodes[static_cast<std::size_t>(i)];
        const Pose2& from = nodes[static_cast<std::size_t>(parent)];
        curves.push_back(child_to_parent ? shortest_curve(model, child, from) : shortest_curve(model, from, child));
        rows += sample_count(curves.back(), spacing) + (curves.size() > 1 ? 1.0 : 0.0);
    }
    require_memory(rows * 2.0 * sizeof(double),
                   "the curves of " + std::to_string(curves.size()) + " edges at spacing " + format_number(spacing), fn);
    Points2 out(static_cast<Eigen::Index>(rows), 2);
    Eigen::Index row = 0;
    for (std::size_t k = 0; k < curves.size(); ++k) {
        if (k > 0) out.row(row++).setConstant(std::numeric_limits<double>::quiet_NaN());
        for (const CurvePoint& point : sample_curve(curves[k], spacing)) {
            out(row, 0) = point.pose.x;
            out(row, 1) = point.pose.y;
            ++row;
        }
    }
    return out;
}

}  // namespace gridnav
