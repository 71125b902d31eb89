#include "gridnav/sensor_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/grid_geometry.hpp"

namespace gridnav {

SensorModel SensorModel::constant(double l_occ, double l_free) {
    if (!std::isfinite(l_occ) || !std::isfinite(l_free) || !(l_occ > 0.0) || !(l_free < 0.0)) {
        throw std::invalid_argument("SensorModel: need finite l_occ > 0 > l_free, got l_occ=" +
                                    format_number(l_occ) + ", l_free=" + format_number(l_free));
    }
    return SensorModel{static_cast<float>(l_occ), static_cast<float>(l_free)};
}

SensorModel SensorModel::from_probabilities(double p_hit_given_occupied, double p_hit_given_free) {
    auto check = [](double p, const char* name) {
        if (!(p > 0.0 && p < 1.0)) {
            throw std::invalid_argument(std::string("SensorModel.from_probabilities: ") + name +
                                        " must lie in (0, 1), got " + format_number(p));
        }
    };
    check(p_hit_given_occupied, "p_hit_given_occupied");
    check(p_hit_given_free, "p_hit_given_free");
    if (!(p_hit_given_occupied > p_hit_given_free)) {
        throw std::invalid_argument(
            "SensorModel.from_probabilities: need p_hit_given_occupied > p_hit_given_free (a sensor no "
            "better than chance carries no information)");
    }
    const double l_occ = std::log(p_hit_given_occupied / p_hit_given_free);
    const double l_free = -std::log((1.0 - p_hit_given_free) / (1.0 - p_hit_given_occupied));
    return SensorModel{static_cast<float>(l_occ), static_cast<float>(l_free)};
}

}  // namespace gridnav
