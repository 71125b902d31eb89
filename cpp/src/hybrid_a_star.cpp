#include "gridnav/hybrid_a_star.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gridnav/pose_planner.hpp"

namespace gridnav {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The largest ratio of the length of an 8-neighbour grid path to the straight distance between its
// ends (1 + (sqrt 2 - 1) tan 22.5 deg over 1 / cos 22.5 deg): dividing by it makes the grid's
// distances lower bounds of the plane's.
constexpr double kOctileOverEuclid = 1.0823922002923940;
// Turning radii by which the cheapest Dubins or Reeds-Shepp curve may exceed the straight distance
// between its ends, at most: 4 pi covers two full turns, more than either model's curves need.
constexpr double kTurnsSlack = 4.0 * kPi;

struct Node {
    Pose2 pose;
    double g = 0.0;
    long long parent = -1;
    CurveSegment via;  // the primitive from the parent
    int direction = 0; // +1 forward, -1 reverse, 0 the root or a turn in place
};

// Dijkstra from the goal's cell over the free cells, 8 neighbours: each cell's grid distance to it
// (world units), +inf where the free cells do not reach.
std::vector<double> goal_distance_field(const OccupancyGrid& grid, const Pose2& goal) {
    const GridGeometry& g = grid.geometry();
    const int w = g.width(), h = g.height();
    std::vector<double> dist(static_cast<std::size_t>(g.cell_count()), kInf);
    const Cell c0 = g.world_to_cell(goal.x, goal.y);
    using Item = std::pair<double, long long>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    const long long k0 = g.linear_index(c0);
    dist[static_cast<std::size_t>(k0)] = 0.0;
    open.emplace(0.0, k0);
    const double res = g.resolution();
    const double diagonal = std::sqrt(2.0) * res;
    while (!open.empty()) {
        const auto [d, k] = open.top();
        open.pop();
        if (d > dist[static_cast<std::size_t>(k)]) continue;
        const int ix = static_cast<int>(k % w), iy = static_cast<int>(k / w);
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0) continue;
                const Cell n{ix + dx, iy + dy};
                if (n.ix < 0 || n.iy < 0 || n.ix >= w || n.iy >= h || grid.occupied_unchecked(n)) continue;
                const double nd = d + (dx != 0 && dy != 0 ? diagonal : res);
                const long long nk = g.linear_index(n);
                if (nd < dist[static_cast<std::size_t>(nk)]) {
                    dist[static_cast<std::size_t>(nk)] = nd;
                    open.emplace(nd, nk);
                }
            }
        }
    }
    return dist;
}

class HybridAStarSearch {
public:
    HybridAStarSearch(const PoseProblem& p, PlannerResult& r)
        : p_(p), r_(r), model_(p.space.model()), grid_(p.space.grid()),
          geometry_(grid_.geometry()), field_(goal_distance_field(grid_, p.goal.state)),
          closed_(static_cast<std::size_t>(geometry_.cell_count()) * kHybridHeadingBins, false) {
        make_primitives();
        cost_primitives();
        best_g_.reserve(1 << 16);
    }

    void run() {
        const Pose2& start = p_.start;
        const Pose2& goal = p_.goal.state;
        r_.stop_reason = StopReason::SearchComplete;
        add(Node{start, 0.0, -1, {}, 0});
        long long expansions = 0;
        while (!open_.empty()) {
            if (p_.budget.out_of_time()) {
                r_.stop_reason = StopReason::TimeLimit;
                break;
            }
            if (!p_.budget.allows(expansions + 1)) {
                r_.stop_reason = StopReason::IterationBudget;
                break;
            }
            const Entry e = open_.top();
            open_.pop();
            const Node node = nodes_[e.index];
            if (closed_[static_cast<std::size_t>(e.bin)] || node.g > best_g_[e.bin]) continue;  // a stale entry
            closed_[static_cast<std::size_t>(e.bin)] = true;
            ++expansions;
            expanded_.push_back(node.pose);
            if (node.pose == goal) {
                solve(e.index, Curve{node.pose, {}}, expansions);
                break;
            }
            if (try_analytic(e.index, expansions)) break;
            for (std::size_t k = 0; k < primitives_.size(); ++k) expand(e.index, k);
        }
        r_.iterations = expansions;
        finish();
    }

private:
    struct Entry {
        double f;
        long long order;  // ties go to the node made first: the search is the same on every run
        std::size_t index;
        long long bin;
        bool operator>(const Entry& o) const { return f > o.f || (f == o.f && order > o.order); }
    };

