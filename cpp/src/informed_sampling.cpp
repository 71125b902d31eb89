#include "gridnav/informed_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "gridnav/portable_random.hpp"

namespace gridnav {

InformedSampler::InformedSampler(const Vector2& start, const Vector2& goal)
    : centre_((start + goal) * 0.5), axis_(1.0, 0.0), c_min_((goal - start).norm()) {
    if (c_min_ > 0.0) axis_ = (goal - start) / c_min_;
}

double InformedSampler::measure(double c_best) const {
    if (!(c_best > c_min_)) return 0.0;
    constexpr double kPi = 3.14159265358979323846;
    return kPi * (c_best * 0.5) * (std::sqrt(c_best * c_best - c_min_ * c_min_) * 0.5);
}

bool InformedSampler::sample(std::mt19937_64& rng, double c_best, Vector2& out) const {
    const double a = c_best * 0.5;
    const double b = std::sqrt(std::max(c_best * c_best - c_min_ * c_min_, 0.0)) * 0.5;
    for (int draw = 0; draw < 64; ++draw) {
        const double u = 2.0 * uniform01(rng) - 1.0;
        const double v = 2.0 * uniform01(rng) - 1.0;
        if (u * u + v * v > 1.0) continue;
        // (a u, b v) in the ellipse's own frame, then rotated by the axis (cos, sin) = axis_.
        const double x = a * u;
        const double y = b * v;
        out = centre_ + Vector2(axis_.x() * x - axis_.y() * y, axis_.y() * x + axis_.x() * y);
        return true;
    }
    return false;
}

}  // namespace gridnav
