#include "gridnav/path_shortcut.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gridnav/portable_random.hpp"
#include "gridnav/segment_check.hpp"

namespace gridnav {

namespace {

using Polyline = std::vector<Vector2>;

constexpr int kMaxRounds = 32;
constexpr int kAttemptsPerVertex = 20;

double length_of(const Polyline& p) {
    double sum = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) sum += (p[i] - p[i - 1]).norm();
    return sum;
}

// From each kept vertex, the farthest later vertex in straight sight.
Polyline greedy_pass(const OccupancyGrid& grid, const Polyline& p) {
    Polyline out{p.front()};
    std::size_t i = 0;
    while (i + 1 < p.size()) {
        std::size_t j = p.size() - 1;
        while (j > i + 1 && !segment_is_free(grid, p[i], p[j])) --j;  // j = i + 1 is a segment of the path
        out.push_back(p[j]);
        i = j;
    }
    return out;
}

// The segment that arc length s (in [0, total)) falls on, and the point there.
std::size_t locate(const Polyline& p, const std::vector<double>& cumulative, double s, Vector2& point) {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), s) -
                                                   cumulative.begin());
    const std::size_t seg = std::min(k == 0 ? 0 : k - 1, p.size() - 2);
    const double len = cumulative[seg + 1] - cumulative[seg];
    const double t = len > 0.0 ? std::min(std::max((s - cumulative[seg]) / len, 0.0), 1.0) : 0.0;
    point = p[seg] + (p[seg + 1] - p[seg]) * t;
    return seg;
}

// Appends q unless it repeats the last point: no zero-length segments.
void append(Polyline& out, const Vector2& q) {
    if (out.empty() || out.back() != q) out.push_back(q);
}

Polyline random_pass(const OccupancyGrid& grid, Polyline p, std::mt19937_64& rng) {
    const long long attempts = kAttemptsPerVertex * static_cast<long long>(p.size());
    std::vector<double> cumulative;
    double current = length_of(p);
    for (long long a = 0; a < attempts && p.size() >= 3; ++a) {
        cumulative.assign(1, 0.0);
        for (std::size_t i = 1; i < p.size(); ++i) cumulative.push_back(cumulative.back() + (p[i] - p[i - 1]).norm());
        double s1 = uniform01(rng) * cumulative.back();
        double s2 = uniform01(rng) * cumulative.back();
        if (s2 < s1) std::swap(s1, s2);
        Vector2 q1, q2;
        const std::size_t i1 = locate(p, cumulative, s1, q1);
        const std::size_t i2 = locate(p, cumulative, s2, q2);
        if (i1 == i2) continue;  // one segment: straight already
        // p[0..i1], q1, q2, p[i2+1..]: the three segments around the shortcut are new and checked.
        if (!segment_is_free(grid, p[i1], q1) || !segment_is_free(grid, q1, q2) ||
            !segment_is_free(grid, q2, p[i2 + 1])) {
            continue;
        }
        Polyline candidate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
        append(candidate, q1);
        append(candidate, q2);
        for (std::size_t i = i2 + 1; i < p.size(); ++i) append(candidate, p[i]);
        const double length = length_of(candidate);
        if (length < current) {
            p.swap(candidate);
            current = length;
        }
    }
    return p;
}

}  // namespace

double polyline_length(const Points2& path) {
    double sum = 0.0;
    for (Eigen::Index i = 1; i < path.rows(); ++i) sum += (path.row(i) - path.row(i - 1)).norm();
    return sum;
}

Points2 shortcut_path(const OccupancyGrid& grid, const Points2& path, std::mt19937_64& rng) {
    if (path.rows() < 3) return path;
    Polyline p;
    for (Eigen::Index i = 0; i < path.rows(); ++i) p.push_back(path.row(i).transpose());
    double length = length_of(p);
    const double original = length;
    for (int round = 0; round < kMaxRounds; ++round) {
        Polyline next = random_pass(grid, greedy_pass(grid, p), rng);
        const double next_length = length_of(next);
        if (!(next_length < length)) break;
        p.swap(next);
        length = next_length;
    }
    Points2 out(static_cast<Eigen::Index>(p.size()), 2);
    for (std::size_t i = 0; i < p.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
    // Rounding never makes the result longer than the input, as polyline_length measures both.
    return polyline_length(out) <= polyline_length(path) && length <= original ? out : path;
}

}  // namespace gridnav
