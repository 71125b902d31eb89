#pragma once
// The planning problems of the benchmark: the canonical one, and queries of MovingAI maps.
#include <string>

#include "gridnav/occupancy_grid.hpp"
#include "gridnav/types.hpp"

namespace gridnav::plan_bench {

struct BenchProblem {
    std::string name;           // "canonical", or "<map file name>#<query index>"
    OccupancyGrid grid;
    Vector2 start;
    Vector2 goal;
    double step;                // steer distance of every planner, world units
    double goal_radius;         // goal region of every planner
    double octile_length;       // the .scen file's 8-connected optimum; NaN for the canonical problem
};

// The canonical problem: 1000 x 1000 cells, the square 250..500, (70, 422) -> (658, 435), step
// 25, goal radius 10 (docs/conventions.md, python/gridnav/data/canonical.toml).
BenchProblem canonical_problem();

// Query `index` of a MovingAI scenario file on its map (gridnav/movingai.hpp), with the given step and
// goal radius. Throws std::runtime_error for a missing query or a start or goal on a blocked cell.
BenchProblem movingai_problem(const std::string& map_path, const std::string& scen_path, int index, double step,
                              double goal_radius);

// A query of one's own on a MovingAI-format map (a real map exported to that format, in its cells):
// no .scen, so no octile length (NaN). Throws std::runtime_error for a start or goal on a blocked cell.
BenchProblem map_query_problem(const std::string& map_path, const Vector2& start, const Vector2& goal, double step,
                               double goal_radius);

}  // namespace gridnav::plan_bench
