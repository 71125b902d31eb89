#pragma once
// The validity checker of the pose space: a pose is valid when the robot's footprint placed there
// overlaps no occupied cell, a motion when the whole curve the motion model drives between the two
// poses does (footprint_check.hpp: exact for straight pieces, conservative by a stated bound along arcs
// and turns in place). So every path a planner returns is certified collision-free for the footprint
// along its continuous motion.
#include "gridnav/footprint_check.hpp"
#include "gridnav/se2_space.hpp"

namespace gridnav {

class Se2Validity {
public:
    // Keeps references to `space` and `checker`, which must outlive it.
    Se2Validity(const Se2Space& space, const FootprintChecker& checker) : space_(&space), checker_(&checker) {}

    bool state_valid(const Pose2& p) const { return checker_->pose_free(p); }
    // Directed: the curve from `from` to `to`, as the path drives it.
    bool motion_valid(const Pose2& from, const Pose2& to) const { return checker_->curve_free(space_->curve(from, to)); }

    const FootprintChecker& checker() const { return *checker_; }

private:
    const Se2Space* space_;
    const FootprintChecker* checker_;
};

}  // namespace gridnav
