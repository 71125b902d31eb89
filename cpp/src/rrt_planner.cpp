#include "gridnav/rrt_planner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/any_angle_optimum.hpp"
#include "gridnav/distance_transform.hpp"
#include "gridnav/informed_sampling.hpp"
#include "gridnav/memory_budget.hpp"
#include "gridnav/path_shortcut.hpp"
#include "gridnav/planning_query.hpp"
#include "gridnav/portable_random.hpp"
#include "gridnav/rrt_connect.hpp"
#include "gridnav/segment_check.hpp"
#include "search_tree.hpp"

namespace gridnav {

namespace {

using Clock = std::chrono::steady_clock;
using detail::distance;
using detail::Tree;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

std::string normalised(std::string s) {
    std::replace(s.begin(), s.end(), '_', '-');
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// endpoint_problem on the planning grid, whose occupied cells include the inflated ones.
std::string planner_endpoint_problem(const OccupancyGrid& grid, const Vector2& p, double robot_radius, const char* what) {
    std::string problem = endpoint_problem(grid, p, what);
    if (!problem.empty() && robot_radius > 0.0 && grid.geometry().contains_point(p.x(), p.y())) {
        problem += " or within robot_radius " + num(robot_radius) + " of one";
    }
    return problem;
}

// min(gamma sqrt(log n / n), step), 0 for n <= 1; portable_log so that it does not depend on the math
// library.
double rrt_star_radius(double gamma, std::size_t n, double step) {
    if (n <= 1) return 0.0;
    const double dn = static_cast<double>(n);
    return std::min(gamma * std::sqrt(portable_log(dn) / dn), step);
}

// One table per enum serves parsing, naming and the error message: the canonical name first, then
// the aliases the parser also accepts (in normalised() form); unused slots are null.
template <class Enum>
struct NameEntry {
    Enum value;
    const char* names[3];
};

constexpr NameEntry<PlannerType> kPlannerNames[] = {
    {PlannerType::Rrt, {"rrt"}},
    {PlannerType::RrtStar, {"rrt-star", "rrt*", "rrtstar"}},
    {PlannerType::RrtConnect, {"rrt-connect", "rrtconnect"}},
    {PlannerType::InformedRrtStar, {"informed-rrt-star", "informed-rrt*", "informedrrtstar"}},
    {PlannerType::AnyAngle, {"any-angle", "anyangle"}},
};

constexpr NameEntry<NearestNeighborsType> kNearestNames[] = {
    {NearestNeighborsType::Gnat, {"gnat"}},
    {NearestNeighborsType::SqrtApprox, {"sqrt-approx", "sqrtapprox"}},
    {NearestNeighborsType::Linear, {"linear"}},
};

template <class Enum, std::size_t N>
Enum value_from_name(const NameEntry<Enum> (&table)[N], const std::string& name, const char* option) {
    const std::string s = normalised(name);
    for (const NameEntry<Enum>& entry : table) {
        for (const char* alias : entry.names) {
            if (alias != nullptr && s == alias) return entry.value;
        }
    }
    std::string expected;
    for (std::size_t i = 0; i < N; ++i) {
        expected += std::string(i == 0 ? "'" : i + 1 == N ? " or '" : ", '") + table[i].names[0] + "'";
    }
    throw std::invalid_argument(std::string(option) + " must be " + expected + ", got '" + name + "'");
}

template <class Enum, std::size_t N>
const char* name_of(const NameEntry<Enum> (&table)[N], Enum value) {
    for (const NameEntry<Enum>& entry : table) {
        if (entry.value == value) return entry.names[0];
    }
    throw std::invalid_argument("not a valid enumerator");  // only a value cast from a bad integer
}

template <class Enum, std::size_t N>
std::vector<std::string> canonical_names(const NameEntry<Enum> (&table)[N]) {
    std::vector<std::string> names;
    for (const NameEntry<Enum>& entry : table) names.emplace_back(entry.names[0]);
    return names;
}

}  // namespace

PlannerType planner_type_from_name(const std::string& name) { return value_from_name(kPlannerNames, name, "planner"); }

NearestNeighborsType nearest_neighbors_from_name(const std::string& name) {
    return value_from_name(kNearestNames, name, "nearest");
}

const char* planner_type_name(PlannerType type) { return name_of(kPlannerNames, type); }

const char* nearest_neighbors_name(NearestNeighborsType type) { return name_of(kNearestNames, type); }

std::vector<std::string> planner_type_names() { return canonical_names(kPlannerNames); }

std::vector<std::string> nearest_neighbors_names() { return canonical_names(kNearestNames); }

const char* status_name(PlannerStatus status) {
    switch (status) {
        case PlannerStatus::Solved: return "solved";
        case PlannerStatus::NoPath: return "no_path";
        case PlannerStatus::InvalidStart: return "invalid_start";
        default: return "invalid_goal";
    }
}

const char* stop_reason_name(StopReason reason) {
    switch (reason) {
        case StopReason::FirstSolution: return "first_solution";
        case StopReason::IterationBudget: return "iteration_budget";
        case StopReason::TimeLimit: return "time_limit";
        case StopReason::SearchComplete: return "search_complete";
        default: return "invalid_input";
    }
}

bool default_keep_running(PlannerType type) {
    return type == PlannerType::RrtStar || type == PlannerType::InformedRrtStar;
}

void validate(const PlannerOptions& o) {
    // Options are named as Python spells them: the bindings pass every message through unchanged.
    auto fail = [](const std::string& what, double v) {
        throw std::invalid_argument("RrtPlanner: " + what + ", got " + num(v));
    };
    auto finite = [&fail](const char* option, double v) {
        if (!std::isfinite(v)) fail(std::string(option) + " must be finite", v);
    };
    finite("step", o.step);
    if (o.step <= 0.0) fail("step must be > 0", o.step);
    if (!(o.goal_bias >= 0.0 && o.goal_bias <= 1.0)) fail("goal_bias must lie in [0, 1]", o.goal_bias);
    finite("goal_radius", o.goal_radius);
    if (o.goal_radius < 0.0) fail("goal_radius must be >= 0", o.goal_radius);
    if (o.max_iterations < 1) fail("max_iterations must be >= 1", static_cast<double>(o.max_iterations));
    if (std::isnan(o.time_limit_s) || o.time_limit_s <= 0.0) fail("time_limit must be > 0 (seconds)", o.time_limit_s);
    if (o.gamma.has_value()) {
        finite("gamma", *o.gamma);
        if (*o.gamma <= 0.0) fail("gamma must be > 0 when given", *o.gamma);
    }
    finite("robot_radius", o.robot_radius);
    if (o.robot_radius < 0.0) fail("robot_radius must be >= 0", o.robot_radius);
}

double default_rrt_star_gamma(double free_area) {
    if (!std::isfinite(free_area) || free_area <= 0.0) {
        throw std::invalid_argument("default_rrt_star_gamma: free_area must be finite and > 0, got " + num(free_area));
    }
    constexpr double kPi = 3.14159265358979323846;
    return 1.1 * std::sqrt(6.0 * free_area / kPi);
}

namespace {

// Refuses an iteration budget whose trees could outgrow the memory limit, before anything is built:
// every sample adds at most one vertex to a tree (RRT-Connect: one to each of its two trees, give or
// take the greedy steps of its connect). With a finite time limit the clock may end the run long
// before the iteration budget (a budget of 10^12 samples and 1 s is a way to run for a second), so
// the tree is then checked as it grows instead (Tree::add).
void require_tree_memory(const PlannerOptions& o) {
    if (o.planner == PlannerType::AnyAngle || std::isfinite(o.time_limit_s)) return;
    const double trees = o.planner == PlannerType::RrtConnect ? 2.0 : 1.0;
    const double vertices = trees * (static_cast<double>(o.max_iterations) + 1.0);
    require_memory(vertices * detail::kVertexBytes,
                   "a tree of max_iterations + 1 = " + format_number(static_cast<double>(o.max_iterations) + 1.0) + " vertices" +
                       (trees > 1.0 ? " (two of them)" : ""),
                   "RrtPlanner");
}

// The planner's own grid: the inflated copy when robot_radius > 0 (on the heap, so that the planner's
// grid pointer stays valid when the planner is moved or copied), none otherwise. Validates first.
std::shared_ptr<const OccupancyGrid> inflated_copy(const OccupancyGrid& grid, const PlannerOptions& options) {
    validate(options);
    require_tree_memory(options);
    if (options.robot_radius == 0.0) return nullptr;
    return std::make_shared<const OccupancyGrid>(inflate_obstacles(grid, options.robot_radius));
}

}  // namespace

RrtPlanner::RrtPlanner(const OccupancyGrid& grid, const PlannerOptions& options, Clock::time_point started)
    : inflated_(inflated_copy(grid, options)),
      grid_(inflated_ ? inflated_.get() : &grid),
      options_(options),
      free_cells_(*grid_) {
    if (options_.gamma.has_value()) {
        gamma_ = *options_.gamma;
    } else {
        gamma_ = free_cells_.free_count() == 0 ? 0.0 : default_rrt_star_gamma(free_area());
    }
    setup_s_ = std::chrono::duration<double>(Clock::now() - started).count();
}

double RrtPlanner::free_area() const {
    const double res = grid_->geometry().resolution();
    return static_cast<double>(free_cells_.free_count()) * res * res;
}

double RrtPlanner::near_radius(std::size_t n) const { return rrt_star_radius(gamma_, n, options_.step); }

namespace {

// One run of RRT, RRT* or Informed RRT* (see rrt_planner.hpp) on one query.
//
// Informed RRT*: a vertex whose cost-to-come plus straight distance to the goal is not below the best
// length lies on no shorter path, nor does anything grown from it (that sum never falls from parent to
// child: the triangle inequality). Such vertices are pruned lazily: never the parent of a new vertex,
// and dropped from the tree once they are a twentieth of it.
class RrtSearch {
public:
    // `gamma`: the planner's RRT* constant; `free_area`: the measure of the free cells.
    RrtSearch(const PlanningQuery& q, std::mt19937_64& rng, double gamma, double free_area, PlannerResult& r)
        : q_(q), o_(q.options), rng_(rng), r_(r), tree_(q.options.nearest), ellipse_(q.start, q.goal),
          gamma_(gamma), free_area_(free_area), star_(o_.planner != PlannerType::Rrt),
          informed_(o_.planner == PlannerType::InformedRrtStar) {}

