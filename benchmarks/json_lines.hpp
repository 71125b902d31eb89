#pragma once
// The output of both benchmark executables (gridnav_bench, gridnav_plan_bench): one JSON object per
// line on stdout, which the Python sections (benchmarks/*.py) read with json.loads. nlohmann-json
// escapes the strings and writes each double in the shortest form that parses back to the same
// value; NaN and infinity (a planner without a path, a time never reached), which JSON cannot
// carry, it writes as null.
#include <iostream>

#include <nlohmann/json.hpp>

namespace gridnav::bench_io {

// Keys in the order the code writes them, so that a line reads like the code that wrote it.
using JsonLine = nlohmann::ordered_json;

// Flushed at once, so that a driver sees a long sweep's lines as they are measured.
inline void print_json_line(const JsonLine& line) { std::cout << line.dump() << std::endl; }

}  // namespace gridnav::bench_io
