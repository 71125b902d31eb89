#include "gridnav/se2_space.hpp"

#include "gridnav/portable_random.hpp"

#include <utility>

namespace gridnav {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kPi = 3.14159265358979323846;

Vector2 position(const Pose2& p) { return Vector2(p.x, p.y); }
}  // namespace

Se2InformedSampler::Se2InformedSampler(const Pose2& start, const Pose2& goal)
    : positions_(position(start), position(goal)) {}

double Se2InformedSampler::measure(double c_best) const { return positions_.measure(c_best) * kTwoPi; }

bool Se2InformedSampler::sample(std::mt19937_64& rng, double c_best, Pose2& out) const {
    Vector2 p;
    if (!positions_.sample(rng, c_best, p)) return false;
    out = Pose2{p.x(), p.y(), uniform01(rng) * kTwoPi - kPi};
    return true;
}

// The planners' and Hybrid A*'s most frequent call: the cost alone, without building the curve
// (bit for bit curve_cost(curve(a, b))).
double Se2Space::distance(const State& a, const State& b) const { return shortest_curve_cost(*model_, a, b); }

Se2Space::State Se2Space::steer(const State& from, const State& to, double d, double step) const {
    if (d <= step) return to;
    return truncate_by_cost(*model_, curve(from, to), step).end();
}

Se2Space::State Se2Space::steer_back(const State& to, const State& from, double d, double step) const {
    if (d <= step) return from;
    return truncate_by_cost(*model_, curve(from, to), d - step).end();
}

bool Se2Space::sample_free(std::mt19937_64& rng, State& out) const {
    Vector2 p;
    if (!free_cells_->sample(rng, p)) return false;
    out = Pose2{p.x(), p.y(), uniform01(rng) * kTwoPi - kPi};
    return true;
}

void set_pose_path(PlannerResult& r, Curve curve, const MotionModel& model, double spacing,
                   std::vector<Pose2> waypoints) {
    PosePath path;
    path.curve = std::move(curve);
    path.waypoints = std::move(waypoints);
    path.spacing = spacing;
    path.samples = sample_curve(path.curve, spacing);
    path.travelled = path.curve.length();
    path.direction_changes = direction_changes(path.curve);
    r.status = PlannerStatus::Solved;
    r.path.resize(static_cast<Eigen::Index>(path.samples.size()), 2);
    for (std::size_t i = 0; i < path.samples.size(); ++i) {
        r.path(static_cast<Eigen::Index>(i), 0) = path.samples[i].pose.x;
        r.path(static_cast<Eigen::Index>(i), 1) = path.samples[i].pose.y;
    }
    r.path_length = curve_cost(model, path.curve);
    r.poses = std::move(path);
}

void Se2Space::set_path(PlannerResult& r, const std::vector<State>& points) const {
    Curve joined;
    joined.start = points.front();
    for (std::size_t i = 1; i < points.size(); ++i) {
        const Curve piece = curve(points[i - 1], points[i]);
        joined.segments.insert(joined.segments.end(), piece.segments.begin(), piece.segments.end());
    }
    // A quarter of a cell: the pictures' outlines and the independent checks read the poses this dense.
    set_pose_path(r, std::move(joined), *model_, free_cells_->grid().geometry().resolution() / 4.0, points);
}

double Se2Space::free_measure() const {
    const double res = free_cells_->grid().geometry().resolution();
    return static_cast<double>(free_cells_->free_count()) * res * res * kTwoPi;
}

}  // namespace gridnav
