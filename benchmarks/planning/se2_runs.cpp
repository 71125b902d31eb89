#include "se2_runs.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sst/SST.h>

#include "gridnav/ompl_exact_checks.hpp"
#include "gridnav/ompl_footprint_checks.hpp"
#include "gridnav/pose_planner.hpp"

namespace gridnav::plan_bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr Se2Planner kAllPlanners[] = {
    Se2Planner::GridnavRrtConnect, Se2Planner::GridnavRrt,  Se2Planner::GridnavHybridAStar,
    Se2Planner::OmplRrtConnect,    Se2Planner::OmplRrtStar, Se2Planner::OmplInformedRrtStar,
    Se2Planner::OmplBitStar,       Se2Planner::OmplKpiece1, Se2Planner::OmplSst,
};

// SST keeps its best solution to itself until solve() returns, an approximate one too (the path to
// the state nearest the goal); an exact one is read here, so that the run can stop there as every
// other run does. prevSolution_ runs from its last state back to the start.
class FirstSolutionSst : public og::SST {
public:
    using og::SST::SST;
    bool has_exact_solution() const {
        return !prevSolution_.empty() && pdef_->getGoal()->isSatisfied(prevSolution_.front());
    }
};

Robot with_motion(const Robot& robot, MotionKind kind) {
    Robot r = robot;
    r.motion.kind = kind;
    return r;
}

// Both checks of a path given as the poses its curves join (see se2_runs.hpp).
void check_path(const FootprintChecker& checker, const MotionModel& model, const std::vector<Pose2>& poses, Se2Run& run) {
    run.edges = poses.empty() ? 0 : static_cast<long long>(poses.size()) - 1;
    run.certified_free = !poses.empty();
    run.sampled_free = !poses.empty();
    const double spacing = checker.geometry().resolution() / 100.0;
    for (std::size_t i = 1; i < poses.size(); ++i) {
        const Curve curve = shortest_curve(model, poses[i - 1], poses[i]);
        if (!checker.curve_free(curve)) run.certified_free = false;
        for (const CurvePoint& p : sample_curve(curve, spacing)) {
            if (!checker.pose_free(p.pose)) {
                run.sampled_free = false;
                break;
            }
        }
    }
}

}  // namespace

Se2Planner se2_planner_from_name(const std::string& name) {
    for (Se2Planner p : kAllPlanners) {
        if (name == se2_planner_name(p)) return p;
    }
    throw std::invalid_argument("unknown SE(2) planner '" + name + "'");
}

const char* se2_planner_name(Se2Planner planner) {
    switch (planner) {
        case Se2Planner::GridnavRrtConnect: return "gridnav-rrt-connect";
        case Se2Planner::GridnavRrt: return "gridnav-rrt";
        case Se2Planner::GridnavHybridAStar: return "gridnav-hybrid-a-star";
        case Se2Planner::OmplRrtConnect: return "ompl-rrtconnect";
        case Se2Planner::OmplRrtStar: return "ompl-rrtstar";
        case Se2Planner::OmplInformedRrtStar: return "ompl-informed-rrtstar";
        case Se2Planner::OmplBitStar: return "ompl-bitstar";
        case Se2Planner::OmplKpiece1: return "ompl-kpiece1";
        default: return "ompl-sst";
    }
}

bool is_gridnav(Se2Planner planner) {
    return planner == Se2Planner::GridnavRrtConnect || planner == Se2Planner::GridnavRrt ||
           planner == Se2Planner::GridnavHybridAStar;
}

const char* se2_setup_name(Se2Setup setup) {
    switch (setup) {
        case Se2Setup::Gridnav: return "gridnav";
        case Se2Setup::Certified: return "certified";
        default: return "discrete";
    }
}

Se2Runner::Se2Runner(const Se2Scene& scene) : scene_(scene) {}

Se2Run Se2Runner::run(Se2Planner planner, MotionKind motion, Se2Setup setup, std::uint64_t seed,
                      double time_limit_s) const {
    if (motion == MotionKind::PointTurn) throw std::invalid_argument("the SE(2) comparison is for cars");
    if (is_gridnav(planner) != (setup == Se2Setup::Gridnav)) {
        throw std::invalid_argument("gridnav's planners run in set-up gridnav, OMPL's in certified or discrete");
    }
    const Robot robot = with_motion(scene_.robot, motion);
    try {
        if (is_gridnav(planner)) return run_gridnav(planner, robot, seed, time_limit_s);
        return run_ompl(planner, robot, setup, time_limit_s);
    } catch (const std::exception& e) {
        Se2Run failed;
        failed.error = e.what();
        return failed;
    }
}

