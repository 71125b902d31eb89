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

// OMPL 1.5.2's GNAT header uses std::cout without including <iostream>.
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>

#include "gridnav/distance_transform.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav {

namespace {

using Clock = std::chrono::steady_clock;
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

// A uniform double in [0, 1) from the top 53 bits of one 64-bit draw: the same value from the same
// bits on every platform (std::uniform_real_distribution's algorithm is left to the library).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// ln x from frexp, +, -, *, / only, each exact or correctly rounded in IEEE 754, so that the RRT*
// radius does not depend on the math library's log. x = m 2^e with m in [sqrt(1/2), sqrt(2)), and
// ln m = 2 atanh(s) = 2 (s + s^3/3 + s^5/5 + ...) with s = (m - 1)/(m + 1), |s| < 0.172: 14 terms
// take the series below 1e-21.
double portable_log(double x) {
    int e = 0;
    double m = std::frexp(x, &e);
    if (m < 0.70710678118654752440) {
        m *= 2.0;
        --e;
    }
    const double s = (m - 1.0) / (m + 1.0);
    const double s2 = s * s;
    double term = s;
    double sum = 0.0;
    for (int k = 0; k < 14; ++k) {
        sum += term / (2 * k + 1);
        term *= s2;
    }
    return 2.0 * sum + e * 0.69314718055994530942;
}

double distance(const Vector2& a, const Vector2& b) {
    const double dx = a.x() - b.x();
    const double dy = a.y() - b.y();
    return std::sqrt(dx * dx + dy * dy);
}

// endpoint_problem on the planning grid, whose occupied cells include the inflated ones.
std::string planner_endpoint_problem(const OccupancyGrid& grid, const Vector2& p, double robot_radius, const char* what) {
    std::string problem = endpoint_problem(grid, p, what);
    if (!problem.empty() && robot_radius > 0.0 && grid.geometry().contains_point(p.x(), p.y())) {
        problem += " or within robot_radius " + num(robot_radius) + " of one";
    }
    return problem;
}

// The tree of one plan() call: vertices, parents, costs, children and OMPL's nearest-neighbour
// structure over vertex indices. The distance function reads the vertex array; the index kQuery
// stands for the point being queried. Not copyable: the structure's distance function holds `this`.
class Tree {
public:
    static constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();

    explicit Tree(NearestNeighborsType type) : type_(type) {
        switch (type) {
            case NearestNeighborsType::Gnat:
                nn_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<std::size_t>>();
                break;
            case NearestNeighborsType::SqrtApprox:
                nn_ = std::make_unique<ompl::NearestNeighborsSqrtApprox<std::size_t>>();
                break;
            case NearestNeighborsType::Linear:
                nn_ = std::make_unique<ompl::NearestNeighborsLinear<std::size_t>>();
                break;
        }
        nn_->setDistanceFunction([this](const std::size_t& a, const std::size_t& b) { return distance(at(a), at(b)); });
    }
    Tree(const Tree&) = delete;
    Tree& operator=(const Tree&) = delete;

    std::size_t size() const { return points_.size(); }
    const Vector2& point(std::size_t i) const { return points_[i]; }
    double cost(std::size_t i) const { return costs_[i]; }
    long long parent(std::size_t i) const { return parents_[i]; }

    std::size_t add(const Vector2& p, long long parent, double cost) {
        const std::size_t i = points_.size();
        points_.push_back(p);
        parents_.push_back(parent);
        costs_.push_back(cost);
        children_.emplace_back();
        if (parent >= 0) children_[static_cast<std::size_t>(parent)].push_back(i);
        nn_->add(i);
        return i;
    }

    // The nearest vertex; among equally near ones the oldest, so that GNAT (whose internal order is
    // random) answers exactly as the linear scan does. One query decides: the two nearest show whether
    // there is a tie at all, and only then (rarely) are all equally near vertices gathered. SqrtApprox
    // is approximate by design and keeps its own (deterministic) answer.
    std::size_t nearest(const Vector2& q) {
        query_ = q;
        if (type_ != NearestNeighborsType::Gnat) return nn_->nearest(kQuery);
        nn_->nearestK(kQuery, 2, scratch_);
        std::size_t best = scratch_[0];
        const double d = distance(points_[best], q);
        if (scratch_.size() == 2 && distance(points_[scratch_[1]], q) == d) {
            nn_->nearestR(kQuery, d, scratch_);
            for (const std::size_t i : scratch_) {
                if (i < best && distance(points_[i], q) == d) best = i;
            }
        }
        return best;
    }

    // Every vertex within `radius` of q, in index order (the structures sort by distance, with ties
    // in their internal order).
    void near(const Vector2& q, double radius, std::vector<std::size_t>& out) {
        query_ = q;
        nn_->nearestR(kQuery, radius, out);
        std::sort(out.begin(), out.end());
    }

