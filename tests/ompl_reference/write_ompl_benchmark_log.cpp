// Writes the log of OMPL's own ompl::tools::Benchmark on a trivial problem (an empty unit square,
// RRT, RRT-Connect and RRT* (whose best cost over time fills the log's progress section), two runs
// each, one experiment parameter) to the path given, so that the tests can compare the structure of
// gridnav's OMPL benchmark logs (python/gridnav/formats/ompl_benchmark_log.py) with the one OMPL writes.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: " << argv[0] << " LOG\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);  // every random process seeded
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    setup.setStartAndGoalStates(start, goal, 0.05);
    setup.setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation()));

    ompl::tools::Benchmark benchmark(setup, "trivial");
    benchmark.addPlanner(std::make_shared<og::RRT>(setup.getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    benchmark.addPlanner(std::make_shared<og::RRTstar>(setup.getSpaceInformation()));
    benchmark.addExperimentParameter("side", "REAL", "1");
    ompl::tools::Benchmark::Request request(0.2, 1024.0, 2);
    request.displayProgress = false;
    request.saveConsoleOutput = false;  // no ompl_HOST_DATE.console file in the working folder
    benchmark.benchmark(request);
    return benchmark.saveResultsToFile(argv[1]) ? 0 : 1;
}
