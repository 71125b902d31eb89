// The planner's set-up: the free cells found by counting (equal to a list of them), no copy of the grid
// without a robot radius, and RRT's and RRT*'s trees as they were with the list, bit for bit.
#include <doctest/doctest.h>

#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/planner.hpp"
#include "planning_checks.hpp"

using namespace gridnav;
using test::kGoal;
using test::kStart;

TEST_CASE("FreeCellSampler finds the k-th free cell as a list of the free cells would") {
    std::mt19937_64 rng(5);
    for (const auto& [w, h, fraction] : {std::tuple{1, 1, 0.0}, std::tuple{7, 3, 0.5}, std::tuple{64, 2, 0.1},
                                         std::tuple{129, 37, 0.02}, std::tuple{100, 100, 0.97}, std::tuple{33, 65, 1.0}}) {
        OccupancyGrid grid(GridGeometry(w, h, 0.5, -3.0, 2.0));
        std::bernoulli_distribution occupied(fraction);
        std::vector<long long> list;
        for (int iy = 0; iy < h; ++iy) {
            for (int ix = 0; ix < w; ++ix) {
                const bool o = fraction >= 1.0 || occupied(rng);
                grid.set_occupied(Cell{ix, iy}, o);
                if (!o) list.push_back(static_cast<long long>(iy) * w + ix);
            }
        }
        const FreeCellSampler s(grid);
        REQUIRE(s.free_count() == static_cast<long long>(list.size()));
        for (std::size_t k = 0; k < list.size(); ++k) REQUIRE(s.free_cell(static_cast<long long>(k)) == list[k]);
        std::mt19937_64 draws(1);
        Vector2 p;
        if (list.empty()) {
            CHECK_FALSE(s.sample(draws, p));
            continue;
        }
        for (int i = 0; i < 200; ++i) {
            REQUIRE(s.sample(draws, p));
            CHECK(grid.is_free_point(p.x(), p.y()));
        }
    }
}

TEST_CASE("without a robot radius the planner reads the caller's grid; with one it keeps its own copy") {
    const OccupancyGrid world = test::canonical_world();
    PlannerOptions o = test::options(PlannerType::Rrt, 1);
    const Planner direct(world, o);
    CHECK(&direct.planning_grid() == &world);
    o.robot_radius = 3.0;
    Planner inflated(world, o);
    CHECK(&inflated.planning_grid() != &world);
    CHECK(inflated.planning_grid().occupied_count() > world.occupied_count());
    // Its parts point into its own members, so it can be neither copied nor moved (the bindings keep
    // it on the heap); the same query twice gives the same tree.
    static_assert(!std::is_copy_constructible_v<Planner> && !std::is_move_constructible_v<Planner>);
    CHECK(test::same_tree(inflated.plan(kStart, kGoal), inflated.plan(kStart, kGoal)));
    CHECK(inflated.setup_s() > direct.setup_s());  // the inflation is the set-up's main cost
}

TEST_CASE("RRT and RRT* grow the trees they grew before the free cells were counted instead of listed") {
    // Lengths, tree sizes and cost sums of the canonical problem, 2000 iterations, from the planner
    // that kept a list of the free cells.
    struct Golden {
        PlannerType type;
        std::uint64_t seed;
        double length;
        long long nodes;
        long long first;
        double cost_sum;
    };
    const Golden golden[] = {
        {PlannerType::Rrt, 1, 936.66283064902893, 306, 340, 172115.51035376985},
        {PlannerType::Rrt, 7, 791.83852032829066, 116, 127, 51235.826895758335},
        {PlannerType::Rrt, 42, 755.02031700014652, 60, 66, 22575.000000000004},
        {PlannerType::RrtStar, 1, 876.1455367555883, 1883, 340, 1340429.6782323767},
        {PlannerType::RrtStar, 7, 744.55608532839335, 1906, 127, 1387924.5182497727},
        {PlannerType::RrtStar, 42, 699.15280457895062, 1892, 66, 1348202.4355294395},
    };
    const OccupancyGrid world = test::canonical_world();
    for (const Golden& g : golden) {
        CAPTURE(planner_type_name(g.type));
        CAPTURE(g.seed);
        const PlannerResult r = plan(world, kStart, kGoal, test::options(g.type, g.seed, 2000));
        CHECK(r.path_length == doctest::Approx(g.length).epsilon(1e-13));
        CHECK(r.tree->nodes.rows() == g.nodes);
        CHECK(r.first_solution_iteration == g.first);
        double sum = 0.0;
        for (const double c : r.tree->costs) sum += c;
        CHECK(sum == doctest::Approx(g.cost_sum).epsilon(1e-13));
    }
}
