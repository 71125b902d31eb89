#include "nearest_neighbors_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

// OMPL 1.5.2's GNAT header uses std::cout without including <iostream>.
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>

#include "gridnav/planner.hpp"
#include "gridnav/types.hpp"

namespace gridnav::plan_bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();

// The planner's distance (rrt_planner.cpp), so that every structure sees the same distances and ties.
double planar_distance(const Vector2& a, const Vector2& b) {
    const double dx = a.x() - b.x();
    const double dy = a.y() - b.y();
    return std::sqrt(dx * dx + dy * dy);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::unique_ptr<ompl::NearestNeighbors<std::size_t>> make_structure(const std::string& name) {
    if (name == "gnat") return std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<std::size_t>>();
    if (name == "sqrt-approx") return std::make_unique<ompl::NearestNeighborsSqrtApprox<std::size_t>>();
    return std::make_unique<ompl::NearestNeighborsLinear<std::size_t>>();
}

// One structure behind the three operations timed, so that every structure runs the same loops.
class Structure {
public:
    Structure(const std::string& name, const std::vector<Vector2>& points)
        : points_(points), ompl_(make_structure(name)) {
        ompl_->setDistanceFunction([this](const std::size_t& a, const std::size_t& b) {
            return planar_distance(a == kQuery ? query_ : points_[a], b == kQuery ? query_ : points_[b]);
        });
    }
    void add(std::size_t i) {
        ompl_->add(i);
    }
    std::size_t nearest(const Vector2& q) {
        query_ = q;
        return ompl_->nearest(kQuery);
    }
    void within(const Vector2& q, double radius, std::vector<std::size_t>& out) {
        query_ = q;
        ompl_->nearestR(kQuery, radius, out);
    }

private:
    const std::vector<Vector2>& points_;
    std::unique_ptr<ompl::NearestNeighbors<std::size_t>> ompl_;
    Vector2 query_ = Vector2::Zero();
};

// RRT*'s neighbourhood radius on the canonical map with n vertices.
double canonical_near_radius(long long n) {
    OccupancyGrid world(GridGeometry(1000, 1000, 1.0, 0.5, 0.5));
    world.add_rectangle(250, 250, 500, 500);
    PlannerOptions o;
    o.planner = PlannerType::RrtStar;
    return Planner(world, o).near_radius(static_cast<std::size_t>(n));
}

}  // namespace

std::vector<NearestTiming> time_nearest_neighbors(const std::vector<long long>& sizes, long long queries,
                                                  long long linear_queries, std::uint64_t seed) {
    std::vector<NearestTiming> out;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> coordinate(0.5, 1000.5);
    for (const long long n : sizes) {
        std::vector<Vector2> points(static_cast<std::size_t>(n));
        for (Vector2& p : points) p = Vector2(coordinate(rng), coordinate(rng));
        std::vector<Vector2> query_points(static_cast<std::size_t>(std::max(queries, linear_queries)));
        for (Vector2& q : query_points) q = Vector2(coordinate(rng), coordinate(rng));
        const double radius = canonical_near_radius(n);

        // The true nearest distances, from the linear scan without OMPL, for the exactness column.
        std::vector<double> true_nearest(query_points.size());
        for (std::size_t k = 0; k < query_points.size(); ++k) {
            double best = std::numeric_limits<double>::infinity();
            for (const Vector2& p : points) best = std::min(best, planar_distance(p, query_points[k]));
            true_nearest[k] = best;
        }

        for (const std::string name : {"gnat", "sqrt-approx", "linear"}) {
            Structure structure(name, points);
            NearestTiming t;
            t.structure = name;
            t.size = n;
            t.near_radius = radius;
            t.queries = name == "linear" ? linear_queries : queries;

            Clock::time_point t0 = Clock::now();
            for (std::size_t i = 0; i < points.size(); ++i) structure.add(i);
            t.insert_s = seconds_since(t0) / static_cast<double>(n);

            std::vector<std::size_t> answers(static_cast<std::size_t>(t.queries));
            t0 = Clock::now();
            for (std::size_t k = 0; k < answers.size(); ++k) answers[k] = structure.nearest(query_points[k]);
            t.nearest_s = seconds_since(t0) / static_cast<double>(t.queries);
            long long exact = 0;
            for (std::size_t k = 0; k < answers.size(); ++k) {
                exact += planar_distance(points[answers[k]], query_points[k]) == true_nearest[k] ? 1 : 0;
            }
            t.exact_fraction = static_cast<double>(exact) / static_cast<double>(t.queries);

            std::vector<std::size_t> near;
            t0 = Clock::now();
            for (long long k = 0; k < t.queries; ++k) {
                structure.within(query_points[static_cast<std::size_t>(k)], radius, near);
            }
            t.near_s = seconds_since(t0) / static_cast<double>(t.queries);
            out.push_back(t);
        }
    }
    return out;
}

}  // namespace gridnav::plan_bench
