// gridnav_plan_bench: the planning benchmarks of `make bench` (benchmarks/planning_bench.py drives
// it). Each command prints one JSON object per line.
//
//   gridnav_plan_bench compare  PROBLEM --planners P1,P2,... [--seeds N] [--first-limit S] [--budget S]
//   gridnav_plan_bench optimum  PROBLEM
//   gridnav_plan_bench nearest  --sizes N1,N2,... [--queries Q] [--linear-queries Q] [--seed S]
//   gridnav_plan_bench scaling  --iterations N1,N2,... [--seeds N]
//
// PROBLEM is `--problem canonical`, or `--map FILE.map --scen FILE.scen --query K [--step S]
// [--goal-radius R]` for a MovingAI query (defaults: step 10, goal radius 2 cells). compare runs every
// planner once per seed, the planners interleaved (their order rotating with the seed), so that
// machine noise hits all of them alike.
#include <cstdint>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../command_line.hpp"
#include "../json_record.hpp"
#include "bench_problem.hpp"
#include "gridnav/any_angle_optimum.hpp"
#include "nearest_neighbors_timing.hpp"
#include "planner_runs.hpp"
#include "planner_scaling.hpp"

using namespace gridnav;
using namespace gridnav::plan_bench;

namespace {

// OMPL's generator is process-wide and takes its seed only before its first RNG exists.
constexpr std::uint_fast32_t kOmplSeed = 20240611;

using bench_cli::Options;
using bench_io::JsonRecord;
using bench_cli::option;

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> items;
    std::stringstream s(list);
    for (std::string item; std::getline(s, item, ',');) items.push_back(item);
    return items;
}

std::vector<long long> numbers(const std::string& list) {
    std::vector<long long> v;
    for (const std::string& item : split(list)) v.push_back(std::stoll(item));
    return v;
}

BenchProblem problem_from(const Options& o) {
    if (o.count("problem")) {
        if (o.at("problem") != "canonical") throw std::invalid_argument("--problem must be canonical");
        return canonical_problem();
    }
    return movingai_problem(option(o, "map", ""), option(o, "scen", ""), std::stoi(option(o, "query", "")),
                            std::stod(option(o, "step", "10")), std::stod(option(o, "goal-radius", "2")));
}

void print_problem(const BenchProblem& p) {
    const GridGeometry& g = p.grid.geometry();
    const double cells = static_cast<double>(g.cell_count());
    std::cout << JsonRecord()
                     .add("kind", "problem")
                     .add("problem", p.name)
                     .add("width", g.width())
                     .add("height", g.height())
                     .add("free_fraction", 1.0 - static_cast<double>(p.grid.occupied_count()) / cells)
                     .add("start_x", p.start.x())
                     .add("start_y", p.start.y())
                     .add("goal_x", p.goal.x())
                     .add("goal_y", p.goal.y())
                     .add("step", p.step)
                     .add("goal_radius", p.goal_radius)
                     .add("octile_length", p.octile_length)
                     .str()
              << "\n";
}

int compare(const Options& o) {
    const BenchProblem p = problem_from(o);
    std::vector<BenchPlanner> planners;
    for (const std::string& name : split(option(o, "planners", ""))) planners.push_back(bench_planner_from_name(name));
    const int seeds = std::stoi(option(o, "seeds", "30"));
    RunLimits limits;
    limits.first_solution_limit_s = std::stod(option(o, "first-limit", "1"));
    limits.anytime_budget_s = std::stod(option(o, "budget", "1"));
    print_problem(p);
    const PlannerRunner runner(p);
    for (int seed = 1; seed <= seeds; ++seed) {
        for (std::size_t k = 0; k < planners.size(); ++k) {
            const BenchPlanner planner = planners[(k + static_cast<std::size_t>(seed)) % planners.size()];
            const PlannerRun r = runner.run(planner, static_cast<std::uint64_t>(seed), limits);
            std::cout << JsonRecord()
                             .add("kind", "run")
                             .add("problem", p.name)
                             .add("planner", bench_planner_name(planner))
                             .add("seed", seed)
                             .add("solved", r.solved)
                             .add("path_valid", r.path_valid)
                             .add("time_to_first_solution_s", r.time_to_first_solution_s)
                             .add("first_length", r.first_length)
                             .add("final_length", r.final_length)
                             .add("iterations", r.iterations)
                             .add("vertices", r.vertices)
                             .add("elapsed_s", r.elapsed_s)
                             .add("improvements", r.improvements)
                             .str()
                      << std::endl;
        }
    }
    return 0;
}

int optimum(const Options& o) {
    const BenchProblem p = problem_from(o);
    const AnyAngleOptimum a = any_angle_optimum(p.grid, p.start, p.goal);
    std::vector<std::pair<double, double>> path;
    for (Eigen::Index i = 0; i < a.path.rows(); ++i) path.emplace_back(a.path(i, 0), a.path(i, 1));
    std::cout << JsonRecord()
                     .add("kind", "optimum")
                     .add("problem", p.name)
                     .add("length", a.length)
                     .add("octile_length", p.octile_length)
                     .add("corners", static_cast<long long>(a.corners))
                     .add("segment_checks", a.segment_checks)
                     .add("path", path)
                     .str()
              << "\n";
    return 0;
}

int nearest(const Options& o) {
    const std::vector<NearestTiming> timings =
        time_nearest_neighbors(numbers(option(o, "sizes", "")), std::stoll(option(o, "queries", "10000")),
                               std::stoll(option(o, "linear-queries", "200")), std::stoull(option(o, "seed", "1")));
    for (const NearestTiming& t : timings) {
        std::cout << JsonRecord()
                         .add("kind", "nearest")
                         .add("structure", t.structure)
                         .add("size", t.size)
                         .add("insert_s", t.insert_s)
                         .add("nearest_s", t.nearest_s)
                         .add("near_s", t.near_s)
                         .add("near_radius", t.near_radius)
                         .add("queries", t.queries)
                         .add("exact_fraction", t.exact_fraction)
                         .str()
                  << "\n";
    }
    return 0;
}

int scaling(const Options& o) {
    for (const ScalingPoint& s : time_planner_scaling(numbers(option(o, "iterations", "")),
                                                      std::stoi(option(o, "seeds", "3")))) {
        std::cout << JsonRecord()
                         .add("kind", "scaling")
                         .add("planner", planner_type_name(s.planner))
                         .add("iterations", s.iterations)
                         .add("seed", static_cast<long long>(s.seed))
                         .add("elapsed_s", s.elapsed_s)
                         .add("vertices", s.vertices)
                         .str()
                  << "\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    ompl::RNG::setSeed(kOmplSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // planners INFORM about every solve
    try {
        const std::string command = argc > 1 ? argv[1] : "";
        const Options o = bench_cli::parse_options(argc, argv, 2);
        if (command == "compare") return compare(o);
        if (command == "optimum") return optimum(o);
        if (command == "nearest") return nearest(o);
        if (command == "scaling") return scaling(o);
        std::cerr << "usage: gridnav_plan_bench compare|optimum|nearest|scaling [--option value ...]\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "gridnav_plan_bench: " << e.what() << "\n";
        return 1;
    }
}
