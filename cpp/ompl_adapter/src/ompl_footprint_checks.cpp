#include "gridnav/ompl_footprint_checks.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

namespace gridnav::ompl_footprint {

namespace ob = ompl::base;

Pose2 pose_of(const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return Pose2{se2->getX(), se2->getY(), se2->getYaw()};
}

FootprintValidityChecker::FootprintValidityChecker(const ob::SpaceInformationPtr& si, const FootprintChecker& checker)
    : ob::StateValidityChecker(si), checker_(checker) {}

bool FootprintValidityChecker::isValid(const ob::State* s) const { return checker_.pose_free(pose_of(s)); }

CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr& si, const FootprintChecker& checker,
                                                   const MotionModel& model)
    : ob::MotionValidator(si), checker_(checker), model_(model) {
    validate(model_);
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const bool free = checker_.curve_free(shortest_curve(model_, pose_of(s1), pose_of(s2)));
    if (free) {
        ++valid_;
    } else {
        ++invalid_;
    }
    return free;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
    const Curve curve = shortest_curve(model_, pose_of(s1), pose_of(s2));
    if (checker_.curve_free(curve)) {
        ++valid_;
        return true;
    }
    ++invalid_;
    const double length = curve.length();
    double free_fraction = 0.0;
    double blocked_fraction = 1.0;
    for (int i = 0; i < 16; ++i) {
        const double mid = 0.5 * (free_fraction + blocked_fraction);
        if (checker_.curve_free(truncate_by_cost(model_, curve, mid * length))) {
            free_fraction = mid;
        } else {
            blocked_fraction = mid;
        }
    }
    // The state returned must be what a planner's edge to it is: the shortest curve from s1 to it,
    // which may be another curve than the prefix where two words tie in length. Certified as such,
    // backing off toward s1 until it is.
    Pose2 end = pose_of(s1);
    double fraction = 0.0;
    for (double f = free_fraction; f > 1.0 / 65536.0; f *= 0.5) {
        const Pose2 p = truncate_by_cost(model_, curve, f * length).end();
        const Pose2 wrapped{p.x, p.y, wrap_angle(p.yaw)};
        if (checker_.curve_free(shortest_curve(model_, pose_of(s1), wrapped))) {
            end = wrapped;
            fraction = f;
            break;
        }
    }
    last_valid.second = fraction;
    if (last_valid.first != nullptr) {
        auto* se2 = last_valid.first->as<ob::SE2StateSpace::StateType>();
        se2->setXY(end.x, end.y);
        se2->setYaw(end.yaw);
    }
    return false;
}

}  // namespace gridnav::ompl_footprint
