#include "gridnav/rrt_star.hpp"

#include "gridnav/pose_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/portable_random.hpp"
#include "rrt_star_search.hpp"

namespace gridnav {

template <class Problem>
void rrt_star(const Problem& problem, std::mt19937_64& rng, PlannerResult& result) {
    detail::run_rrt_star<Problem, false>(problem, rng, result);
}

template void rrt_star<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
template void rrt_star<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

double default_rrt_star_gamma(double free_area) {
    if (!std::isfinite(free_area) || free_area <= 0.0) {
        throw std::invalid_argument("default_rrt_star_gamma: free_area must be finite and > 0, got " + format_number(free_area));
    }
    constexpr double kPi = 3.14159265358979323846;
    return 1.1 * std::sqrt(6.0 * free_area / kPi);
}

double resolved_rrt_star_gamma(const PlannerOptions& options, double free_measure) {
    if (options.gamma.has_value()) return *options.gamma;
    return free_measure > 0.0 ? default_rrt_star_gamma(free_measure) : 0.0;
}

double rrt_star_radius(double gamma, std::size_t n, double step) {
    if (n <= 1) return 0.0;
    const double dn = static_cast<double>(n);
    return std::min(gamma * std::sqrt(portable_log(dn) / dn), step);
}

namespace {
void require_dimension(int dimension, const char* what) {
    if (dimension != 2 && dimension != 3) {
        throw std::invalid_argument(std::string(what) + ": dimension must be 2 or 3, got " + std::to_string(dimension));
    }
}
}  // namespace

double default_rrt_star_gamma(double measure, int dimension) {
    require_dimension(dimension, "default_rrt_star_gamma");
    if (dimension == 2) return default_rrt_star_gamma(measure);
    if (!std::isfinite(measure) || measure <= 0.0) {
        throw std::invalid_argument("default_rrt_star_gamma: measure must be finite and > 0, got " + format_number(measure));
    }
    constexpr double kPi = 3.14159265358979323846;
    // 2 (4/3)^(1/3) (mu / (4 pi / 3))^(1/3) = 2 (mu / pi)^(1/3)
    return 1.1 * 2.0 * std::cbrt(measure / kPi);
}

double resolved_rrt_star_gamma(const PlannerOptions& options, double free_measure, int dimension) {
    if (options.gamma.has_value()) return *options.gamma;
    return free_measure > 0.0 ? default_rrt_star_gamma(free_measure, dimension) : 0.0;
}

double rrt_star_radius(double gamma, std::size_t n, double step, int dimension) {
    require_dimension(dimension, "rrt_star_radius");
    if (dimension == 2) return rrt_star_radius(gamma, n, step);
    if (n <= 1) return 0.0;
    const double dn = static_cast<double>(n);
    return std::min(gamma * std::cbrt(portable_log(dn) / dn), step);
}

}  // namespace gridnav
