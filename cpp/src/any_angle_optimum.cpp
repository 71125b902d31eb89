#include "gridnav/any_angle_optimum.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gridnav/segment_check.hpp"

namespace gridnav {

namespace {

constexpr double kNudgeCells = 1e-6;

// Convex corners of the blocked cells, each nudged into the free cell that sees it.
std::vector<Vector2> convex_corners(const OccupancyGrid& grid) {
    const GridGeometry& g = grid.geometry();
    auto blocked = [&](int ix, int iy) {
        const Cell c{ix, iy};
        return !g.contains(c) || grid.occupied_unchecked(c);
    };
    const double nudge = kNudgeCells * g.resolution();
    std::vector<Vector2> corners;
    for (int j = 0; j <= g.height(); ++j) {
        for (int i = 0; i <= g.width(); ++i) {
            // The four cells at vertex (i, j): f = (i + dx, j + dy) for dx, dy in {-1, 0}.
            for (int dy = -1; dy <= 0; ++dy) {
                for (int dx = -1; dx <= 0; ++dx) {
                    const int fx = i + dx, fy = j + dy;
                    const int ox = i - 1 - dx, oy = j - 1 - dy;  // the cell diagonally opposite f
                    if (blocked(fx, fy) || blocked(ox, fy) || blocked(fx, oy) || !blocked(ox, oy)) continue;
                    const double sx = dx < 0 ? -1.0 : 1.0;  // toward f's centre
                    const double sy = dy < 0 ? -1.0 : 1.0;
                    corners.emplace_back(g.origin_x() + i * g.resolution() + sx * nudge,
                                         g.origin_y() + j * g.resolution() + sy * nudge);
                }
            }
        }
    }
    return corners;
}

}  // namespace

AnyAngleOptimum any_angle_optimum(const OccupancyGrid& grid, const Vector2& start, const Vector2& goal) {
    auto check = [&grid](const Vector2& p, const char* what) {
        const std::string problem = endpoint_problem(grid, p, what);
        if (!problem.empty()) throw std::invalid_argument("any_angle_optimum: " + problem);
    };
    check(start, "start");
    check(goal, "goal");
    std::vector<Vector2> points{start, goal};
    const std::vector<Vector2> corners = convex_corners(grid);
    points.insert(points.end(), corners.begin(), corners.end());
    const std::size_t n = points.size();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> cost(n, kInf);
    std::vector<std::size_t> previous(n, n);
    std::vector<char> settled(n, 0);
    AnyAngleOptimum result;
    result.corners = corners.size();

    using Entry = std::pair<double, std::size_t>;  // (cost + distance to the goal, vertex)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    cost[0] = 0.0;
    open.emplace((goal - start).norm(), 0);
    while (!open.empty()) {
        const std::size_t u = open.top().second;
        open.pop();
        if (settled[u]) continue;
        settled[u] = 1;
        if (u == 1) break;
        for (std::size_t w = 1; w < n; ++w) {
            if (settled[w]) continue;
            const double c = cost[u] + (points[w] - points[u]).norm();
            if (c >= cost[w]) continue;
            ++result.segment_checks;
            if (!segment_is_free(grid, points[u], points[w])) continue;
            cost[w] = c;
            previous[w] = u;
            open.emplace(c + (goal - points[w]).norm(), w);
        }
    }
    result.length = cost[1];
    if (cost[1] == kInf) {
        result.path.resize(0, 2);
        return result;
    }
    std::vector<std::size_t> order;
    for (std::size_t v = 1; v != n; v = previous[v]) order.push_back(v);
    result.path.resize(static_cast<Eigen::Index>(order.size()), 2);
    for (std::size_t k = 0; k < order.size(); ++k) {
        result.path.row(static_cast<Eigen::Index>(k)) = points[order[order.size() - 1 - k]].transpose();
    }
    return result;
}

}  // namespace gridnav
