#include "gridnav/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/memory_budget.hpp"

namespace gridnav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One dimension of Felzenszwalb & Huttenlocher (2012): d[q] = min over p of (q - p)^2 + f[p], over
// the sites p where f is finite. The lower envelope of the parabolas is built from the left; z[k] is
// where parabola k starts to be the lowest. Every input is an integer below 2^26, so the numerators
// are exact; a boundary s that is not an integer lies at least 1/(2n) away from one, far beyond
// rounding, and one that is an integer is a tie that both parabolas answer alike: the result is exact.
class Envelope1D {
public:
    explicit Envelope1D(int n) : v_(n), z_(n + 1), f_(n), d_(n) {}

    double* input() { return f_.data(); }
    const double* output() const { return d_.data(); }

    void run(int n) {
        int k = -1;
        for (int q = 0; q < n; ++q) {
            if (!std::isfinite(f_[q])) continue;
            if (k < 0) {
                k = 0;
                v_[0] = q;
                z_[0] = -kInf;
                z_[1] = kInf;
                continue;
            }
            const double fq = f_[q] + static_cast<double>(q) * q;
            double s;
            while (true) {
                const int p = v_[k];
                s = (fq - (f_[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
                if (s <= z_[k]) {
                    --k;  // never below 0: z_[0] is -inf
                } else {
                    break;
                }
            }
            ++k;
            v_[k] = q;
            z_[k] = s;
            z_[k + 1] = kInf;
        }
        if (k < 0) {
            for (int q = 0; q < n; ++q) d_[q] = kInf;
            return;
        }
        k = 0;
        for (int q = 0; q < n; ++q) {
            while (z_[k + 1] < q) ++k;
            const double dq = static_cast<double>(q - v_[k]);
            d_[q] = dq * dq + f_[v_[k]];
        }
    }

private:
    std::vector<int> v_;
    std::vector<double> z_;
    std::vector<double> f_;
    std::vector<double> d_;
};

// Squared distance transform of "value != 0" in a row-major uint8 matrix.
DistanceMatrix squared_edt(const OccupancyMatrix& occupied, const char* caller) {
    const int h = static_cast<int>(occupied.rows());
    const int w = static_cast<int>(occupied.cols());
    require_memory(static_cast<double>(h) * w * sizeof(double),
                   "the distance transform of a " + std::to_string(w) + " x " + std::to_string(h) + " grid", caller);
    DistanceMatrix out(h, w);
    Envelope1D col(h);
    for (int ix = 0; ix < w; ++ix) {
        double* f = col.input();
        for (int iy = 0; iy < h; ++iy) f[iy] = occupied(iy, ix) ? 0.0 : kInf;
        col.run(h);
        for (int iy = 0; iy < h; ++iy) out(iy, ix) = col.output()[iy];
    }
    Envelope1D row(w);
    for (int iy = 0; iy < h; ++iy) {
        double* f = row.input();
        for (int ix = 0; ix < w; ++ix) f[ix] = out(iy, ix);
        row.run(w);
        for (int ix = 0; ix < w; ++ix) out(iy, ix) = row.output()[ix];
    }
    return out;
}

}  // namespace

DistanceMatrix squared_distance_transform(const OccupancyGrid& grid) {
    return squared_edt(grid.data(), "squared_distance_transform");
}

DistanceMatrix distance_transform(const OccupancyGrid& grid) {
    DistanceMatrix d = squared_edt(grid.data(), "distance_transform");
    const double res = grid.geometry().resolution();
    for (Eigen::Index i = 0; i < d.size(); ++i) d.data()[i] = std::sqrt(d.data()[i]) * res;
    return d;
}

OccupancyGrid inflate_obstacles(const OccupancyGrid& grid, double radius) {
    if (!std::isfinite(radius) || radius < 0.0) {
        throw std::invalid_argument("inflate_obstacles: radius must be finite and >= 0, got " + format_number(radius));
    }
    // The copy, the grown obstacles and their squared distances, per cell.
    require_memory(static_cast<double>(grid.geometry().cell_count()) * (2 * sizeof(std::uint8_t) + sizeof(double)),
                   "inflating a " + grid.geometry().describe(), "inflate_obstacles");
    OccupancyGrid out = grid;
    if (radius == 0.0) return out;
    const OccupancyMatrix& in = grid.data();
    const int h = static_cast<int>(in.rows());
    const int w = static_cast<int>(in.cols());
    // The square-to-square distance between cells (dx, dy) apart is |(max(|dx|-1, 0), max(|dy|-1, 0))|:
    // the centre distance to the nearest of the 3 x 3 cells around the obstacle cell. So the centre
    // distance transform of the obstacles grown by their 8 neighbours is the square distance.
    OccupancyMatrix grown = OccupancyMatrix::Zero(h, w);
    for (int iy = 0; iy < h; ++iy) {
        for (int ix = 0; ix < w; ++ix) {
            if (!in(iy, ix)) continue;
            for (int y = std::max(0, iy - 1); y <= std::min(h - 1, iy + 1); ++y) {
                for (int x = std::max(0, ix - 1); x <= std::min(w - 1, ix + 1); ++x) grown(y, x) = 1;
            }
        }
    }
    const DistanceMatrix d2 = squared_edt(grown, "inflate_obstacles");
    const double r = radius / grid.geometry().resolution();
    const double r2 = r * r;
    OccupancyMatrix& o = out.data();
    for (Eigen::Index i = 0; i < o.size(); ++i) {
        // A neighbour touches the obstacle (square distance 0): inside any radius > 0, even one whose
        // square underflows to 0.
        const double d = d2.data()[i];
        if (d == 0.0 ? radius > 0.0 : d < r2) o.data()[i] = 1;
    }
    return out;
}

}  // namespace gridnav
