#pragma once
// A dense 2D occupancy map in log-odds: the state of a binary Bayes filter per cell.
#include <algorithm>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/types.hpp"

namespace gridnav {

// Every cell starts at the prior log-odds. An update adds a measurement's log-likelihood ratio and
// clamps the result to [clamp_min, clamp_max] (float arithmetic, as OctoMap). A cell is "unknown"
// while its value equals the prior exactly: is_known_value() is that rule, and everything that asks
// (the known mask, thresholding for a planner) asks it.
class LogOddsGrid {
public:
    // Default clamping bounds: far beyond what a few dozen updates of the canonical model reach, so
    // that the canonical scenario is never clamped, yet finite so that probabilities stay in (0, 1).
    static constexpr float kDefaultClampMin = -20.0f;
    static constexpr float kDefaultClampMax = 20.0f;

    // Throws std::invalid_argument for a bad geometry (see GridGeometry), a non-finite prior, or
    // clamping bounds that are not ordered clamp_min <= prior <= clamp_max.
    explicit LogOddsGrid(const GridGeometry& geometry, float prior_log_odds = 0.0f,
                         float clamp_min = kDefaultClampMin, float clamp_max = kDefaultClampMax);

    const GridGeometry& geometry() const { return geometry_; }
    float prior_log_odds() const { return prior_; }
    float clamp_min() const { return clamp_min_; }
    float clamp_max() const { return clamp_max_; }
    // Throws std::invalid_argument unless clamp_min <= prior <= clamp_max; existing values are kept.
    void set_clamping(float clamp_min, float clamp_max);

    // Single-cell access; throws std::out_of_range outside the grid.
    float log_odds(const Cell& c) const;
    void set_log_odds(const Cell& c, float value);
    double probability(const Cell& c) const;
    // Known: observed, i.e. its value differs from the prior. Throws std::out_of_range outside the grid.
    bool is_known(const Cell& c) const;
    // The rule itself, for a value of this grid.
    bool is_known_value(float log_odds) const { return log_odds != prior_; }

    // Whole-grid conversions into a caller's buffer of cell_count() values, row-major [iy, ix] (the
    // layout of data()): occupancy probabilities, and is_known_value per cell.
    void fill_probabilities(double* out) const;
    void fill_known_mask(bool* out) const;

    // Bayes update of one cell inside the grid (unchecked: the caller has checked the index).
    void add(long long linear_index, float update) {
        float& v = data_.data()[linear_index];
        v = clamped_sum(v, update, clamp_min_, clamp_max_);
    }
    // The arithmetic of add(), for inner loops that hold the bounds in registers: value + update in
    // float, clamped to [lo, hi].
    static float clamped_sum(float value, float update, float lo, float hi) {
        // max then min: two branch-free instructions (a cell that is clamped is not rare).
        return std::min(std::max(value + update, lo), hi);
    }

    // Every cell back to the prior.
    void reset();

    LogOddsMatrix& data() { return data_; }
    const LogOddsMatrix& data() const { return data_; }
    // Bytes held by the map itself (the dense float storage).
    std::size_t memory_bytes() const { return static_cast<std::size_t>(data_.size()) * sizeof(float); }

private:
    GridGeometry geometry_;
    float prior_;
    float clamp_min_;
    float clamp_max_;
    LogOddsMatrix data_;
};

// p = 1 / (1 + exp(-l)).
double log_odds_to_probability(double log_odds);
// l = log(p / (1 - p)); throws std::invalid_argument unless 0 < p < 1.
double probability_to_log_odds(double probability);

}  // namespace gridnav
