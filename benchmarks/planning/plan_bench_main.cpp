// gridnav_plan_bench: the planning benchmarks of `make bench` (benchmarks/planning_bench.py drives
// it). Each command prints one JSON object per line; `gridnav_plan_bench COMMAND --help` lists its
// options and their defaults.
//
//   gridnav_plan_bench compare  PROBLEM --planners P1[+POST][@V1[:B1]],P2[@V2],... [--seeds N] [--first-limit S] [--budget S]
//   gridnav_plan_bench optimum  PROBLEM [--repeat N]
//   gridnav_plan_bench nearest  --sizes N1,N2,... [--queries Q] [--linear-queries Q] [--seed S]
//   gridnav_plan_bench scaling  --iterations N1,N2,... [--seeds N]
//   gridnav_plan_bench se2      --scenario canonical-car|parking --planners P1,P2,... [--motions M1,M2]
//                               [--seeds N] [--time-limit S]
//
// PROBLEM is `--problem canonical`, or `--map FILE.map --scen FILE.scen --query K [--step S]
// [--goal-radius R]` for a MovingAI query (defaults: step 10, goal radius 2 cells), or `--map FILE.map
// --start X,Y --goal X,Y` for a query of one's own on a MovingAI-format map (a real map exported to
// that format). compare runs every planner once per seed, the planners interleaved (their order
// rotating with the seed), so that machine noise hits all of them alike; P@V runs planner P at
// setting V (planner_runs.hpp: a steer distance, or the BIT* family's samples per batch), P@V:B also
// at goal bias B, so that one process sweeps a planner's settings beside the others; P+shortcut and
// P+simplify are pipelines, the planner followed by gridnav's shortcut or OMPL's path simplifier.
// se2 runs a car's scene (se2_problems.hpp) with gridnav's pose planners and OMPL's planners on
// ReedsSheppStateSpace / DubinsStateSpace, each OMPL planner in both set-ups of se2_runs.hpp, to the
// first solution, interleaved like compare.
#include <chrono>
#include <limits>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../command_line.hpp"
#include "../json_lines.hpp"
#include "bench_problem.hpp"
#include "gridnav/any_angle_optimum.hpp"
#include "nearest_neighbors_timing.hpp"
#include "planner_runs.hpp"
#include "planner_scaling.hpp"
#include "se2_problems.hpp"
#include "se2_runs.hpp"

using namespace gridnav;
using namespace gridnav::plan_bench;

