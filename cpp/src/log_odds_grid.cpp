#include "gridnav/log_odds_grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/memory_budget.hpp"

namespace gridnav {

namespace {
void check_bounds(float clamp_min, float prior, float clamp_max, const char* caller) {
    if (std::isnan(clamp_min) || std::isnan(clamp_max) || !(clamp_min <= prior && prior <= clamp_max)) {
        throw std::invalid_argument(std::string(caller) + ": need clamp_min <= prior <= clamp_max, got " +
                                    format_number(clamp_min) + ", " + format_number(prior) + ", " +
                                    format_number(clamp_max));
    }
}

void check_cell(const GridGeometry& g, const Cell& c, const char* caller) {
    if (!g.contains(c)) {
        throw std::out_of_range(std::string(caller) + ": cell (" + std::to_string(c.ix) + ", " +
                                std::to_string(c.iy) + ") outside the " + g.describe());
    }
}
}  // namespace

LogOddsGrid::LogOddsGrid(const GridGeometry& geometry, float prior_log_odds, float clamp_min, float clamp_max)
    : geometry_(geometry), prior_(prior_log_odds), clamp_min_(clamp_min), clamp_max_(clamp_max) {
    if (!std::isfinite(prior_log_odds)) {
        throw std::invalid_argument("LogOddsGrid: prior_log_odds must be finite");
    }
    check_bounds(clamp_min, prior_log_odds, clamp_max, "LogOddsGrid");
    require_memory(static_cast<double>(geometry.cell_count()) * sizeof(float), "a " + geometry.describe(),
                   "LogOddsGrid");
    data_ = LogOddsMatrix::Constant(geometry.height(), geometry.width(), prior_);
}

void LogOddsGrid::set_clamping(float clamp_min, float clamp_max) {
    check_bounds(clamp_min, prior_, clamp_max, "LogOddsGrid.set_clamping");
    clamp_min_ = clamp_min;
    clamp_max_ = clamp_max;
}

float LogOddsGrid::log_odds(const Cell& c) const {
    check_cell(geometry_, c, "LogOddsGrid.log_odds");
    return data_(c.iy, c.ix);
}

void LogOddsGrid::set_log_odds(const Cell& c, float value) {
    check_cell(geometry_, c, "LogOddsGrid.set_log_odds");
    if (std::isnan(value)) throw std::invalid_argument("LogOddsGrid.set_log_odds: value is NaN");
    data_(c.iy, c.ix) = value;
}

double LogOddsGrid::probability(const Cell& c) const { return log_odds_to_probability(log_odds(c)); }

bool LogOddsGrid::is_known(const Cell& c) const {
    check_cell(geometry_, c, "LogOddsGrid.is_known");
    return is_known_value(data_(c.iy, c.ix));
}

void LogOddsGrid::fill_probabilities(double* out) const {
    const float* in = data_.data();
    const long long n = geometry_.cell_count();
    for (long long i = 0; i < n; ++i) out[i] = log_odds_to_probability(in[i]);
}

void LogOddsGrid::fill_known_mask(bool* out) const {
    const float* in = data_.data();
    const long long n = geometry_.cell_count();
    for (long long i = 0; i < n; ++i) out[i] = is_known_value(in[i]);
}

void LogOddsGrid::reset() { data_.setConstant(prior_); }

double log_odds_to_probability(double log_odds) { return 1.0 / (1.0 + std::exp(-log_odds)); }

double probability_to_log_odds(double probability) {
    if (!(probability > 0.0 && probability < 1.0)) {
        throw std::invalid_argument("probability_to_log_odds: probability must lie in (0, 1), got " +
                                    format_number(probability));
    }
    return std::log(probability / (1.0 - probability));
}

}  // namespace gridnav
