#pragma once
// Real laser scans (a whole CARMEN log, written as beam endpoints by tests/make_real_scan_fixture.py
// --all) into gridnav and into OctoMap, timed: gridnav's per-scan and per-beam endpoint insertion
// beside OctoMap's insertPointCloud and insertRay, on the same scans, grid and sensor model.
#include <string>

#include "../../tests/cpp/real_scan_file.hpp"

namespace gridnav::bench {

enum class RealVariant {
    Setup,         // nothing: the process's memory with the inputs alone
    PerScan,       // ScanInserter::insert_endpoints, InsertMode::PerScan, scan by scan
    PerBeam,       // the same, InsertMode::PerBeam
    OctomapCloud,  // OcTree::insertPointCloud per scan
    OctomapRay,    // OcTree::insertRay per beam
};

// Throws std::invalid_argument for an unknown name.
RealVariant parse_real_variant(const std::string& name);
const char* real_variant_name(RealVariant v);

struct RealRunSpec {
    double resolution = 0.05;  // metres per cell, for both libraries
    double max_range = 30.0;   // metres; longer beams (the no-return readings) are misses
    long long scans = 0;       // the first `scans` of the file; 0: all
    int repeat = 1;            // runs on fresh maps, in one process; the median is reported
};

struct RealRunResult {
    long long scans = 0, rays = 0, hits = 0;
    double seconds = 0.0;         // the median over the repeats
    long long cell_updates = -1;  // gridnav's (free + occupied); -1 for OctoMap (not counted)
    long long map_bytes = 0;      // the map structure after the last run
    long long scratch_bytes = 0;  // gridnav's ScanScratch after the last run (0 for OctoMap)
    long long cells = 0;          // cells of gridnav's grid (the same area for OctoMap)
};

// The scans of `file` (the format of tests/cpp/real_scan_file.hpp) inserted in one way. Both
// libraries use OctoMap's default sensor model and clamping (prob_hit 0.7, prob_miss 0.4, clamping
// 0.12 .. 0.97), as `gridnav carmen` does; gridnav's grid covers every beam (test::covering_grid),
// and OctoMap gets the same endpoints as float points in one z-plane. Only the insertion is timed.
RealRunResult run_real_scans(RealVariant v, const test::RealScans& scans, const RealRunSpec& spec);

}  // namespace gridnav::bench
