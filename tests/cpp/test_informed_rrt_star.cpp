// Informed RRT*: the ellipse sampler (inside the ellipse, uniform, the right measure), the same first
// solution as RRT* from the same seed, a pruned tree that stays a tree, and convergence.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "gridnav/informed_sampling.hpp"
#include "gridnav/planner.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOptimum = 617.4914852;  // the any-angle optimum of the canonical problem

}  // namespace

TEST_CASE("InformedSampler draws uniformly from the ellipse with foci start and goal") {
    const Vector2 a(10, 20), b(70, 100);  // c_min = 100
    const InformedSampler s(a, b);
    CHECK(s.c_min() == 100.0);
    CHECK(s.measure(100.0) == 0.0);
    CHECK(s.measure(125.0) == doctest::Approx(kPi * 62.5 * 37.5).epsilon(1e-14));  // b = sqrt(125^2 - 100^2) / 2
    std::mt19937_64 rng(3);
    const int n = 40000;
    int inner = 0;
    int toward_goal = 0;
    Vector2 sum = Vector2::Zero();
    for (int i = 0; i < n; ++i) {
        Vector2 p;
        REQUIRE(s.sample(rng, 125.0, p));
        const double focal = (p - a).norm() + (p - b).norm();
        REQUIRE(focal <= 125.0 * (1 + 1e-12));
        // The ellipse of the same centre and axes scaled by 1/sqrt(2) has half the area.
        const Vector2 d = p - (a + b) / 2;
        const Vector2 axis = (b - a) / 100.0;
        const double u = d.dot(axis) / 62.5;
        const double v = (axis.x() * d.y() - axis.y() * d.x()) / 37.5;
        inner += u * u + v * v <= 0.5 ? 1 : 0;
        toward_goal += d.dot(axis) > 0 ? 1 : 0;
        sum += p;
    }
    // Binomial standard deviation sqrt(n / 4) = 100: 5 sigma.
    CHECK(std::abs(inner - n / 2) < 500);
    CHECK(std::abs(toward_goal - n / 2) < 500);
    CHECK((sum / n - (a + b) / 2).norm() < 1.0);
    // The same seed, the same points; a start on the goal gives a disc.
    std::mt19937_64 one(3), other(3);
    Vector2 p, q;
    REQUIRE(s.sample(one, 125.0, p));
    REQUIRE(s.sample(other, 125.0, q));
    CHECK(p == q);
    const InformedSampler disc(a, a);
    REQUIRE(disc.sample(rng, 10.0, p));
    CHECK((p - a).norm() <= 5.0);
}

TEST_CASE("Informed RRT* finds RRT*'s first solution from the same seed, then prunes and converges") {
    const OccupancyGrid world = test::canonical_world();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        CAPTURE(seed);
        const PlannerResult star = plan(world, kStart, kGoal, test::options(PlannerType::RrtStar, seed, 12000));
        const PlannerResult informed = plan(world, kStart, kGoal, test::options(PlannerType::InformedRrtStar, seed, 12000));
        test::check_solution(world, informed, kStart, kGoal);
        REQUIRE_FALSE(test::improvements(star).empty());
        REQUIRE_FALSE(test::improvements(informed).empty());
        // Before the first solution both sample the free cells alike.
        CHECK(informed.first_solution_iteration == star.first_solution_iteration);
        CHECK(test::improvements(informed)[0].length == test::improvements(star)[0].length);
        CHECK(informed.iterations == 12000);
        for (std::size_t i = 1; i < test::improvements(informed).size(); ++i) {
            CHECK(test::improvements(informed)[i].length < test::improvements(informed)[i - 1].length);
        }
        // Pruning kept a tree: every vertex's cost is its parent's plus the edge, and it reaches the root.
        const std::size_t n = informed.tree->parents.size();
        CHECK(n < static_cast<std::size_t>(star.tree->nodes.rows()));
        for (std::size_t i = 1; i < n; ++i) {
            const long long p = informed.tree->parents[i];
            REQUIRE(p >= 0);
            REQUIRE(p < static_cast<long long>(n));
            const double edge = (informed.tree->nodes.row(static_cast<Eigen::Index>(i)) - informed.tree->nodes.row(p)).norm();
            REQUIRE(informed.tree->costs[i] == doctest::Approx(informed.tree->costs[static_cast<std::size_t>(p)] + edge).epsilon(1e-12));
        }
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t v = i;
            for (std::size_t hops = 0; v != 0; ++hops) {
                REQUIRE(hops < n);
                v = static_cast<std::size_t>(informed.tree->parents[v]);
            }
        }
        CHECK(informed.path_length >= kOptimum);
        CHECK(informed.path_length < 1.01 * kOptimum);
        // The radius constant shrank with the informed set.
        CHECK(*informed.gamma < *star.gamma);
    }
}

TEST_CASE("Informed RRT* keeps an explicit gamma, and stops at its first solution when asked") {
    const OccupancyGrid world = test::canonical_world();
    PlannerOptions o = test::options(PlannerType::InformedRrtStar, 4, 3000);
    o.gamma = 900.0;
    const PlannerResult r = plan(world, kStart, kGoal, o);
    test::check_solution(world, r, kStart, kGoal);
    CHECK(r.gamma == 900.0);  // optional<double> compares with its value
    o.keep_running = false;
    const PlannerResult first = plan(world, kStart, kGoal, o);
    CHECK(first.stop_reason == StopReason::FirstSolution);
    o.planner = PlannerType::RrtStar;
    CHECK(test::same_tree(first, plan(world, kStart, kGoal, o)));
}
