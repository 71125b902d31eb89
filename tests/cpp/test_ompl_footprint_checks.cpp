// OMPL's planners on gridnav's certified footprint check (ompl_footprint_checks.hpp), as the SE(2)
// benchmark uses them: a state is valid exactly where FootprintChecker::pose_free says so, a motion
// exactly where the model's shortest curve is certified free, the curve OMPL's Reeds-Shepp space
// interpolates, and the last valid state of a blocked motion is reached by a certified free curve.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <random>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "gridnav/footprint.hpp"
#include "gridnav/footprint_check.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/ompl_footprint_checks.hpp"

using namespace gridnav;
namespace ob = ompl::base;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 5.0;

struct Scene {
    OccupancyGrid grid{GridGeometry(60, 40, 1.0, 0.0, 0.0)};
    std::unique_ptr<FootprintChecker> checker;
    MotionModel model;
    std::shared_ptr<ob::ReedsSheppStateSpace> space;
    ob::SpaceInformationPtr si;

    Scene() {
        grid.add_rectangle(25.0, 0.0, 30.0, 25.0);
        grid.add_rectangle(40.0, 20.0, 45.0, 40.0);
        checker = std::make_unique<FootprintChecker>(grid, Footprint::rectangle(4.0, 2.0, 1.0), 0.05);
        model.kind = MotionKind::ReedsShepp;
        model.turning_radius = kRadius;
        space = std::make_shared<ob::ReedsSheppStateSpace>(kRadius);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, 0.0), bounds.setHigh(0, 60.0), bounds.setLow(1, 0.0), bounds.setHigh(1, 40.0);
        space->setBounds(bounds);
        si = std::make_shared<ob::SpaceInformation>(space);
    }

    void set(ob::State* s, const Pose2& p) const {
        auto* se2 = s->as<ob::SE2StateSpace::StateType>();
        se2->setX(p.x);
        se2->setY(p.y);
        se2->setYaw(p.yaw);
    }
};

Pose2 random_pose(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> x(3.0, 57.0), y(3.0, 37.0), yaw(-kPi, kPi);
    return {x(rng), y(rng), yaw(rng)};
}

}  // namespace

TEST_CASE("OMPL's validity and motion checks are gridnav's certified ones, and the last valid state is reached freely") {
    Scene scene;
    const ompl_footprint::FootprintValidityChecker validity(scene.si, *scene.checker);
    const ompl_footprint::CertifiedMotionValidator motions(scene.si, *scene.checker, scene.model);
    ob::State* a = scene.si->allocState();
    ob::State* b = scene.si->allocState();
    ob::State* last = scene.si->allocState();
    std::mt19937_64 rng(7);
    int blocked = 0, free = 0;
    for (int i = 0; i < 400; ++i) {
        const Pose2 p = random_pose(rng), q = random_pose(rng);
        scene.set(a, p);
        scene.set(b, q);
        CHECK(validity.isValid(a) == scene.checker->pose_free(p));
        CHECK(same_pose(ompl_footprint::pose_of(a), p, 0.0));
        if (!scene.checker->pose_free(p)) continue;
        const Curve c = shortest_curve(scene.model, p, q);
        // The curve gridnav checks is the one OMPL's space measures and interpolates.
        CHECK(c.length() == doctest::Approx(scene.space->distance(a, b)).epsilon(1e-9));
        const bool ok = scene.checker->curve_free(c);
        CHECK(motions.checkMotion(a, b) == ok);
        std::pair<ob::State*, double> last_valid(last, -1.0);
        const bool ok_too = motions.checkMotion(a, b, last_valid);
        CHECK(ok_too == ok);
        if (ok) {
            ++free;
            continue;
        }
        ++blocked;
        CHECK(last_valid.second >= 0.0);
        CHECK(last_valid.second < 1.0);
        // KPIECE1 adds the last valid state with an edge from a: that edge must be free.
        const Pose2 reached = ompl_footprint::pose_of(last);
        CHECK(scene.checker->curve_free(shortest_curve(scene.model, p, reached)));
    }
    CHECK(blocked > 50);
    CHECK(free > 20);
    scene.si->freeState(a);
    scene.si->freeState(b);
    scene.si->freeState(last);
}