    // Makes `parent` the parent of i, with i's new cost, and updates the costs below i. Costs along a
    // tree path only grow (each is its parent's plus a length >= 0, in floating point too), and a
    // rewire needs cost(parent) + length < cost(i); so the parent is never below i: no cycles.
    void reparent(std::size_t i, std::size_t parent, double cost) {
        std::vector<std::size_t>& old = children_[static_cast<std::size_t>(parents_[i])];
        old.erase(std::find(old.begin(), old.end(), i));
        parents_[i] = static_cast<long long>(parent);
        children_[parent].push_back(i);
        costs_[i] = cost;
        stack_.assign(1, i);
        while (!stack_.empty()) {
            const std::size_t u = stack_.back();
            stack_.pop_back();
            for (const std::size_t c : children_[u]) {
                costs_[c] = costs_[u] + distance(points_[u], points_[c]);
                stack_.push_back(c);
            }
        }
    }

    void export_to(PlannerResult& r) const {
        const std::size_t n = points_.size();
        r.nodes.resize(static_cast<Eigen::Index>(n), 2);
        for (std::size_t i = 0; i < n; ++i) {
            r.nodes(static_cast<Eigen::Index>(i), 0) = points_[i].x();
            r.nodes(static_cast<Eigen::Index>(i), 1) = points_[i].y();
        }
        r.parents = parents_;
        r.costs = costs_;
    }

private:
    const Vector2& at(std::size_t i) const { return i == kQuery ? query_ : points_[i]; }

    NearestNeighborsType type_;
    std::unique_ptr<ompl::NearestNeighbors<std::size_t>> nn_;
    std::vector<Vector2> points_;
    std::vector<long long> parents_;
    std::vector<double> costs_;
    std::vector<std::vector<std::size_t>> children_;
    std::vector<std::size_t> scratch_;
    std::vector<std::size_t> stack_;
    Vector2 query_ = Vector2::Zero();
};

}  // namespace

namespace {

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
        default: return "invalid_input";
    }
}

bool default_keep_running(PlannerType type) { return type == PlannerType::RrtStar; }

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

RrtPlanner::RrtPlanner(const OccupancyGrid& grid, const PlannerOptions& options)
    : grid_(grid), options_(options) {
    validate(options_);
    if (options_.robot_radius > 0.0) grid_ = inflate_obstacles(grid, options_.robot_radius);
    const std::uint8_t* cells = grid_.data().data();
    const long long n = grid_.geometry().cell_count();
    for (long long i = 0; i < n; ++i) {
        if (!cells[i]) free_cells_.push_back(i);
    }
    if (options_.gamma.has_value()) {
        gamma_ = *options_.gamma;
    } else {
        gamma_ = free_cells_.empty() ? 0.0 : default_rrt_star_gamma(free_area());
    }
}

double RrtPlanner::free_area() const {
    const double res = grid_.geometry().resolution();
    return static_cast<double>(free_cells_.size()) * res * res;
}

double RrtPlanner::near_radius(std::size_t n) const {
    if (n <= 1) return 0.0;
    const double dn = static_cast<double>(n);
    return std::min(gamma_ * std::sqrt(portable_log(dn) / dn), options_.step);
}