    void run() {
        tree_.add(q_.start, -1, 0.0);
        offer(0);
        update_best(0);
        r_.stop_reason = StopReason::IterationBudget;
        if (best_ >= 0 && !o_.keep_running) {
            r_.stop_reason = StopReason::FirstSolution;
        } else {
            for (long long it = 1; it <= o_.max_iterations; ++it) {
                if (q_.out_of_time()) {
                    r_.stop_reason = StopReason::TimeLimit;
                    break;
                }
                r_.iterations = it;
                const long long i_new = extend();
                if (i_new < 0) continue;
                offer(static_cast<std::size_t>(i_new));
                if (update_best(it) && informed_) prune();
                if (best_ >= 0 && !o_.keep_running) {
                    r_.stop_reason = StopReason::FirstSolution;
                    break;
                }
            }
        }
        finish();
    }

private:
    // SampleFree: the goal with probability goal_bias, else uniform over the free cells' area, or
    // (Informed RRT* with a solution) over the informed ellipse's part of it when the ellipse is the
    // smaller set. A point off the free cells is drawn again, at most 64 times (then the iteration adds
    // nothing): every iteration does a bounded amount of work.
    bool sample(Vector2& x_rand) {
        if (uniform01(rng_) < o_.goal_bias) {
            x_rand = q_.goal;
            return true;
        }
        if (!(informed_ && best_ >= 0 && ellipse_.measure(best_length_) < free_area_)) {
            return q_.free_cells.sample(rng_, x_rand);
        }
        for (int draw = 0; draw < 64; ++draw) {
            if (!ellipse_.sample(rng_, best_length_, x_rand)) return false;
            if (q_.grid.is_free_point(x_rand.x(), x_rand.y())) return true;
        }
        return false;
    }

