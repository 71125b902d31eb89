#pragma once
// The one table of gridnav's planners: each planner's name (and the aliases the parsers accept), its
// title, what kind of planner it is, which options it uses, whether it improves its path while it runs,
// and the function that runs it. The bindings export it (`_core.planner_registry()`), and the Python
// package derives its choices, traits, CLI options and help from it, so that no front end keeps a list
// of planners of its own or compares a planner's name as a string.
#include <random>
#include <string>
#include <vector>

namespace gridnav {

struct PlannerResult;
struct PointProblem;
struct PoseProblem;

enum class PlannerType { Rrt, RrtStar, RrtConnect, InformedRrtStar, AnyAngle, HybridAStar };

// OMPL's nearest-neighbour structures. GNAT and Linear are exact (Linear is the brute-force
// oracle); SqrtApprox is approximate and may pick another vertex than the nearest.
enum class NearestNeighborsType { Gnat, SqrtApprox, Linear };

// What a planner is, which decides what its result holds (planner_result.hpp).
enum class PlannerKind {
    SingleTree,     // a tree grown from the start, which reaches the goal within goal_radius
    TwoTrees,       // a tree from the start and one from the goal, joined exactly
    ExactSearch,    // no samples, no budget: a complete search that ends with the optimum or a proof of none
    LatticeSearch,  // no samples: a deterministic search over a lattice of motions, under the budgets
};

// Runs one planner on one valid query (start and goal checked): fills the result's status, stop
// reason, path, iterations, trees and improvements.
using PointPlannerRun = void (*)(const PointProblem& problem, std::mt19937_64& rng, PlannerResult& result);
// The same for a robot with a heading (pose_planner.hpp).
using PosePlannerRun = void (*)(const PoseProblem& problem, std::mt19937_64& rng, PlannerResult& result);

struct PlannerInfo {
    PlannerType type;
    const char* name;                  // canonical, as the CLI and Python spell it: "rrt-star"
    std::vector<std::string> aliases;  // also accepted by the parser, in normalised form ("rrt*", "rrtstar")
    const char* title;                 // for pictures and tables: "RRT*"
    PlannerKind kind;
    bool anytime;                      // improves its path while it runs: keep_running's default
    std::vector<std::string> options;  // the options of PlannerOptions it reads, as Python spells them
    const char* summary;               // one line for --help: what it does, after whom
    PointPlannerRun run;          // nullptr: the planner does not plan for a point robot
    PosePlannerRun run_poses;     // nullptr: it does not plan poses (a heading, a footprint, a motion model)
};

// Every planner, in the order of the enumerators.
const std::vector<PlannerInfo>& planner_registry();
const PlannerInfo& planner_info(PlannerType type);
// Whether `type` reads the option named `option` (Python's spelling: "goal_bias", "time_limit").
bool uses_option(PlannerType type, const std::string& option);

// The parsers ignore case and accept '_' for '-' and the registry's aliases; anything else throws
// std::invalid_argument naming the option ("planner", "nearest") and the canonical names. The *_name
// functions throw std::invalid_argument for a value that is no enumerator (cast from a bad integer).
PlannerType planner_type_from_name(const std::string& name);
NearestNeighborsType nearest_neighbors_from_name(const std::string& name);
const char* planner_type_name(PlannerType type);
const char* nearest_neighbors_name(NearestNeighborsType type);
const char* planner_kind_name(PlannerKind kind);  // "single-tree", "two-trees", "exact-search", "lattice-search"
// Every canonical name, in the order of the enumerators.
std::vector<std::string> planner_type_names();
std::vector<std::string> nearest_neighbors_names();

}  // namespace gridnav
