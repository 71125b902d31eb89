#include "gridnav/planner_registry.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "gridnav/any_angle_planner.hpp"
#include "gridnav/hybrid_a_star.hpp"
#include "gridnav/informed_rrt_star.hpp"
#include "gridnav/pose_planner.hpp"
#include "gridnav/rrt.hpp"
#include "gridnav/rrt_connect.hpp"
#include "gridnav/rrt_star.hpp"

namespace gridnav {

namespace {

// The options every sampling planner reads; the single-tree ones add the goal's, RRT* its constant.
const std::vector<std::string> kSamplingOptions = {"nearest", "step", "max_iterations", "time_limit", "keep_running",
                                                   "robot_radius", "seed", "shortcut"};

std::vector<std::string> with(std::vector<std::string> options, const std::vector<std::string>& more) {
    options.insert(options.end(), more.begin(), more.end());
    return options;
}

const std::vector<PlannerInfo>& registry() {
    static const std::vector<PlannerInfo> planners = {
        {PlannerType::Rrt, "rrt", {}, "RRT", PlannerKind::SingleTree, false,
         with(kSamplingOptions, {"goal_bias", "goal_radius"}),
         "RRT (LaValle 1998): one tree from the start, goal-biased; its first path is its answer", &rrt<PointProblem>, &rrt<PoseProblem>},
        {PlannerType::RrtStar, "rrt-star", {"rrt*", "rrtstar"}, "RRT*", PlannerKind::SingleTree, true,
         with(kSamplingOptions, {"goal_bias", "goal_radius", "gamma"}),
         "RRT* (Karaman & Frazzoli 2011): RRT that rewires its tree, shortening the path while it runs",
         &rrt_star<PointProblem>, &rrt_star<PoseProblem>},
        {PlannerType::RrtConnect, "rrt-connect", {"rrtconnect"}, "RRT-Connect", PlannerKind::TwoTrees, false,
         kSamplingOptions,
         "RRT-Connect (Kuffner & LaValle 2000): a tree from the start and one from the goal, joined exactly",
         &rrt_connect<PointProblem>, &rrt_connect<PoseProblem>},
        {PlannerType::InformedRrtStar, "informed-rrt-star", {"informed-rrt*", "informedrrtstar"}, "Informed RRT*",
         PlannerKind::SingleTree, true, with(kSamplingOptions, {"goal_bias", "goal_radius", "gamma"}),
         "Informed RRT* (Gammell et al. 2014): RRT* that samples only where a shorter path can lie, once it has one",
         &informed_rrt_star<PointProblem>, &informed_rrt_star<PoseProblem>},
        {PlannerType::AnyAngle, "any-angle", {"anyangle"}, "any-angle optimum", PlannerKind::ExactSearch, false,
         {"robot_radius", "seed", "shortcut"},
         "the exact shortest path of straight segments (A* on the visibility graph of the obstacles' corners)",
         &any_angle_plan, nullptr},
        {PlannerType::HybridAStar, "hybrid-a-star", {"hybrid-astar", "hybridastar", "hybrid-a*"}, "Hybrid A*",
         PlannerKind::LatticeSearch, false, {"max_iterations", "time_limit", "shortcut"},
         "Hybrid A* (Dolgov et al. 2008): A* over (x, y, heading) cells with the robot's arcs, ended by the exact "
         "curve to the goal; deterministic, for a robot with a heading",
         nullptr, &hybrid_a_star},
    };
    return planners;
}

struct NearestEntry {
    NearestNeighborsType type;
    const char* name;
    const char* alias;
};

constexpr NearestEntry kNearest[] = {
    {NearestNeighborsType::Gnat, "gnat", nullptr},
    {NearestNeighborsType::SqrtApprox, "sqrt-approx", "sqrtapprox"},
    {NearestNeighborsType::Linear, "linear", nullptr},
};

std::string normalised(std::string s) {
    std::replace(s.begin(), s.end(), '_', '-');
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// "'a', 'b' or 'c'"
std::string listed(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        out += std::string(i == 0 ? "'" : i + 1 == names.size() ? " or '" : ", '") + names[i] + "'";
    }
    return out;
}

}  // namespace

const std::vector<PlannerInfo>& planner_registry() { return registry(); }

const PlannerInfo& planner_info(PlannerType type) {
    for (const PlannerInfo& info : registry()) {
        if (info.type == type) return info;
    }
    throw std::invalid_argument("not a valid planner enumerator");  // only a value cast from a bad integer
}

bool uses_option(PlannerType type, const std::string& option) {
    const std::vector<std::string>& options = planner_info(type).options;
    return std::find(options.begin(), options.end(), option) != options.end();
}

PlannerType planner_type_from_name(const std::string& name) {
    const std::string s = normalised(name);
    for (const PlannerInfo& info : registry()) {
        if (s == info.name || std::find(info.aliases.begin(), info.aliases.end(), s) != info.aliases.end()) return info.type;
    }
    throw std::invalid_argument("planner must be " + listed(planner_type_names()) + ", got '" + name + "'");
}

NearestNeighborsType nearest_neighbors_from_name(const std::string& name) {
    const std::string s = normalised(name);
    for (const NearestEntry& e : kNearest) {
        if (s == e.name || (e.alias != nullptr && s == e.alias)) return e.type;
    }
    throw std::invalid_argument("nearest must be " + listed(nearest_neighbors_names()) + ", got '" + name + "'");
}

const char* planner_type_name(PlannerType type) { return planner_info(type).name; }

const char* nearest_neighbors_name(NearestNeighborsType type) {
    for (const NearestEntry& e : kNearest) {
        if (e.type == type) return e.name;
    }
    throw std::invalid_argument("not a valid nearest-neighbour enumerator");
}

const char* planner_kind_name(PlannerKind kind) {
    switch (kind) {
        case PlannerKind::SingleTree: return "single-tree";
        case PlannerKind::TwoTrees: return "two-trees";
        case PlannerKind::LatticeSearch: return "lattice-search";
        default: return "exact-search";
    }
}

std::vector<std::string> planner_type_names() {
    std::vector<std::string> names;
    for (const PlannerInfo& info : registry()) names.emplace_back(info.name);
    return names;
}

std::vector<std::string> nearest_neighbors_names() {
    std::vector<std::string> names;
    for (const NearestEntry& e : kNearest) names.emplace_back(e.name);
    return names;
}

}  // namespace gridnav
