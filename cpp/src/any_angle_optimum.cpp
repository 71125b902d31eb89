#include "gridnav/any_angle_optimum.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gridnav/memory_budget.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav {

namespace {

constexpr double kNudgeCells = 1e-6;

// Convex corners of the blocked cells, each nudged into the free cell that sees it: a grid vertex
// where one of its four cells is blocked and the other three are free. Only blocked cells can
// have one, so only they are visited (a sparse map has few: the canonical one takes about 1 ms
// instead of the 16 M neighbour tests of visiting every vertex); cells outside the grid count as
// blocked but can never have one. The corners are sorted by vertex (row, column) and then by the
// free cell's side, the order in which the search meets its ties.
std::vector<Vector2> convex_corners(const OccupancyGrid& grid) {
    const GridGeometry& g = grid.geometry();
    auto free = [&](int ix, int iy) {
        const Cell c{ix, iy};
        return g.contains(c) && !grid.occupied_unchecked(c);
    };
    struct Corner {
        long long order;  // ((j * (width + 1) + i) * 4 + side), side = (dy + 1) * 2 + (dx + 1)
        Vector2 point;
    };
    const double nudge = kNudgeCells * g.resolution();
    std::vector<Corner> found;
    for (int by = 0; by < g.height(); ++by) {
        for (int bx = 0; bx < g.width(); ++bx) {
            if (!grid.occupied_unchecked(Cell{bx, by})) continue;
            for (int dy = -1; dy <= 0; ++dy) {
                for (int dx = -1; dx <= 0; ++dx) {
                    // The vertex (i, j) with this blocked cell diagonally opposite the free cell f.
                    const int i = bx + 1 + dx, j = by + 1 + dy;
                    const int fx = i + dx, fy = j + dy;
                    if (!free(fx, fy) || !free(bx, fy) || !free(fx, by)) continue;
                    const double sx = dx < 0 ? -1.0 : 1.0;  // toward f's centre
                    const double sy = dy < 0 ? -1.0 : 1.0;
                    const long long vertex = static_cast<long long>(j) * (g.width() + 1) + i;
                    found.push_back({vertex * 4 + (dy + 1) * 2 + (dx + 1),
                                     Vector2(g.origin_x() + i * g.resolution() + sx * nudge,
                                             g.origin_y() + j * g.resolution() + sy * nudge)});
                }
            }
        }
    }
    std::sort(found.begin(), found.end(), [](const Corner& a, const Corner& b) { return a.order < b.order; });
    std::vector<Vector2> corners;
    corners.reserve(found.size());
    for (const Corner& c : found) corners.push_back(c.point);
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
    // Every convex corner is one of the four of an occupied cell: the search's vertices, each with
    // its point (twice, while the corners are gathered), cost, predecessor and flag.
    require_memory((4.0 * static_cast<double>(grid.occupied_count()) + 2.0) *
                       (2 * sizeof(Vector2) + sizeof(double) + sizeof(std::size_t) + sizeof(char)),
                   "the visibility graph of " + grid.geometry().describe(), "any_angle_optimum");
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