    // One iteration: Sample, Nearest, Steer, ObstacleFree, then (RRT*) choose the parent and rewire.
    // The new vertex, or -1 when the iteration adds none.
    long long extend() {
        Vector2 x_rand;
        if (!sample(x_rand)) return -1;
        const std::size_t i_near = tree_.nearest(x_rand);
        const Vector2 p_near = tree_.point(i_near);
        const double d = distance(p_near, x_rand);
        if (d == 0.0) return -1;  // already a vertex
        const Vector2 x_new = d <= o_.step ? x_rand : Vector2(p_near + (x_rand - p_near) * (o_.step / d));
        if (!segment_is_free(q_.grid, p_near, x_new)) return -1;
        if (!star_) {
            return static_cast<long long>(
                tree_.add(x_new, static_cast<long long>(i_near), tree_.cost(i_near) + distance(p_near, x_new)));
        }
        // Choose the parent: the cheapest collision-free way to x_new among the neighbours.
        tree_.near(x_new, rrt_star_radius(gamma_, tree_.size(), o_.step), neighbours_);
        const bool near_ok = can_improve(i_near);
        long long parent = near_ok ? static_cast<long long>(i_near) : -1;
        double c_min = near_ok ? tree_.cost(i_near) + distance(p_near, x_new) : kInf;
        for (const std::size_t j : neighbours_) {
            if (j == i_near || !can_improve(j)) continue;
            const double c = tree_.cost(j) + distance(tree_.point(j), x_new);
            if (c < c_min && segment_is_free(q_.grid, tree_.point(j), x_new)) {
                parent = static_cast<long long>(j);
                c_min = c;
            }
        }
        if (parent < 0) return -1;
        if (informed_ && best_ >= 0 && !(c_min + distance(x_new, q_.goal) < best_length_)) return -1;
        const std::size_t i_new = tree_.add(x_new, parent, c_min);
        // Rewire: neighbours reached more cheaply through x_new (edges checked parent -> child).
        for (const std::size_t j : neighbours_) {
            if (static_cast<long long>(j) == parent) continue;
            const double c = c_min + distance(x_new, tree_.point(j));
            if (c < tree_.cost(j) && segment_is_free(q_.grid, x_new, tree_.point(j))) tree_.reparent(j, i_new, c);
        }
        return static_cast<long long>(i_new);
    }

