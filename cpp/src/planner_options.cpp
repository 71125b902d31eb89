#include "gridnav/planner_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/grid_geometry.hpp"

namespace gridnav {

void validate(const PlannerOptions& o) {
    // Options are named as Python spells them: the bindings pass every message through unchanged.
    auto fail = [](const std::string& what, double v) {
        throw std::invalid_argument("Planner: " + what + ", got " + format_number(v));
    };
    auto finite = [&fail](const char* option, double v) {
        if (!std::isfinite(v)) fail(std::string(option) + " must be finite", v);
    };
    finite("step", o.step);
    if (o.step <= 0.0) fail("step must be > 0", o.step);
    if (!(o.goal_bias >= 0.0 && o.goal_bias <= 1.0)) fail("goal_bias must lie in [0, 1]", o.goal_bias);
    finite("goal_radius", o.goal_radius);
    if (o.goal_radius < 0.0) fail("goal_radius must be >= 0", o.goal_radius);
    if (o.max_iterations && *o.max_iterations < 1) {
        throw std::invalid_argument("Planner: max_iterations must be >= 1, got " + std::to_string(*o.max_iterations));
    }
    if (std::isnan(o.time_limit_s) || o.time_limit_s <= 0.0) fail("time_limit must be > 0 (seconds)", o.time_limit_s);
    if (!o.max_iterations && !std::isfinite(o.time_limit_s) && planner_info(o.planner).kind != PlannerKind::ExactSearch) {
        throw std::invalid_argument(
            "Planner: max_iterations None (no iteration budget) needs a finite time_limit, got inf: the run would "
            "never end without a path");
    }
    if (o.gamma.has_value()) {
        finite("gamma", *o.gamma);
        if (*o.gamma <= 0.0) fail("gamma must be > 0 when given", *o.gamma);
    }
    finite("robot_radius", o.robot_radius);
    if (o.robot_radius < 0.0) fail("robot_radius must be >= 0", o.robot_radius);
}

}  // namespace gridnav
