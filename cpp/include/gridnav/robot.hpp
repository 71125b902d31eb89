#pragma once
// A robot with a heading: its footprint (footprint.hpp) and how it moves (motion_model.hpp), and how
// closely the certified check follows its arcs (FootprintChecker's tolerance, world units).
#include "gridnav/footprint.hpp"
#include "gridnav/motion_model.hpp"

namespace gridnav {

struct Robot {
    Footprint footprint;
    MotionModel motion;
    double check_tolerance = 0.0;  // > 0; the bindings default it to a twentieth of a cell
};

}  // namespace gridnav