    // A vertex within the goal radius whose edge to the goal is free reaches the goal.
    void offer(std::size_t i) {
        if (distance(tree_.point(i), q_.goal) <= o_.goal_radius && segment_is_free(q_.grid, tree_.point(i), q_.goal)) {
            at_goal_.push_back(i);
        }
    }

    // Costs only fall (rewiring), so the best length never grows. True when it fell.
    bool update_best(long long iteration) {
        const double before = best_length_;
        for (const std::size_t i : at_goal_) {
            const double length = tree_.cost(i) + distance(tree_.point(i), q_.goal);
            if (length < best_length_) {
                best_length_ = length;
                best_ = static_cast<long long>(i);
            }
        }
        if (best_length_ < before) record_improvement(r_, iteration, q_.seconds(), best_length_);
        return best_length_ < before;
    }

    bool can_improve(std::size_t i) const {
        return !informed_ || best_ < 0 || tree_.cost(i) + distance(tree_.point(i), q_.goal) < best_length_;
    }

    // Drops the vertices that cannot improve once they are a twentieth of the tree; the best path
    // always stays.
    void prune() {
        const std::size_t n = tree_.size();
        std::vector<char> keep(n, 0);
        for (long long v = best_; v >= 0; v = tree_.parent(static_cast<std::size_t>(v))) {
            keep[static_cast<std::size_t>(v)] = 1;
        }
        std::size_t dead = 0;
        for (std::size_t i = 0; i < n; ++i) dead += (keep[i] || can_improve(i)) ? 0 : 1;
        if (dead * 20 < n) return;
        // Top-down from the root, so that a kept vertex always keeps its parent.
        keep[0] = 1;
        std::vector<std::size_t> stack{0};
        std::vector<char> reached(n, 0);
        reached[0] = 1;
        while (!stack.empty()) {
            const std::size_t u = stack.back();
            stack.pop_back();
            for (const std::size_t c : tree_.children(u)) {
                if (keep[c] || can_improve(c)) {
                    reached[c] = 1;
                    stack.push_back(c);
                }
            }
        }
        const std::vector<long long> index = tree_.keep_only(reached);
        std::vector<std::size_t> kept;
        for (const std::size_t i : at_goal_) {
            if (index[i] >= 0) kept.push_back(static_cast<std::size_t>(index[i]));
        }
        at_goal_.swap(kept);
        best_ = index[static_cast<std::size_t>(best_)];
        // The radius constant for the informed set's measure (Gammell et al. 2018; OMPL does the same):
        // fewer vertices in a smaller region, the same density.
        if (!o_.gamma.has_value()) {
            const double measure = std::min(ellipse_.measure(best_length_), free_area_);
            if (measure > 0.0) gamma_ = default_rrt_star_gamma(measure);
        }
    }