    // The primitives: one heading bin of turn per arc (more where one bin's arc would stay inside a
    // cell's diagonal), the straight piece as long as the arcs, forward and, for Reeds-Shepp, reverse.
    void make_primitives() {
        const double bin = 2.0 * kPi / kHybridHeadingBins;
        const double res = geometry_.resolution();
        if (model_.kind == MotionKind::PointTurn) {
            const double straight = std::sqrt(2.0) * res;
            primitives_ = {{SegmentKind::Straight, straight, 0.0},
                           {SegmentKind::TurnInPlace, bin, 0.0},
                           {SegmentKind::TurnInPlace, -bin, 0.0}};
            return;
        }
        const double r = model_.turning_radius;
        const double bins = std::ceil(std::sqrt(2.0) * res / (r * bin));
        const double length = r * bin * std::max(1.0, bins);
        primitives_ = {{SegmentKind::Left, length, r}, {SegmentKind::Straight, length, 0.0}, {SegmentKind::Right, length, r}};
        if (model_.kind == MotionKind::ReedsShepp) {
            for (int i = 0; i < 3; ++i) {
                CurveSegment back = primitives_[static_cast<std::size_t>(i)];
                back.length = -back.length;
                primitives_.push_back(back);
            }
        }
    }

    // A primitive's cost depends on its kind, length and direction only, not on where it is driven:
    // computed once, not at every expansion.
    void cost_primitives() {
        for (const CurveSegment& primitive : primitives_) {
            primitive_costs_.push_back(curve_cost(model_, Curve{Pose2{}, {primitive}}));
        }
    }

    // The heading bins are centred on the headings the primitives reach, the start's plus whole bins:
    // bounded by them, rounding put two consecutive ones into one bin (-35 and -40 degrees from a
    // start at 0), and a robot turning in place, which stays in its cell, could turn no further.
    long long bin_of(const Pose2& p) const {
        const Cell c = geometry_.world_to_cell(p.x, p.y);
        const double bins = (p.yaw - p_.start.yaw) / (2.0 * kPi) * kHybridHeadingBins;
        const long long h = static_cast<long long>(std::floor(bins + 0.5)) % kHybridHeadingBins;
        return geometry_.linear_index(c) * kHybridHeadingBins + (h + kHybridHeadingBins) % kHybridHeadingBins;
    }

    // A lower bound of the length of any path of the reference point from p to the goal through free
    // cells (+inf where none reaches): the field is measured between cell centres, and the pose and
    // the goal lie anywhere in theirs.
    double planar_lower_bound(const Pose2& p) const {
        const Cell c = geometry_.world_to_cell(p.x, p.y);
        const double planar = field_[static_cast<std::size_t>(geometry_.linear_index(c))];
        if (!std::isfinite(planar)) return kInf;
        return std::max(0.0, planar - std::sqrt(2.0) * geometry_.resolution()) / kOctileOverEuclid;
    }

    // The larger of the cost of the model's curve to the goal without obstacles and the 8-neighbour
    // grid distance of the position to the goal's through the free cells. The latter may exceed the
    // true distance by up to 8 % (kOctileOverEuclid), so the search is not guaranteed to find the best
    // path of its lattice; it is much faster than with the admissible bound, whose slack of 8 % of the
    // distance A* would have to rule out everywhere. (No Hybrid A* is optimal anyway: its nodes keep
    // the continuous pose they were first reached at.)
    double heuristic(const Pose2& p) const {
        const Cell c = geometry_.world_to_cell(p.x, p.y);
        const double planar = field_[static_cast<std::size_t>(geometry_.linear_index(c))];
        if (!std::isfinite(planar)) return kInf;
        // Far from the goal the plane's distance is the larger: the curve's cost exceeds the straight
        // distance by at most a few turns (kTurnsSlack turning radii, generous for Dubins and
        // Reeds-Shepp), so it is computed only where it could matter.
        if (model_.kind != MotionKind::PointTurn) {
            const double straight = std::hypot(p.x - p_.goal.state.x, p.y - p_.goal.state.y);
            if (planar > straight + kTurnsSlack * model_.turning_radius) return planar;
        }
        return std::max(planar, p_.space.distance(p, p_.goal.state));
    }

    void add(const Node& node) {
        if (!geometry_.contains_point(node.pose.x, node.pose.y)) return;
        const double h = heuristic(node.pose);
        if (!std::isfinite(h)) return;
        const long long b = bin_of(node.pose);
        if (closed_[static_cast<std::size_t>(b)]) return;
        auto it = best_g_.find(b);
        if (it != best_g_.end() && it->second <= node.g) return;
        best_g_[b] = node.g;
        nodes_.push_back(node);
        open_.push(Entry{node.g + h, order_++, nodes_.size() - 1, b});
    }

