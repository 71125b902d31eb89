#include "bench_problem.hpp"

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <vector>

#include "gridnav/movingai.hpp"

namespace gridnav::plan_bench {

BenchProblem canonical_problem() {
    OccupancyGrid grid(GridGeometry(1000, 1000, 1.0, 0.5, 0.5));
    grid.add_rectangle(250, 250, 500, 500);
    return BenchProblem{"canonical", grid, Vector2(70, 422), Vector2(658, 435), 25.0, 10.0,
                        std::numeric_limits<double>::quiet_NaN()};
}

BenchProblem movingai_problem(const std::string& map_path, const std::string& scen_path, int index, double step,
                              double goal_radius) {
    const std::vector<MovingAIQuery> queries = read_movingai_scenario(scen_path);
    if (index < 0 || index >= static_cast<int>(queries.size())) {
        throw std::runtime_error(scen_path + " has no query " + std::to_string(index));
    }
    const MovingAIQuery& q = queries[static_cast<std::size_t>(index)];
    OccupancyGrid grid = read_movingai_map(map_path);
    if (!grid.is_free_point(q.start.x(), q.start.y()) || !grid.is_free_point(q.goal.x(), q.goal.y())) {
        throw std::runtime_error(scen_path + ": query " + std::to_string(index) + " starts or ends on a blocked cell");
    }
    const std::string name = std::filesystem::path(map_path).filename().string() + "#" + std::to_string(index);
    return BenchProblem{name, grid, q.start, q.goal, step, goal_radius, q.octile_length};
}

BenchProblem map_query_problem(const std::string& map_path, const Vector2& start, const Vector2& goal, double step,
                               double goal_radius) {
    OccupancyGrid grid = read_movingai_map(map_path);
    if (!grid.is_free_point(start.x(), start.y()) || !grid.is_free_point(goal.x(), goal.y())) {
        throw std::runtime_error(map_path + ": the start or the goal is on a blocked cell");
    }
    const std::string name = std::filesystem::path(map_path).stem().string();
    return BenchProblem{name, grid, start, goal, step, goal_radius, std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace gridnav::plan_bench