    void finish() {
        tree_.export_to(r_.nodes, r_.parents, r_.costs);
        r_.gamma = star_ ? gamma_ : kNaN;
        if (best_ < 0) {
            r_.status = PlannerStatus::NoPath;
            return;
        }
        std::vector<Vector2> points = tree_.path_to_root(static_cast<std::size_t>(best_));
        std::reverse(points.begin(), points.end());
        if (points.back() != q_.goal) points.push_back(q_.goal);
        set_solved_path(r_, points);
    }

    const PlanningQuery& q_;
    const PlannerOptions& o_;
    std::mt19937_64& rng_;
    PlannerResult& r_;
    Tree tree_;
    const InformedSampler ellipse_;
    double gamma_;
    const double free_area_;
    const bool star_;
    const bool informed_;
    std::vector<std::size_t> at_goal_;  // vertices within the goal radius whose edge to the goal is free
    long long best_ = -1;               // the one of them on the best path
    double best_length_ = kInf;
    std::vector<std::size_t> neighbours_;
};

// The exact optimum as a planner's result: no tree, no samples.
void plan_any_angle(const PlanningQuery& q, PlannerResult& r) {
    const AnyAngleOptimum optimum = any_angle_optimum(q.grid, q.start, q.goal);
    r.stop_reason = StopReason::SearchComplete;
    if (!std::isfinite(optimum.length)) {
        r.status = PlannerStatus::NoPath;
        return;
    }
    std::vector<Vector2> points;
    for (Eigen::Index i = 0; i < optimum.path.rows(); ++i) points.push_back(optimum.path.row(i).transpose());
    record_improvement(r, 0, q.seconds(), polyline_length(optimum.path));
    set_solved_path(r, points);
}

}  // namespace

double PlanningQuery::seconds() const { return std::chrono::duration<double>(Clock::now() - started).count(); }

void record_improvement(PlannerResult& r, long long iteration, double time_s, double length) {
    if (!r.improvements.empty() && !(length < r.improvements.back().length)) return;
    if (r.improvements.empty()) {
        r.first_solution_iteration = iteration;
        r.time_to_first_solution_s = time_s;
    }
    r.improvements.push_back(Improvement{iteration, time_s, length});
}

void set_solved_path(PlannerResult& r, const std::vector<Vector2>& points) {
    r.status = PlannerStatus::Solved;
    r.path.resize(static_cast<Eigen::Index>(points.size()), 2);
    for (std::size_t i = 0; i < points.size(); ++i) r.path.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    r.path_length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) r.path_length += distance(points[i - 1], points[i]);
}

PlannerResult RrtPlanner::plan(const Vector2& start, const Vector2& goal) const {
    const PlanningQuery q{*grid_, free_cells_, options_, start, goal, Clock::now()};
    const PlannerOptions& o = options_;
    PlannerResult r;
    r.setup_s = setup_s_;
    r.path.resize(0, 2);
    r.nodes.resize(0, 2);
    r.goal_nodes.resize(0, 2);

    r.message = planner_endpoint_problem(*grid_, start, o.robot_radius, "start");
    if (r.message.empty()) {
        r.message = planner_endpoint_problem(*grid_, goal, o.robot_radius, "goal");
        if (!r.message.empty()) r.status = PlannerStatus::InvalidGoal;
    } else {
        r.status = PlannerStatus::InvalidStart;
    }
    if (!r.message.empty()) {
        r.path_before_shortcut = r.path;
        r.elapsed_s = q.seconds();
        return r;
    }

    std::mt19937_64 rng(o.seed);
    switch (o.planner) {
        case PlannerType::RrtConnect: rrt_connect(q, rng, r); break;
        case PlannerType::AnyAngle: plan_any_angle(q, r); break;
        default: RrtSearch(q, rng, gamma_, free_area(), r).run(); break;
    }
    // The shortcut draws from the same generator, after the planner: the planner's own result does not
    // depend on whether the shortcut is on.
    r.path_before_shortcut = r.path;
    r.length_before_shortcut = r.path_length;
    if (o.shortcut && r.status == PlannerStatus::Solved) {
        const double t = q.seconds();
        r.path = shortcut_path(*grid_, r.path, rng);
        r.path_length = polyline_length(r.path);
        r.shortcut_time_s = q.seconds() - t;
    }
    r.elapsed_s = q.seconds();
    return r;
}

PlannerResult plan(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal, const PlannerOptions& options) {
    return RrtPlanner(grid, options).plan(start, goal);
}

}  // namespace gridnav
