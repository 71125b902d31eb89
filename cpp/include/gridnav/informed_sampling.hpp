#pragma once
// Direct sampling of the informed set of a shortest-path problem in the plane (Gammell, Srinivasa &
// Barfoot, IROS 2014 and IEEE TRO 2018): the points x with |x - start| + |x - goal| <= c_best, which
// alone can lie on a path shorter than c_best. In 2D the prolate hyperspheroid is the ellipse with
// foci start and goal, transverse diameter c_best and conjugate diameter sqrt(c_best^2 - c_min^2),
// c_min = |goal - start|.
#include <random>

#include "gridnav/types.hpp"

namespace gridnav {

class InformedSampler {
public:
    InformedSampler(const Vector2& start, const Vector2& goal);

    // |goal - start|: no path is shorter.
    double c_min() const { return c_min_; }
    // The ellipse's area pi a b (world units^2) for c_best; 0 when c_best <= c_min.
    double measure(double c_best) const;
    // A point drawn uniformly from the ellipse of c_best >= c_min: a point uniformly in the unit disc
    // (by rejection from its bounding square, acceptance pi/4, at most 64 pairs of uniform01 draws),
    // scaled by the semi-axes c_best / 2 and sqrt(c_best^2 - c_min^2) / 2, rotated onto the line from
    // start to goal and moved to its midpoint. Only +, -, *, / and sqrt, so the same bits everywhere.
    // Returns false (after the 64 pairs, with probability below 1e-42) without a point.
    bool sample(std::mt19937_64& rng, double c_best, Vector2& out) const;

private:
    Vector2 centre_;
    Vector2 axis_;  // unit vector from start to goal ((1, 0) when they coincide)
    double c_min_;
};

}  // namespace gridnav