    void expand(std::size_t i, std::size_t k) {
        const Node& from = nodes_[i];
        const CurveSegment& primitive = primitives_[k];
        if (!p_.validity.checker().segment_free(from.pose, primitive)) return;
        const int direction = primitive.kind == SegmentKind::TurnInPlace ? 0 : (primitive.length > 0.0 ? 1 : -1);
        double g = from.g + primitive_costs_[k];
        if (direction != 0 && from.direction != 0 && direction != from.direction) g += model_.gear_change_cost;
        add(Node{advance(from.pose, primitive, primitive.length), g, static_cast<long long>(i), primitive, direction});
    }

    // Dolgov's analytic expansion: the exact curve to the goal, tried from every node near the goal
    // and from every n-th node farther away, n growing with the distance (in primitives) to the goal.
    // A curve shorter than the obstacle-aware distance of its ends in the plane must cross an obstacle:
    // it is refused without a check.
    bool try_analytic(std::size_t i, long long expansions) {
        const Node& node = nodes_[i];
        const double h = p_.space.distance(node.pose, p_.goal.state);
        const double primitive = std::max(travelled(primitives_.front()), geometry_.resolution());
        const long long every = std::max(1LL, static_cast<long long>(h / (10.0 * primitive)));
        if (expansions % every != 0) return false;
        const Curve tail = p_.space.curve(node.pose, p_.goal.state);
        if (tail.length() < planar_lower_bound(node.pose)) return false;
        if (!p_.validity.checker().curve_free(tail)) return false;
        solve(i, tail, expansions);
        return true;
    }

    void solve(std::size_t i, const Curve& tail, long long expansions) {
        std::vector<CurveSegment> segments(tail.segments.rbegin(), tail.segments.rend());
        std::vector<Pose2> waypoints;
        for (long long v = static_cast<long long>(i); nodes_[static_cast<std::size_t>(v)].parent >= 0;
             v = nodes_[static_cast<std::size_t>(v)].parent) {
            waypoints.push_back(nodes_[static_cast<std::size_t>(v)].pose);
            segments.push_back(nodes_[static_cast<std::size_t>(v)].via);
        }
        waypoints.push_back(p_.start);
        std::reverse(segments.begin(), segments.end());
        std::reverse(waypoints.begin(), waypoints.end());
        if (waypoints.back() != p_.goal.state) waypoints.push_back(p_.goal.state);
        Curve path{p_.start, std::move(segments)};
        set_pose_path(r_, std::move(path), model_, geometry_.resolution() / 4.0, std::move(waypoints));
        record_improvement(r_, expansions, p_.budget.seconds(), r_.path_length);
        r_.stop_reason = StopReason::FirstSolution;
    }

    void finish() {
        if (r_.status != PlannerStatus::Solved) r_.status = PlannerStatus::NoPath;
        TreeArrays tree;
        tree.nodes.resize(static_cast<Eigen::Index>(nodes_.size()), 3);
        tree.parents.reserve(nodes_.size());
        tree.costs.reserve(nodes_.size());
        for (std::size_t k = 0; k < nodes_.size(); ++k) {
            Se2Space::write(nodes_[k].pose, tree.nodes.row(static_cast<Eigen::Index>(k)).data());
            tree.parents.push_back(nodes_[k].parent);
            tree.costs.push_back(nodes_[k].g);
        }
        r_.tree = std::move(tree);
        StateRows expanded(static_cast<Eigen::Index>(expanded_.size()), 3);
        for (std::size_t k = 0; k < expanded_.size(); ++k) {
            Se2Space::write(expanded_[k], expanded.row(static_cast<Eigen::Index>(k)).data());
        }
        r_.expanded = std::move(expanded);
    }

    const PoseProblem& p_;
    PlannerResult& r_;
    const MotionModel& model_;
    const OccupancyGrid& grid_;
    const GridGeometry& geometry_;
    std::vector<double> field_;
    std::vector<bool> closed_;  // one bit a bin: cells x headings
    std::vector<CurveSegment> primitives_;
    std::vector<double> primitive_costs_;  // primitives_[k]'s cost under the model
    std::vector<Node> nodes_;
    std::vector<Pose2> expanded_;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
    std::unordered_map<long long, double> best_g_;
    long long order_ = 0;
};

}  // namespace

void hybrid_a_star(const PoseProblem& problem, std::mt19937_64& /*rng*/, PlannerResult& result) {
    HybridAStarSearch search(problem, result);
    search.run();
}

}  // namespace gridnav
