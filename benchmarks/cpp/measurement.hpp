#pragma once
// What a benchmark run reports: wall time of the measured part and the process's peak RSS (written as
// JSON lines with ../json_lines.hpp).
#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <string>

namespace gridnav::bench {

class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

// The most resident memory this process's image has held so far: VmHWM, not getrusage's ru_maxrss,
// which Linux carries over from the parent across fork and exec (a Python driver's tens of MB).
inline long long peak_rss_bytes() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6)) * 1024;  // "VmHWM:   1234 kB"
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<long long>(u.ru_maxrss) * 1024;
}

}  // namespace gridnav::bench
