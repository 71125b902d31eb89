#pragma once
// Random numbers and logarithms that give the same bits on every platform, for the planners'
// reproducibility: a seed gives the same tree with any standard library and any math library.
#include <random>

namespace gridnav {

// A uniform double in [0, 1) from the top 53 bits of one 64-bit draw: the same value from the same
// bits on every platform (std::uniform_real_distribution's algorithm is left to the library).
double uniform01(std::mt19937_64& rng);

// ln x for finite x > 0 from frexp, +, -, *, / only, each exact or correctly rounded in IEEE 754, so
// that it does not depend on the math library's log. Within a few ulps of std::log.
double portable_log(double x);

}  // namespace gridnav