namespace {

// OMPL's generator is process-wide and takes its seed only before its first RNG exists.
constexpr std::uint_fast32_t kOmplSeed = 20240611;

using bench_io::JsonLine;
using bench_io::print_json_line;

// PROBLEM: either the canonical problem or a MovingAI query.
struct ProblemOptions {
    std::string canonical;  // "canonical" when chosen
    std::string map_path;
    std::string scen_path;
    int query = 0;
    std::vector<double> start;  // a query of one's own instead of --scen and --query
    std::vector<double> goal;
    double step = 10.0;
    double goal_radius = 2.0;
};

struct CompareOptions {
    ProblemOptions problem;
    std::vector<std::string> planners;  // PLANNER or PLANNER@VALUE
    int seeds = 30;
    // Seeds first_seed .. first_seed + seeds - 1, and OMPL's process-wide generator seeded from
    // first_seed too: a driver can run one seed per process (for a planner that may abort) and still
    // get the runs a single process would give different seeds.
    int first_seed = 1;
    RunLimits limits;
};

struct OptimumOptions {
    ProblemOptions problem;
    int repeat = 1;  // calls timed, for the time of the exact search
};

struct NearestOptions {
    std::vector<long long> sizes;
    long long queries = 10000;
    long long linear_queries = 200;
    std::uint64_t seed = 1;
};

struct Se2Options {
    std::string scenario;
    std::vector<std::string> planners;
    std::vector<std::string> motions{"reeds-shepp"};
    int seeds = 5;
    int first_seed = 1;
    double time_limit_s = 2.0;
    // gridnav's step as a fraction of the map's diagonal (OMPL's default range is 0.2 of it); NaN: the
    // scene's own step.
    double gridnav_step_fraction = std::numeric_limits<double>::quiet_NaN();
};

struct ScalingOptions {
    std::vector<long long> iterations;
    int seeds = 3;
};

// Exactly one of --problem and --map; the rest of a MovingAI query only with --map.
void add_problem_options(CLI::App& command, ProblemOptions& p) {
    CLI::Option_group* choice = command.add_option_group("PROBLEM", "the canonical problem or a MovingAI query");
    choice->add_option("--problem", p.canonical, "the canonical problem")->check(CLI::IsMember({"canonical"}));
    CLI::Option* map = choice->add_option("--map", p.map_path, "a MovingAI .map file")->check(CLI::ExistingFile);
    choice->require_option(1);
    CLI::Option* scen = command.add_option("--scen", p.scen_path, "the map's .scen file")
                            ->check(CLI::ExistingFile)
                            ->needs(map);
    CLI::Option* query = command.add_option("--query", p.query, "the query: line K of the .scen file's queries")
                             ->check(bench_cli::kNonNegative)
                             ->needs(map);
    scen->needs(query);
    query->needs(scen);
    CLI::Option* start = command.add_option("--start", p.start, "X,Y: the start, in the map's cells")
                             ->delimiter(',')
                             ->expected(2)
                             ->needs(map)
                             ->excludes(scen);
    CLI::Option* goal = command.add_option("--goal", p.goal, "X,Y: the goal, in the map's cells")
                            ->delimiter(',')
                            ->expected(2)
                            ->needs(map)
                            ->excludes(scen);
    start->needs(goal);
    goal->needs(start);
    command.add_option("--step", p.step, "steer distance of every planner, cells")
        ->check(bench_cli::kPositive)
        ->needs(map);
    command.add_option("--goal-radius", p.goal_radius, "goal radius of every planner, cells")
        ->check(bench_cli::kPositive)
        ->needs(map);
}

BenchProblem problem_from(const ProblemOptions& o) {
    if (!o.canonical.empty()) return canonical_problem();
    if (!o.start.empty()) {
        return map_query_problem(o.map_path, Vector2(o.start[0], o.start[1]), Vector2(o.goal[0], o.goal[1]), o.step,
                                 o.goal_radius);
    }
    if (o.scen_path.empty()) throw std::invalid_argument("--map needs --scen and --query, or --start and --goal");
    return movingai_problem(o.map_path, o.scen_path, o.query, o.step, o.goal_radius);
}

void print_problem(const BenchProblem& p) {
    const GridGeometry& g = p.grid.geometry();
    const double cells = static_cast<double>(g.cell_count());
    print_json_line(JsonLine{
        {"kind", "problem"},
        {"problem", p.name},
        {"width", g.width()},
        {"height", g.height()},
        {"free_fraction", 1.0 - static_cast<double>(p.grid.occupied_count()) / cells},
        {"start_x", p.start.x()},
        {"start_y", p.start.y()},
        {"goal_x", p.goal.x()},
        {"goal_y", p.goal.y()},
        {"step", p.step},
        {"goal_radius", p.goal_radius},
        {"octile_length", p.octile_length},
    });
}

int compare(const CompareOptions& o) {
    ompl::RNG::setSeed(kOmplSeed + static_cast<std::uint_fast32_t>(o.first_seed - 1));
    const BenchProblem p = problem_from(o.problem);
    std::vector<PlannerConfig> planners;
    for (const std::string& text : o.planners) planners.push_back(planner_config_from_text(text));
    print_problem(p);
    const PlannerRunner runner(p);
    for (int seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
        for (std::size_t k = 0; k < planners.size(); ++k) {
            const PlannerConfig& planner = planners[(k + static_cast<std::size_t>(seed)) % planners.size()];
            const PlannerRun r = runner.run(planner, static_cast<std::uint64_t>(seed), o.limits);
            print_json_line(JsonLine{
                {"kind", "run"},
                {"problem", p.name},
                {"planner", bench_planner_name(planner.planner)},
                {"config", planner.spelling},
                {"setting", r.setting},
                {"seed", seed},
                {"solved", r.solved},
                {"path_valid", r.path_valid},
                {"time_to_first_solution_s", r.time_to_first_solution_s},
                {"first_length", r.first_length},
                {"final_length", r.final_length},
                {"planner_length", r.planner_length},
                {"post_s", r.post_s},
                {"goal_bias", r.goal_bias},
                {"iterations", r.iterations},
                {"vertices", r.vertices},
                {"elapsed_s", r.elapsed_s},
                {"setup_s", r.setup_s},
                {"improvements", r.improvements},
            });
        }
    }
    return 0;
}

int optimum(const OptimumOptions& o) {
    const BenchProblem p = problem_from(o.problem);
    // The first call is timed too: the search builds its graph from scratch on every call.
    std::vector<double> times;
    AnyAngleOptimum a;
    for (int i = 0; i < o.repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        a = any_angle_optimum(p.grid, p.start, p.goal);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::vector<std::pair<double, double>> path;
    for (Eigen::Index i = 0; i < a.path.rows(); ++i) path.emplace_back(a.path(i, 0), a.path(i, 1));
    print_json_line(JsonLine{
        {"kind", "optimum"},
        {"problem", p.name},
        {"length", a.length},
        {"octile_length", p.octile_length},
        {"corners", static_cast<long long>(a.corners)},
        {"segment_checks", a.segment_checks},
        {"times_s", times},
        {"path", path},
    });
    return 0;
}

int nearest(const NearestOptions& o) {
    for (const NearestTiming& t : time_nearest_neighbors(o.sizes, o.queries, o.linear_queries, o.seed)) {
        print_json_line(JsonLine{
            {"kind", "nearest"},
            {"structure", t.structure},
            {"size", t.size},
            {"insert_s", t.insert_s},
            {"nearest_s", t.nearest_s},
            {"near_s", t.near_s},
            {"near_radius", t.near_radius},
            {"queries", t.queries},
            {"exact_fraction", t.exact_fraction},
        });
    }
    return 0;
}

int scaling(const ScalingOptions& o) {
    for (const ScalingPoint& s : time_planner_scaling(o.iterations, o.seeds)) {
        print_json_line(JsonLine{
            {"kind", "scaling"},
            {"planner", planner_type_name(s.planner)},
            {"iterations", s.iterations},
            {"seed", static_cast<long long>(s.seed)},
            {"elapsed_s", s.elapsed_s},
            {"vertices", s.vertices},
        });
    }
    return 0;
}

int se2(const Se2Options& o) {
    ompl::RNG::setSeed(kOmplSeed + static_cast<std::uint_fast32_t>(o.first_seed - 1));
    Se2Scene scene = se2_scene_from_name(o.scenario);
    if (std::isfinite(o.gridnav_step_fraction)) {
        const GridGeometry& sg = scene.grid.geometry();
        scene.step = o.gridnav_step_fraction * std::hypot(sg.width() * sg.resolution(), sg.height() * sg.resolution());
    }
    std::vector<Se2Planner> planners;
    for (const std::string& name : o.planners) planners.push_back(se2_planner_from_name(name));
    std::vector<MotionKind> motions;
    for (const std::string& name : o.motions) {
        const MotionKind kind = motion_kind_from_name(name);
        if (kind == MotionKind::PointTurn) throw std::invalid_argument("--motions: reeds-shepp or dubins");
        if (kind == MotionKind::Dubins && !scene.dubins_applies) {
            throw std::invalid_argument(scene.name + " cannot be solved driving forward only: no dubins");
        }
        motions.push_back(kind);
    }
    const GridGeometry& g = scene.grid.geometry();
    print_json_line(JsonLine{
        {"kind", "se2_scene"},
        {"scene", scene.name},
        {"width", g.width()},
        {"height", g.height()},
        {"resolution", g.resolution()},
        {"footprint", scene.robot.footprint.describe()},
        {"turning_radius", scene.robot.motion.turning_radius},
        {"check_tolerance", scene.robot.check_tolerance},
        {"start", {scene.start.x, scene.start.y, scene.start.yaw}},
        {"goal", {scene.goal.x, scene.goal.y, scene.goal.yaw}},
        {"step", scene.step},
        {"goal_radius", scene.goal_radius},
        {"time_limit_s", o.time_limit_s},
    });
    const Se2Runner runner(scene);
    for (int seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
        for (std::size_t k = 0; k < planners.size(); ++k) {
            const Se2Planner planner = planners[(k + static_cast<std::size_t>(seed)) % planners.size()];
            std::vector<Se2Setup> setups{Se2Setup::Gridnav};
            if (!is_gridnav(planner)) setups = {Se2Setup::Certified, Se2Setup::Discrete};
            for (MotionKind motion : motions) {
                for (Se2Setup setup : setups) {
                    const Se2Run r = runner.run(planner, motion, setup, static_cast<std::uint64_t>(seed), o.time_limit_s);
                    print_json_line(JsonLine{
                        {"kind", "se2_run"},
                        {"scene", scene.name},
                        {"planner", se2_planner_name(planner)},
                        {"motion", motion_kind_name(motion)},
                        {"setup", se2_setup_name(setup)},
                        {"seed", seed},
                        {"solved", r.solved},
                        {"time_to_first_solution_s", r.time_to_first_solution_s},
                        {"first_length", r.first_length},
                        {"certified_free", r.certified_free},
                        {"sampled_free", r.sampled_free},
                        {"edges", r.edges},
                        {"vertices", r.vertices},
                        {"motion_checks", r.motion_checks},
                        {"setting", r.setting},
                        {"resolution", r.resolution},
                        {"setup_s", r.setup_s},
                        {"error", r.error},
                    });
                }
            }
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // planners INFORM about every solve
    CLI::App app{"The planning benchmarks of `make bench`: gridnav's planners beside OMPL's.", "gridnav_plan_bench"};
    bench_cli::configure(app);

    CompareOptions compare_options;
    CLI::App* compare_command = app.add_subcommand("compare", "every planner once per seed, interleaved");
    add_problem_options(*compare_command, compare_options.problem);
    compare_command->add_option("--planners", compare_options.planners, "comma-separated PLANNER or PLANNER@VALUE: "
                                "gridnav-rrt, gridnav-rrt-star, gridnav-rrt-connect, gridnav-informed-rrt-star, "
                                "ompl-rrt, ompl-rrtconnect, ompl-rrtstar, ompl-informed-rrtstar, ompl-sorrtstar, "
                                "ompl-bitstar, ompl-abitstar, ompl-aitstar, each optionally followed by +shortcut "
                                "(gridnav's), +simplify or +simplify-converged (OMPL's PathSimplifier); VALUE a steer distance or samples "
                                "per batch, optionally :BIAS, the goal bias")
        ->required()
        ->delimiter(',')
        ->check(bench_cli::accepted_by(planner_config_from_text, "PLANNER[@VALUE]"));
    compare_command->add_option("--seeds", compare_options.seeds, "seeds per planner")->check(bench_cli::kPositive);
    compare_command->add_option("--first-seed", compare_options.first_seed, "the first seed (and OMPL's generator's)")
        ->check(bench_cli::kPositive);
    compare_command->add_option("--first-limit", compare_options.limits.first_solution_limit_s,
                                "seconds before a planner that stops at its first solution fails")
        ->check(bench_cli::kPositive);
    compare_command->add_option("--budget", compare_options.limits.anytime_budget_s,
                                "seconds the RRT* family runs")
        ->check(bench_cli::kPositive);

    OptimumOptions optimum_options;
    CLI::App* optimum_command = app.add_subcommand("optimum", "the problem's any-angle optimum");
    add_problem_options(*optimum_command, optimum_options.problem);
    optimum_command->add_option("--repeat", optimum_options.repeat, "calls of the exact search, each timed")
        ->check(bench_cli::kPositive);

    NearestOptions nearest_options;
    CLI::App* nearest_command = app.add_subcommand("nearest", "OMPL's nearest-neighbour structures, timed");
    bench_cli::add_positive_list(*nearest_command, "--sizes", nearest_options.sizes,
                                 "points in the structure, comma-separated");
    nearest_command->add_option("--queries", nearest_options.queries, "nearest and radius queries each")
        ->check(bench_cli::kPositive);
    nearest_command->add_option("--linear-queries", nearest_options.linear_queries,
                                "queries of the linear scan, whose queries cost O(size)")
        ->check(bench_cli::kPositive);
    nearest_command->add_option("--seed", nearest_options.seed, "seed of the points")->check(bench_cli::kNonNegative);

    ScalingOptions scaling_options;
    CLI::App* scaling_command = app.add_subcommand("scaling", "gridnav's RRT and RRT* for fixed iterations, timed");
    bench_cli::add_positive_list(*scaling_command, "--iterations", scaling_options.iterations,
                                 "iteration counts, comma-separated");
    scaling_command->add_option("--seeds", scaling_options.seeds, "seeds per iteration count")
        ->check(bench_cli::kPositive);

    Se2Options se2_options;
    CLI::App* se2_command = app.add_subcommand("se2", "a car's scene: gridnav's pose planners beside OMPL's");
    se2_command->add_option("--scenario", se2_options.scenario, "the scene")
        ->required()
        ->check(CLI::IsMember({"canonical-car", "parking"}));
    se2_command->add_option("--planners", se2_options.planners, "comma-separated: gridnav-rrt-connect, gridnav-rrt, "
                            "gridnav-hybrid-a-star, ompl-rrtconnect, ompl-rrtstar, ompl-informed-rrtstar, "
                            "ompl-bitstar, ompl-kpiece1, ompl-sst")
        ->required()
        ->delimiter(',')
        ->check(bench_cli::accepted_by(se2_planner_from_name, "PLANNER"));
    se2_command->add_option("--motions", se2_options.motions, "comma-separated: reeds-shepp, dubins")
        ->delimiter(',')
        ->check(CLI::IsMember({"reeds-shepp", "dubins"}));
    se2_command->add_option("--seeds", se2_options.seeds, "seeds per planner")->check(bench_cli::kPositive);
    se2_command->add_option("--first-seed", se2_options.first_seed, "the first seed (and OMPL's generator's)")
        ->check(bench_cli::kPositive);
    se2_command->add_option("--gridnav-step-fraction", se2_options.gridnav_step_fraction,
                            "gridnav's step as a fraction of the map's diagonal (OMPL's default range: 0.2)")
        ->check(bench_cli::kPositive);
    se2_command->add_option("--time-limit", se2_options.time_limit_s, "seconds before a run fails")
        ->check(bench_cli::kPositive);

    return bench_cli::parse_and_run(app, argc, argv, [&] {
        if (compare_command->parsed()) return compare(compare_options);
        if (se2_command->parsed()) return se2(se2_options);
        ompl::RNG::setSeed(kOmplSeed);
        if (optimum_command->parsed()) return optimum(optimum_options);
        if (nearest_command->parsed()) return nearest(nearest_options);
        if (scaling_command->parsed()) return scaling(scaling_options);
        throw std::logic_error("no command");  // require_subcommand(1) rules this out
    });
}
