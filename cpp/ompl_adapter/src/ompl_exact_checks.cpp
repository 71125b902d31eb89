#include "gridnav/ompl_exact_checks.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <limits>
#include <memory>

#include "gridnav/segment_check.hpp"

namespace gridnav::ompl_exact {

namespace ob = ompl::base;

Vector2 point_of(const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return Vector2(v[0], v[1]);
}

ExactMotionValidator::ExactMotionValidator(const ob::SpaceInformationPtr& si, const OccupancyGrid& grid)
    : MotionValidator(si), grid_(grid) {}

bool ExactMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const bool free = free_both_ways(point_of(s1), point_of(s2));
    (free ? valid_ : invalid_)++;
    return free;
}

bool ExactMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& last_valid) const {
    const Vector2 a = point_of(s1);
    const Vector2 b = point_of(s2);
    if (free_both_ways(a, b)) {
        ++valid_;
        return true;
    }
    ++invalid_;
    double lo = 0.0;  // s1 is valid by OMPL's contract
    double hi = 1.0;
    for (int i = 0; i < 48; ++i) {
        const double mid = 0.5 * (lo + hi);
        (free_both_ways(a, a + (b - a) * mid) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    last_valid.second = lo;
    return false;
}

bool ExactMotionValidator::free_both_ways(const Vector2& a, const Vector2& b) const {
    return segment_is_free(grid_, a, b) && segment_is_free(grid_, b, a);
}

ob::SpaceInformationPtr make_space_information(const OccupancyGrid& grid) {
    const GridGeometry& g = grid.geometry();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, g.origin_x());
    bounds.setHigh(0, g.origin_x() + g.width() * g.resolution());
    bounds.setLow(1, g.origin_y());
    bounds.setHigh(1, g.origin_y() + g.height() * g.resolution());
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([&grid](const ob::State* s) {
        const Vector2 p = point_of(s);
        return grid.is_free_point(p.x(), p.y());
    });
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, grid));
    si->setup();
    return si;
}

double exact_goal_threshold() { return std::numeric_limits<double>::epsilon(); }

ob::ProblemDefinitionPtr make_problem(const ob::SpaceInformationPtr& si, const Vector2& start, const Vector2& goal) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::RealVectorStateSpace> s(si);
    s[0] = start.x();
    s[1] = start.y();
    ob::ScopedState<ob::RealVectorStateSpace> g(si);
    g[0] = goal.x();
    g[1] = goal.y();
    // What SimpleSetup::setStartAndGoalStates(start, goal) does, without a SimpleSetup.
    pdef->setStartAndGoalStates(s.get(), g.get(), exact_goal_threshold());
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    return pdef;
}

Points2 solution_points(const ompl::geometric::PathGeometric& path) {
    const std::size_t n = path.getStateCount();
    Points2 p(static_cast<Eigen::Index>(n), 2);
    for (std::size_t i = 0; i < n; ++i) p.row(static_cast<Eigen::Index>(i)) = point_of(path.getState(i)).transpose();
    return p;
}

double polyline_length(const Points2& p) {
    double length = 0.0;
    for (Eigen::Index i = 1; i < p.rows(); ++i) length += (p.row(i) - p.row(i - 1)).norm();
    return length;
}

}  // namespace gridnav::ompl_exact
