#pragma once
// Real laser scans as beam endpoints, in the text format that tests/make_real_scan_fixture.py writes
// (its header documents the format; the script reads the log with gridnav's CARMEN reader, so that
// no C++ code parses CARMEN). Read by the OctoMap cross-validation on real scans and by the real-log
// benchmark (benchmarks/cpp/real_scans.cpp), which maps the whole log in this format.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/types.hpp"

namespace gridnav::test {

// The scans in the layout of ScanInserter::insert_endpoint_scans: scan i's beams are the rows
// offsets[i] .. offsets[i+1] - 1 of `ends`.
struct RealScans {
    std::vector<long long> index;       // each scan's index in its log
    Points2 origins;                    // (S, 2) the laser's position, metres
    Points2 ends;                       // (N, 2) beam endpoints, metres
    Offsets offsets;                    // (S + 1,)
    std::vector<std::uint8_t> no_return;  // (N,) 1 for a no-return reading (its endpoint is far along the beam)

    long long scan_count() const { return static_cast<long long>(index.size()); }
    long long beam_count() const { return ends.rows(); }
    long long first_beam(long long s) const { return offsets[s]; }
    long long beams_of(long long s) const { return offsets[s + 1] - offsets[s]; }
    Points2 scan_ends(long long s) const { return ends.middleRows(offsets[s], beams_of(s)); }
};

namespace real_scan_detail {

[[noreturn]] inline void fail(const std::string& path, long long line, const std::string& what) {
    throw std::runtime_error(path + ": line " + std::to_string(line) + ": " + what);
}

// The whole token as a finite double; strtod rounds correctly, so the writer's shortest round-trip
// text gives back the writer's double exactly.
inline double number(const std::string& token, const std::string& path, long long line) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(token.c_str(), &end);
    if (token.empty() || end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v)) {
        fail(path, line, "expected a finite number, got '" + token + "'");
    }
    return v;
}

}  // namespace real_scan_detail

// Throws std::runtime_error naming the file and line for a file that cannot be opened or does not
// follow the format (a wrong keyword, a count that does not match, a value that is not a number).
inline RealScans read_real_scans(const std::string& path) {
    using real_scan_detail::fail;
    using real_scan_detail::number;
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::string text;
    long long line_no = 0;
    // The next line that is not a comment, split into words.
    auto next = [&](std::vector<std::string>& words) {
        while (std::getline(in, text)) {
            ++line_no;
            if (text.empty() || text[0] == '#') continue;
            std::istringstream ws(text);
            words.clear();
            for (std::string w; ws >> w;) words.push_back(w);
            return true;
        }
        return false;
    };
    std::vector<std::string> w;
    if (!next(w) || w.size() != 2 || w[0] != "scans") fail(path, line_no, "expected 'scans S'");
    const long long scans = static_cast<long long>(number(w[1], path, line_no));
    if (scans < 1) fail(path, line_no, "expected at least one scan");
    RealScans r;
    r.origins.resize(scans, 2);
    r.offsets.resize(scans + 1);
    r.offsets[0] = 0;
    std::vector<double> ends;
    for (long long s = 0; s < scans; ++s) {
        if (!next(w) || w.size() != 5 || w[0] != "scan") fail(path, line_no, "expected 'scan INDEX B OX OY'");
        r.index.push_back(static_cast<long long>(number(w[1], path, line_no)));
        const long long beams = static_cast<long long>(number(w[2], path, line_no));
        if (beams < 1) fail(path, line_no, "expected at least one beam");
        r.origins(s, 0) = number(w[3], path, line_no);
        r.origins(s, 1) = number(w[4], path, line_no);
        for (long long k = 0; k < beams; ++k) {
            if (!next(w) || w.size() != 3 || (w[2] != "0" && w[2] != "1")) fail(path, line_no, "expected 'EX EY M'");
            ends.push_back(number(w[0], path, line_no));
            ends.push_back(number(w[1], path, line_no));
            r.no_return.push_back(w[2] == "1");
        }
        r.offsets[s + 1] = r.offsets[s] + beams;
    }
    if (next(w)) fail(path, line_no, "expected the end of the file after " + std::to_string(scans) + " scans");
    r.ends = Eigen::Map<const Points2>(ends.data(), static_cast<Eigen::Index>(ends.size() / 2), 2);
    return r;
}

// The grid every beam of the scans can touch at `max_range`: the origins' box widened by max_range
// and a metre, its origin on whole metres. Whole metres are boundaries of OctoMap's keys at any
// resolution that divides a metre (coordToKey floors x / resolution from 0), so that each cell of
// this grid is one OctoMap key.
inline GridGeometry covering_grid(const RealScans& s, double max_range, double resolution) {
    const double reach = max_range + 1.0;
    const double x0 = std::floor(s.origins.col(0).minCoeff() - reach), y0 = std::floor(s.origins.col(1).minCoeff() - reach);
    const double x1 = s.origins.col(0).maxCoeff() + reach, y1 = s.origins.col(1).maxCoeff() + reach;
    return GridGeometry(static_cast<int>(std::ceil((x1 - x0) / resolution)), static_cast<int>(std::ceil((y1 - y0) / resolution)),
                        resolution, x0, y0);
}

// A file under tests/data, found from this header so that the tests run from any working directory.
inline std::string test_data_file(const std::string& name) {
    return (std::filesystem::path(__FILE__).parent_path() / ".." / "data" / name).string();
}

}  // namespace gridnav::test