Se2Run Se2Runner::run_gridnav(Se2Planner planner, const Robot& robot, std::uint64_t seed, double time_limit_s) const {
    PlannerOptions o;
    o.planner = planner == Se2Planner::GridnavRrtConnect ? PlannerType::RrtConnect
              : planner == Se2Planner::GridnavRrt        ? PlannerType::Rrt
                                                         : PlannerType::HybridAStar;
    o.step = scene_.step;
    o.goal_radius = scene_.goal_radius;
    o.max_iterations = std::nullopt;  // the time limit (or the first solution) ends the run
    o.time_limit_s = time_limit_s;
    o.keep_running = false;
    o.seed = seed;
    const PosePlanner pose_planner(scene_.grid, robot, o);

    const Clock::time_point t0 = Clock::now();
    const PlannerResult r = pose_planner.plan(scene_.start, scene_.goal);
    const double elapsed = seconds_since(t0);
    Se2Run run;
    run.setup_s = pose_planner.setup_s();
    run.motion_checks = -1;
    if (planner != Se2Planner::GridnavHybridAStar) run.setting = o.step;
    run.vertices = r.tree ? r.tree->nodes.rows() + (r.goal_tree ? r.goal_tree->nodes.rows() : 0)
                          : (r.expanded ? r.expanded->rows() : 0);
    run.solved = r.status == PlannerStatus::Solved;
    if (!run.solved) return run;
    run.time_to_first_solution_s = elapsed;
    run.first_length = r.poses->travelled;
    check_path(pose_planner.checker(), robot.motion, r.poses->waypoints, run);
    return run;
}

Se2Run Se2Runner::run_ompl(Se2Planner planner, const Robot& robot, Se2Setup setup, double time_limit_s) const {
    const double radius = robot.motion.turning_radius;
    ob::StateSpacePtr space = robot.motion.kind == MotionKind::ReedsShepp
                                  ? ob::StateSpacePtr(std::make_shared<ob::ReedsSheppStateSpace>(radius))
                                  : ob::StateSpacePtr(std::make_shared<ob::DubinsStateSpace>(radius));
    const GridGeometry& g = scene_.grid.geometry();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, g.origin_x());
    bounds.setHigh(0, g.origin_x() + g.width() * g.resolution());
    bounds.setLow(1, g.origin_y());
    bounds.setHigh(1, g.origin_y() + g.height() * g.resolution());
    space->as<ob::SE2StateSpace>()->setBounds(bounds);

    const FootprintChecker checker(scene_.grid, robot.footprint, robot.check_tolerance);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ompl_footprint::FootprintValidityChecker>(si, checker));
    if (setup == Se2Setup::Certified) {
        si->setMotionValidator(std::make_shared<ompl_footprint::CertifiedMotionValidator>(si, checker, robot.motion));
    }
    si->setup();

    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(scene_.start.x, scene_.start.y);
    start->setYaw(scene_.start.yaw);
    goal->setXY(scene_.goal.x, scene_.goal.y);
    goal->setYaw(scene_.goal.yaw);
    pdef->setStartAndGoalStates(start, goal, ompl_exact::exact_goal_threshold());
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

    // Every planner ends at its first solution: RRTConnect and KPIECE1 by themselves, the others by
    // the termination condition once they have one.
    bool found = false;
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) { found = true; });
    ob::PlannerPtr p;
    std::function<bool()> has_solution = [&]() { return found; };
    std::function<double()> range;
    switch (planner) {
        case Se2Planner::OmplRrtConnect: {
            auto q = std::make_shared<og::RRTConnect>(si);
            range = [q]() { return q->getRange(); };
            p = q;
            break;
        }
        case Se2Planner::OmplRrtStar: {
            auto q = std::make_shared<og::RRTstar>(si);
            range = [q]() { return q->getRange(); };
            p = q;
            break;
        }
        case Se2Planner::OmplInformedRrtStar: {
            auto q = std::make_shared<og::InformedRRTstar>(si);
            range = [q]() { return q->getRange(); };
            p = q;
            break;
        }
        case Se2Planner::OmplBitStar: {
            auto q = std::make_shared<og::BITstar>(si);
            has_solution = [q]() { return std::isfinite(q->bestCost().value()); };
            p = q;
            break;
        }
        case Se2Planner::OmplKpiece1: {
            auto q = std::make_shared<og::KPIECE1>(si);
            range = [q]() { return q->getRange(); };
            p = q;
            break;
        }
        default: {
            auto q = std::make_shared<FirstSolutionSst>(si);
            has_solution = [q]() { return q->has_exact_solution(); };
            range = [q]() { return q->getRange(); };
            p = q;
            break;
        }
    }
    p->setProblemDefinition(pdef);
    Se2Run run;
    const Clock::time_point setup_started = Clock::now();
    p->setup();
    run.setup_s = seconds_since(setup_started);
    if (range) run.setting = range();
    if (setup == Se2Setup::Discrete) {
        run.resolution = si->getStateValidityCheckingResolution() * space->getMaximumExtent();
    }

    const Clock::time_point t0 = Clock::now();
    const Clock::time_point deadline =
        t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit_s));
    const ob::PlannerTerminationCondition ptc([&]() { return has_solution() || Clock::now() >= deadline; });
    const ob::PlannerStatus status = p->solve(ptc);
    const double elapsed = seconds_since(t0);
    run.motion_checks = static_cast<long long>(si->getMotionValidator()->getCheckedMotionCount());
    ob::PlannerData data(si);
    p->getPlannerData(data);
    run.vertices = data.numVertices();
    run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (!run.solved) return run;
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Pose2> poses;
    for (std::size_t i = 0; i < path->getStateCount(); ++i) poses.push_back(ompl_footprint::pose_of(path->getState(i)));
    if (!same_pose(poses.back(), scene_.goal, 1e-9)) {
        throw std::logic_error(std::string(se2_planner_name(planner)) + "'s path does not end at the goal state");
    }
    run.time_to_first_solution_s = elapsed;
    run.first_length = path->length();
    check_path(checker, robot.motion, poses, run);
    return run;
}

}  // namespace gridnav::plan_bench