PlannerResult RrtPlanner::plan(const Vector2& start, const Vector2& goal) const {
    const Clock::time_point t0 = Clock::now();
    auto seconds = [&t0]() { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    const PlannerOptions& o = options_;
    const bool star = o.planner == PlannerType::RrtStar;
    PlannerResult r;
    r.gamma = star ? gamma_ : kNaN;
    r.path.resize(0, 2);
    r.nodes.resize(0, 2);

    r.message = planner_endpoint_problem(grid_, start, o.robot_radius, "start");
    if (!r.message.empty()) {
        r.status = PlannerStatus::InvalidStart;
        r.elapsed_s = seconds();
        return r;
    }
    r.message = planner_endpoint_problem(grid_, goal, o.robot_radius, "goal");
    if (!r.message.empty()) {
        r.status = PlannerStatus::InvalidGoal;
        r.elapsed_s = seconds();
        return r;
    }

    const GridGeometry& g = grid_.geometry();
    const double res = g.resolution();
    Tree tree(o.nearest);
    tree.add(start, -1, 0.0);

    // Vertices within the goal radius whose edge to the goal is free. Costs only fall (rewiring), so
    // the best length never grows.
    std::vector<std::size_t> at_goal;
    long long best = -1;
    double best_length = kInf;
    auto offer = [&](std::size_t i) {
        if (distance(tree.point(i), goal) <= o.goal_radius && segment_is_free(grid_, tree.point(i), goal)) {
            at_goal.push_back(i);
        }
    };
    auto update_best = [&](long long iteration) {
        for (const std::size_t i : at_goal) {
            const double length = tree.cost(i) + distance(tree.point(i), goal);
            if (length < best_length) {
                best_length = length;
                best = static_cast<long long>(i);
            }
        }
        if (best >= 0 && (r.improvements.empty() || best_length < r.improvements.back().length)) {
            const double t = seconds();
            if (r.improvements.empty()) {
                r.first_solution_iteration = iteration;
                r.time_to_first_solution_s = t;
            }
            r.improvements.push_back(Improvement{iteration, t, best_length});
        }
    };

    offer(0);
    update_best(0);
    r.stop_reason = StopReason::IterationBudget;
    std::mt19937_64 rng(o.seed);
    const double n_free = static_cast<double>(free_cells_.size());
    std::vector<std::size_t> neighbours;
    if (best >= 0 && !o.keep_running) {
        r.stop_reason = StopReason::FirstSolution;
    } else {
        for (long long it = 1; it <= o.max_iterations; ++it) {
            if (seconds() >= o.time_limit_s) {
                r.stop_reason = StopReason::TimeLimit;
                break;
            }
            r.iterations = it;

            // SampleFree: the goal with probability goal_bias, else uniform over the free cells' area
            // (a free cell uniformly, then a point uniformly inside it). A point that rounding puts on
            // a neighbouring occupied cell is drawn again, at most kMaxDraws times (then the
            // iteration adds nothing): every iteration does a bounded amount of work.
            Vector2 x_rand;
            bool sampled = false;
            if (uniform01(rng) < o.goal_bias) {
                x_rand = goal;
                sampled = true;
            } else {
                constexpr int kMaxDraws = 64;
                for (int draw = 0; draw < kMaxDraws && !sampled; ++draw) {
                    const std::size_t k = std::min(static_cast<std::size_t>(uniform01(rng) * n_free), free_cells_.size() - 1);
                    const long long cell = free_cells_[k];
                    const long long ix = cell % g.width();
                    const long long iy = cell / g.width();
                    const double ux = uniform01(rng);
                    const double uy = uniform01(rng);
                    x_rand = Vector2(g.origin_x() + (static_cast<double>(ix) + ux) * res,
                                     g.origin_y() + (static_cast<double>(iy) + uy) * res);
                    sampled = grid_.is_free_point(x_rand.x(), x_rand.y());
                }
            }
            if (!sampled) continue;

            // Nearest and Steer.
            const std::size_t i_near = tree.nearest(x_rand);
            const Vector2& p_near = tree.point(i_near);
            const double d = distance(p_near, x_rand);
            if (d == 0.0) continue;  // already a vertex
            const Vector2 x_new = d <= o.step ? x_rand : Vector2(p_near + (x_rand - p_near) * (o.step / d));
            if (!segment_is_free(grid_, p_near, x_new)) continue;  // ObstacleFree

            std::size_t i_new;
            if (!star) {
                i_new = tree.add(x_new, static_cast<long long>(i_near), tree.cost(i_near) + distance(p_near, x_new));
            } else {
                // Choose the parent: the cheapest collision-free way to x_new among the neighbours.
                tree.near(x_new, near_radius(tree.size()), neighbours);
                std::size_t parent = i_near;
                double c_min = tree.cost(i_near) + distance(p_near, x_new);
                for (const std::size_t j : neighbours) {
                    if (j == i_near) continue;
                    const double c = tree.cost(j) + distance(tree.point(j), x_new);
                    if (c < c_min && segment_is_free(grid_, tree.point(j), x_new)) {
                        parent = j;
                        c_min = c;
                    }
                }
                i_new = tree.add(x_new, static_cast<long long>(parent), c_min);
                // Rewire: neighbours reached more cheaply through x_new (edges checked parent -> child).
                for (const std::size_t j : neighbours) {
                    if (j == parent) continue;
                    const double c = c_min + distance(x_new, tree.point(j));
                    if (c < tree.cost(j) && segment_is_free(grid_, x_new, tree.point(j))) tree.reparent(j, i_new, c);
                }
            }
            offer(i_new);
            update_best(it);
            if (best >= 0 && !o.keep_running) {
                r.stop_reason = StopReason::FirstSolution;
                break;
            }
        }
    }

    tree.export_to(r);
    if (best >= 0) {
        r.status = PlannerStatus::Solved;
        std::vector<Vector2> reversed;
        for (long long i = best; i >= 0; i = tree.parent(static_cast<std::size_t>(i))) {
            reversed.push_back(tree.point(static_cast<std::size_t>(i)));
        }
        const bool ends_at_goal = reversed.front() == goal;
        const Eigen::Index k = static_cast<Eigen::Index>(reversed.size()) + (ends_at_goal ? 0 : 1);
        r.path.resize(k, 2);
        for (std::size_t i = 0; i < reversed.size(); ++i) {
            r.path.row(static_cast<Eigen::Index>(i)) = reversed[reversed.size() - 1 - i].transpose();
        }
        if (!ends_at_goal) r.path.row(k - 1) = goal.transpose();
        r.path_length = 0.0;
        for (Eigen::Index i = 1; i < k; ++i) {
            r.path_length += distance(r.path.row(i - 1).transpose(), r.path.row(i).transpose());
        }
    } else {
        r.status = PlannerStatus::NoPath;
    }
    r.elapsed_s = seconds();
    return r;
}

PlannerResult plan(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal, const PlannerOptions& options) {
    return RrtPlanner(grid, options).plan(start, goal);
}

}  // namespace gridnav
