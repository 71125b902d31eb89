#pragma once
// OMPL's geometric planners for a robot with a footprint on ompl::base::ReedsSheppStateSpace or
// DubinsStateSpace (whose SE(2) states store yaw in radians counter-clockwise, gridnav's convention):
// a state is valid when FootprintChecker::pose_free holds there, and the certified motion check
// replaces OMPL's sampled one (DiscreteMotionValidator, which checks the states it interpolates at
// its resolution and nothing between them): a motion is gridnav's shortest_curve of the model between
// the two states (the shortest Reeds-Shepp or Dubins curve, the one the state space interpolates),
// free under FootprintChecker::curve_free. The checker must outlive every object built on it.
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include "gridnav/footprint_check.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/se2_curve.hpp"

namespace gridnav::ompl_footprint {

// The pose of a state of an SE2StateSpace (ReedsShepp and Dubins derive from it).
Pose2 pose_of(const ompl::base::State* s);

class FootprintValidityChecker : public ompl::base::StateValidityChecker {
public:
    FootprintValidityChecker(const ompl::base::SpaceInformationPtr& si, const FootprintChecker& checker);
    bool isValid(const ompl::base::State* s) const override;

private:
    const FootprintChecker& checker_;
};

class CertifiedMotionValidator : public ompl::base::MotionValidator {
public:
    // `model`: the model whose shortest curve the state space interpolates (Reeds-Shepp at reverse
    // cost 1 and no gear-change cost, or Dubins, at the space's turning radius).
    CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& si, const FootprintChecker& checker,
                             const MotionModel& model);

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;

    // The longest free prefix of the curve, by bisection of its length on the certified check (to
    // 2^-16): last_valid.second the fraction, last_valid.first (when given) the pose at its end.
    // KPIECE1 adds that state to its tree with an edge from s1, i.e. the shortest curve from s1 to
    // it, which need not be the prefix where two curves tie in length: the state is returned only
    // once that curve is certified free too, halving the fraction until it is (0 and s1 otherwise).
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& last_valid) const override;

private:
    const FootprintChecker& checker_;
    MotionModel model_;
};

}  // namespace gridnav::ompl_footprint
